#include "cat/frame_printer.hpp"

#include <cstdio>

#include <google/protobuf/util/json_util.h>

#include "frame_text/frame_text.hpp"
#include "frame_text/names.hpp"

namespace percept::cat {

std::optional<OutputFormat> output_format_from_name(std::string_view name) {
  if (name == "text") return OutputFormat::kText;
  if (name == "json") return OutputFormat::kJson;
  if (name == "table") return OutputFormat::kTable;
  if (name == "grid") return OutputFormat::kGrid;
  return std::nullopt;
}

std::string header(OutputFormat format) {
  if (format != OutputFormat::kTable) return "";
  return "robot    frame   age_ms  objects (kind bearing_deg/range_cm)";
}

namespace {

std::string json_line(const v1::Frame& frame) {
  google::protobuf::util::JsonPrintOptions options;
  options.preserve_proto_field_names = true;     // t_capture_us, as in the schema
  options.always_print_primitive_fields = true;  // robot_id 0 is there for jq, not left out
  std::string out;
  if (!google::protobuf::util::MessageToJsonString(frame, &out, options).ok()) return "{}";
  return out;
}

std::string table_row(const v1::Frame& frame, Micros t_receipt_us) {
  char cell[96];
  const double age_ms = frame.t_capture_us() != 0 ? static_cast<double>(t_receipt_us - frame.t_capture_us()) / 1e3 : 0.0;
  std::snprintf(cell, sizeof cell, "%5u %8llu %8.2f ", frame.robot_id(),
                static_cast<unsigned long long>(frame.frame_number()), age_ms);
  std::string row = cell;
  if (frame.objects_size() == 0) row += " -";
  for (const auto& o : frame.objects()) {
    std::snprintf(cell, sizeof cell, " %s %.1f/%.0f", std::string(frame_text::kind_name(o.kind())).c_str(),
                  static_cast<double>(o.bearing_deg()), static_cast<double>(o.range_cm()));
    row += cell;
  }
  return row;
}

// The grid as the camera sees it: '.' free, '#' occupied, ' ' unknown, '*' the interest peak.
std::string grid_picture(const v1::Frame& frame) {
  char line[96];
  std::snprintf(line, sizeof line, "frame %llu", static_cast<unsigned long long>(frame.frame_number()));
  std::string out = line;
  if (!frame.has_free_space()) return out + ": no free-space grid (subscribe with --free-space)";
  const auto& g = frame.free_space();
  if (frame.has_suggested_motion()) {
    std::snprintf(line, sizeof line, "  motion %.1f cm/s at %.1f deg", static_cast<double>(frame.suggested_motion().speed_cm_s()),
                  static_cast<double>(frame.suggested_motion().heading_deg()));
    out += line;
  }
  for (std::uint32_t r = 0; r < g.rows(); ++r) {
    out += "\n|";
    for (std::uint32_t c = 0; c < g.cols(); ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * g.cols() + c;
      const int v = i < g.cells().size() ? static_cast<unsigned char>(g.cells()[i]) : 2;
      const bool peak = g.has_interest() && g.interest().cell() == i;
      out += peak ? '*' : v == 1 ? '.' : v == 0 ? '#' : ' ';
    }
    out += '|';
  }
  return out;
}

}  // namespace

std::string format_frame(const v1::Frame& frame, OutputFormat format, Micros t_receipt_us) {
  switch (format) {
    case OutputFormat::kText:
      return frame_text::write(frame);
    case OutputFormat::kJson:
      return json_line(frame);
    case OutputFormat::kTable:
      return table_row(frame, t_receipt_us);
    case OutputFormat::kGrid:
      return grid_picture(frame);
  }
  return "";
}

}  // namespace percept::cat
