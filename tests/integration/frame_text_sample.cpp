// Writes N random frames as text, one per line, cycling through both
// dialects, 0..30 objects, and with or without the extended keys; for tests
// that feed our text to other readers.

#include <cstdlib>
#include <iostream>

#include "frame_text/frame_text.hpp"
#include "support/random_frame.hpp"

int main(int argc, char** argv) {
  if (argc != 2 || std::atoi(argv[1]) <= 0) {
    std::cerr << "usage: frame_text_sample N   (writes N frames as text to stdout)\n";
    return 2;
  }
  const int n = std::atoi(argv[1]);
  using percept::frame_text::Dialect;
  std::string line;
  for (int i = 0; i < n; ++i) {
    percept::testing::RandomFrameOptions opt;
    opt.objects = i % 31;
    opt.free_space = i % 3 != 0;
    opt.extras = i % 5 != 0;
    const auto frame = percept::testing::random_frame(static_cast<std::uint64_t>(i) + 1000, opt);
    percept::frame_text::WriteOptions w;
    w.dialect = i % 2 == 0 ? Dialect::kGrouped : Dialect::kLiteral;
    w.extended = i % 7 != 0;
    line.clear();
    percept::frame_text::append(frame, w, line);
    std::cout << line << '\n';
  }
  return 0;
}
