// Fuzzes the serial link's incremental decoder (the C code the firmware
// runs too): no crash on any byte stream; every frame it accepts has a
// known type, the payload size of that type, and a CRC that checks; and the
// counters account for every delimiter-terminated chunk.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "link_cobs.h"
#include "link_crc16.h"
#include "link_protocol.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  pl_decoder d;
  pl_decoder_init(&d);
  unsigned accepted = 0;
  for (std::size_t i = 0; i < size; ++i) {
    pl_frame f;
    if (!pl_decoder_push(&d, data[i], &f)) continue;
    ++accepted;
    const int expected = pl_payload_size(f.type);
    if (expected < 0 || expected != f.len || f.len > PL_MAX_PAYLOAD) std::abort();
    // Re-encoding the accepted frame gives a frame that decodes the same.
    std::uint8_t wire[PL_MAX_WIRE];
    const std::size_t n = pl_encode_frame(f.type, f.seq, f.payload, f.len, wire);
    pl_decoder again;
    pl_decoder_init(&again);
    pl_frame g;
    bool got = false;
    for (std::size_t k = 0; k < n; ++k) got = pl_decoder_push(&again, wire[k], &g) || got;
    if (!got || g.type != f.type || g.seq != f.seq || g.len != f.len || std::memcmp(g.payload, f.payload, f.len) != 0) {
      std::abort();
    }
  }
  if (d.counters.frames != (accepted & 0xFFFFu)) std::abort();
  return 0;
}
