// percept-train: trains detector models from any PASCAL VOC dataset (the
// simulator's, or real images of your own field).
//   percept-train detector --dataset DIR --class ball --out DIR [--set train.stages=15 ...]
//   percept-train cascade  ...   (the boosted stages only)
// Writes DIR/cascade.xml (OpenCV's format: cv::CascadeClassifier loads it),
// DIR/svm.yml (the SVM last stage, trained on the cascade's false alarms in
// the training images) and DIR/manifest.yaml (what data, which seed, which
// settings, per-stage statistics, training time).

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <sstream>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "cli/standard_options.hpp"
#include "version/version.hpp"
#include "vision/dataset/voc.hpp"
#include "vision/haar/cascade_trainer.hpp"
#include "vision/haar/cascade_xml.hpp"
#include "vision/haar/detector.hpp"
#include "vision/haar/svm_stage.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace percept;

namespace {

struct TrainSettings {
  std::uint32_t window_px = 20;
  std::uint32_t stages = 15;
  double min_hit_rate = 0.995;
  double max_false_alarm = 0.5;
  std::uint32_t max_weak = 60;
  std::uint32_t max_features = 6000;
  std::uint32_t negatives_per_stage = 0;
  std::uint32_t min_box_px = 8;
  double margin = 0.15;
  std::uint32_t seed = 1;
  std::uint32_t threads = 2;

  void register_all(settings::Registry& r) {
    r.add("train.window_px", &window_px, "cascade window (square), pixels");
    r.add("train.stages", &stages, "cascade stages (the paper: 15)");
    r.add("train.min_hit_rate", &min_hit_rate, "each stage keeps at least this share of the positives");
    r.add("train.max_false_alarm", &max_false_alarm, "each stage passes at most this share of its negatives");
    r.add("train.max_weak", &max_weak, "most stumps in a stage");
    r.add("train.max_features", &max_features, "random subset of the Haar features to choose from");
    r.add("train.negatives_per_stage", &negatives_per_stage, "hard negatives mined per stage; 0: twice the positives");
    r.add("train.min_box_px", &min_box_px, "objects smaller than this (height) are not used");
    r.add("train.margin", &margin, "crop margin round an object's box, as a fraction of its size");
    r.add("train.seed", &seed, "seed of feature sampling and negative mining");
    r.add("train.threads", &threads, "threads");
  }
};

}  // namespace

