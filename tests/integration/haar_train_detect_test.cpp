// A tiny end-to-end run, seconds long: train a cascade on ball crops from
// simulated images, then find the ball in simulated images never used for
// training.
#include <gtest/gtest.h>

#include <cstdio>

#include <opencv2/imgproc.hpp>

#include "render/renderer.hpp"
#include "vision/haar/cascade_trainer.hpp"
#include "vision/haar/detector.hpp"
#include "vision/haar/svm_stage.hpp"
#include "world/world_generator.hpp"

namespace percept {
namespace {

using namespace sim;
using namespace vision;

cv::Mat grey(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

const ObjectTruth* visible_ball(const RenderedFrame& f, int min_px) {
  for (const auto& t : f.objects) {
    if (t.kind == Kind::kBall && t.visible_fraction > 0.95 && t.box.height >= min_px) return &t;
  }
  return nullptr;
}

TEST(HaarTrainDetect, ATinyCascadeTrainedOnSimulatedBallsFindsTheBallAndTheSvmStageRemovesFalseAlarms) {
  const Renderer r({}, {}, FieldSpec{});
  RenderOptions opt;
  const cv::Size win(20, 20);
  std::vector<cv::Mat> positives, colour_positives, colour_backgrounds;
  std::vector<Background> backgrounds;
  for (std::uint64_t seed = 1; positives.size() < 240 && seed < 2000; ++seed) {
    World w = random_world(seed);
    const RenderedFrame f = r.render(w, opt, seed);
    if (const ObjectTruth* b = visible_ball(f, 12)) {
      // A square a little larger than the ball, resized to the window.
      const auto crop_box = object_crop(b->box, {static_cast<int>(b->centroid.x), static_cast<int>(b->centroid.y)}, 0.15, f.image.size());
      if (!crop_box) continue;
      const cv::Rect sq = *crop_box;
      cv::Mat crop;
      cv::resize(grey(f.image)(sq), crop, win, 0, 0, cv::INTER_AREA);
      colour_positives.push_back(f.image(sq).clone());
      positives.push_back(crop);
      cv::Mat flipped;
      cv::flip(crop, flipped, 1);
      positives.push_back(flipped);
    }
    if (seed % 4 == 0 && backgrounds.size() < 40) {  // the same kind of scene without the ball
      w.ball.pos_cm = {w.self.pose.x_cm, w.self.pose.y_cm};  // under our robot: out of sight
      const cv::Mat bg = r.render(w, opt, seed + 7).image;
      backgrounds.push_back({grey(bg), {}});
      colour_backgrounds.push_back(bg);
    }
  }
  ASSERT_GE(positives.size(), 200u);
  CascadeTrainOptions topt;
  topt.window = win;
  topt.stages = 5;
  topt.stage.min_hit_rate = 0.995;
  topt.stage.max_false_alarm = 0.4;
  topt.max_features = 3000;
  topt.negatives_per_stage = 500;
  std::vector<StageReport> report;
  const Cascade c = train_cascade(positives, backgrounds, topt, &report, [](const StageReport& s) {
    std::printf("stage %d: %d pos, %d neg, %d stumps, hit %.3f, false alarm %.3f, background acceptance %.2e, %.1f s\n",
                s.stage, s.positives, s.negatives, s.stats.stumps, s.stats.hit_rate, s.stats.false_alarm,
                s.background_acceptance, s.seconds);
  });
  ASSERT_GE(c.stages.size(), 3u);

  // The last stage: an SVM on the windows the cascade accepts in the
  // backgrounds (its false alarms) against the balls.
  std::vector<cv::Mat> svm_negatives;
  for (const auto& bg : colour_backgrounds) {
    ScanOptions raw;
    raw.min_size = {14, 14};
    raw.min_neighbors = 0;
    for (const auto& h : scan(c, grey(bg), raw)) {
      if (svm_negatives.size() < 1500 && (svm_negatives.size() % 3 == 0 || h.width > 30)) svm_negatives.push_back(bg(h).clone());
    }
  }
  SvmStage svm;
  svm.train(colour_positives, svm_negatives);

  int tested = 0, found = 0, found_svm = 0;
  long false_positives = 0, false_positives_svm = 0;
  for (std::uint64_t seed = 50'000; tested < 25 && seed < 52'000; ++seed) {
    const World w = random_world(seed);
    const RenderedFrame f = r.render(w, opt, seed);
    const ObjectTruth* b = visible_ball(f, 16);
    if (!b) continue;
    ++tested;
    ScanOptions so;
    so.min_size = {14, 14};
    so.min_neighbors = 2;
    const auto hits = scan(c, grey(f.image), so);
    bool hit = false, hit_svm = false;
    for (const auto& h : hits) {
      const double iou = static_cast<double>((h & b->box).area()) / static_cast<double>((h | b->box).area());
      const bool kept = svm.accepts(f.image(h & cv::Rect(0, 0, f.image.cols, f.image.rows)));
      if (iou >= 0.4) {
        hit = true;
        hit_svm = hit_svm || kept;
      } else {
        ++false_positives;
        false_positives_svm += kept;
      }
    }
    found += hit;
    found_svm += hit_svm;
  }
  const double fp = static_cast<double>(false_positives) / tested, fp_svm = static_cast<double>(false_positives_svm) / tested;
  std::printf("cascade alone (%zu stages): the ball in %d of %d new images, %.2f false positives per image\n",
              c.stages.size(), found, tested, fp);
  std::printf("cascade + SVM: the ball in %d of %d, %.2f false positives per image (%zu SVM negatives)\n", found_svm,
              tested, fp_svm, svm_negatives.size());
  ASSERT_GE(tested, 20);
  EXPECT_GE(found, static_cast<int>(0.8 * tested));
  EXPECT_GE(found_svm, static_cast<int>(0.8 * tested)) << "the SVM keeps the balls";
  EXPECT_LE(fp_svm * 5, fp) << "and removes most false alarms";
}

}  // namespace
}  // namespace percept
