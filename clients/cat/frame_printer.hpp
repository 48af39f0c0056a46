#pragma once
// How percept-cat prints a frame: as the text protocol, as one JSON object
// a line (for jq), as a short row for a person, or as the free-space grid
// drawn in characters.

#include <optional>
#include <string>
#include <string_view>

#include "percept.pb.h"
#include "time/monotonic.hpp"

namespace percept::cat {

enum class OutputFormat { kText, kJson, kTable, kGrid };

std::optional<OutputFormat> output_format_from_name(std::string_view name);  // text | json | table | grid

// The line before the first frame ("" when the format has none).
std::string header(OutputFormat format);
// One line (the grid: a line per grid row), without the last newline.
// `t_receipt_us`: when it arrived (the table's age column).
std::string format_frame(const v1::Frame& frame, OutputFormat format, Micros t_receipt_us);

}  // namespace percept::cat
