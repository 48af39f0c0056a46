#include "eval_tool/track_eval.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <numbers>

#include <Eigen/Geometry>

#include "eval_tool/box_overlap.hpp"
#include "eval_tool/track_eval_scenario.hpp"
#include "render/renderer.hpp"

namespace percept::eval {
namespace {

// Withholds the ball's detections while on: a ball hidden from the detector.
class Withhold final : public pipeline::Stage {
 public:
  std::string name() const override { return "withhold"; }
  void process(pipeline::FrameContext& c) override {
    if (!on) return;
    auto& objects = *c.out.mutable_objects();
    for (int i = objects.size() - 1; i >= 0; --i) {
      if (objects[i].kind() == v1::BALL) objects.DeleteSubrange(i, 1);
    }
  }
  bool on = false;
};

bool same_class(v1::ObjectKind k, sim::Kind truth) {
  if (k == v1::BALL) return truth == sim::Kind::kBall;
  if (k == v1::GOAL) return truth == sim::Kind::kGoal;
  return sim::is_robot(truth) || truth == sim::Kind::kObstacle;
}

// For each truth object (by index in the scene), the detection it matched:
// same class, box IoU >= 0.3, each truth its best detection.
std::map<int, int> match(const v1::Frame& f, const std::vector<sim::ObjectTruth>& truth) {
  std::map<int, std::pair<int, double>> best;
  for (int i = 0; i < f.objects_size(); ++i) {
    const auto& o = f.objects(i);
    const cv::Rect box(o.box().x_px(), o.box().y_px(), o.box().width_px(), o.box().height_px());
    for (const auto& t : truth) {
      const double v = same_class(o.kind(), t.kind) ? iou(box, t.box) : 0;
      auto& b = best.try_emplace(t.object, -1, 0.0).first->second;
      if (v >= 0.3 && v > b.second) b = {i, v};
    }
  }
  std::map<int, int> out;
  for (const auto& [object, b] : best) {
    if (b.first >= 0) out[object] = b.first;
  }
  return out;
}

struct Tally {
  std::map<int, std::uint32_t> last_id;  // per truth object
  double err2 = 0;
};

void score(const pipeline::FrameContext& c, const tracking::TrackStage& track, const sim::RenderedFrame& r,
           const sim::Scene& scene, std::map<sim::Kind, Tally>& tallies, TrackEvalResult& out) {
  const double h = c.field_pose ? c.field_pose->heading_deg * std::numbers::pi / 180 : 0;
  const Eigen::Matrix2d to_robot = Eigen::Rotation2Dd(-h).toRotationMatrix();
  for (const auto& [object, i] : match(c.out, r.objects)) {
    const auto& o = c.out.objects(i);
    const sim::WorldObject& truth = scene.objects[static_cast<std::size_t>(object)];
    if (truth.kind == sim::Kind::kGoal) continue;  // static, and their ids are 0/1, not tracks'
    const bool ball = truth.kind == sim::Kind::kBall;
    ClassFigures& fig = ball ? out.ball : out.robots;
    Tally& tally = tallies[ball ? sim::Kind::kBall : sim::Kind::kOpponent];
    ++fig.matched;
    const std::uint32_t id = track.last_track_ids()[static_cast<std::size_t>(i)];
    if (id == 0) continue;
    auto& last = tally.last_id[object];
    if (last != 0 && last != id) ++fig.id_switches;
    last = id;
    if (!o.track_confirmed() || o.track_age_frames() < kSettledFrames) continue;
    const Eigen::Vector2d v_true = to_robot * truth.velocity_cm_s;
    tally.err2 += (Eigen::Vector2d(o.vx_cm_s(), o.vy_cm_s()) - v_true).squaredNorm();
    ++fig.velocity_samples;
  }
}

}  // namespace

void add_stages(pipeline::Pipeline& stages, const TrackEvalOptions& o, std::unique_ptr<pipeline::Stage> occlusion,
                tracking::TrackStage*& track) {
  auto detect = std::make_unique<vision::VisionStage>(o.vision, o.intrinsics, o.head);
  const std::string models_dir = detect->models_dir();
  stages.add(std::move(detect));
  stages.add(std::make_unique<calibration::CalibrationStage>(o.calibration, o.intrinsics, o.head, models_dir));
  stages.add(std::move(occlusion));
  auto t = std::make_unique<tracking::TrackStage>(o.tracking, o.intrinsics, o.head);
  track = t.get();
  stages.add(std::move(t));
}

}  // namespace percept::eval

namespace percept::eval {
namespace {

// The ball's detections withheld once, from the first frame at half the
// run whose ball has a confirmed track; then the ball's next track id.
struct Occlusion {
  enum class Phase { kWaiting, kHiding, kWatching, kDone } phase = Phase::kWaiting;
  std::uint32_t left = 0;

