#pragma once
// Bounds on what the reader accepts. Every bound is a setting of the program
// that reads (perceptd: `commands.*`); these are the defaults for client
// commands, which are short. Frames are read with frame_text::frame_limits().

#include <cstddef>

namespace percept::sexp {

struct Limits {
  std::size_t max_input_bytes = 4096;  // one line / one whole input
  std::size_t max_depth = 16;          // list nesting; "()" is depth 1
  std::size_t max_token_bytes = 256;   // one symbol, number or string
  std::size_t max_nodes = 1024;        // atoms and lists in total
};

}  // namespace percept::sexp
