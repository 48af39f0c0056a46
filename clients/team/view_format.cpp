#include "team/view_format.hpp"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

#include "frame_text/names.hpp"

namespace percept::team {

std::optional<ViewFormat> view_format_from_name(std::string_view name) {
  if (name == "table") return ViewFormat::kTable;
  if (name == "json") return ViewFormat::kJson;
  return std::nullopt;
}

namespace {

// printf into a std::string.
[[gnu::format(printf, 1, 2)]] std::string fmt(const char* format, ...) {
  char buf[256];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(buf, sizeof buf, format, args);
  va_end(args);
  return n < 0 ? std::string() : std::string(buf, std::min<std::size_t>(static_cast<std::size_t>(n), sizeof buf - 1));
}

std::string kind(v1::ObjectKind k) { return std::string(frame_text::kind_name(k)); }
std::string thing(Thing t) { return t == Thing::kBall ? "ball" : "robot"; }

std::string table_robot(const RobotRow& r) {
  std::string line = fmt("%5u %8llu ", r.robot_id, static_cast<unsigned long long>(r.frame_number));
  line += r.stale ? "   stale" : r.age_ms ? fmt("%8.1f", *r.age_ms) : std::string("       -");
  line += r.pose ? fmt("  %7.1f %7.1f %6.1f", r.pose->x_cm, r.pose->y_cm, r.pose->heading_deg)
                 : std::string("        -       -      -");
  line += r.ball ? fmt("  %6.1f %6.1f ", r.ball->range_cm, r.ball->bearing_deg) : std::string("       -      - ");
  if (r.objects.empty()) line += " -";
  for (const auto& o : r.objects) {
    line += o.placed() ? fmt(" %s %.1f/%.0f", kind(o.kind).c_str(), o.bearing_deg, o.range_cm) : " " + kind(o.kind) + " -";
  }
  return line;
}

std::string table_fused(const Fused& f, const std::optional<std::uint32_t>& identity) {
  std::string line = fmt("%-6s %-9s %7.1f %7.1f ", thing(f.thing).c_str(), kind(f.kind).c_str(), f.at.x_cm, f.at.y_cm);
  for (const auto& o : f.seen) line += fmt(" %u:%.0f", o.robot_id, o.range_cm);
  if (identity) line += fmt("  (robot %u)", *identity);
  return line;
}

std::string table(const TeamView& v, std::uint64_t number) {
  std::string out = fmt("view %llu robots=%zu", static_cast<unsigned long long>(number), v.robots.size());
  out += v.nearest_to_ball ? fmt(" nearest_to_ball=%u\n", *v.nearest_to_ball) : std::string(" nearest_to_ball=-\n");
  out += "robot    frame  age_ms     x_cm    y_cm  hd_deg  ball_cm b_deg  objects (kind bearing_deg/range_cm)\n";
  for (const auto& r : v.robots) out += table_robot(r) + "\n";
  if (!v.fused.empty()) out += "merged kind         x_cm    y_cm  seen_by (robot:range_cm)\n";
  for (std::size_t i = 0; i < v.fused.size(); ++i) out += table_fused(v.fused[i], v.fused_identity[i]) + "\n";
  return out;
}

std::string json_seen(const Seen& s) {
  if (!s.placed()) return fmt(R"({"kind":"%s"})", kind(s.kind).c_str());
  return fmt(R"({"kind":"%s","bearing_deg":%.2f,"range_cm":%.1f})", kind(s.kind).c_str(), s.bearing_deg, s.range_cm);
}

std::string json_robot(const RobotRow& r) {
  std::string out = fmt(R"({"robot_id":%u,"frame_number":%llu,"stale":%s)", r.robot_id,
                        static_cast<unsigned long long>(r.frame_number), r.stale ? "true" : "false");
  if (r.age_ms) out += fmt(R"(,"age_ms":%.1f)", *r.age_ms);
  if (r.pose) {
    out += fmt(R"(,"field_pose":{"x_cm":%.1f,"y_cm":%.1f,"heading_deg":%.1f})", r.pose->x_cm, r.pose->y_cm,
               r.pose->heading_deg);
  }
  if (r.ball) out += R"(,"ball":)" + json_seen(*r.ball);
  out += R"(,"objects":[)";
  for (std::size_t i = 0; i < r.objects.size(); ++i) out += (i ? "," : "") + json_seen(r.objects[i]);
  return out + "]}";
}

std::string json_fused(const Fused& f, const std::optional<std::uint32_t>& identity) {
  std::string out = fmt(R"({"thing":"%s","kind":"%s","x_cm":%.1f,"y_cm":%.1f)", thing(f.thing).c_str(),
                        kind(f.kind).c_str(), f.at.x_cm, f.at.y_cm);
  if (identity) out += fmt(R"(,"robot_id":%u)", *identity);
  out += R"(,"seen_by":[)";
  for (std::size_t i = 0; i < f.seen.size(); ++i) {
    const auto& o = f.seen[i];
    out += fmt(R"(%s{"robot_id":%u,"kind":"%s","range_cm":%.1f,"x_cm":%.1f,"y_cm":%.1f})", i ? "," : "",
               o.robot_id, kind(o.kind).c_str(), o.range_cm, o.at.x_cm, o.at.y_cm);
  }
  return out + "]}";
}

std::string json(const TeamView& v, std::uint64_t number) {
  std::string out = fmt(R"({"view":%llu)", static_cast<unsigned long long>(number));
  if (v.nearest_to_ball) out += fmt(R"(,"nearest_to_ball":%u)", *v.nearest_to_ball);
  out += R"(,"robots":[)";
  for (std::size_t i = 0; i < v.robots.size(); ++i) out += (i ? "," : "") + json_robot(v.robots[i]);
  out += R"(],"merged":[)";
  for (std::size_t i = 0; i < v.fused.size(); ++i) out += (i ? "," : "") + json_fused(v.fused[i], v.fused_identity[i]);
  return out + "]}";
}

}  // namespace

std::string format_view(const TeamView& view, std::uint64_t number, ViewFormat format) {
  return format == ViewFormat::kJson ? json(view, number) : table(view, number);
}

}  // namespace percept::team
