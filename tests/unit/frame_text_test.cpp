#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "frame_compare.hpp"
#include "frame_text/frame_text.hpp"
#include "sexp/reader.hpp"
#include "support/random_frame.hpp"

namespace percept::frame_text {
namespace {

using percept::testing::frame_differences;
using percept::testing::random_frame;
using percept::testing::RandomFrameOptions;

struct Case {
  int objects;
  Dialect dialect;
};

class FrameTextRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(FrameTextRoundTrip, PreservesEveryFieldToTheDocumentedPrecision) {
  const auto [objects, dialect] = GetParam();
  for (std::uint64_t seed = 1; seed <= 50; ++seed) {
    RandomFrameOptions opt;
    opt.objects = objects;
    const v1::Frame frame = random_frame(seed, opt);
    const std::string line = write(frame, {dialect, true});
    ASSERT_EQ(line.find('\n'), std::string::npos) << "one frame, one line";
    auto back = read(line);
    ASSERT_TRUE(back.ok()) << back.error().code << ": " << back.error().message << "\n" << line;
    EXPECT_EQ(frame_differences(frame, back.value()), "") << line;
    // And once more: text -> frame -> text is a fixed point.
    EXPECT_EQ(write(back.value(), {dialect, true}), line);
  }
}

INSTANTIATE_TEST_SUITE_P(
    ObjectsAndDialects, FrameTextRoundTrip,
    ::testing::Values(Case{0, Dialect::kGrouped}, Case{1, Dialect::kGrouped},
                      Case{30, Dialect::kGrouped}, Case{0, Dialect::kLiteral},
                      Case{1, Dialect::kLiteral}, Case{30, Dialect::kLiteral}),
    [](const auto& p) {
      return std::to_string(p.param.objects) + "_objects_" +
             std::string(dialect_name(p.param.dialect));
    });

v1::Frame paper_ball_frame() {
  v1::Frame f;
  f.set_frame_number(12);
  f.set_t_capture_us(40'125'000);
  auto* o = f.add_objects();
  o->set_kind(v1::BALL);
  o->set_bearing_deg(3.2f);
  o->set_range_cm(41.5f);
  o->mutable_velocity()->set_low(0.10f);
  o->mutable_velocity()->set_medium(0.85f);
  o->mutable_velocity()->set_high(0.05f);
  return f;
}

TEST(FrameText, PaperKeysOnlyGivesThePapersLiteralForm) {
  EXPECT_EQ(write(paper_ball_frame(), {Dialect::kLiteral, false}),
            "(frame 12 (see 40.125000) (object_name ball) (angle 3.20) (dist 41.50) "
            "(vel 0.100 0.850 0.050))");
  EXPECT_EQ(write(paper_ball_frame(), {Dialect::kGrouped, false}),
            "(frame 12 (see 40.125000) (object (object_name ball) (angle 3.20) (dist 41.50) "
            "(vel 0.100 0.850 0.050)))");
}

TEST(FrameText, ReadsThePapersExampleAsWritten) {
  auto r = read("(frame 12 (see 40.125) (object_name ball) (angle 3.2) (dist 41.5) (vel 0.10 0.85 0.05))");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(frame_differences(paper_ball_frame(), r.value()), "");
}

TEST(FrameText, LiteralLineWithSeveralExpressionsKeepsObjectOrder) {
  auto r = read(
      "(frame 7 (see 1.5) (object_name ball) (angle 1) (dist 20) (vel 1 0 0))"
      " (frame 7 (see 1.5) (object_name opponent) (angle -4) (dist 60) (vel 0 1 0))"
      " (frame 7 (see 1.5) (object_name goal) (angle 10) (dist 300) (vel 0 0 1))");
  ASSERT_TRUE(r.ok()) << r.error().message;
  ASSERT_EQ(r.value().objects_size(), 3);
  EXPECT_EQ(r.value().objects(0).kind(), v1::BALL);
  EXPECT_EQ(r.value().objects(1).kind(), v1::OPPONENT);
  EXPECT_EQ(r.value().objects(2).kind(), v1::GOAL);
  EXPECT_FLOAT_EQ(r.value().objects(1).bearing_deg(), -4.0f);
  EXPECT_EQ(r.value().t_capture_us(), 1'500'000);
}

TEST(FrameText, UnknownKeysAndNamesAreIgnored) {
  auto r = read(
      "(frame 3 (see 1) (weather sunny 12) stray_atom 42 (head 10 20)"
      " (object (object_name hovercraft) (spin 3 4) (angle 1.5) \"note\"))");
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_FLOAT_EQ(r.value().head().pan_deg(), 10.0f);
  ASSERT_EQ(r.value().objects_size(), 1);
  EXPECT_EQ(r.value().objects(0).kind(), v1::OBJECT_KIND_UNSPECIFIED);
  EXPECT_FLOAT_EQ(r.value().objects(0).bearing_deg(), 1.5f);
}

TEST(FrameText, TimesAreExactMicroseconds) {
  v1::Frame f;
  for (std::int64_t us : {0LL, 1LL, -1LL, 999'999LL, -40'125'001LL, 86'400'000'000'123LL}) {
    f.set_t_capture_us(us);
    f.set_t_sent_us(us + 7);
    auto r = read(write(f));
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r.value().t_capture_us(), us) << write(f);
    EXPECT_EQ(r.value().t_sent_us(), us + 7);
  }
  auto r = read("(frame 1 (see 1.2345678) (sent 2e-6))");  // beyond six decimals: rounded
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r.value().t_capture_us(), 1'234'568);
  EXPECT_EQ(r.value().t_sent_us(), 2);
}

TEST(FrameText, NonFiniteValuesAreWrittenAsSymbolsAndReadBack) {
  v1::Frame f = paper_ball_frame();
  f.mutable_objects(0)->set_range_cm(std::numeric_limits<float>::quiet_NaN());
  f.mutable_objects(0)->set_bearing_deg(-std::numeric_limits<float>::infinity());
  const std::string line = write(f);
  EXPECT_NE(line.find("(dist nan)"), std::string::npos) << line;
  EXPECT_NE(line.find("(angle -inf)"), std::string::npos) << line;
  auto r = read(line);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(std::isnan(r.value().objects(0).range_cm()));
  EXPECT_EQ(r.value().objects(0).bearing_deg(), -std::numeric_limits<float>::infinity());
}

TEST(FrameText, FreeSpaceCellsOutsideTheAlphabetBecomeUnknown) {
  v1::Frame f;
  auto* g = f.mutable_free_space();
  g->set_rows(2);
  g->set_cols(3);
  g->set_cells(std::string("\x00\x01\x07\x01", 4));  // one bad value, two cells missing
  const std::string line = write(f);
  EXPECT_NE(line.find("(free_space 2 3 0 0 \"012\" \"122\")"), std::string::npos) << line;
}

std::string error_of(std::string_view line) {
  auto r = read(line);
  return r.ok() ? "ok" : r.error().code;
}

TEST(FrameTextErrors, EachMalformedLineGetsItsCode) {
  EXPECT_EQ(error_of(""), sexp::kErrEmpty);
  EXPECT_EQ(error_of("(frame 1 (see 2)"), sexp::kErrUnterminatedList);
  EXPECT_EQ(error_of("(frme 1)"), kErrNotAFrame);
  EXPECT_EQ(error_of("frame"), kErrNotAFrame);
  EXPECT_EQ(error_of("(frame)"), kErrNotAFrame);
  EXPECT_EQ(error_of("(frame -1)"), kErrNotAFrame);
  EXPECT_EQ(error_of("(frame 1.5)"), kErrNotAFrame);
  EXPECT_EQ(error_of("(frame 1) (frame 2)"), kErrFrameMismatch);
  EXPECT_EQ(error_of("(frame 1) (ping)"), kErrNotAFrame);
  EXPECT_EQ(error_of("(frame 1 (see soon))"), kErrBadField);
  EXPECT_EQ(error_of("(frame 1 (see))"), kErrBadField);
  EXPECT_EQ(error_of("(frame 1 (robot -2))"), kErrBadField);
  EXPECT_EQ(error_of("(frame 1 (robot 4294967296))"), kErrBadField);
  EXPECT_EQ(error_of("(frame 1 (object (angle left)))"), kErrBadField);
  EXPECT_EQ(error_of("(frame 1 (object_name 5))"), kErrBadField);
  EXPECT_EQ(error_of("(frame 1 (vel 0.1 0.2))"), kErrBadField);
  EXPECT_EQ(error_of("(frame 1 (box 1 2 3 x))"), kErrBadField);
  EXPECT_EQ(error_of("(frame 1 (free_space 2 2 8 8 \"01\"))"), kErrBadField);
  EXPECT_EQ(error_of("(frame 1 (free_space 1 2 8 8 \"013\"))"), kErrBadField);
  EXPECT_EQ(error_of("(frame 1 (free_space 1 2 8 8 \"03\"))"), kErrBadField);
  EXPECT_EQ(error_of("(frame 1 (timing (detect -5)))"), kErrBadField);
  EXPECT_EQ(error_of("(frame 1 (see 1e999))"), sexp::kErrNumberOutOfRange);
  EXPECT_EQ(error_of("(frame 1 (see 1e15))"), kErrBadField);
}

TEST(FrameTextErrors, MessageNamesTheField) {
  auto r = read("(frame 1 (object (dist far)))");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("(dist ...)"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace percept::frame_text
