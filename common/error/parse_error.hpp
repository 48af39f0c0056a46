#pragma once
// ParseError: what went wrong with a piece of input, in a form that can be
// shown to a person, counted by code, and sent to a client as `(error ...)`.

#include <cstddef>
#include <string>

namespace percept {

struct ParseError {
  // Machine-readable reason, a lower-case symbol such as "too_deep".
  std::string code;
  // For a person: what was wrong and, where it helps, what to do.
  std::string message;
  // Byte offset in the input where the problem was found (0 if not known).
  std::size_t offset = 0;
};

}  // namespace percept
