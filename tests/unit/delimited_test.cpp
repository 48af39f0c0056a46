#include <gtest/gtest.h>

#include <google/protobuf/io/zero_copy_stream_impl_lite.h>
#include <google/protobuf/util/delimited_message_util.h>
#include <google/protobuf/util/message_differencer.h>

#include "delimited/delimited.hpp"
#include "support/random_frame.hpp"

namespace percept::delimited {
namespace {

using Status = Decoder::Status;

v1::ServerMessage frame_message(std::uint64_t seed) {
  v1::ServerMessage m;
  *m.mutable_frame() = testing::random_frame(seed);
  return m;
}

TEST(Delimited, MatchesProtobufsOwnDelimitedFormat) {
  const auto msg = frame_message(1);
  std::string theirs;
  {
    google::protobuf::io::StringOutputStream out(&theirs);
    ASSERT_TRUE(google::protobuf::util::SerializeDelimitedToZeroCopyStream(msg, &out));
  }
  EXPECT_EQ(encode(msg), theirs);
}

TEST(Delimited, DecodesAStreamFedOneByteAtATime) {
  std::string stream;
  for (std::uint64_t s = 1; s <= 20; ++s) append(frame_message(s), stream);
  append(v1::ServerMessage{}, stream);  // an empty message is 1 byte: "\0"
  Decoder dec;
  int got = 0;
  for (char c : stream) {
    dec.feed(std::string_view(&c, 1));
    v1::ServerMessage m;
    while (dec.next(m) == Status::kMessage) {
      ++got;
      if (got <= 20) {
        EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(m, frame_message(got)));
      }
    }
    ASSERT_FALSE(dec.failed());
  }
  EXPECT_EQ(got, 21);
  EXPECT_EQ(dec.consumed_bytes(), stream.size());
  EXPECT_EQ(dec.buffered_bytes(), 0u);
}

TEST(Delimited, OversizedMessageFailsTheStream) {
  Decoder dec(100);
  dec.feed(std::string("\xE8\x07", 2));  // 1000
  std::string_view payload;
  EXPECT_EQ(dec.next(payload), Status::kFailed);
  EXPECT_EQ(dec.error().code, kErrTooLarge);
  dec.feed("more");
  EXPECT_EQ(dec.next(payload), Status::kFailed) << "stays failed";
}

TEST(Delimited, OverlongVarintFailsTheStream) {
  Decoder dec;
  dec.feed(std::string(6, '\x80'));
  std::string_view payload;
  EXPECT_EQ(dec.next(payload), Status::kFailed);
  EXPECT_EQ(dec.error().code, kErrBadVarint);
}

TEST(Delimited, IncompletePrefixOrPayloadWaitsForMore) {
  Decoder dec;
  std::string_view payload;
  dec.feed("\x80");
  EXPECT_EQ(dec.next(payload), Status::kNeedMore);
  dec.feed(std::string("\x01", 1));  // length 128
  EXPECT_EQ(dec.next(payload), Status::kNeedMore);
  dec.feed(std::string(127, 'x'));
  EXPECT_EQ(dec.next(payload), Status::kNeedMore);
  dec.feed("x");
  ASSERT_EQ(dec.next(payload), Status::kMessage);
  EXPECT_EQ(payload.size(), 128u);
}

TEST(Delimited, UnparsablePayloadIsReportedAndTheStreamGoesOn) {
  std::string stream = std::string("\x02\xFF\xFF", 3);  // not a valid message
  append(frame_message(3), stream);
  Decoder dec;
  dec.feed(stream);
  v1::ServerMessage m;
  EXPECT_EQ(dec.next(m), Status::kFailed);
  EXPECT_EQ(dec.error().code, kErrBadMessage);
  EXPECT_FALSE(dec.failed());
  EXPECT_EQ(dec.next(m), Status::kMessage);
  EXPECT_TRUE(google::protobuf::util::MessageDifferencer::Equals(m, frame_message(3)));
}

}  // namespace
}  // namespace percept::delimited
