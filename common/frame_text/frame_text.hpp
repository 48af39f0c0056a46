#pragma once
// The text form of a Frame (seed 000, section 4), one line per camera image.
// Grammar, keys and precision: docs/text-protocol.md.
//
// Grouped dialect (default), every object of the image in one expression:
//   (frame 12 (see 40.125000) ... (object (object_name ball) (angle 3.20)
//     (dist 41.50) (vel 0.100 0.850 0.050) ...) (object ...))
// Literal dialect, the paper's form, one expression per object on the line:
//   (frame 12 (see 40.125000) (object_name ball) (angle 3.20) ...) (frame 12 ...)

#include <optional>
#include <string>
#include <string_view>

#include "error/result.hpp"
#include "percept.pb.h"
#include "sexp/limits.hpp"

namespace percept::frame_text {

enum class Dialect { kGrouped, kLiteral };

struct WriteOptions {
  Dialect dialect = Dialect::kGrouped;
  // false: only the paper's keys (see, object_name, angle, dist, vel).
  bool extended = true;
};

// Fixed number of decimals for each kind of quantity.
inline constexpr int kTimeDecimals = 6;      // seconds: exact microseconds
inline constexpr int kAngleDecimals = 2;     // degrees
inline constexpr int kLengthDecimals = 2;    // cm, cm/s
inline constexpr int kFractionDecimals = 3;  // memberships, confidence, visible fraction
inline constexpr int kPixelDecimals = 2;     // centroids (boxes are whole pixels)

// Appends one line (without newline) to `out`.
void append(const v1::Frame& frame, const WriteOptions& options, std::string& out);
std::string write(const v1::Frame& frame, const WriteOptions& options = {});

// Limits suited to frames (long lines, shallow nesting).
sexp::Limits frame_limits();

// Reads either dialect (told apart per expression). Unknown keys are ignored;
// unknown kind or source names read as UNSPECIFIED (forward compatible).
Result<v1::Frame> read(std::string_view line, const sexp::Limits& limits = frame_limits());

inline constexpr std::string_view kErrNotAFrame = "not_a_frame";
inline constexpr std::string_view kErrBadField = "bad_field";
inline constexpr std::string_view kErrFrameMismatch = "frame_mismatch";

std::optional<Dialect> dialect_from_name(std::string_view name);  // "grouped" | "literal"
std::string_view dialect_name(Dialect dialect);

}  // namespace percept::frame_text
