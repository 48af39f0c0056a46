// Fuzzes the frame text reader: no crash; any frame it accepts is written
// and read again to the same text (the codec's fixed point).
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "frame_text/frame_text.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view line(reinterpret_cast<const char*>(data), size);
  auto frame = percept::frame_text::read(line);
  if (!frame.ok()) return 0;
  const std::string once = percept::frame_text::write(frame.value());
  auto again = percept::frame_text::read(once);
  if (!again.ok()) std::abort();
  if (percept::frame_text::write(again.value()) != once) std::abort();
  return 0;
}