  // Before frame `n`: whether to withhold its ball.
  bool before(std::uint64_t n, std::uint32_t ball_id_confirmed, const TrackEvalOptions& o, TrackEvalResult& r) {
    if (phase == Phase::kWaiting && n >= o.frames / 2 && ball_id_confirmed != 0 && o.withheld_frames > 0) {
      phase = Phase::kHiding;
      left = o.withheld_frames;
      r.withheld_from = n;
      r.id_before = ball_id_confirmed;
    }
    return phase == Phase::kHiding;
  }
  // After it, with the ball's track id this frame (0: not matched).
  void after(std::uint32_t ball_id, TrackEvalResult& r) {
    if (phase == Phase::kHiding) {
      ++r.withheld;
      if (--left == 0) phase = Phase::kWatching;
    } else if (phase == Phase::kWatching && ball_id != 0) {
      r.id_after = ball_id;
      r.kept = ball_id == r.id_before;
      phase = Phase::kDone;
    }
  }
};

// The world at time `t_s`: the scripted ball and head.
void advance(TrackScenario& s, double t_s) {
  sim::World& w = s.scenario.world;
  if (t_s > w.time_s) w.step(t_s - w.time_s);
  if (s.ball) {
    w.ball.pos_cm = s.ball->position(t_s);
    w.ball.vel_cm_s = s.ball->velocity(t_s);
  }
  const auto [pan, tilt] = s.scenario.head_at(t_s);
  w.self.pan_deg = pan;
  w.self.tilt_deg = tilt;
}

pipeline::FrameContext context_of(const sim::World& w, const sim::RenderedFrame& r, std::uint64_t n, double t_s) {
  pipeline::FrameContext c;
  c.camera.number = n;
  c.camera.t_capture_us = 1'000'000 + std::llround(t_s * 1e6);
  c.camera.image = r.image;
  c.head = pipeline::HeadPoseDeg{w.self.pan_deg, w.self.tilt_deg};
  const sim::Pose p = w.self_pose();
  c.field_pose = capture::FieldPose{p.x_cm, p.y_cm, p.heading_deg};
  c.out.set_frame_number(n);
  c.out.set_t_capture_us(c.camera.t_capture_us);
  c.out.set_image_width_px(static_cast<std::uint32_t>(r.image.cols));
  c.out.set_image_height_px(static_cast<std::uint32_t>(r.image.rows));
  return c;
}

// The ball's track id in this frame's matches (0: none), and whether confirmed.
std::pair<std::uint32_t, bool> ball_track(const pipeline::FrameContext& c, const tracking::TrackStage& track,
                                          const sim::RenderedFrame& r) {
  for (const auto& [object, i] : match(c.out, r.objects)) {
    const auto it = std::find_if(r.objects.begin(), r.objects.end(), [&](const auto& t) { return t.object == object; });
    if (it == r.objects.end() || it->kind != sim::Kind::kBall) continue;
    return {track.last_track_ids()[static_cast<std::size_t>(i)], c.out.objects(i).track_confirmed()};
  }
  return {0, false};
}

}  // namespace

TrackEvalResult run_track_eval(const TrackEvalOptions& o, const Progress& progress) {
  const double duration_s = o.frames / o.fps;
  TrackScenario ts = o.scenario.empty() ? tracking_scenario(o.seed, duration_s)
                                        : TrackScenario{sim::Scenario::load(o.scenario), std::nullopt};
  const sim::Renderer renderer(o.intrinsics, o.head, ts.scenario.world.field);
  sim::RenderOptions render;
  render.lux = ts.scenario.lux.value_or(render.lux);
  pipeline::Pipeline stages;
  auto withhold = std::make_unique<Withhold>();
  Withhold* hide = withhold.get();
  tracking::TrackStage* track = nullptr;
  add_stages(stages, o, std::move(withhold), track);
  TrackEvalResult out;
  out.seed = o.seed;
  out.frames = o.frames;
  std::map<sim::Kind, Tally> tallies;
  Occlusion occlusion;
  std::uint32_t ball_confirmed = 0;
  double stage_s = 0;
  for (std::uint64_t n = 1; n <= o.frames; ++n) {
    const double t_s = static_cast<double>(n - 1) / o.fps;
    advance(ts, t_s);
    const sim::RenderedFrame r = renderer.render(ts.scenario.world, render, o.seed * 7919 + n);
    pipeline::FrameContext c = context_of(ts.scenario.world, r, n, t_s);
    hide->on = occlusion.before(n, ball_confirmed, o, out);
    const auto t0 = std::chrono::steady_clock::now();
    stages.run(c);
    stage_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    score(c, *track, r, ts.scenario.world.scene(), tallies, out);
    const auto [ball_id, confirmed] = ball_track(c, *track, r);
    ball_confirmed = confirmed ? ball_id : 0;
    occlusion.after(ball_id, out);
    if (progress) progress(static_cast<std::uint32_t>(n), o.frames);
  }
  for (auto [kind, fig] : {std::pair{sim::Kind::kBall, &out.ball}, std::pair{sim::Kind::kOpponent, &out.robots}}) {
    const Tally& t = tallies[kind];
    fig->velocity_rms_cm_s = fig->velocity_samples ? std::sqrt(t.err2 / static_cast<double>(fig->velocity_samples)) : 0;
  }
  out.id_switches_per_1000_frames =
      o.frames ? 1000.0 * static_cast<double>(out.ball.id_switches + out.robots.id_switches) / o.frames : 0;
  out.track_figures = track->figures();
  out.ms_per_frame = o.frames ? 1000 * stage_s / o.frames : 0;
  return out;
}

}  // namespace percept::eval
