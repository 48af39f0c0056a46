#include "freespace/floor_model.hpp"

#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <fmt/format.h>

namespace percept::freespace {
namespace {

constexpr const char* kMagic = "percept-floor";
constexpr int kVersion = 1;
constexpr int kMaxCells = 64 * 64;
constexpr int kMaxSide = 8192;
constexpr int kMaxBanks = 256;

ParseError bad(std::string code, std::string message, std::size_t at = 0) {
  return {std::move(code), "floor template file: " + std::move(message), at};
}

// Reads the byte string a piece at a time, never past its end.
struct Reader {
  const std::string& s;
  std::size_t at = 0;
  bool take(void* out, std::size_t n) {
    if (s.size() - at < n) return false;
    std::memcpy(out, s.data() + at, n);
    at += n;
    return true;
  }
};

void put_bytes(std::string& out, const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); }

void put_matrix(std::string& out, const cv::Mat& m, int rows, int cols, int type = CV_32F) {
  cv::Mat f = m.empty() ? cv::Mat::zeros(rows, cols, type) : m;
  for (int r = 0; r < rows; ++r) {
    put_bytes(out, f.ptr<float>(r), sizeof(float) * static_cast<std::size_t>(cols * f.channels()));
  }
}

enum class Take { kOk, kShort, kBadValue };

Take take_matrix(Reader& in, cv::Mat& m, int rows, int cols, int type = CV_32F) {
  m.create(rows, cols, type);
  for (int r = 0; r < rows; ++r) {
    if (!in.take(m.ptr<float>(r), sizeof(float) * static_cast<std::size_t>(cols * m.channels()))) return Take::kShort;
  }
  return cv::checkRange(m, true, nullptr, 0, 1e12) ? Take::kOk : Take::kBadValue;
}

Result<FloorBank> take_bank(Reader& in, const FloorModel& m, int index) {
  FloorBank b;
  double tilt = 0;
  float spread = 0;
  std::uint8_t has[64];
  const auto cut = [&] { return bad("truncated", fmt::format("bank {} is cut short", index), in.at); };
  if (!in.take(&tilt, sizeof tilt) || !in.take(&spread, sizeof spread) || !in.take(&b.paint, sizeof b.paint) ||
      !in.take(&b.paint_cut, sizeof b.paint_cut) || !in.take(&b.row_step, sizeof b.row_step) ||
      !in.take(has, static_cast<std::size_t>(m.rows))) {
    return cut();
  }
  const bool paint_ok = std::isfinite(b.paint[0]) && std::isfinite(b.paint[1]) && std::isfinite(b.paint[2]) &&
                        b.paint[0] >= 0 && b.paint[1] >= 0 && b.paint[2] >= 0 && b.paint[0] < 1e3 &&
                        b.paint[1] < 1e3 && b.paint[2] < 1e3 && std::isfinite(b.paint_cut) &&
                        b.paint_cut >= 0 && b.paint_cut < 1e4 && b.row_step >= 1 && b.row_step <= 16;
  if (!std::isfinite(tilt) || std::fabs(tilt) > 90 || !std::isfinite(spread) || spread < 0 || !paint_ok) {
    return bad("bad_value", fmt::format("bank {} has a tilt, spread, paint or row step out of range", index), in.at);
  }
  b.tilt_deg = tilt;
  b.spread = spread;
  const int cw = m.image.width / m.cols, ch = m.image.height / m.rows;
  b.templates.resize(static_cast<std::size_t>(m.rows));
  for (int r = 0; r < m.rows; ++r) {
    if (has[r] > 1) return bad("bad_value", fmt::format("bank {} row {}: flag {} is not 0 or 1", index, r, has[r]), in.at);
    if (!has[r]) continue;
    cv::Mat t(ch, cw, CV_8UC3);
    for (int y = 0; y < ch; ++y) {
      if (!in.take(t.ptr(y), static_cast<std::size_t>(cw) * 3)) return cut();
    }
    b.templates[static_cast<std::size_t>(r)] = t;
  }
  for (auto [mat, type] : {std::pair{&b.expected_sad, CV_32F}, std::pair{&b.colour, CV_32FC3}, std::pair{&b.cut, CV_32F}}) {
    const Take t = take_matrix(in, *mat, m.rows, m.cols, type);
    if (t == Take::kShort) return cut();
    if (t == Take::kBadValue) return bad("bad_value", fmt::format("bank {}: a value is negative or not a number", index), in.at);
  }
  for (int i = 0; i < m.rows * m.cols; ++i) {  // E divides: a cell's is 0 (not evaluated) or a real SAD
    const float e = b.expected_sad.at<float>(i / m.cols, i % m.cols);
    if (e != 0 && e < 0.25f) return bad("bad_value", fmt::format("bank {}: E of cell {} is {}, under 0.25", index, i, e), in.at);
  }
  return b;
}

}  // namespace

const cv::Scalar& FloorBank::template_mean(int row) const {
  if (means_.size() != templates.size()) {
    means_.clear();
    for (const auto& t : templates) means_.push_back(t.empty() ? cv::Scalar() : cv::mean(t));
  }
  return means_[static_cast<std::size_t>(row)];
}

void FloorBank::cell_template(int row, int col, double gain, cv::Mat& out) const {
  const cv::Mat& t = templates[static_cast<std::size_t>(row)];
  if (t.empty()) {
    out.release();
    return;
  }
  const cv::Scalar& mean = template_mean(row);
  const cv::Vec3f want = colour.at<cv::Vec3f>(row, col);
  cv::Scalar scale;
  for (int k = 0; k < 3; ++k) scale[k] = mean[k] > 0.5 ? gain * want[k] / mean[k] : gain;
  cv::multiply(t, scale, out, 1.0, CV_8UC3);  // saturating
}

