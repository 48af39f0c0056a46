// The whole detector (cascade + SVM stage, every model, with and without the
// ground prior) against cv::CascadeClassifier::detectMultiScale with the
// same cascade files, on the same 640x480 simulated frames, side by side in
// one run, one core. Prints milliseconds per frame, the ball recall each
// reaches on the frames (must-find balls, IoU >= 0.5), and the ratio; JSON
// with --json.
//   detector_bench [--models DIR (models)] [--classes ball,robot,goal] [--frames N (40)] [--reps N (2)]
//                  [--ours-only] [--json FILE]
// --ours-only times our detector alone (no comparison): for a profiler.
//
// detectMultiScale cannot search below its cascade's window (20 px, a ball
// of 17 px), so it runs at min size = the window and scale factor 1.15, its
// best recall on these frames; ours searches from 10 px (upsampled).

#include <array>
#include <chrono>
#include <map>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <opencv2/core/utility.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect.hpp>

#include "render/renderer.hpp"
#include "settings/list.hpp"
#include "vision/detector/colour_planes.hpp"
#include "vision/detector/detector.hpp"
#include "vision/haar/compiled_cascade.hpp"
#include "vision/haar/cascade_trainer.hpp"
#include "world/world_generator.hpp"

using namespace percept;

namespace {

double iou(const cv::Rect& a, const cv::Rect& b) {
  const double i = (a & b).area();
  return i / (a.area() + b.area() - i);
}

// Must-find balls of the frame that some box (an object box) matches.
int balls_found(const sim::RenderedFrame& f, const std::vector<cv::Rect>& boxes, int* must) {
  int hits = 0;
  for (const auto& t : f.objects) {
    if (t.kind != sim::Kind::kBall || t.visible_fraction < 0.5 || t.box.height < 8) continue;
    ++*must;
    for (const auto& b : boxes) {
      if (iou(b, t.box) >= 0.5) {
        ++hits;
        break;
      }
    }
  }
  return hits;
}

struct Side {
  const char* name;
  double seconds = 0;
  int found = 0, must = 0;
};

}  // namespace

