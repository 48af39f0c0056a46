#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "link_cobs.h"
#include "link_crc16.h"
#include "link_protocol.h"

namespace {

using Bytes = std::vector<std::uint8_t>;

TEST(LinkCrc16, CheckValueOfTheMcrf4xxCatalogue) {
  const char* s = "123456789";
  EXPECT_EQ(pl_crc16(reinterpret_cast<const std::uint8_t*>(s), 9), 0x6F91);
  EXPECT_EQ(pl_crc16(nullptr, 0), 0xFFFF);
}

Bytes cobs(const Bytes& in) {
  Bytes out(PL_COBS_MAX_ENCODED(in.size()));
  out.resize(pl_cobs_encode(in.data(), in.size(), out.data()));
  return out;
}

Bytes uncobs(const Bytes& in, std::size_t cap = 1024) {
  Bytes out(cap);
  const int n = pl_cobs_decode(in.data(), in.size(), out.data(), out.size());
  if (n < 0) return {0xDE, 0xAD};  // marker: invalid
  out.resize(static_cast<std::size_t>(n));
  return out;
}

TEST(LinkCobs, PublishedVectors) {
  // The examples of Cheshire & Baker's COBS paper (as listed on Wikipedia).
  EXPECT_EQ(cobs({0x00}), (Bytes{0x01, 0x01}));
  EXPECT_EQ(cobs({0x00, 0x00}), (Bytes{0x01, 0x01, 0x01}));
  EXPECT_EQ(cobs({0x00, 0x11, 0x00}), (Bytes{0x01, 0x02, 0x11, 0x01}));
  EXPECT_EQ(cobs({0x11, 0x22, 0x00, 0x33}), (Bytes{0x03, 0x11, 0x22, 0x02, 0x33}));
  EXPECT_EQ(cobs({0x11, 0x22, 0x33, 0x44}), (Bytes{0x05, 0x11, 0x22, 0x33, 0x44}));
  EXPECT_EQ(cobs({0x11, 0x00, 0x00, 0x00}), (Bytes{0x02, 0x11, 0x01, 0x01, 0x01}));
  EXPECT_EQ(cobs({}), (Bytes{0x01}));
}

TEST(LinkCobs, LongRunsOfNonZeroBytes) {
  Bytes b254(254), b255(255);
  for (std::size_t i = 0; i < b255.size(); ++i) b255[i] = static_cast<std::uint8_t>(i % 255 + 1);
  std::copy(b255.begin(), b255.begin() + 254, b254.begin());
  const Bytes e254 = cobs(b254);
  ASSERT_EQ(e254.size(), 256u);
  EXPECT_EQ(e254.front(), 0xFF);
  EXPECT_EQ(e254.back(), 0x01);
  const Bytes e255 = cobs(b255);
  ASSERT_EQ(e255.size(), 257u);
  EXPECT_EQ(e255[255], 0x02);
  EXPECT_EQ(uncobs(e254), b254);
  EXPECT_EQ(uncobs(e255), b255);
}

TEST(LinkCobs, RoundTripsZeroHeavyAndRandomData) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 2000; ++trial) {
    Bytes in(rng() % 300);
    for (auto& b : in) b = (rng() % 3 == 0) ? 0 : static_cast<std::uint8_t>(rng());
    const Bytes enc = cobs(in);
    EXPECT_EQ(std::count(enc.begin(), enc.end(), 0), 0);
    EXPECT_LE(enc.size(), PL_COBS_MAX_ENCODED(in.size()));
    EXPECT_EQ(uncobs(enc), in);
  }
  EXPECT_EQ(uncobs(cobs(Bytes(100, 0))), Bytes(100, 0));
}

TEST(LinkCobs, RejectsMalformedInput) {
  EXPECT_EQ(uncobs({0x05, 0x11, 0x22}), (Bytes{0xDE, 0xAD})) << "code runs past the end";
  EXPECT_EQ(uncobs({0x02, 0x00}), (Bytes{0xDE, 0xAD})) << "a zero inside";
  EXPECT_EQ(uncobs({0x00}), (Bytes{0xDE, 0xAD}));
  EXPECT_EQ(uncobs({0x05, 1, 2, 3, 4}, 3), (Bytes{0xDE, 0xAD})) << "does not fit";
}

// Pushes bytes; returns the frames decoded.
std::vector<pl_frame> push_all(pl_decoder& d, const Bytes& bytes) {
  std::vector<pl_frame> out;
  for (auto b : bytes) {
    pl_frame f;
    if (pl_decoder_push(&d, b, &f)) out.push_back(f);
  }
  return out;
}

template <class Enc>
Bytes wire(Enc enc) {
  Bytes w(PL_MAX_WIRE);
  w.resize(enc(w.data()));
  return w;
}

