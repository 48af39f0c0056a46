#include "cat/frame_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace percept::cat {

void LatencySamples::add(Micros sample_us) {
  ++seen_;
  if (samples_.size() < max_) {
    samples_.push_back(sample_us);
    return;
  }
  rng_ = rng_ * 6364136223846793005ull + 1442695040888963407ull;  // a 64-bit LCG step
  const std::uint64_t slot = (rng_ >> 11) % seen_;
  if (slot < max_) samples_[slot] = sample_us;
}

std::optional<Micros> LatencySamples::percentile(double p) const {
  if (samples_.empty()) return std::nullopt;
  std::vector<Micros> sorted = samples_;
  std::sort(sorted.begin(), sorted.end());
  const auto rank = static_cast<std::size_t>(std::ceil(p / 100.0 * static_cast<double>(sorted.size())));
  return sorted[std::clamp<std::size_t>(rank, 1, sorted.size()) - 1];
}

void FrameStats::add(const v1::Frame& frame, Micros t_receipt_us) {
  ++frames_;
  const std::uint64_t n = frame.frame_number();
  auto [it, first] = robots_.try_emplace(frame.robot_id());
  RobotFrames& r = it->second;
  ++r.frames;
  if (first) {
    r.last = n;
  } else if (n > r.last) {
    if (n > r.last + 1) {
      r.missing += n - r.last - 1;
      ++r.gaps;
    }
    r.last = n;
  } else if (r.last - n < kRestartSpan) {
    ++r.late;  // counted missing when it was skipped over
    if (r.missing > 0) --r.missing;
  } else {
    ++r.restarts;
    r.last = n;
  }
  if (frame.t_sent_us() != 0) from_sent_.add(t_receipt_us - frame.t_sent_us());
  if (frame.t_capture_us() != 0) from_capture_.add(t_receipt_us - frame.t_capture_us());
  if (frame.t_received_us() != 0) from_received_.add(t_receipt_us - frame.t_received_us());
  for (const auto& t : frame.timings()) stages_[t.stage()].add(t.duration_us());
}

std::uint64_t FrameStats::missing() const {
  std::uint64_t total = 0;
  for (const auto& [id, r] : robots_) total += r.missing;
  return total;
}

namespace {

std::string percentiles_line(const std::string& name, const LatencySamples& s) {
  const auto p50 = s.percentile(50), p99 = s.percentile(99);
  if (!p50) return name + " none";
  char line[160];
  std::snprintf(line, sizeof line, " p50=%.3f p99=%.3f samples=%llu", static_cast<double>(*p50) / 1e3,
                static_cast<double>(*p99) / 1e3, static_cast<unsigned long long>(s.count()));
  return name + line;
}

std::string latency_line(const char* name, const LatencySamples& s) {
  return percentiles_line(std::string("latency_") + name + "_ms", s);
}

}  // namespace

std::vector<std::string> FrameStats::summary() const {
  std::vector<std::string> lines;
  lines.push_back("frames=" + std::to_string(frames_) + " missing=" + std::to_string(missing()) +
                  " robots=" + std::to_string(robots_.size()));
  for (const auto& [id, r] : robots_) {
    lines.push_back("robot=" + std::to_string(id) + " frames=" + std::to_string(r.frames) +
                    " missing=" + std::to_string(r.missing) + " gaps=" + std::to_string(r.gaps) +
                    " late=" + std::to_string(r.late) + " restarts=" + std::to_string(r.restarts) +
                    " last_frame=" + std::to_string(r.last));
  }
  lines.push_back(latency_line("from_sent", from_sent_));
  lines.push_back(latency_line("from_received", from_received_));
  lines.push_back(latency_line("from_capture", from_capture_));
  for (const auto& [stage, samples] : stages_) lines.push_back(percentiles_line("stage_ms stage=" + stage, samples));
  return lines;
}

}  // namespace percept::cat
