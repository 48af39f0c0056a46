// Writes seed inputs for the fuzz targets into three folders: frame lines
// (both dialects), client-command-like expressions, and delimited streams.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "delimited/delimited.hpp"
#include "frame_text/frame_text.hpp"
#include "support/random_frame.hpp"

namespace fs = std::filesystem;

static void put(const fs::path& dir, int i, const std::string& bytes) {
  std::ofstream(dir / ("seed" + std::to_string(i)), std::ios::binary) << bytes;
}

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_seed_corpus DIR   (writes DIR/sexp, DIR/frame_text, DIR/delimited)\n";
    return 2;
  }
  const fs::path root = argv[1];
  for (const char* sub : {"sexp", "frame_text", "delimited"}) fs::create_directories(root / sub);
  using percept::frame_text::Dialect;
  for (int i = 0; i < 12; ++i) {
    percept::testing::RandomFrameOptions opt;
    opt.objects = i % 4;
    const auto frame = percept::testing::random_frame(static_cast<std::uint64_t>(i), opt);
    const auto text = percept::frame_text::write(frame, {i % 2 ? Dialect::kLiteral : Dialect::kGrouped, i % 3 != 0});
    put(root / "frame_text", i, text);
    put(root / "sexp", i, text.substr(0, 4000));
    percept::v1::ServerMessage msg;
    *msg.mutable_frame() = frame;
    put(root / "delimited", i, std::string(1, static_cast<char>(i * 7)) + percept::delimited::encode(msg));
  }
  const char* commands[] = {"(subscribe (format sexp) (transport tcp))", "(head 10.5 -20)", "(ping)",
                            "(error too_deep \"x\")", "(a \"esc\\\"aped\" ; comment\n b)"};
  int i = 100;
  for (const char* c : commands) put(root / "sexp", i++, c);
  return 0;
}
