#pragma once
// UTF-8 validation (RFC 3629: no overlongs, no surrogates, at most U+10FFFF).

#include <cstddef>
#include <optional>
#include <string_view>

namespace percept::sexp {

// Offset of the first byte that is not part of well-formed UTF-8, if any.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

}  // namespace percept::sexp
