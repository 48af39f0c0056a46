#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <string_view>

#include "frame_text/frame_text.hpp"
#include "frame_text/names.hpp"
#include "sexp/writer.hpp"

namespace percept::frame_text {
namespace {

using sexp::Writer;

// Non-finite values are written as the symbols nan, inf and -inf.
void real(Writer& w, double v, int decimals) {
  if (std::isnan(v)) {
    w.raw_atom("nan");
  } else if (std::isinf(v)) {
    w.raw_atom(v > 0 ? "inf" : "-inf");
  } else {
    w.fixed(v, decimals);
  }
}

// Microseconds as seconds with exactly six decimals, without rounding.
void seconds(Writer& w, std::int64_t us) {
  std::array<char, 32> buf{};
  char* p = buf.data();
  std::uint64_t mag = us < 0 ? 0 - static_cast<std::uint64_t>(us) : static_cast<std::uint64_t>(us);
  if (us < 0) *p++ = '-';
  p = std::to_chars(p, buf.data() + buf.size(), mag / 1000000).ptr;
  *p++ = '.';
  std::uint64_t frac = mag % 1000000;
  for (int i = 5; i >= 0; --i) {
    p[i] = static_cast<char>('0' + frac % 10);
    frac /= 10;
  }
  p += 6;
  w.raw_atom(std::string_view(buf.data(), static_cast<std::size_t>(p - buf.data())));
}

void header(Writer& w, const v1::Frame& f, bool extended) {
  w.open("frame").unsigned_integer(f.frame_number());
  w.open("see");
  seconds(w, f.t_capture_us());
  w.close();
  if (!extended) return;
  w.open("sent");
  seconds(w, f.t_sent_us());
  w.close();
  if (f.t_received_us() != 0) {
    w.open("received");
    seconds(w, f.t_received_us());
    w.close();
  }
  w.open("robot").unsigned_integer(f.robot_id()).close();
  w.open("camera").unsigned_integer(f.camera_id()).close();
  w.open("image").unsigned_integer(f.image_width_px()).unsigned_integer(f.image_height_px()).close();
  w.open("head");
  real(w, f.head().pan_deg(), kAngleDecimals);
  real(w, f.head().tilt_deg(), kAngleDecimals);
  w.close();
  if (f.has_field_pose()) {
    w.open("pose");
    real(w, f.field_pose().x_cm(), kLengthDecimals);
    real(w, f.field_pose().y_cm(), kLengthDecimals);
    real(w, f.field_pose().heading_deg(), kAngleDecimals);
    w.close();
  }
}

// Whether `v` written with `decimals` shows a digit other than 0 (or is not
// finite): a key written only then reads back as written (the fixed point).
bool shows_nonzero(double v, int decimals) {
  if (!std::isfinite(v)) return true;
  std::array<char, 340> buf{};
  const auto end = std::to_chars(buf.data(), buf.data() + buf.size(), v, std::chars_format::fixed, decimals).ptr;
  return std::string_view(buf.data(), static_cast<std::size_t>(end - buf.data())).find_first_of("123456789") !=
         std::string_view::npos;
}

// The track stage's fields, each only when set (absent reads as unset).
void track_fields(Writer& w, const v1::Object& o) {
  if (shows_nonzero(o.vx_cm_s(), kLengthDecimals) || shows_nonzero(o.vy_cm_s(), kLengthDecimals)) {
    w.open("vel_cm_s");
    real(w, o.vx_cm_s(), kLengthDecimals);
    real(w, o.vy_cm_s(), kLengthDecimals);
    w.close();
  }
  if (o.track_age_frames() != 0 || o.track_confirmed()) {
    w.open("track").unsigned_integer(o.track_age_frames()).symbol(o.track_confirmed() ? "confirmed" : "tentative");
    w.close();
  }
}

void object_fields(Writer& w, const v1::Object& o, bool extended) {
  w.open("object_name").symbol(kind_name(o.kind())).close();
  w.open("angle");
  real(w, o.bearing_deg(), kAngleDecimals);
  w.close().open("dist");
  real(w, o.range_cm(), kLengthDecimals);
  w.close().open("vel");
  real(w, o.velocity().low(), kFractionDecimals);
  real(w, o.velocity().medium(), kFractionDecimals);
  real(w, o.velocity().high(), kFractionDecimals);
  w.close();
  if (!extended) return;
  w.open("id").unsigned_integer(o.id()).close();
  w.open("source").symbol(source_name(o.bearing_source())).symbol(source_name(o.range_source())).close();
  if (o.ir_sensor() != 0) w.open("ir_sensor").unsigned_integer(o.ir_sensor()).close();
  w.open("conf");
  real(w, o.confidence(), kFractionDecimals);
  w.close().open("visible");
  real(w, o.visible_fraction(), kFractionDecimals);
  w.close();
  if (o.has_box()) {
    const auto& b = o.box();
    w.open("box").integer(b.x_px()).integer(b.y_px()).integer(b.width_px()).integer(b.height_px());
    w.close();
  }
  if (o.has_centroid()) {
    w.open("centroid");
    real(w, o.centroid().x_px(), kPixelDecimals);
    real(w, o.centroid().y_px(), kPixelDecimals);
    w.close();
  }
  track_fields(w, o);
}

// Cells are written one string per row, a digit per cell: 0 occupied, 1 free,
// 2 unknown. Any other byte value, and cells missing from a short `cells`
// field, are written as 2.
void free_space(Writer& w, const v1::FreeSpaceGrid& g) {
  w.open("free_space").unsigned_integer(g.rows()).unsigned_integer(g.cols());
  w.unsigned_integer(g.cell_width_px()).unsigned_integer(g.cell_height_px());
  std::string row;
  for (std::uint32_t r = 0; r < g.rows(); ++r) {
    row.clear();
    for (std::uint32_t c = 0; c < g.cols(); ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * g.cols() + c;
      const auto v = i < g.cells().size() ? static_cast<std::uint8_t>(g.cells()[i]) : 2;
      row.push_back(static_cast<char>('0' + (v <= 2 ? v : 2)));
    }
    w.string(row);
  }
  w.close();
}

void frame_extras(Writer& w, const v1::Frame& f) {
  if (!f.ir().empty()) {
    w.open("ir");
    for (const auto& s : f.ir()) {
      w.open("sensor").unsigned_integer(s.sensor());
      real(w, s.range_cm(), kLengthDecimals);
      w.symbol(s.valid() ? "valid" : "invalid").close();
    }
    w.close();
  }
  if (f.has_free_space()) free_space(w, f.free_space());
  if (f.has_free_space() && f.free_space().has_interest()) {
    const auto& p = f.free_space().interest();
    w.open("interest").unsigned_integer(p.cell());
    real(w, p.response(), kLengthDecimals);
    if (!p.label().empty()) {
      w.string(p.label());
      real(w, p.label_score(), kLengthDecimals);
    }
    w.close();
  }
  if (f.has_suggested_motion()) {
    w.open("motion");
    real(w, f.suggested_motion().speed_cm_s(), kLengthDecimals);
    real(w, f.suggested_motion().heading_deg(), kAngleDecimals);
    w.close();
  }
  if (!f.timings().empty()) {
    w.open("timing");
    for (const auto& t : f.timings()) w.open().name(t.stage()).unsigned_integer(t.duration_us()).close();
    w.close();
  }
}

}  // namespace

void append(const v1::Frame& frame, const WriteOptions& options, std::string& out) {
  Writer w(out);
  if (options.dialect == Dialect::kGrouped) {
    header(w, frame, options.extended);
    for (const auto& o : frame.objects()) {
      w.open("object");
      object_fields(w, o, options.extended);
      w.close();
    }
    if (options.extended) frame_extras(w, frame);
    w.close();
    return;
  }
  // Literal: one expression per object; an image without objects still
  // gets one expression. Frame-wide extras go in the first only.
  const int n = frame.objects_size();
  for (int i = 0; i == 0 || i < n; ++i) {
    header(w, frame, options.extended);
    if (i < n) object_fields(w, frame.objects(i), options.extended);
    if (i == 0 && options.extended) frame_extras(w, frame);
    w.close();
  }
}

std::string write(const v1::Frame& frame, const WriteOptions& options) {
  std::string out;
  append(frame, options, out);
  return out;
}

sexp::Limits frame_limits() {
  sexp::Limits l;
  l.max_input_bytes = 1u << 20;
  l.max_depth = 8;
  l.max_token_bytes = 4096;
  l.max_nodes = 1u << 16;
  return l;
}

}  // namespace percept::frame_text