TEST(LinkMessages, EveryMessageEncodesAndDecodes) {
  pl_decoder d;
  pl_decoder_init(&d);

  const pl_hello hello{PL_PROTOCOL_VERSION, 1, 2, 3, PL_RESET_WATCHDOG};
  const pl_sensors sensors{0xFEDCBA98u, {0, 1, 512, 1023, 0x3FF}, 1500, 2100, PL_FLAG_FAILSAFE};
  const pl_status status{123456u, 1, 2, 3, 4, 5, 6, 7, 8, 1};
  const pl_ack ack{PL_CONFIG, 77, 0};
  const pl_ack nack{PL_CONFIG, 78, PL_NACK_BAD_VALUE};
  const pl_pong pong{0xCAFEBABEu, 42u};
  const pl_set_head head{-12345, 3500};
  const pl_config config{50, 10, 500, 6000, 900, 2100, 1500, 100, -100, 200};
  const pl_ping ping{99u};

  Bytes stream;
  for (const Bytes& w : {wire([&](auto* o) { return pl_encode_hello(&hello, 1, o); }),
                         wire([&](auto* o) { return pl_encode_sensors(&sensors, 2, o); }),
                         wire([&](auto* o) { return pl_encode_status(&status, 3, o); }),
                         wire([&](auto* o) { return pl_encode_ack(&ack, 4, o); }),
                         wire([&](auto* o) { return pl_encode_nack(&nack, 5, o); }),
                         wire([&](auto* o) { return pl_encode_pong(&pong, 6, o); }),
                         wire([&](auto* o) { return pl_encode_set_head(&head, 7, o); }),
                         wire([&](auto* o) { return pl_encode_config(&config, 8, o); }),
                         wire([&](auto* o) { return pl_encode_ping(&ping, 9, o); }),
                         wire([&](auto* o) { return pl_encode_heartbeat(10, o); })}) {
    EXPECT_LE(w.size(), PL_MAX_WIRE);
    EXPECT_EQ(w.back(), 0);
    EXPECT_EQ(std::count(w.begin(), w.end() - 1, 0), 0);
    stream.insert(stream.end(), w.begin(), w.end());
  }
  const auto frames = push_all(d, stream);
  ASSERT_EQ(frames.size(), 10u);
  for (std::size_t i = 0; i < frames.size(); ++i) EXPECT_EQ(frames[i].seq, i + 1);

  pl_hello h{};
  ASSERT_TRUE(pl_decode_hello(&frames[0], &h));
  EXPECT_EQ(std::memcmp(&h, &hello, sizeof h), 0);
  pl_sensors s{};
  ASSERT_TRUE(pl_decode_sensors(&frames[1], &s));
  EXPECT_EQ(s.t_device_us, sensors.t_device_us);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(s.adc[i], sensors.adc[i]);
  EXPECT_EQ(s.pan_pulse_us, 1500);
  EXPECT_EQ(s.tilt_pulse_us, 2100);
  EXPECT_EQ(s.flags, PL_FLAG_FAILSAFE);
  pl_status st{};
  ASSERT_TRUE(pl_decode_status(&frames[2], &st));
  EXPECT_EQ(st.t_device_us, 123456u);
  EXPECT_EQ(st.rx_bad_crc, 2);
  EXPECT_EQ(st.tx_dropped, 7);
  EXPECT_EQ(st.failsafe_count, 8);
  EXPECT_EQ(st.failsafe, 1);
  pl_ack a{};
  ASSERT_TRUE(pl_decode_ack(&frames[3], &a));
  EXPECT_EQ(a.type, PL_CONFIG);
  EXPECT_EQ(a.seq, 77);
  ASSERT_TRUE(pl_decode_ack(&frames[4], &a));
  EXPECT_EQ(frames[4].type, PL_NACK);
  EXPECT_EQ(a.reason, PL_NACK_BAD_VALUE);
  pl_pong p{};
  ASSERT_TRUE(pl_decode_pong(&frames[5], &p));
  EXPECT_EQ(p.nonce, 0xCAFEBABEu);
  EXPECT_EQ(p.t_device_us, 42u);
  pl_set_head sh{};
  ASSERT_TRUE(pl_decode_set_head(&frames[6], &sh));
  EXPECT_EQ(sh.pan_cdeg, -12345);
  EXPECT_EQ(sh.tilt_cdeg, 3500);
  pl_config c{};
  ASSERT_TRUE(pl_decode_config(&frames[7], &c));
  EXPECT_EQ(std::memcmp(&c, &config, sizeof c), 0);
  pl_ping pg{};
  ASSERT_TRUE(pl_decode_ping(&frames[8], &pg));
  EXPECT_EQ(pg.nonce, 99u);
  EXPECT_EQ(frames[9].type, PL_HEARTBEAT);
  EXPECT_EQ(frames[9].len, 0);
  // Decoding as the wrong type fails.
  EXPECT_FALSE(pl_decode_sensors(&frames[0], &s));
  EXPECT_EQ(d.counters.frames, 10);
}

