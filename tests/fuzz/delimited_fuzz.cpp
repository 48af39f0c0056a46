// Fuzzes the length-delimited stream decoder: the input is cut into chunks
// (sizes taken from the first byte) and fed piecewise; the decoder must
// never crash, must account for every byte, and each message it returns must
// parse or be reported.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "delimited/delimited.hpp"
#include "percept.pb.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t chunk = 1 + data[0] % 64;
  const std::string_view stream(reinterpret_cast<const char*>(data) + 1, size - 1);
  percept::delimited::Decoder dec(4096);
  std::size_t fed = 0;
  for (std::size_t at = 0; at < stream.size(); at += chunk) {
    const auto piece = stream.substr(at, chunk);
    dec.feed(piece);
    fed += piece.size();
    percept::v1::ServerMessage msg;
    for (;;) {
      const auto status = dec.next(msg);
      if (status == percept::delimited::Decoder::Status::kNeedMore) break;
      if (status == percept::delimited::Decoder::Status::kFailed && dec.failed()) break;
    }
    if (dec.failed()) return 0;
    if (dec.consumed_bytes() + dec.buffered_bytes() != fed) std::abort();
  }
  return 0;
}
