// percept-eval detection: how well a model folder finds the objects of a
// labelled dataset, per class and per illumination level.
//
// Matching rule: a detection matches a ground-truth object of its class if
// their boxes overlap with IoU >= 0.5 (PASCAL VOC's rule); each object
// matches at most one detection, best IoU first. Objects marked difficult
// (less than half visible, or under 8 px tall, for percept-sim data) are not
// counted either way: a detection of one is neither a hit nor a false alarm.
//
// Classification rate (the paper's Tables 4 and 6): the share of the
// objects that must be found which are detected with the right class; with
// one class per model this is the recall.
//
// Illumination comes from the dataset's manifest.jsonl (percept-sim writes
// it); images without it are grouped as "unknown".
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "cli/standard_options.hpp"
#include "vision/dataset/voc.hpp"
#include "vision/detector/detector.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace percept;

namespace {

struct Tally {
  long images = 0, must = 0, hits = 0, false_alarms = 0;
  double seconds = 0;
};

std::map<std::string, std::string> lux_by_image(const std::string& dataset) {
  std::map<std::string, std::string> out;
  std::ifstream in(fs::path(dataset) / "manifest.jsonl");
  // The two fields percept-sim writes first on each line: "image": "...", "lux": N
  const auto field = [](const std::string& line, const std::string& key, bool quoted) -> std::string {
    const std::string tag = "\"" + key + "\": " + (quoted ? "\"" : "");
    const auto at = line.find(tag);
    if (at == std::string::npos) return {};
    const auto start = at + tag.size();
    const auto end = line.find_first_of(quoted ? "\"" : ",}", start);
    return end == std::string::npos ? std::string() : line.substr(start, end - start);
  };
  for (std::string line; std::getline(in, line);) {
    const std::string image = field(line, "image", true), lux = field(line, "lux", false);
    if (!image.empty() && !lux.empty()) out[fs::path(image).filename().string()] = lux;
  }
  return out;
}

double iou(const cv::Rect& a, const cv::Rect& b) {
  const double i = (a & b).area();
  return i / (a.area() + b.area() - i);
}

}  // namespace

