// Frame encodings: one shared buffer per view and wire; a view's kinds and
// free-space choice obeyed; a datagram too large trimmed in the documented
// steps, never cut.
#include "net/frame_encoding.hpp"

#include <gtest/gtest.h>

#include "delimited/delimited.hpp"
#include "frame_text/frame_text.hpp"

namespace percept::net {
namespace {

v1::Frame sample_frame(int grid_cells = 0) {
  v1::Frame f;
  f.set_frame_number(12);
  f.set_t_capture_us(40'125'000);
  for (auto k : {v1::BALL, v1::TEAMMATE, v1::GOAL, v1::BALL}) {
    auto* o = f.add_objects();
    o->set_kind(k);
    o->set_bearing_deg(3.25f);
    o->set_range_cm(41.5f);
    o->mutable_box()->set_width_px(20);
  }
  if (grid_cells) {
    f.mutable_free_space()->set_rows(1);
    f.mutable_free_space()->set_cols(static_cast<std::uint32_t>(grid_cells));
    f.mutable_free_space()->set_cells(std::string(static_cast<std::size_t>(grid_cells), '\1'));
  }
  return f;
}

TEST(FrameEncoding, AViewKeepsItsKindsAndDropsFreeSpaceUnlessAsked) {
  const v1::Frame f = sample_frame(64);
  View balls;
  balls.kinds_mask = 1u << v1::BALL;
  const v1::Frame b = apply_view(f, balls);
  ASSERT_EQ(b.objects_size(), 2);
  EXPECT_EQ(b.objects(0).kind(), v1::BALL);
  EXPECT_EQ(b.objects(1).kind(), v1::BALL);
  EXPECT_FALSE(b.has_free_space());
  View all_with_grid;
  all_with_grid.free_space = true;
  EXPECT_EQ(apply_view(f, all_with_grid).objects_size(), 4);
  EXPECT_TRUE(apply_view(f, all_with_grid).has_free_space());
}

TEST(FrameEncoding, BothWiresCarryTheSameFrame) {
  const v1::Frame f = sample_frame();
  View text_view;  // grouped text
  const std::string line = encode_frame(f, text_view, Wire::kText);
  ASSERT_EQ(line.back(), '\n');
  const auto from_text = frame_text::read(std::string_view(line).substr(0, line.size() - 1));
  ASSERT_TRUE(from_text.ok());
  View proto_view;
  proto_view.format = v1::PROTOBUF;
  delimited::Decoder d;
  d.feed(encode_frame(f, proto_view, Wire::kProtoStream));
  v1::ServerMessage m;
  ASSERT_EQ(d.next(m), delimited::Decoder::Status::kMessage);
  ASSERT_EQ(m.frame().objects_size(), from_text.value().objects_size());
  for (int i = 0; i < m.frame().objects_size(); ++i) {
    EXPECT_EQ(m.frame().objects(i).kind(), from_text.value().objects(i).kind());
    EXPECT_FLOAT_EQ(m.frame().objects(i).bearing_deg(), from_text.value().objects(i).bearing_deg());
  }
  EXPECT_EQ(m.frame().t_capture_us(), from_text.value().t_capture_us());
}

TEST(FrameEncoding, EachViewAndWireIsEncodedOnceAndShared) {
  FrameEncodings e(std::make_shared<const v1::Frame>(sample_frame()));
  View v;
  const Buffer a = e.get(v, Wire::kText);
  const Buffer b = e.get(v, Wire::kText);
  EXPECT_EQ(a.get(), b.get());
  View literal;
  literal.format = v1::SEXP_LITERAL;
  EXPECT_NE(e.get(literal, Wire::kText).get(), a.get());
  EXPECT_EQ(e.encodings(), 2u);
}

TEST(FrameEncoding, ADatagramTooLargeIsTrimmedInStepsOrNotSent) {
  View v;
  v.format = v1::PROTOBUF;
  v.free_space = true;
  FrameEncodings e(std::make_shared<const v1::Frame>(sample_frame(3000)));
  Trim trim = Trim::kTooLarge;
  EXPECT_EQ(e.datagram(v, 65000, trim)->size(), e.get(v, Wire::kProtoDatagram)->size());
  EXPECT_EQ(trim, Trim::kWhole);
  const Buffer no_grid = e.datagram(v, 1000, trim);
  ASSERT_TRUE(no_grid);
  EXPECT_EQ(trim, Trim::kNoFreeSpace);
  v1::ServerMessage m;
  ASSERT_TRUE(m.ParseFromString(*no_grid));
  EXPECT_FALSE(m.frame().has_free_space());
  EXPECT_EQ(m.frame().objects_size(), 4);
  const std::size_t detail = no_grid->size();
  const Buffer bare = e.datagram(v, detail - 1, trim);
  ASSERT_TRUE(bare);
  EXPECT_EQ(trim, Trim::kNoDetail);
  EXPECT_LT(bare->size(), detail);
  EXPECT_FALSE(e.datagram(v, 4, trim));
  EXPECT_EQ(trim, Trim::kTooLarge);
}

}  // namespace
}  // namespace percept::net