int main(int argc, char** argv) {
  std::string models = "models", classes = "ball,robot,goal", json;
  int frames = 40, reps = 2;
  bool ours_only = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--models") && i + 1 < argc) models = argv[++i];
    else if (!std::strcmp(argv[i], "--classes") && i + 1 < argc) classes = argv[++i];
    else if (!std::strcmp(argv[i], "--frames") && i + 1 < argc) frames = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--json") && i + 1 < argc) json = argv[++i];
    else if (!std::strcmp(argv[i], "--ours-only")) ours_only = true;
    else if (!std::strcmp(argv[i], "--reps") && i + 1 < argc) reps = std::max(1, std::atoi(argv[++i]));
    else {
      std::printf("usage: detector_bench [--models DIR (models)] [--classes ball,robot,goal] [--frames N (40)] [--reps N (2)]\n"
                  "                      [--ours-only (no whole-image or OpenCV side: for a profiler)] [--json FILE]\n");
      return std::strcmp(argv[i], "--help") == 0 ? 0 : 2;
    }
  }
  cv::setNumThreads(1);  // one core, both sides
  const std::vector<std::string> names = settings::split_list(classes);
  const vision::Detector detector = vision::Detector::load(models, names);
  std::vector<cv::CascadeClassifier> theirs;
  for (const auto& n : names) theirs.emplace_back((std::filesystem::path(models) / n / "cascade.xml").string());
  const sim::Renderer r({}, {}, sim::FieldSpec{});
  std::vector<sim::RenderedFrame> shots;
  std::vector<Eigen::Isometry3d> poses;
  for (int i = 0; i < frames; ++i) {
    const sim::World w = sim::random_world(90'000 + static_cast<std::uint64_t>(i));
    shots.push_back(r.render(w, {}, 1));
    poses.push_back(r.head().camera_in_robot(w.self.pan_deg, w.self.tilt_deg));
  }
  const vision::DetectOptions prior;  // perceptd's
  vision::DetectOptions whole = prior;
  whole.ground_prior = false;
  Side ours{"percept, ground prior"}, full{"percept, whole image"}, cv{"cv::detectMultiScale"};
  const std::size_t ball = static_cast<std::size_t>(std::find(names.begin(), names.end(), "ball") - names.begin());
  const auto ball_boxes = [](const std::vector<vision::Detection>& d) {
    std::vector<cv::Rect> b;
    for (const auto& x : d) {
      if (x.cls == "ball") b.push_back(x.box);
    }
    return b;
  };
  std::vector<vision::ModelStats> stats;
  // Per model, ms: scan (of it resizing, integral tables, windows), SVM stage, ground prior, channel, after.
  constexpr std::array<const char*, 8> kParts{"scan", "resize", "tables", "windows", "svm", "prior", "channel", "after"};
  std::map<std::string, std::array<double, kParts.size()>> parts;
  for (int rep = 0; rep < reps; ++rep) {  // interleaved, so all sides see the same machine
    for (std::size_t i = 0; i < shots.size(); ++i) {
      const cv::Mat& img = shots[i].image;
      auto t0 = std::chrono::steady_clock::now();
      const auto a = detector.detect(img, prior, &poses[i], &stats);
      auto t1 = std::chrono::steady_clock::now();
      for (const auto& st : stats) {
        auto& p = parts[st.cls];
        p[0] += st.cascade_ms - st.prior_ms - st.channel_ms;
        p[1] += st.scan.resize_ms;
        p[2] += st.scan.integral_ms;
        p[3] += st.scan.windows_ms;
        p[4] += st.svm_ms;
        p[5] += st.prior_ms;
        p[6] += st.channel_ms;
        p[7] += st.post_ms;
      }
      if (ours_only) {
        ours.seconds += std::chrono::duration<double>(t1 - t0).count();
        if (rep == 0) ours.found += balls_found(shots[i], ball_boxes(a), &ours.must);
        continue;
      }
      const auto b = detector.detect(img, whole, &poses[i]);
      auto t2 = std::chrono::steady_clock::now();
      cv::Mat grey;
      cv::cvtColor(img, grey, cv::COLOR_BGR2GRAY);
      std::vector<cv::Rect> theirs_ball;
      for (std::size_t m = 0; m < theirs.size(); ++m) {
        std::vector<cv::Rect> found;
        theirs[m].detectMultiScale(grey, found, 1.15, 1, 0, detector.models()[m].cascade.window);
        if (m == ball) {
          for (const auto& w : found) theirs_ball.push_back(vision::object_box(w, detector.models()[m].info.margin));
        }
      }
      auto t3 = std::chrono::steady_clock::now();
      ours.seconds += std::chrono::duration<double>(t1 - t0).count();
      full.seconds += std::chrono::duration<double>(t2 - t1).count();
      cv.seconds += std::chrono::duration<double>(t3 - t2).count();
      if (rep == 0) {
        ours.found += balls_found(shots[i], ball_boxes(a), &ours.must);
        full.found += balls_found(shots[i], ball_boxes(b), &full.must);
        cv.found += balls_found(shots[i], theirs_ball, &cv.must);
      }
    }
  }
  const double n = static_cast<double>(reps) * frames;
  std::printf("640x480, one core, models %s (%zu), %d frames\n", classes.c_str(), names.size(), frames);
  const bool planes_avx2 = vision::colour_planes_vectorised();
  const bool windows_avx2 = vision::CompiledCascade(detector.models()[0].cascade, 64).vectorised();
  std::printf("vector paths: colour planes %s, cascade windows %s\n", planes_avx2 ? "AVX2" : "cvtColor",
              windows_avx2 ? "AVX2 lockstep" : "one by one");
  std::printf("%-30s %10s %12s\n", "", "ms/frame", "ball recall");
  for (const Side* s : {&ours, &full, &cv}) {
    if (ours_only && s != &ours) continue;
    std::printf("%-30s %10.2f %11.1f%%\n", s->name, 1000 * s->seconds / n, 100.0 * s->found / std::max(1, s->must));
  }
  double model_ms = 0;
  std::printf("ours, per model and frame (ms): scan (of it: resizing, integral tables, windows), SVM stage, ground prior,\n"
              "channel conversion, after the SVM (refinement, team)\n");
  std::printf("  %-6s", "model");
  for (const char* name : kParts) std::printf(" %7s", name);
  std::printf("\n");
  for (const auto& [cls, p] : parts) {
    std::printf("  %-6s", cls.c_str());
    for (double v : p) std::printf(" %7.2f", v / n);
    std::printf("\n");
    for (const std::size_t k : {0, 4, 5, 6, 7}) model_ms += p[k] / n;
  }
  std::printf("  the rest (outside the models' loop): %.2f\n", 1000 * ours.seconds / n - model_ms);
  if (ours_only) return 0;
  std::printf("ratio detectMultiScale / percept (ground prior): %.2f; whole image / ground prior: %.2f\n",
              cv.seconds / ours.seconds, full.seconds / ours.seconds);
  if (!json.empty()) {
    std::ofstream out(json);
    out << "{\"benchmark\": \"detector\", \"frames\": " << frames << ", \"models\": \"" << classes
        << "\", \"ours_ms\": " << 1000 * ours.seconds / n << ", \"ours_whole_image_ms\": " << 1000 * full.seconds / n
        << ", \"opencv_ms\": " << 1000 * cv.seconds / n << ", \"ratio\": " << cv.seconds / ours.seconds
        << ", \"ours_ball_recall\": " << static_cast<double>(ours.found) / std::max(1, ours.must)
        << ", \"opencv_ball_recall\": " << static_cast<double>(cv.found) / std::max(1, cv.must)
        << ", \"avx2\": {\"colour_planes\": " << (planes_avx2 ? "true" : "false")
        << ", \"cascade_windows\": " << (windows_avx2 ? "true" : "false") << "}, \"per_model_ms\": {";
    bool first_model = true;
    for (const auto& [cls, p] : parts) {
      out << (first_model ? "" : ", ") << "\"" << cls << "\": {";
      for (std::size_t k = 0; k < p.size(); ++k) out << (k ? ", " : "") << "\"" << kParts[k] << "\": " << p[k] / n;
      out << "}";
      first_model = false;
    }
    out << "}}\n";
  }
  return 0;
}
