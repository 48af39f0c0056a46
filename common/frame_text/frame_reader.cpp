#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "frame_text/frame_text.hpp"
#include "frame_text/names.hpp"
#include "sexp/reader.hpp"

namespace percept::frame_text {
namespace {

using sexp::Value;

// Reads the arguments of one `(key arg ...)` field, remembering the first
// problem. Extra arguments are ignored (forward compatible).
class Field {
 public:
  Field(const Value& list, std::optional<ParseError>& error) : list_(list), error_(error) {}

  std::string_view key() const { return list_.head(); }
  std::size_t args() const { return list_.items().size() - 1; }

  const Value* arg(std::size_t i) {
    if (i + 1 < list_.items().size()) return &list_.items()[i + 1];
    fail("needs at least " + std::to_string(i + 1) + " argument(s)");
    return nullptr;
  }

  // A number, or one of the symbols nan, inf, -inf.
  double real(std::size_t i) {
    const Value* v = arg(i);
    if (!v) return 0.0;
    if (v->is_number()) return v->number();
    if (v->is_symbol("nan")) return std::numeric_limits<double>::quiet_NaN();
    if (v->is_symbol("inf")) return std::numeric_limits<double>::infinity();
    if (v->is_symbol("-inf")) return -std::numeric_limits<double>::infinity();
    fail("argument " + std::to_string(i + 1) + " must be a number");
    return 0.0;
  }

  float real32(std::size_t i) { return static_cast<float>(real(i)); }

  std::int64_t integer(std::size_t i, std::int64_t min, std::int64_t max) {
    const Value* v = arg(i);
    if (!v) return 0;
    const auto n = v->integer();
    if (!n || *n < min || *n > max) {
      fail("argument " + std::to_string(i + 1) + " must be an integer in " + std::to_string(min) +
           ".." + std::to_string(max));
      return 0;
    }
    return *n;
  }

  std::uint32_t u32(std::size_t i) {
    return static_cast<std::uint32_t>(integer(i, 0, std::numeric_limits<std::uint32_t>::max()));
  }
  std::int32_t i32(std::size_t i) {
    return static_cast<std::int32_t>(integer(i, std::numeric_limits<std::int32_t>::min(),
                                             std::numeric_limits<std::int32_t>::max()));
  }

  std::string_view symbol(std::size_t i) {
    const Value* v = arg(i);
    if (!v) return {};
    if (!v->is_symbol()) fail("argument " + std::to_string(i + 1) + " must be a symbol");
    return v->text();
  }

  // Symbol or string.
  std::string_view name(std::size_t i) {
    const Value* v = arg(i);
    if (!v) return {};
    if (!v->is_symbol() && !v->is_string()) {
      fail("argument " + std::to_string(i + 1) + " must be a symbol or a string");
    }
    return v->text();
  }

  // Seconds, as written by the writer, to microseconds. Up to six decimals
  // are converted exactly; more, or an exponent, are rounded.
  std::int64_t micros(std::size_t i) {
    const Value* v = arg(i);
    if (!v) return 0;
    if (!v->is_number()) {
      fail("argument " + std::to_string(i + 1) + " must be a time in seconds");
      return 0;
    }
    if (std::fabs(v->number()) > 9.0e12) {
      fail("time is out of range");
      return 0;
    }
    std::string_view t = v->text();
    const bool negative = !t.empty() && t.front() == '-';
    if (!t.empty() && (t.front() == '-' || t.front() == '+')) t.remove_prefix(1);
    const std::size_t dot = t.find('.');
    const std::string_view frac = dot == std::string_view::npos ? "" : t.substr(dot + 1);
    if (t.find_first_of("eE") != std::string_view::npos || frac.size() > 6) {
      return std::llround(v->number() * 1e6);
    }
    std::int64_t whole = 0, part = 0;
    for (char c : t.substr(0, dot)) whole = whole * 10 + (c - '0');
    for (std::size_t k = 0; k < 6; ++k) part = part * 10 + (k < frac.size() ? frac[k] - '0' : 0);
    const std::int64_t us = whole * 1000000 + part;
    return negative ? -us : us;
  }

