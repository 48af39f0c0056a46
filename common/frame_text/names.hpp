#pragma once
// Symbols used for enum values in the text form.

#include <string_view>

#include "percept.pb.h"

namespace percept::frame_text {

std::string_view kind_name(v1::ObjectKind kind);
v1::ObjectKind kind_from_name(std::string_view name);  // unknown -> UNSPECIFIED
std::string_view source_name(v1::Source source);
v1::Source source_from_name(std::string_view name);  // unknown -> UNSPECIFIED

}  // namespace percept::frame_text