int main(int argc, char** argv) {
  TrainSettings ts;
  settings::Registry registry;
  ts.register_all(registry);
  cli::StandardOptions standard;
  std::string command, dataset, cls, out;
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add_options()("command", po::value(&command), "detector | cascade")
      ("dataset", po::value(&dataset)->value_name("DIR"), "PASCAL VOC dataset")
      ("class", po::value(&cls)->value_name("NAME"), "the VOC class to detect (e.g. ball)")
      ("out,o", po::value(&out)->value_name("DIR"), "model folder to write");
  po::positional_options_description pos;
  pos.add("command", 1);
  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, "percept-train",
                             "Trains detector models from a PASCAL VOC dataset.\n"
                             "Usage: percept-train detector|cascade --dataset DIR --class NAME --out DIR",
                             desc, standard, registry, vm, &pos)) {
    return *code;
  }
  try {
    if (command != "cascade" && command != "detector") {
      throw std::invalid_argument("unknown command '" + command + "' (detector | cascade)");
    }
    if (dataset.empty() || cls.empty() || out.empty()) throw std::invalid_argument("--dataset, --class and --out are required");
    const auto t0 = std::chrono::steady_clock::now();
    const auto images = vision::read_voc(dataset);
    const cv::Size win(static_cast<int>(ts.window_px), static_cast<int>(ts.window_px));
    std::vector<cv::Mat> positives, colour_positives;
    std::vector<vision::Background> backgrounds;
    std::vector<std::string> image_paths;
    int used_images = 0;
    for (const auto& img : images) {
      const cv::Mat colour = cv::imread(img.image_path, cv::IMREAD_COLOR);
      if (colour.empty()) throw std::runtime_error(img.image_path + ": cannot read the image");
      cv::Mat grey;
      cv::cvtColor(colour, grey, cv::COLOR_BGR2GRAY);
      image_paths.push_back(img.image_path);
      vision::Background bg{grey, {}};
      for (const auto& o : img.objects) {
        if (o.name != cls) continue;
        bg.avoid.push_back(o.box);
        if (o.difficult || o.truncated || o.box.height < static_cast<int>(ts.min_box_px)) continue;
        const auto crop_box = vision::object_crop(o.box, {o.box.x + o.box.width / 2, o.box.y + o.box.height / 2}, ts.margin, grey.size());
        if (!crop_box) continue;
        const cv::Rect sq = *crop_box;
        cv::Mat crop, flipped;
        cv::resize(grey(sq), crop, win, 0, 0, cv::INTER_AREA);
        cv::flip(crop, flipped, 1);
        positives.push_back(crop);
        positives.push_back(flipped);
        colour_positives.push_back(colour(sq).clone());
        cv::Mat cf;
        cv::flip(colour(sq), cf, 1);
        colour_positives.push_back(cf);
      }
      backgrounds.push_back(std::move(bg));
      if (++used_images % 50 == 0 || used_images == static_cast<int>(images.size())) {
        std::fprintf(stderr, "reading %d/%zu images, %zu positives\n", used_images, images.size(), positives.size());
      }
    }
    if (positives.empty()) throw std::runtime_error(dataset + ": no usable '" + cls + "' objects");

    vision::CascadeTrainOptions o;
    o.window = win;
    o.stages = static_cast<int>(ts.stages);
    o.stage.min_hit_rate = ts.min_hit_rate;
    o.stage.max_false_alarm = ts.max_false_alarm;
    o.stage.max_weak = static_cast<int>(ts.max_weak);
    o.stage.threads = static_cast<int>(ts.threads);
    o.max_features = static_cast<int>(ts.max_features);
    o.negatives_per_stage = static_cast<int>(ts.negatives_per_stage);
    o.seed = ts.seed;
    std::vector<vision::StageReport> report;
    const vision::Cascade c = vision::train_cascade(positives, backgrounds, o, &report, [](const vision::StageReport& s) {
      if (s.stats.stumps == 0) {
        std::fprintf(stderr, "stage %2d: not trained: only %d hard negatives left in the backgrounds "
                             "(background acceptance %.2e); more background images would allow more stages\n",
                     s.stage, s.negatives, s.background_acceptance);
        return;
      }
      std::fprintf(stderr, "stage %2d: %d positives, %d negatives, %2d stumps, hit %.4f, false alarm %.3f, "
                           "background acceptance %.2e, %.1f s\n",
                   s.stage, s.positives, s.negatives, s.stats.stumps, s.stats.hit_rate, s.stats.false_alarm,
                   s.background_acceptance, s.seconds);
    });
    fs::create_directories(out);
    vision::write_cascade_xml(c, (fs::path(out) / "cascade.xml").string());
    std::size_t svm_negatives = 0;
    if (command == "detector") {
      // The SVM stage: the cascade's false alarms in the training images
      // (windows clear of every object of the class) against the objects.
      std::vector<cv::Mat> negatives;
      std::mt19937 rng(ts.seed);
      vision::ScanOptions raw;
      raw.min_size = {static_cast<int>(ts.min_box_px), static_cast<int>(ts.min_box_px)};
      raw.min_neighbors = 0;
      for (std::size_t i = 0; i < backgrounds.size(); ++i) {
        const cv::Mat colour = cv::imread(image_paths[i], cv::IMREAD_COLOR);
        for (const auto& w : vision::scan(c, backgrounds[i].grey, raw)) {
          if (vision::clear_of(w, backgrounds[i].avoid)) negatives.push_back(colour(w).clone());
        }
      }
      std::shuffle(negatives.begin(), negatives.end(), rng);
      if (negatives.size() > 4000) negatives.resize(4000);
      if (negatives.empty()) throw std::runtime_error("the cascade has no false alarms in the training images to train an SVM on");
      std::fprintf(stderr, "svm: %zu positives, %zu negatives (the cascade's false alarms)\n", colour_positives.size(),
                   negatives.size());
      vision::SvmStage svm;
      svm.train(colour_positives, negatives);
      svm.save((fs::path(out) / "svm.yml").string());
      svm_negatives = negatives.size();
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ofstream m(fs::path(out) / "manifest.yaml");
    m << "# percept-train " << kVersion << "\nmodel: cascade\nclass: " << cls << "\ndataset: " << dataset
      << "\nimages: " << images.size() << "\npositives: " << positives.size() << "\ntraining_seconds: " << seconds
      << "\nstages_trained: " << c.stages.size() << "\nfeatures_used: " << c.features.size()
      << "\nsvm_stage: " << (command == "detector" ? "svm.yml" : "none") << "\nsvm_negatives: " << svm_negatives
      << "\nsettings:\n";
    std::istringstream yaml(registry.to_yaml());
    for (std::string line; std::getline(yaml, line);) {
      if (line.find('#') == std::string::npos) m << "  " << line << "\n";
    }
    m << "stages:\n";
    for (const auto& s : report) {
      m << "  - {stage: " << s.stage << ", positives: " << s.positives << ", negatives: " << s.negatives
        << ", stumps: " << s.stats.stumps << ", hit_rate: " << s.stats.hit_rate << ", false_alarm: " << s.stats.false_alarm
        << ", background_acceptance: " << s.background_acceptance << ", seconds: " << s.seconds << "}\n";
    }
    std::fprintf(stderr, "wrote %s/cascade.xml (%zu stages) in %.1f s\n", out.c_str(), c.stages.size(), seconds);
  } catch (const std::exception& e) {
    std::cerr << "percept-train: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