  void fail(const std::string& why) {
    if (error_) return;
    std::string message = "(";
    message.append(key()).append(" ...): ").append(why);
    error_ = ParseError{std::string(kErrBadField), std::move(message), 0};
  }

 private:
  const Value& list_;
  std::optional<ParseError>& error_;
};

bool is_object_key(std::string_view key) {
  static constexpr std::string_view kKeys[] = {"object_name", "id", "angle", "dist", "vel",
                                               "source", "ir_sensor", "conf", "visible",
                                               "box", "centroid", "vel_cm_s", "track"};
  for (auto k : kKeys) {
    if (k == key) return true;
  }
  return false;
}

void object_field(Field& f, v1::Object& o) {
  const auto key = f.key();
  if (key == "object_name") {
    o.set_kind(kind_from_name(f.symbol(0)));
  } else if (key == "id") {
    o.set_id(f.u32(0));
  } else if (key == "angle") {
    o.set_bearing_deg(f.real32(0));
  } else if (key == "dist") {
    o.set_range_cm(f.real32(0));
  } else if (key == "vel") {
    auto* v = o.mutable_velocity();
    v->set_low(f.real32(0));
    v->set_medium(f.real32(1));
    v->set_high(f.real32(2));
  } else if (key == "source") {
    o.set_bearing_source(source_from_name(f.symbol(0)));
    o.set_range_source(source_from_name(f.symbol(1)));
  } else if (key == "ir_sensor") {
    o.set_ir_sensor(f.u32(0));
  } else if (key == "conf") {
    o.set_confidence(f.real32(0));
  } else if (key == "visible") {
    o.set_visible_fraction(f.real32(0));
  } else if (key == "box") {
    auto* b = o.mutable_box();
    b->set_x_px(f.i32(0));
    b->set_y_px(f.i32(1));
    b->set_width_px(f.i32(2));
    b->set_height_px(f.i32(3));
  } else if (key == "centroid") {
    o.mutable_centroid()->set_x_px(f.real32(0));
    o.mutable_centroid()->set_y_px(f.real32(1));
  } else if (key == "vel_cm_s") {
    o.set_vx_cm_s(f.real32(0));
    o.set_vy_cm_s(f.real32(1));
  } else if (key == "track") {
    o.set_track_age_frames(f.u32(0));
    o.set_track_confirmed(f.symbol(1) == "confirmed");
  }
}

void free_space_field(Field& f, v1::FreeSpaceGrid& g) {
  g.set_rows(f.u32(0));
  g.set_cols(f.u32(1));
  g.set_cell_width_px(f.u32(2));
  g.set_cell_height_px(f.u32(3));
  if (f.args() != 4 + g.rows()) {
    f.fail("has " + std::to_string(f.args() - 4) + " rows, expected " + std::to_string(g.rows()));
    return;
  }
  std::string cells;
  for (std::uint32_t r = 0; r < g.rows(); ++r) {
    const std::string_view row = f.name(4 + r);
    if (row.size() != g.cols()) {
      f.fail("row " + std::to_string(r) + " has " + std::to_string(row.size()) + " cells, expected " +
             std::to_string(g.cols()));
      return;
    }
    for (char c : row) {
      if (c < '0' || c > '2') {
        f.fail("cells must be 0 (occupied), 1 (free) or 2 (unknown)");
        return;
      }
      cells.push_back(static_cast<char>(c - '0'));
    }
  }
  g.set_cells(std::move(cells));
}

void frame_field(Field& f, v1::Frame& frame, std::optional<ParseError>& error) {
  const auto key = f.key();
  if (key == "see") {
    frame.set_t_capture_us(f.micros(0));
  } else if (key == "sent") {
    frame.set_t_sent_us(f.micros(0));
  } else if (key == "received") {
    frame.set_t_received_us(f.micros(0));
  } else if (key == "pose") {
    frame.mutable_field_pose()->set_x_cm(f.real32(0));
    frame.mutable_field_pose()->set_y_cm(f.real32(1));
    frame.mutable_field_pose()->set_heading_deg(f.real32(2));
  } else if (key == "robot") {
    frame.set_robot_id(f.u32(0));
  } else if (key == "camera") {
    frame.set_camera_id(f.u32(0));
  } else if (key == "image") {
    frame.set_image_width_px(f.u32(0));
    frame.set_image_height_px(f.u32(1));
  } else if (key == "head") {
    frame.mutable_head()->set_pan_deg(f.real32(0));
    frame.mutable_head()->set_tilt_deg(f.real32(1));
  } else if (key == "ir") {
    for (std::size_t i = 0; i < f.args() && !error; ++i) {
      const Value* s = f.arg(i);
      if (!s->is_list() || s->head() != "sensor") continue;  // unknown entry
      Field sf(*s, error);
      auto* ir = frame.add_ir();
      ir->set_sensor(sf.u32(0));
      ir->set_range_cm(sf.real32(1));
      ir->set_valid(sf.symbol(2) == "valid");
    }
  } else if (key == "free_space") {
    free_space_field(f, *frame.mutable_free_space());
  } else if (key == "interest") {
    auto* p = frame.mutable_free_space()->mutable_interest();
    p->set_cell(f.u32(0));
    p->set_response(f.real32(1));
    if (f.args() >= 4) {
      p->set_label(std::string(f.name(2)));
      p->set_label_score(f.real32(3));
    }
  } else if (key == "motion") {
    frame.mutable_suggested_motion()->set_speed_cm_s(f.real32(0));
    frame.mutable_suggested_motion()->set_heading_deg(f.real32(1));
  } else if (key == "timing") {
    for (std::size_t i = 0; i < f.args() && !error; ++i) {
      const Value* t = f.arg(i);
      if (!t->is_list() || t->items().empty()) continue;
      Field tf(*t, error);
      auto* timing = frame.add_timings();
      const Value& stage = t->items().front();
      if (!stage.is_symbol() && !stage.is_string()) {
        tf.fail("stage name must be a symbol or a string");
        break;
      }
      timing->set_stage(stage.text());
      timing->set_duration_us(tf.u32(0));
    }
  }
}

ParseError frame_error(std::string_view code, std::string message) {
  return ParseError{std::string(code), std::move(message), 0};
}

}  // namespace

Result<v1::Frame> read(std::string_view line, const sexp::Limits& limits) {
  auto parsed = sexp::read_all(line, limits);
  if (!parsed) return parsed.error();
  const auto& exprs = parsed.value();
  if (exprs.empty()) return frame_error(sexp::kErrEmpty, "no frame on the line");

  v1::Frame frame;
  std::optional<ParseError> error;
  for (std::size_t k = 0; k < exprs.size(); ++k) {
    const Value& e = exprs[k];
    if (e.head() != "frame" || e.items().size() < 2) {
      return frame_error(kErrNotAFrame, "expression " + std::to_string(k + 1) +
                                            " is not (frame <number> ...)");
    }
    const auto number = e.items()[1].integer();
    if (!number || *number < 0) {
      return frame_error(kErrNotAFrame, "the frame number must be a non-negative integer");
    }
    if (k == 0) {
      frame.set_frame_number(static_cast<std::uint64_t>(*number));
    } else if (static_cast<std::uint64_t>(*number) != frame.frame_number()) {
      return frame_error(kErrFrameMismatch, "a line holds frames " + std::to_string(frame.frame_number()) +
                                                " and " + std::to_string(*number));
    }
    v1::Object inline_object;
    bool has_inline = false;
    for (std::size_t i = 2; i < e.items().size() && !error; ++i) {
      const Value& item = e.items()[i];
      if (item.head().empty()) continue;  // not a (key ...) field: ignored
      Field f(item, error);
      if (item.head() == "object") {
        v1::Object o;
        for (std::size_t j = 1; j < item.items().size() && !error; ++j) {
          if (item.items()[j].head().empty()) continue;
          Field of(item.items()[j], error);
          object_field(of, o);
        }
        *frame.add_objects() = std::move(o);
      } else if (is_object_key(item.head())) {
        object_field(f, inline_object);
        has_inline = true;
      } else if (k == 0) {
        frame_field(f, frame, error);
      }
    }
    if (error) return std::move(*error);
    if (has_inline) *frame.add_objects() = std::move(inline_object);
  }
  return frame;
}

}  // namespace percept::frame_text