cv::Mat FloorBank::cell_template(int row, int col, double gain) const {
  cv::Mat out;
  cell_template(row, col, gain, out);
  return out;
}

std::optional<cv::Vec3b> FloorBank::cell_paint(int row, int col, double gain) const {
  if (!has_paint()) return std::nullopt;
  const cv::Vec3f v = paint.mul(colour.at<cv::Vec3f>(row, col)) * static_cast<float>(gain);
  return cv::Vec3b(cv::saturate_cast<std::uint8_t>(v[0]), cv::saturate_cast<std::uint8_t>(v[1]),
                   cv::saturate_cast<std::uint8_t>(v[2]));
}

double FloorBank::intensity(int row, int col) const {
  const cv::Vec3f c = colour.at<cv::Vec3f>(row, col);
  return (static_cast<double>(c[0]) + c[1] + c[2]) / 3.0;
}

const FloorBank* FloorModel::bank_for(double tilt_deg, double tolerance_deg) const {
  const FloorBank* best = nullptr;
  for (const auto& b : banks) {
    if (!best || std::fabs(b.tilt_deg - tilt_deg) < std::fabs(best->tilt_deg - tilt_deg)) best = &b;
  }
  return best && std::fabs(best->tilt_deg - tilt_deg) <= tolerance_deg ? best : nullptr;
}

void FloorModel::put(FloorBank bank) {
  for (auto& b : banks) {
    if (std::fabs(b.tilt_deg - bank.tilt_deg) < 0.5) {
      b = std::move(bank);
      return;
    }
  }
  banks.push_back(std::move(bank));
}

std::string write_floor_model(const FloorModel& m) {
  std::string out = fmt::format("{} {} rows={} cols={} width={} height={} banks={}\n", kMagic, kVersion, m.rows, m.cols,
                                m.image.width, m.image.height, m.banks.size());
  for (const auto& b : m.banks) {
    put_bytes(out, &b.tilt_deg, sizeof b.tilt_deg);
    put_bytes(out, &b.spread, sizeof b.spread);
    put_bytes(out, &b.paint, sizeof b.paint);
    put_bytes(out, &b.paint_cut, sizeof b.paint_cut);
    put_bytes(out, &b.row_step, sizeof b.row_step);
    for (int r = 0; r < m.rows; ++r) out.push_back(b.row_has_floor(r) ? 1 : 0);
    for (int r = 0; r < m.rows; ++r) {
      if (!b.row_has_floor(r)) continue;
      const cv::Mat& t = b.templates[static_cast<std::size_t>(r)];
      for (int y = 0; y < t.rows; ++y) put_bytes(out, t.ptr(y), static_cast<std::size_t>(t.cols) * 3);
    }
    put_matrix(out, b.expected_sad, m.rows, m.cols);
    put_matrix(out, b.colour, m.rows, m.cols, CV_32FC3);
    put_matrix(out, b.cut, m.rows, m.cols);
  }
  return out;
}

Result<FloorModel> read_floor_model(const std::string& bytes) {
  const std::size_t eol = bytes.find('\n');
  if (eol == std::string::npos || eol > 200) return bad("bad_header", "no header line (is this a floor template file?)");
  const std::string line = bytes.substr(0, eol + 1);
  std::istringstream head(line);
  std::string magic;
  int version = 0;
  FloorModel m;
  std::size_t banks = 0;
  char rest = 0;
  head >> magic >> version;
  const std::streamoff pos = head ? static_cast<std::streamoff>(head.tellg()) : -1;
  const bool fields = pos > 0 &&
                      std::sscanf(line.c_str() + pos,
                                  " rows=%d cols=%d width=%d height=%d banks=%zu%c", &m.rows, &m.cols, &m.image.width,
                                  &m.image.height, &banks, &rest) == 6 && rest == '\n';
  if (magic != kMagic) return bad("bad_header", "not a floor template file (it does not start with 'percept-floor')");
  if (version != kVersion) return bad("bad_version", fmt::format("version {} (this build reads {})", version, kVersion));
  if (!fields) return bad("bad_header", "the header line should be 'rows=R cols=C width=W height=H banks=N'");
  if (m.rows < 1 || m.cols < 1 || m.rows > 64 || m.cols > 64 || m.rows * m.cols > kMaxCells || m.image.width < 2 * m.cols ||
      m.image.height < 2 * m.rows || m.image.width > kMaxSide || m.image.height > kMaxSide || banks > kMaxBanks) {
    return bad("bad_header", fmt::format("grid {}x{} on {}x{} with {} banks is out of range", m.rows, m.cols,
                                         m.image.width, m.image.height, banks));
  }
  Reader in{bytes, eol + 1};
  for (std::size_t i = 0; i < banks; ++i) {
    auto b = take_bank(in, m, static_cast<int>(i));
    if (!b) return b.error();
    m.banks.push_back(std::move(b).value());
  }
  if (in.at != bytes.size()) return bad("trailing_bytes", fmt::format("{} bytes after the last bank", bytes.size() - in.at), in.at);
  return m;
}

Result<FloorModel> load_floor_model(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  if (!f) return bad("missing", "cannot open '" + path + "' (capture one with perceptd --capture-floor)");
  std::ostringstream s;
  s << f.rdbuf();
  auto m = read_floor_model(s.str());
  if (!m) return ParseError{m.error().code, m.error().message + " ('" + path + "')", m.error().offset};
  return m;
}

void save_floor_model(const FloorModel& m, const std::string& path) {
  std::ofstream f(path, std::ios::binary | std::ios::trunc);
  const std::string bytes = write_floor_model(m);
  f.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!f) throw std::runtime_error("cannot write the floor template file '" + path + "'");
}

}  // namespace percept::freespace
