#include "eval_tool/colour_eval.hpp"

#include <chrono>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "vision/colour/blob_detector.hpp"
#include "vision/colour/colour_training.hpp"
#include "vision/dataset/voc.hpp"

namespace percept::eval {
namespace {

std::string kind_of(const vision::VocObject& o) {
  if (o.name == "ball") return "ball";
  if (o.name == "teammate" || o.name == "opponent" || o.name == "robot") return "robot";
  if (o.name == "goal") return "goal";
  return "";
}

struct ColourTally {
  long must = 0, matched = 0, false_blobs = 0, images = 0;
  std::map<std::string, std::pair<long, long>> by_kind;  // kind -> (matched, must)
  double ms = 0;
};

void score(const std::vector<vision::VocObject>& truth, const std::vector<vision::Detection>& blobs, ColourTally& t) {
  std::vector<bool> used(blobs.size(), false);
  for (const auto& o : truth) {
    const std::string kind = kind_of(o);
    if (kind.empty()) continue;
    int hit = -1;
    for (std::size_t b = 0; b < blobs.size() && hit < 0; ++b) {
      if (used[b] || blobs[b].cls != kind || (!o.team.empty() && kind != "ball" && blobs[b].team != o.team)) continue;
      if (o.box.contains(cv::Point(static_cast<int>(blobs[b].centroid.x), static_cast<int>(blobs[b].centroid.y)))) {
        hit = static_cast<int>(b);
      }
    }
    if (hit >= 0) used[static_cast<std::size_t>(hit)] = true;
    if (o.difficult) continue;
    ++t.must;
    ++t.by_kind[kind].second;
    if (hit >= 0) {
      ++t.matched;
      ++t.by_kind[kind].first;
    }
  }
  for (std::size_t b = 0; b < blobs.size(); ++b) {
    if (used[b]) continue;
    bool on_object = false;  // on a difficult or unlisted object: neither way
    for (const auto& o : truth) {
      on_object = on_object || o.box.contains(cv::Point(static_cast<int>(blobs[b].centroid.x), static_cast<int>(blobs[b].centroid.y)));
    }
    if (!on_object) ++t.false_blobs;
  }
  ++t.images;
}

}  // namespace

int run_colour(const std::string& train, const std::string& test, const std::vector<std::string>& kernels, int train_images,
               const std::string& json) {
  const std::map<std::string, double> paper{{"linear", 77.6}, {"rbf", 84.6}, {"sigmoid", 78.5}, {"poly3", 64.2}};
  const auto images = vision::read_voc(test);
  std::vector<cv::Mat> frames;
  for (const auto& img : images) {
    frames.push_back(cv::imread(img.image_path, cv::IMREAD_COLOR));
    if (frames.back().empty()) throw std::runtime_error(img.image_path + ": cannot read the image");
  }
  std::ostringstream js;
  js << "{\"train\": \"" << train << "\", \"dataset\": \"" << test << "\", \"kernels\": [";
  std::printf("%-8s %8s %8s %8s %8s %8s %10s %9s %8s\n", "kernel", "samples", "ball", "robot", "goal", "overall",
              "paper T5", "fp/frame", "ms/frame");
  for (std::size_t k = 0; k < kernels.size(); ++k) {
    vision::ColourTrainOptions o;
    o.kernel = vision::parse_kernel(kernels[k]);
    o.images = train_images;
    const auto t0 = std::chrono::steady_clock::now();
    int samples = 0;
    const auto classifier = vision::train_colour(train, o, &samples);
    const double train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ColourTally t;
    for (std::size_t i = 0; i < images.size(); ++i) {
      const auto t1 = std::chrono::steady_clock::now();
      const auto blobs = vision::detect_blobs(classifier, frames[i], {});
      t.ms += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
      score(images[i].objects, blobs, t);
    }
    const auto rate = [](std::pair<long, long> p) { return p.second ? 100.0 * static_cast<double>(p.first) / static_cast<double>(p.second) : 0.0; };
    const double overall = rate({t.matched, t.must});
    const double fpf = static_cast<double>(t.false_blobs) / static_cast<double>(std::max<long>(1, t.images));
    const double ms = t.ms / static_cast<double>(std::max<long>(1, t.images));
    std::printf("%-8s %8d %7.1f%% %7.1f%% %7.1f%% %7.1f%% %9.1f%% %9.2f %8.2f   (trained in %.1f s)\n", kernels[k].c_str(),
                samples, rate(t.by_kind["ball"]), rate(t.by_kind["robot"]), rate(t.by_kind["goal"]), overall,
                paper.count(kernels[k]) ? paper.at(kernels[k]) : 0.0, fpf, ms, train_s);
    js << (k ? ", " : "") << "{\"kernel\": \"" << kernels[k] << "\", \"samples\": " << samples
       << ", \"ball\": " << rate(t.by_kind["ball"]) / 100 << ", \"robot\": " << rate(t.by_kind["robot"]) / 100
       << ", \"goal\": " << rate(t.by_kind["goal"]) / 100 << ", \"classification_rate\": " << overall / 100
       << ", \"paper_table5\": " << (paper.count(kernels[k]) ? paper.at(kernels[k]) / 100 : 0.0)
       << ", \"false_blobs_per_frame\": " << fpf << ", \"ms_per_frame\": " << ms << ", \"training_seconds\": " << train_s << "}";
  }
  js << "]}\n";
  std::printf("(the paper's Table 5: linear 77.6, Gaussian (rbf) 84.6, sigmoid 78.5, 3rd-degree polynomial 64.2%%)\n");
  if (!json.empty()) std::ofstream(json) << js.str();
  return 0;
}

}  // namespace percept::eval
