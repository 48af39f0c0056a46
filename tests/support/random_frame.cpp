#include "support/random_frame.hpp"

#include <random>
#include <string>

namespace percept::testing {

v1::Frame random_frame(std::uint64_t seed, const RandomFrameOptions& options) {
  std::mt19937_64 rng(seed);
  auto uni = [&](double lo, double hi) {
    return static_cast<float>(std::uniform_real_distribution<double>(lo, hi)(rng));
  };
  auto integer = [&](std::int64_t lo, std::int64_t hi) {
    return std::uniform_int_distribution<std::int64_t>(lo, hi)(rng);
  };

  // The track fields from a stream of their own, so the other fields stay
  // what they were for a seed before tracks existed.
  std::mt19937_64 track_rng(seed ^ 0x747261636bULL);
  auto track_uni = [&](double lo, double hi) {
    return static_cast<float>(std::uniform_real_distribution<double>(lo, hi)(track_rng));
  };

  v1::Frame f;
  f.set_frame_number(static_cast<std::uint64_t>(integer(0, 10'000'000)));
  f.set_t_capture_us(integer(0, 86'400'000'000));
  f.set_t_sent_us(f.t_capture_us() + integer(500, 20'000));
  f.set_t_received_us(f.t_capture_us() + integer(100, 400));
  f.set_robot_id(static_cast<std::uint32_t>(integer(0, 11)));
  f.set_camera_id(static_cast<std::uint32_t>(integer(0, 1)));
  f.set_image_width_px(640);
  f.set_image_height_px(480);
  f.mutable_head()->set_pan_deg(uni(-90, 90));
  f.mutable_head()->set_tilt_deg(uni(0, 70));
  f.mutable_field_pose()->set_x_cm(uni(-450, 450));
  f.mutable_field_pose()->set_y_cm(uni(-300, 300));
  f.mutable_field_pose()->set_heading_deg(uni(-180, 180));

  for (int i = 0; i < options.objects; ++i) {
    auto* o = f.add_objects();
    o->set_kind(static_cast<v1::ObjectKind>(integer(1, 5)));
    o->set_id(static_cast<std::uint32_t>(integer(0, 11)));
    o->set_bearing_deg(uni(-30, 30));
    o->set_range_cm(uni(5, 300));
    const float low = uni(0, 1);
    o->mutable_velocity()->set_low(low);
    o->mutable_velocity()->set_medium(uni(0, 1 - low));
    o->mutable_velocity()->set_high(uni(0, 1));
    o->set_bearing_source(static_cast<v1::Source>(integer(1, 3)));
    o->set_range_source(static_cast<v1::Source>(integer(1, 3)));
    o->set_ir_sensor(static_cast<std::uint32_t>(integer(0, 5)));
    o->set_confidence(uni(0.5, 1));
    o->set_visible_fraction(uni(0.3, 1));
    if (track_uni(0, 1) < 0.8) {  // most objects have a track
      o->set_vx_cm_s(track_uni(-300, 300));
      o->set_vy_cm_s(track_uni(-300, 300));
      o->set_track_age_frames(static_cast<std::uint32_t>(track_uni(1, 5000)));
      o->set_track_confirmed(o->track_age_frames() > 2);
    }
    if (integer(0, 9) > 0) {  // most objects were seen by the camera
      auto* b = o->mutable_box();
      b->set_x_px(static_cast<std::int32_t>(integer(-20, 620)));
      b->set_y_px(static_cast<std::int32_t>(integer(-20, 460)));
      b->set_width_px(static_cast<std::int32_t>(integer(8, 200)));
      b->set_height_px(static_cast<std::int32_t>(integer(8, 200)));
      o->mutable_centroid()->set_x_px(static_cast<float>(b->x_px()) + uni(0, b->width_px()));
      o->mutable_centroid()->set_y_px(static_cast<float>(b->y_px()) + uni(0, b->height_px()));
    }
  }
  if (options.free_space) {
    auto* g = f.mutable_free_space();
    g->set_rows(12);
    g->set_cols(16);
    g->set_cell_width_px(40);
    g->set_cell_height_px(40);
    std::string cells(12 * 16, '\0');
    for (auto& c : cells) c = static_cast<char>(integer(0, 2));
    g->set_cells(cells);
  }
  if (options.extras) {
    for (std::uint32_t s = 1; s <= 5; ++s) {
      auto* ir = f.add_ir();
      ir->set_sensor(s);
      ir->set_range_cm(uni(8, 90));
      ir->set_valid(ir->range_cm() >= 10 && ir->range_cm() <= 80);
    }
    f.mutable_suggested_motion()->set_speed_cm_s(uni(0, 100));
    f.mutable_suggested_motion()->set_heading_deg(uni(-45, 45));
    for (const char* stage : {"capture", "detect", "calibrate", "fuse", "encode"}) {
      auto* t = f.add_timings();
      t->set_stage(stage);
      t->set_duration_us(static_cast<std::uint32_t>(integer(1, 5000)));
    }
  }
  return f;
}

}  // namespace percept::testing
