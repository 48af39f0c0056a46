#include "eval_tool/colour_eval.hpp"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include <opencv2/imgcodecs.hpp>

#include "vision/colour/blob_detector.hpp"
#include "vision/colour/colour_training.hpp"
#include "vision/dataset/sim_manifest.hpp"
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
  const std::map<std::string, double> table5{{"linear", 77.6}, {"rbf", 84.6}, {"sigmoid", 78.5}, {"poly3", 64.2}};
  const std::map<std::string, double> table4{{"570", 87.75}, {"660", 84.08}, {"780", 84.87},
                                             {"800", 86.36}, {"920", 87.72}, {"970", 90.00}};
  const auto images = vision::read_voc(test);
  const auto facts = vision::read_sim_manifest(test);
  std::vector<cv::Mat> frames;
  std::vector<std::string> lux;
  for (const auto& img : images) {
    frames.push_back(cv::imread(img.image_path, cv::IMREAD_COLOR));
    if (frames.back().empty()) throw std::runtime_error(img.image_path + ": cannot read the image");
    const auto f = facts.find(std::filesystem::path(img.image_path).filename().string());
    lux.push_back(f == facts.end() ? "unknown" : f->second.lux);
  }
  const auto rate = [](std::pair<long, long> p) {
    return p.second ? 100.0 * static_cast<double>(p.first) / static_cast<double>(p.second) : 0.0;
  };
  std::ostringstream js;
  js << "{\"train\": \"" << train << "\", \"dataset\": \"" << test << "\", \"kernels\": [";
  std::map<std::string, std::map<std::string, ColourTally>> all;  // kernel -> lux -> tally
  for (std::size_t k = 0; k < kernels.size(); ++k) {
    vision::ColourTrainOptions o;
    o.kernel = vision::parse_kernel(kernels[k]);
    o.images = train_images;
    const auto t0 = std::chrono::steady_clock::now();
    int samples = 0;
    const auto classifier = vision::train_colour(train, o, &samples);
    const double train_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::fprintf(stderr, "colour %s: trained on %d pixels in %.1f s\n", kernels[k].c_str(), samples, train_s);
    auto& by_lux = all[kernels[k]];
    for (std::size_t i = 0; i < images.size(); ++i) {
      const auto t1 = std::chrono::steady_clock::now();
      const auto blobs = vision::detect_blobs(classifier, frames[i], {});
      const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
      for (const std::string& l : {lux[i], std::string("all")}) {
        by_lux[l].ms += ms;
        score(images[i].objects, blobs, by_lux[l]);
      }
    }
    js << (k ? ", " : "") << "{\"kernel\": \"" << kernels[k] << "\", \"samples\": " << samples
       << ", \"training_seconds\": " << train_s << ", \"by_lux\": {";
    bool first = true;
    for (auto& [l, t] : by_lux) {
      js << (first ? "" : ", ") << "\"" << l << "\": {\"classification_rate\": " << rate({t.matched, t.must}) / 100
         << ", \"ball\": " << rate(t.by_kind["ball"]) / 100 << ", \"robot\": " << rate(t.by_kind["robot"]) / 100
         << ", \"goal\": " << rate(t.by_kind["goal"]) / 100
         << ", \"false_blobs_per_frame\": " << static_cast<double>(t.false_blobs) / static_cast<double>(std::max<long>(1, t.images))
         << ", \"ms_per_frame\": " << t.ms / static_cast<double>(std::max<long>(1, t.images)) << "}";
      first = false;
    }
    js << "}}";
  }
  js << "]}\n";
  std::printf("Kernels (the paper's Table 5 is at 800 lux):\n%-8s %9s %9s %9s %9s %9s %9s %9s %9s\n", "kernel", "800 lux",
              "paper T5", "all lux", "ball", "robot", "goal", "fp/frame", "ms/frame");
  for (const auto& k : kernels) {
    auto& t = all[k]["all"];
    std::printf("%-8s %8.1f%% %8.1f%% %8.1f%% %8.1f%% %8.1f%% %8.1f%% %9.2f %9.2f\n", k.c_str(),
                rate({all[k]["800"].matched, all[k]["800"].must}), table5.count(k) ? table5.at(k) : 0.0,
                rate({t.matched, t.must}), rate(t.by_kind["ball"]), rate(t.by_kind["robot"]), rate(t.by_kind["goal"]),
                static_cast<double>(t.false_blobs) / static_cast<double>(std::max<long>(1, t.images)),
                t.ms / static_cast<double>(std::max<long>(1, t.images)));
  }
  if (all.count("rbf")) {
    std::printf("\nPer illumination, RBF kernel (the paper's Table 4, its colour-SVM system):\n%-6s %9s %9s\n", "lux", "ours",
                "paper T4");
    for (const auto& [l, p] : table4) std::printf("%-6s %8.1f%% %8.2f%%\n", l.c_str(), rate({all["rbf"][l].matched, all["rbf"][l].must}), p);
  }
  if (!json.empty()) std::ofstream(json) << js.str();
  return 0;
}

}  // namespace percept::eval
