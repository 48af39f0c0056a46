// Our cascade scan against cv::CascadeClassifier::detectMultiScale with the
// same cascade file and the same scan settings, on the same 640x480
// simulated frames, side by side in one run, one core; prints milliseconds
// per frame and the ratio (and JSON with --json).
//   detector_bench [--cascade FILE] [--frames N] [--json FILE]
// Without --cascade it first trains a ball cascade on simulated images.

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "render/renderer.hpp"
#include "vision/haar/cascade_trainer.hpp"
#include "vision/haar/cascade_xml.hpp"
#include "vision/haar/detector.hpp"
#include "world/world_generator.hpp"

using namespace percept;

namespace {

cv::Mat grey(const cv::Mat& bgr) {
  cv::Mat g;
  cv::cvtColor(bgr, g, cv::COLOR_BGR2GRAY);
  return g;
}

vision::Cascade train_ball_cascade(const sim::Renderer& r) {
  std::vector<cv::Mat> positives;
  std::vector<vision::Background> backgrounds;
  sim::RenderOptions opt;
  for (std::uint64_t seed = 1; seed < 600; ++seed) {
    sim::World w = sim::random_world(seed);
    const auto f = r.render(w, opt, seed);
    for (const auto& t : f.objects) {
      if (t.kind != sim::Kind::kBall || t.visible_fraction < 0.95 || t.box.height < 12) continue;
      const auto crop_box = vision::object_crop(t.box, {static_cast<int>(t.centroid.x), static_cast<int>(t.centroid.y)}, 0.15, f.image.size());
      if (!crop_box) continue;
      const cv::Rect sq = *crop_box;
      cv::Mat crop;
      cv::resize(grey(f.image)(sq), crop, {20, 20}, 0, 0, cv::INTER_AREA);
      positives.push_back(crop);
      backgrounds.push_back({grey(f.image), {t.box}});
    }
  }
  vision::CascadeTrainOptions o;
  o.stages = 12;
  o.max_features = 4000;
  std::fprintf(stderr, "training a ball cascade on %zu positives...\n", positives.size());
  return vision::train_cascade(positives, backgrounds, o);
}

}  // namespace

int main(int argc, char** argv) {
  std::string cascade_path, json;
  int frames = 30;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--cascade") && i + 1 < argc) cascade_path = argv[++i];
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc) json = argv[++i];
    else {
      std::printf("usage: detector_bench [--cascade FILE] [--frames N (30)] [--json FILE]\n");
      return std::strcmp(argv[i], "--help") == 0 ? 0 : 2;
    }
  }
  cv::setNumThreads(1);  // one core, both sides
  const sim::Renderer r({}, {}, sim::FieldSpec{});
  vision::Cascade cascade;
  if (cascade_path.empty()) {
    cascade = train_ball_cascade(r);
    cascade_path = (std::filesystem::temp_directory_path() / "percept-bench-cascade.xml").string();
    vision::write_cascade_xml(cascade, cascade_path);
  } else {
    cascade = vision::read_cascade_xml(cascade_path);
  }
  cv::CascadeClassifier theirs(cascade_path);
  std::vector<cv::Mat> images;
  for (int i = 0; i < frames; ++i) images.push_back(grey(r.render(sim::random_world(90'000 + static_cast<std::uint64_t>(i)), {}, 1).image));

  vision::ScanOptions so;
  so.scale_factor = 1.15;
  so.min_size = {14, 14};
  so.min_neighbors = 2;
  double ours_s = 0, theirs_s = 0;
  long ours_n = 0, theirs_n = 0;
  for (int rep = 0; rep < 3; ++rep) {  // interleaved, so both see the same machine
    for (const auto& img : images) {
      auto t0 = std::chrono::steady_clock::now();
      ours_n += static_cast<long>(vision::scan(cascade, img, so).size());
      auto t1 = std::chrono::steady_clock::now();
      std::vector<cv::Rect> found;
      theirs.detectMultiScale(img, found, so.scale_factor, so.min_neighbors, 0, so.min_size);
      auto t2 = std::chrono::steady_clock::now();
      theirs_n += static_cast<long>(found.size());
      ours_s += std::chrono::duration<double>(t1 - t0).count();
      theirs_s += std::chrono::duration<double>(t2 - t1).count();
    }
  }
  const double n = 3.0 * frames;
  std::printf("%-32s %10s %14s\n", "640x480, one core", "ms/frame", "detections");
  std::printf("%-32s %10.2f %14.2f\n", "percept scan (cascade only)", 1000 * ours_s / n, static_cast<double>(ours_n) / n);
  std::printf("%-32s %10.2f %14.2f\n", "cv::detectMultiScale", 1000 * theirs_s / n, static_cast<double>(theirs_n) / n);
  std::printf("ratio (detectMultiScale / ours): %.2f  [%zu stages]\n", theirs_s / ours_s, cascade.stages.size());
  if (!json.empty()) {
    std::ofstream(json) << "{\"benchmark\": \"detector\", \"frames\": " << frames << ", \"ours_ms\": " << 1000 * ours_s / n
                        << ", \"opencv_ms\": " << 1000 * theirs_s / n << ", \"ratio\": " << theirs_s / ours_s << "}\n";
  }
  return 0;
}
