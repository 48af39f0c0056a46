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

}  // namespace

std::string format_frame(const v1::Frame& frame, OutputFormat format, Micros t_receipt_us) {
  switch (format) {
    case OutputFormat::kText:
      return frame_text::write(frame);
    case OutputFormat::kJson:
      return json_line(frame);
    case OutputFormat::kTable:
      return table_row(frame, t_receipt_us);
  }
  return "";
}

}  // namespace percept::cat
