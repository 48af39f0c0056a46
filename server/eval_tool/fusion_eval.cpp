#include "eval_tool/fusion_eval.hpp"

#include <cmath>
#include <optional>
#include <random>

#include "eval_tool/box_overlap.hpp"
#include "fusion/frame_fusion.hpp"
#include "fusion/fusion_stage.hpp"
#include "ir/sharp_gp2y0a21.hpp"
#include "calibration/ir/ir_curve.hpp"
#include "render/renderer.hpp"
#include "world/world_generator.hpp"

namespace percept::eval {

namespace {

constexpr double kRad = M_PI / 180.0;
const char* const kBands[] = {"<20", "20-40", "40-80", ">80", "shadow", "all"};

double wrap_deg(double a) { return std::remainder(a, 360.0); }

// One truth object as each sensor saw it (absent where it did not).
struct Seen {
  double truth_bearing = 0, truth_range = 0;
  std::optional<fusion::Reading> camera, ir, fused;
};

// The IR ranges the host would have: true distance -> Sharp output volts
// -> 10-bit ADC -> the link's curve.
fusion::IrRanges ir_through_the_link(const std::array<double, 5>& true_cm, std::uint64_t seed) {
  const calibration::IrCalibration calibration;
  fusion::IrRanges out{};
  for (std::size_t i = 0; i < true_cm.size(); ++i) {
    sim::SharpGp2y0a21 sensor({}, seed * 5 + i);
    const double v = sensor.read_volts(0, true_cm[i]);
    const double adc = std::clamp(std::round(v / calibration.adc_ref_v * 1024.0), 0.0, 1023.0);
    const calibration::IrReading r = calibration.convert(static_cast<int>(i), static_cast<std::uint16_t>(adc));
    out[i] = {r.range_cm, r.valid};
  }
  return out;
}

// Puts the ball in a random beam at a random distance (most random worlds
// hold nothing near the robot), still, beside the beam's axis.
void ball_in_a_beam(sim::World& w, const robot::IrGeometry& mounts, std::mt19937_64& rng) {
  const auto& m = mounts.mounts[rng() % mounts.mounts.size()];
  const double r = std::uniform_real_distribution<double>(4, 100)(rng);
  const double side = std::uniform_real_distribution<double>(-2.5, 2.5)(rng);
  const double a = m.angle_deg * kRad, radius = w.field.ball_radius_cm;
  const Eigen::Vector3d p(m.x_cm + (r + radius) * std::cos(a) - side * std::sin(a),
                          m.y_cm + (r + radius) * std::sin(a) + side * std::cos(a), radius);
  const Eigen::Vector3d in_world = sim::robot_to_world(w.self.pose, p);
  w.ball.pos_cm = {in_world.x(), in_world.y()};
  w.ball.vel_cm_s = {0, 0};
}

bool same_kind(sim::Kind truth, v1::ObjectKind found) {
  if (truth == sim::Kind::kBall) return found == v1::BALL;
  return found == v1::TEAMMATE || found == v1::OPPONENT || found == v1::OBSTACLE;
}

std::optional<fusion::Reading> placed(const v1::Object& o) {
  if (o.bearing_source() == v1::SOURCE_UNSPECIFIED || o.range_source() == v1::SOURCE_UNSPECIFIED) return std::nullopt;
  return fusion::Reading{o.bearing_deg(), o.range_cm(), true};
}

int band_of(double range_cm) { return range_cm < 20 ? 0 : range_cm < 40 ? 1 : range_cm < 80 ? 2 : 3; }

}  // namespace

FusionStages make_fusion_stages(const vision::VisionConfig& vision, const camera::Intrinsics& intrinsics,
                                const camera::HeadGeometry& head, const fusion::FusionConfig& fusion,
                                const robot::IrGeometry& mounts, const calibration::CalibrationConfig& calibration) {
  FusionStages s;
  auto detect = std::make_unique<vision::VisionStage>(vision, intrinsics, head);
  const std::string models_dir = detect->models_dir();
  s.camera.push_back(std::move(detect));
  s.camera.push_back(std::make_unique<calibration::CalibrationStage>(calibration, intrinsics, head, models_dir));
  s.fuse = std::make_unique<fusion::FusionStage>(fusion, mounts);
  return s;
}

void ErrorStats::add(double e) {
  ++n;
  sum_abs += std::fabs(e);
  sum_sq += e * e;
}
double ErrorStats::mean_abs() const { return n ? sum_abs / static_cast<double>(n) : 0; }
double ErrorStats::rms() const { return n ? std::sqrt(sum_sq / static_cast<double>(n)) : 0; }

namespace {

struct Scene {
  sim::World world;
  sim::RenderedFrame frame;
  fusion::IrRanges ir;
  v1::Frame camera_only, fused;
};

// The beam (0-based) that sees the object at `centre` (robot frame) of
// `radius`, by geometry and by the beam's true distance; none if no beam does.
std::optional<std::size_t> truth_beam(const robot::IrGeometry& mounts, const sim::RenderedFrame& f,
                                      const Eigen::Vector3d& centre, double radius, double truth_range) {
  const camera::Polar c = camera::polar_of(centre);
  for (std::size_t k = 0; k < mounts.mounts.size(); ++k) {
    if (std::fabs(mounts.offset_from_beam_cm(k, c.bearing_deg, c.range_cm)) > mounts.beam_width_cm / 2 + radius) continue;
    if (std::fabs(mounts.beam_point(k, f.ir_cm[k]).range_cm - truth_range) <= 1 + radius) return k;
  }
  return std::nullopt;
}

// The camera object (index in camera_only) on the truth object's pixels.
std::optional<int> camera_match(const Scene& s, int object, sim::Kind kind) {
  const sim::ObjectTruth* t = nullptr;
  for (const auto& o : s.frame.objects) t = o.object == object ? &o : t;
  if (!t) return std::nullopt;
  std::optional<int> best;
  double best_iou = 0.3;
  for (int j = 0; j < s.camera_only.objects_size(); ++j) {
    const v1::Object& o = s.camera_only.objects(j);
    const double v = iou(t->box, cv::Rect(o.box().x_px(), o.box().y_px(), o.box().width_px(), o.box().height_px()));
    if (same_kind(kind, o.kind()) && placed(o) && v >= best_iou) {
      best = j;
      best_iou = v;
    }
  }
  return best;
}

bool visible(const Scene& s, int object) {
  for (const auto& o : s.frame.objects) {
    if (o.object == object) return true;
  }
  return false;
}

// What fused reported for beam `k` alone: the IR-only obstacle it added.
std::optional<fusion::Reading> obstacle_of_beam(const Scene& s, std::size_t k) {
  for (int j = s.camera_only.objects_size(); j < s.fused.objects_size(); ++j) {
    if (s.fused.objects(j).ir_sensor() == k + 1) return placed(s.fused.objects(j));
  }
  return std::nullopt;
}

void add(BandRow& row, const Seen& x) {
  const std::optional<fusion::Reading>* by[3] = {&x.camera, &x.ir, &x.fused};
  for (int k = 0; k < 3; ++k) {
    if (!*by[k]) continue;
    row.range[k].add((*by[k])->range_cm - x.truth_range);
    row.bearing[k].add(wrap_deg((*by[k])->bearing_deg - x.truth_bearing));
  }
}

void score(const Scene& s, const fusion::FrameFusion& geometry, const robot::IrGeometry& mounts, FusionEvalResult& r) {
  const sim::Scene scene = s.world.scene();
  for (int k = 0; k < static_cast<int>(scene.objects.size()); ++k) {
    const sim::WorldObject& o = scene.objects[static_cast<std::size_t>(k)];
    if (o.kind != sim::Kind::kBall && !sim::is_robot(o.kind)) continue;
    const double radius = o.kind == sim::Kind::kBall ? s.world.field.ball_radius_cm : s.world.field.robot_radius_cm;
    const Eigen::Vector3d centre = sim::world_to_robot(s.world.self.pose, o.centre_cm);
    const camera::Polar p = camera::polar_of(centre);
    Seen x{p.bearing_deg, p.range_cm - radius, {}, {}, {}};
    const auto beam = truth_beam(mounts, s.frame, centre, radius, x.truth_range);
    if (beam) {
      const fusion::Reading ir = geometry.beam_reading(*beam, s.ir[*beam]);
      if (ir.present) x.ir = ir;
    }
    const auto cam = camera_match(s, k, o.kind);
    if (cam) {
      x.camera = placed(s.camera_only.objects(*cam));
      x.fused = placed(s.fused.objects(*cam));
    }
    if (!x.camera && !x.ir) continue;
    ++r.truths;
    r.camera_matched += x.camera.has_value();
    r.ir_matched += x.ir.has_value();
    if (x.camera && x.ir) {
      add(r.rows[static_cast<std::size_t>(band_of(x.truth_range))], x);
      add(r.rows[5], x);
    } else if (x.camera) {
      ++r.camera_only;
    } else if (!visible(s, k)) {
      x.fused = obstacle_of_beam(s, *beam);
      ++r.shadow;
      add(r.rows[4], x);
    }
  }
}

}  // namespace

FusionEvalResult run_fusion_eval(const FusionEvalOptions& options, FusionStages& stages,
                                 const camera::Intrinsics& intrinsics, const camera::HeadGeometry& head,
                                 const robot::IrGeometry& mounts, const std::function<void(int, int)>& progress) {
  FusionEvalResult result;
  for (const char* b : kBands) result.rows.push_back({b, {}, {}});
  sim::Renderer renderer(intrinsics, head, sim::FieldSpec{});
  static_cast<robot::IrGeometry&>(renderer.ir) = mounts;
  sim::RenderOptions render;
  render.lux = options.lux;
  const fusion::FrameFusion geometry({}, mounts);
  for (int i = 0; i < options.scenes; ++i) {
    const std::uint64_t seed = sim::dataset_image_seed(options.seed, static_cast<std::uint64_t>(i));
    Scene s{sim::random_world(seed), {}, {}, {}, {}};
    std::mt19937_64 rng(seed);
    ball_in_a_beam(s.world, mounts, rng);
    s.frame = renderer.render(s.world, render, seed);
    s.ir = ir_through_the_link(s.frame.ir_cm, seed);
    pipeline::FrameContext ctx;
    ctx.camera.number = static_cast<std::uint64_t>(i);
    ctx.camera.image = s.frame.image;
    ctx.head = pipeline::HeadPoseDeg{s.frame.pan_deg, s.frame.tilt_deg};
    ctx.ir = s.ir;
    for (auto& stage : stages.camera) stage->process(ctx);
    s.camera_only = ctx.out;
    stages.fuse->process(ctx);
    s.fused = std::move(ctx.out);
    score(s, geometry, mounts, result);
    if (progress) progress(i + 1, options.scenes);
  }
  return result;
}

}  // namespace percept::eval
