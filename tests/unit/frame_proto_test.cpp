#include <gtest/gtest.h>

#include <google/protobuf/util/message_differencer.h>

#include "delimited/delimited.hpp"
#include "support/random_frame.hpp"

namespace percept {
namespace {

using google::protobuf::util::MessageDifferencer;

class FrameProtoRoundTrip : public ::testing::TestWithParam<int> {};

TEST_P(FrameProtoRoundTrip, PreservesEveryFieldExactly) {
  testing::RandomFrameOptions opt;
  opt.objects = GetParam();
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    const v1::Frame frame = testing::random_frame(seed, opt);
    ASSERT_EQ(frame.objects_size(), GetParam());
    std::string bytes;
    ASSERT_TRUE(frame.SerializeToString(&bytes));
    v1::Frame back;
    ASSERT_TRUE(back.ParseFromString(bytes));
    EXPECT_TRUE(MessageDifferencer::Equals(frame, back));

    // The same inside a ServerMessage on a delimited stream.
    v1::ServerMessage msg;
    *msg.mutable_frame() = frame;
    delimited::Decoder dec;
    dec.feed(delimited::encode(msg));
    v1::ServerMessage got;
    ASSERT_EQ(dec.next(got), delimited::Decoder::Status::kMessage);
    EXPECT_TRUE(MessageDifferencer::Equals(msg, got));
  }
}

INSTANTIATE_TEST_SUITE_P(Objects, FrameProtoRoundTrip, ::testing::Values(0, 1, 30));

TEST(FrameProto, RandomFramesAreReproducibleAndDiffer) {
  EXPECT_TRUE(MessageDifferencer::Equals(testing::random_frame(7), testing::random_frame(7)));
  EXPECT_FALSE(MessageDifferencer::Equals(testing::random_frame(7), testing::random_frame(8)));
}

}  // namespace
}  // namespace percept