TEST(LinkMessages, LittleEndianOnTheWire) {
  const pl_ping ping{0x04030201u};
  Bytes w = wire([&](auto* o) { return pl_encode_ping(&ping, 0xAB, o); });
  Bytes raw = uncobs(Bytes(w.begin(), w.end() - 1));
  ASSERT_EQ(raw.size(), 8u);  // type seq payload(4) crc(2)
  EXPECT_EQ(raw[0], PL_PING);
  EXPECT_EQ(raw[1], 0xAB);
  EXPECT_EQ((Bytes(raw.begin() + 2, raw.begin() + 6)), (Bytes{1, 2, 3, 4}));
  const std::uint16_t crc = pl_crc16(raw.data(), 6);
  EXPECT_EQ(raw[6], crc & 0xFF);
  EXPECT_EQ(raw[7], crc >> 8);
}

Bytes frame_bytes(std::uint8_t type, std::uint8_t seq, const Bytes& payload) {
  Bytes w(PL_MAX_WIRE);
  w.resize(pl_encode_frame(type, seq, payload.data(), static_cast<std::uint8_t>(payload.size()), w.data()));
  return w;
}

// Builds a wire frame from raw decoded bytes (type, seq, payload, crc as given).
Bytes raw_frame(const Bytes& raw) {
  Bytes w = cobs(raw);
  w.push_back(0);
  return w;
}

TEST(LinkDecoder, RejectsAndCountsEachMalformedCase) {
  pl_decoder d;
  pl_decoder_init(&d);
  const pl_ping ping{7};
  const Bytes good = wire([&](auto* o) { return pl_encode_ping(&ping, 1, o); });

  // bad CRC: flip a payload bit of a good frame
  Bytes raw = uncobs(Bytes(good.begin(), good.end() - 1));
  raw[3] ^= 0x10;
  EXPECT_TRUE(push_all(d, raw_frame(raw)).empty());
  EXPECT_EQ(d.counters.bad_crc, 1);

  // too short to hold type, seq and crc
  EXPECT_TRUE(push_all(d, raw_frame({0x12, 0x01, 0x00})).empty());
  EXPECT_EQ(d.counters.bad_length, 1);

  // valid CRC, wrong payload size for its type
  EXPECT_TRUE(push_all(d, frame_bytes(PL_PING, 2, {1, 2, 3})).empty());
  EXPECT_EQ(d.counters.bad_length, 2);

  // unknown type
  EXPECT_TRUE(push_all(d, frame_bytes(0x7E, 3, {})).empty());
  EXPECT_EQ(d.counters.unknown_type, 1);

  // overflow: more bytes than any frame before a delimiter
  EXPECT_TRUE(push_all(d, Bytes(PL_MAX_WIRE + 10, 0x55)).empty());
  EXPECT_EQ(d.counters.overflow, 1);
  EXPECT_TRUE(push_all(d, {0x00}).empty()) << "the overflowed frame's delimiter yields nothing";

  // not COBS: a code byte running past the end
  EXPECT_TRUE(push_all(d, {0x09, 0x01, 0x02, 0x00}).empty());
  EXPECT_EQ(d.counters.bad_cobs, 1);

  // and after all that, a good frame still decodes
  EXPECT_EQ(push_all(d, good).size(), 1u);
  EXPECT_EQ(d.counters.frames, 1);
}

TEST(LinkDecoder, ResynchronisesAfterGarbageWithinOneFrame) {
  std::mt19937 rng(11);
  pl_decoder d;
  pl_decoder_init(&d);
  const pl_ping ping{7};
  const Bytes good = wire([&](auto* o) { return pl_encode_ping(&ping, 1, o); });
  for (int trial = 0; trial < 200; ++trial) {
    Bytes garbage(rng() % 200);
    for (auto& b : garbage) b = static_cast<std::uint8_t>(rng());
    Bytes stream = garbage;
    stream.insert(stream.end(), good.begin(), good.end());  // may merge with the garbage tail...
    stream.insert(stream.end(), good.begin(), good.end());  // ...but this one is whole
    const auto frames = push_all(d, stream);
    ASSERT_GE(frames.size(), 1u);
    for (const auto& f : frames) {
      pl_ping p{};
      if (f.type == PL_PING && pl_decode_ping(&f, &p) && p.nonce == 7) continue;
      // A frame made of garbage that passes the CRC by chance (1 in 65536).
      ADD_FAILURE() << "garbage decoded as a frame of type " << int(f.type);
    }
  }
}

}  // namespace
