#include "vision/detector/detect_settings.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace percept::vision {
namespace {

std::string message_of(const DetectSettings& s) {
  try {
    (void)s.options();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

// The defaults are DetectOptions' own; --set reaches the options; a value
// out of range is refused naming the setting.
TEST(DetectSettings, DefaultsAreTheDetectorsAndSetValuesReachItsOptions) {
  const DetectOptions d;
  const DetectOptions from_defaults = DetectSettings{}.options();
  EXPECT_EQ(from_defaults.scan.min_size, d.scan.min_size);
  EXPECT_DOUBLE_EQ(from_defaults.scan.scale_factor, d.scan.scale_factor);
  EXPECT_EQ(from_defaults.scan.min_neighbors, d.scan.min_neighbors);
  EXPECT_EQ(from_defaults.ground_prior, d.ground_prior);
  EXPECT_EQ(from_defaults.edge_regions, d.edge_regions);
  EXPECT_DOUBLE_EQ(from_defaults.min_confidence, d.min_confidence);

  DetectSettings s;
  settings::Registry r;
  s.register_all(r, "vision.");
  r.set("vision.min_size_px=16");
  r.set("vision.scale_factor=1.25");
  r.set("vision.ground_prior=false");
  r.set("vision.min_confidence=0.7");
  const DetectOptions o = s.options();
  EXPECT_EQ(o.scan.min_size, cv::Size(16, 16));
  EXPECT_DOUBLE_EQ(o.scan.scale_factor, 1.25);
  EXPECT_FALSE(o.ground_prior);
  EXPECT_DOUBLE_EQ(o.min_confidence, 0.7);

  r.set("vision.min_confidence=1.5");
  EXPECT_NE(message_of(s).find("vision.min_confidence"), std::string::npos);
  r.set("vision.min_confidence=0.5");
  r.set("vision.scale_factor=1");
  EXPECT_NE(message_of(s).find("vision.scale_factor"), std::string::npos);
  r.set("vision.scale_factor=1.1");
  r.set("vision.prior_tolerance=-0.1");
  EXPECT_NE(message_of(s).find("vision.prior_tolerance"), std::string::npos);
}

}  // namespace
}  // namespace percept::vision
