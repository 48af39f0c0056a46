#pragma once
// Compares two frames field by field, each float within the precision the
// text form documents for its kind of quantity.

#include <string>

#include <google/protobuf/util/field_comparator.h>
#include <google/protobuf/util/message_differencer.h>

#include "frame_text/frame_text.hpp"
#include "percept.pb.h"

namespace percept::testing {

// "" when equal within the text form's precision, else the differences.
inline std::string frame_differences(const v1::Frame& expected, const v1::Frame& actual) {
  using google::protobuf::util::DefaultFieldComparator;
  using google::protobuf::util::MessageDifferencer;
  DefaultFieldComparator cmp;
  cmp.set_float_comparison(DefaultFieldComparator::APPROXIMATE);
  cmp.set_treat_nan_as_equal(true);
  const auto margin = [](int decimals) {
    double m = 0.5;
    for (int i = 0; i < decimals; ++i) m /= 10;
    return m + 1e-4;  // plus float rounding of values up to ~1000
  };
  const auto set = [&](const google::protobuf::Descriptor* d, const char* field, int decimals) {
    cmp.SetFractionAndMargin(d->FindFieldByName(field), 0.0, margin(decimals));
  };
  using namespace frame_text;
  set(v1::HeadPose::descriptor(), "pan_deg", kAngleDecimals);
  set(v1::HeadPose::descriptor(), "tilt_deg", kAngleDecimals);
  set(v1::Object::descriptor(), "bearing_deg", kAngleDecimals);
  set(v1::Object::descriptor(), "range_cm", kLengthDecimals);
  set(v1::Object::descriptor(), "vx_cm_s", kLengthDecimals);
  set(v1::Object::descriptor(), "vy_cm_s", kLengthDecimals);
  set(v1::Object::descriptor(), "confidence", kFractionDecimals);
  set(v1::Object::descriptor(), "visible_fraction", kFractionDecimals);
  set(v1::FuzzyVelocity::descriptor(), "low", kFractionDecimals);
  set(v1::FuzzyVelocity::descriptor(), "medium", kFractionDecimals);
  set(v1::FuzzyVelocity::descriptor(), "high", kFractionDecimals);
  set(v1::PixelPoint::descriptor(), "x_px", kPixelDecimals);
  set(v1::PixelPoint::descriptor(), "y_px", kPixelDecimals);
  set(v1::IrRange::descriptor(), "range_cm", kLengthDecimals);
  set(v1::SuggestedMotion::descriptor(), "speed_cm_s", kLengthDecimals);
  set(v1::SuggestedMotion::descriptor(), "heading_deg", kAngleDecimals);
  set(v1::FieldPose::descriptor(), "x_cm", kLengthDecimals);
  set(v1::FieldPose::descriptor(), "y_cm", kLengthDecimals);
  set(v1::FieldPose::descriptor(), "heading_deg", kAngleDecimals);

  MessageDifferencer diff;
  diff.set_field_comparator(&cmp);
  diff.set_message_field_comparison(MessageDifferencer::EQUIVALENT);  // 0.0002 reads as an unset 0
  std::string report;
  diff.ReportDifferencesToString(&report);
  diff.Compare(expected, actual);
  return report;
}

}  // namespace percept::testing