int main(int argc, char** argv) {
  settings::Registry registry;
  std::uint32_t min_size_px = 14;
  double scale_factor = 1.15;
  std::uint32_t min_neighbors = 1;
  registry.add("scan.min_size_px", &min_size_px, "smallest window searched");
  registry.add("scan.scale_factor", &scale_factor, "pyramid step");
  registry.add("scan.min_neighbors", &min_neighbors, "accepted windows a detection needs");
  cli::StandardOptions standard;
  std::string command, dataset, models, classes, json;
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add_options()("command", po::value(&command), "detection")
      ("dataset", po::value(&dataset)->value_name("DIR"), "PASCAL VOC dataset (held out from training)")
      ("models", po::value(&models)->value_name("DIR"), "model folder (one sub-folder per class)")
      ("classes", po::value(&classes)->default_value("ball"), "comma-separated classes to evaluate")
      ("json", po::value(&json)->value_name("FILE"), "also write the figures as JSON");
  po::positional_options_description pos;
  pos.add("command", 1);
  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, "percept-eval",
                             "Evaluates detection models on a labelled dataset: recall, precision, false\n"
                             "positives per frame and the paper's classification rate, per class and lux.\n"
                             "Usage: percept-eval detection --dataset DIR --models DIR [--classes ball,...]",
                             desc, standard, registry, vm, &pos)) {
    return *code;
  }
  try {
    if (command != "detection") throw std::invalid_argument("unknown command '" + command + "' (detection)");
    if (dataset.empty() || models.empty()) throw std::invalid_argument("--dataset and --models are required");
    std::vector<std::string> cls;
    std::stringstream cs(classes);
    for (std::string c; std::getline(cs, c, ',');) cls.push_back(c);
    const vision::Detector detector = vision::Detector::load(models, cls);
    const auto images = vision::read_voc(dataset);
    const auto lux = lux_by_image(dataset);
    std::map<std::pair<std::string, std::string>, Tally> tally;  // (class, lux)
    vision::ScanOptions so;
    so.min_size = {static_cast<int>(min_size_px), static_cast<int>(min_size_px)};
    so.scale_factor = scale_factor;
    so.min_neighbors = static_cast<int>(min_neighbors);
    long n = 0;
    for (const auto& img : images) {
      const cv::Mat bgr = cv::imread(img.image_path, cv::IMREAD_COLOR);
      if (bgr.empty()) throw std::runtime_error(img.image_path + ": cannot read the image");
      const auto t0 = std::chrono::steady_clock::now();
      const auto dets = detector.detect(bgr, so);
      const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const auto it = lux.find(fs::path(img.image_path).filename().string());
      const std::string l = it == lux.end() ? "unknown" : it->second;
      for (const auto& c : cls) {
        Tally& t = tally[{c, l}];
        ++t.images;
        t.seconds += dt / static_cast<double>(cls.size());
        std::vector<const vision::VocObject*> gt;
        for (const auto& o : img.objects) {
          if (o.name == c) gt.push_back(&o);
        }
        std::vector<bool> used(gt.size(), false);
        for (const auto& o : gt) t.must += !o->difficult;
        for (const auto& d : dets) {
          if (d.cls != c) continue;
          int best = -1;
          double best_iou = 0.5;
          for (std::size_t k = 0; k < gt.size(); ++k) {
            if (used[k]) continue;
            const double v = iou(d.box, gt[k]->box);
            if (v >= best_iou) {
              best_iou = v;
              best = static_cast<int>(k);
            }
          }
          if (best < 0) {
            ++t.false_alarms;
          } else {
            used[static_cast<std::size_t>(best)] = true;
            t.hits += !gt[static_cast<std::size_t>(best)]->difficult;
          }
        }
      }
      if (++n % 50 == 0 || n == static_cast<long>(images.size())) std::fprintf(stderr, "evaluated %ld/%zu images\n", n, images.size());
    }
    std::printf("%-10s %6s %7s %6s %9s %9s %8s %14s %9s\n", "class", "lux", "images", "must", "recall", "precision",
                "fp/frame", "classification", "ms/frame");
    std::ostringstream js;
    js << "{\"dataset\": \"" << dataset << "\", \"models\": \"" << models << "\", \"results\": [";
    bool first = true;
    for (const auto& [key, t] : tally) {
      const auto d = [](long v) { return static_cast<double>(v); };
      const double recall = t.must ? d(t.hits) / d(t.must) : 0;
      const double precision = t.hits + t.false_alarms ? d(t.hits) / d(t.hits + t.false_alarms) : 1;
      const double fpf = d(t.false_alarms) / d(t.images);
      const double ms = 1000 * t.seconds / d(t.images);
      std::printf("%-10s %6s %7ld %6ld %8.2f%% %8.2f%% %8.3f %13.2f%% %9.2f\n", key.first.c_str(), key.second.c_str(),
                  t.images, t.must, 100 * recall, 100 * precision, fpf, 100 * recall, ms);
      js << (first ? "" : ", ") << "{\"class\": \"" << key.first << "\", \"lux\": \"" << key.second << "\", \"images\": "
         << t.images << ", \"must_find\": " << t.must << ", \"recall\": " << recall << ", \"precision\": " << precision
         << ", \"false_positives_per_frame\": " << fpf << ", \"classification_rate\": " << recall
         << ", \"ms_per_frame\": " << ms << "}";
      first = false;
    }
    js << "]}\n";
    std::printf("(the paper, Tables 4 and 6: 88-94%% classification rate over 570-970 lux)\n");
    if (!json.empty()) std::ofstream(json) << js.str();
  } catch (const std::exception& e) {
    std::cerr << "percept-eval: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
