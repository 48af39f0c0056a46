// percept-train: trains detector models from any PASCAL VOC dataset (the
// simulator's, or real images of your own field).
//   percept-train detector --dataset DIR --class ball --out DIR [--set train.stages=15 ...]
//   percept-train detector --dataset DIR --class robot --set train.voc_names=teammate,opponent --out DIR
//   percept-train cascade  ...   (the boosted stages only)
//   percept-train svm      ...   (the SVM stage and team classifier again, on the cascade already in --out)
//   percept-train calibration --placements CSV --out DIR   (calibration_command.cpp)
//   percept-train camera --images DIR --board 9x6           (camera_command.cpp)
//   percept-train floor --images DIR --out FILE             (floor_command.cpp)
// Writes DIR/cascade.xml (OpenCV's format: cv::CascadeClassifier loads it),
// DIR/svm.yml.gz (the SVM last stage, trained on the cascade's false alarms
// in the training images), DIR/team.yml.gz (when the objects carry two or more
// team colours) and DIR/manifest.yaml (what the detector needs to know about
// the model, and what data, which seed, which settings, per-stage
// statistics, training time).

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <random>
#include <set>
#include <sstream>

#include <opencv2/imgcodecs.hpp>

#include "cli/standard_options.hpp"
#include "settings/list.hpp"
#include "train_tool/calibration_command.hpp"
#include "train_tool/training_set.hpp"
#include "version/version.hpp"
#include "vision/dataset/voc.hpp"
#include "vision/detector/channel.hpp"
#include "vision/detector/edge_regions.hpp"
#include "vision/detector/team_classifier.hpp"
#include "vision/haar/cascade_trainer.hpp"
#include "vision/haar/cascade_xml.hpp"
#include "vision/haar/detector.hpp"
#include "vision/haar/svm_stage.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace percept;

namespace {

struct TrainSettings {
  std::string voc_names;  // empty: the class name
  std::uint32_t window_px = 20;
  double window_aspect = 1;
  std::string channel = "grey";
  std::string shape = "box";
  std::string refine = "none";
  std::string team_colour = "marker";
  bool one_per_team = false;
  std::uint32_t stages = 15;
  double min_hit_rate = 0.995;
  double max_false_alarm = 0.5;
  std::uint32_t max_weak = 60;
  std::uint32_t max_features = 6000;
  std::uint32_t negatives_per_stage = 0;
  std::uint32_t svm_negatives = 2500;
  std::uint32_t svm_positives = 2000;
  double svm_min_hit_rate = 0.99;
  std::uint32_t svm_window_px = 24;
  std::uint32_t svm_grey_bins = 0;
  std::uint32_t min_box_px = 8;
  double margin = 0.15;
  double outside = 0;
  double object_size_cm = 0;
  double marker_share = 0;
  std::uint32_t seed = 1;
  std::uint32_t threads = 2;
  camera::Intrinsics intrinsics;
  camera::HeadGeometry head;

  void register_all(settings::Registry& r) {
    r.add("train.voc_names", &voc_names, "comma-separated VOC classes that are this model's objects; empty: the class");
    r.add("train.window_px", &window_px, "cascade window height, pixels");
    r.add_choice("train.channel", &channel, {"grey", "y", "cr", "cb"}, "image channel the cascade works on (the ball: cr)");
    r.add_choice("train.shape", &shape, {"box", "sphere"}, "the object's shape for the ground prior (the ball: sphere)");
    r.add_choice("train.team_colour", &team_colour, {"marker", "object"},
                 "where the team colour is: marker, on top of a dark body (robots), or object, the object's own "
                 "(goals)");
    r.add_choice("train.refine", &refine, {"none", "blob", "dark_blob", "colour"},
                 "how the detector refines a box: blob, the bright region of the channel at the window's centre "
                 "(objects that stand out in it: the ball in Cr); dark_blob, the dark one (robots' bodies in grey); "
                 "colour, the regions of a strong colour in a chroma channel, windows without one dropped (goals in "
                 "Cb)");
    r.add("train.one_per_team", &one_per_team,
          "at most one object of each team is in view (goals): the detector merges its detections into one");
    r.add("train.window_aspect", &window_aspect, "cascade window width / height (goals are wide)");
    r.add("train.stages", &stages, "cascade stages (the paper: 15)");
    r.add("train.min_hit_rate", &min_hit_rate, "each stage keeps at least this share of the positives");
    r.add("train.max_false_alarm", &max_false_alarm, "each stage passes at most this share of its negatives");
    r.add("train.max_weak", &max_weak, "most stumps in a stage");
    r.add("train.max_features", &max_features, "random subset of the Haar features to choose from");
    r.add("train.negatives_per_stage", &negatives_per_stage, "hard negatives mined per stage; 0: twice the positives");
    r.add("train.svm_negatives", &svm_negatives, "most cascade false alarms (window groups) the SVM stage trains on");
    r.add("train.svm_positives", &svm_positives, "most object crops the SVM stage trains on (fewer: a smaller model)");
    r.add("train.svm_min_hit_rate", &svm_min_hit_rate, "the SVM stage's threshold keeps this share of held-out objects");
    r.add("train.svm_window_px", &svm_window_px,
          "height of the window the SVM stage's features are taken from; its width follows train.window_aspect "
          "(both in 6 px HOG cells)");
    r.add("train.svm_grey_bins", &svm_grey_bins,
          "bins of a grey-level histogram among the SVM stage's features (2..32; 0: none): how light the window is, "
          "which HOG and the chroma histogram do not see (robots: their dark bodies against grey obstacles)");
    r.add("train.min_box_px", &min_box_px, "objects smaller than this (height) are not used");
    r.add("train.margin", &margin, "crop margin round an object's box, as a fraction of its size");
    r.add("train.outside", &outside, "share of a crop that may pass the image edge (objects the edge cuts); 0: whole objects only");
    r.add("train.object_size_cm", &object_size_cm,
          "the object's size (train.shape) for the ground prior; 0: estimated from the head poses in manifest.jsonl");
    r.add("train.marker_share", &marker_share,
          "robots: their team marker's width over their own (the simulator's: 0.55), written to the manifest; above 0, "
          "the detector also looks for a robot under each marker in view (marker_windows.hpp); 0: not");
    r.add("train.seed", &seed, "seed of feature sampling and negative mining");
    r.add("train.threads", &threads, "threads");
    intrinsics.register_all(r, "camera.");
    head.register_all(r, "head.");
  }
};

void print_stage(const vision::StageReport& s) {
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
}

// The windows the SVM stage is trained on, as the detector will show it
// them: the cascade's accepted windows in the training images, grouped as
// the detector groups them. A group whose object box (the window less its
// margin) overlaps an object of the class by IoU >= 0.5 is a positive (with
// its mirror image); one clear of every object is a negative (a false alarm).
struct CascadeWindows {
  std::vector<cv::Mat> hits, false_alarms;
};

CascadeWindows cascade_windows(const vision::Cascade& c, const train::TrainingSet& ts, const TrainSettings& s) {
  CascadeWindows out;
  vision::ScanOptions raw;
  raw.min_size = {static_cast<int>(s.min_box_px), static_cast<int>(s.min_box_px)};
  raw.min_neighbors = 0;
  raw.outside = s.outside;
  const vision::Refine refine = vision::parse_refine(s.refine);
  const vision::Channel channel = vision::parse_channel(s.channel);
  for (std::size_t i = 0; i < ts.backgrounds.size(); ++i) {
    const cv::Mat colour = cv::imread(ts.image_paths[i], cv::IMREAD_COLOR);
    const cv::Rect image({0, 0}, colour.size());
    std::vector<cv::Rect> candidates = vision::group_windows(vision::scan(c, ts.backgrounds[i].grey, raw), 1);
    // The detector's candidates from regions at the image's edge
    // (edge_regions.hpp) too: the SVM stage learns from those, the objects
    // among them and what is none.
    vision::FrameChannels planes(colour);
    const auto more =
        vision::edge_candidates(refine, channel, planes, c.window, s.margin, vision::kTrainingEdgeSearch);
    candidates.insert(candidates.end(), more.begin(), more.end());
    for (const cv::Rect& w : candidates) {
      const cv::Rect box = vision::object_box(w, s.margin) & image;
      bool hit = false;
      for (const auto& a : ts.backgrounds[i].avoid) {
        const double inter = (box & a).area();
        hit = hit || inter >= 0.5 * (box.area() + a.area() - inter);
      }
      if (hit) {
        cv::Mat crop = vision::crop_with_border(colour, w), mirrored;
        cv::flip(crop, mirrored, 1);
        out.hits.push_back(crop);
        out.hits.push_back(mirrored);
      } else if (vision::clear_of(w, ts.backgrounds[i].avoid)) {
        out.false_alarms.push_back(vision::crop_with_border(colour, w));
      }
    }
    if ((i + 1) % 100 == 0) std::fprintf(stderr, "svm: scanned %zu/%zu images\n", i + 1, ts.backgrounds.size());
  }
  std::mt19937 rng(s.seed);
  std::shuffle(out.false_alarms.begin(), out.false_alarms.end(), rng);
  if (out.false_alarms.size() > s.svm_negatives) out.false_alarms.resize(s.svm_negatives);
  return out;
}

// The team classifier, on the object crops that have a team: those whose
// marker shows (vision::team_visible) as their team, those whose marker the
// annotation counts as not in view at all as "no marker" (""), and neither
// the few in between, whose marker shows in a pixel or two.
void train_team(const train::TrainingSet& set, const TrainSettings& s, const std::string& out) {
  std::vector<cv::Mat> windows;
  std::vector<std::string> names;
  for (std::size_t i = 0; i < set.teams.size(); ++i) {
    const bool seen = vision::team_visible(set.teams[i], set.marker_px[i]);
    if (!seen && !(set.marker_px[i] == 0 && !set.teams[i].empty())) continue;
    windows.push_back(set.colour_positives[i]);
    names.push_back(seen ? set.teams[i] : std::string());
  }
  vision::TeamClassifier team(s.team_colour == "object" ? vision::TeamFeatures::kObject : vision::TeamFeatures::kMarker,
                              s.margin);
  team.train(windows, names);
  team.save((fs::path(out) / "team.yml.gz").string());
  std::fprintf(stderr, "team: %zu objects of %zu teams, %zu with no marker in view\n", windows.size(), team.teams().size(),
               static_cast<std::size_t>(std::count(names.begin(), names.end(), std::string())));
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "calibration") return train::calibration_main(argc - 1, argv + 1);
  if (argc > 1 && std::string(argv[1]) == "camera") return train::camera_main(argc - 1, argv + 1);
  if (argc > 1 && std::string(argv[1]) == "floor") return train::floor_main(argc - 1, argv + 1);
  TrainSettings ts;
  settings::Registry registry;
  ts.register_all(registry);
  cli::StandardOptions standard;
  std::string command, dataset, cls, out;
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add_options()("command", po::value(&command), "detector | cascade | svm (the last stage again, on the cascade in --out) | team (the team "
                      "classifier again, into --out)")
      ("dataset", po::value(&dataset)->value_name("DIR"), "PASCAL VOC dataset")
      ("class", po::value(&cls)->value_name("NAME"), "what the model finds (ball, robot, goal); also the VOC class unless train.voc_names")
      ("out,o", po::value(&out)->value_name("DIR"), "model folder to write");
  po::positional_options_description pos;
  pos.add("command", 1);
  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, "percept-train",
                             "Trains detector models from a PASCAL VOC dataset.\n"
                             "Usage: percept-train detector|cascade|svm|team --dataset DIR --class NAME --out DIR\n"
                             "       percept-train calibration --help; percept-train camera --help;\n"
                             "       percept-train floor --help",
                             desc, standard, registry, vm, &pos)) {
    return *code;
  }
  try {
    if (command != "cascade" && command != "detector" && command != "svm" && command != "team") {
      throw std::invalid_argument("unknown command '" + command + "' (detector | cascade | svm | team)");
    }
    if (dataset.empty() || cls.empty() || out.empty()) throw std::invalid_argument("--dataset, --class and --out are required");
    if (ts.outside < 0 || ts.outside > 0.9) throw std::invalid_argument("train.outside must be within 0..0.9");
    if (!(ts.marker_share >= 0 && ts.marker_share <= 1)) throw std::invalid_argument("train.marker_share must be within 0..1");
    const auto t0 = std::chrono::steady_clock::now();
    train::GatherOptions g;
    g.voc_names = ts.voc_names.empty() ? std::vector<std::string>{cls} : settings::split_list(ts.voc_names);
    if (ts.window_aspect < 0.25 || ts.window_aspect > 6) throw std::invalid_argument("train.window_aspect must be within 0.25..6");
    g.window = {static_cast<int>(std::lround(ts.window_px * ts.window_aspect)), static_cast<int>(ts.window_px)};
    g.margin = ts.margin;
    g.outside = ts.outside;
    g.min_box_px = static_cast<int>(ts.min_box_px);
    g.channel = vision::parse_channel(ts.channel);
    g.shape = vision::parse_shape(ts.shape);
    g.intrinsics = ts.intrinsics;
    g.head = ts.head;
    const train::TrainingSet set = train::gather(dataset, g);
    if (set.positives.empty()) throw std::runtime_error(dataset + ": no usable '" + cls + "' objects");
    std::set<std::string> teams(set.teams.begin(), set.teams.end());  // of the objects that have one
    teams.erase("");
    if (command == "team") {
      if (teams.size() < 2) {
        throw std::runtime_error(dataset + ": the '" + cls + "' objects have fewer than two teams");
      }
      fs::create_directories(out);
      train_team(set, ts, out);
      return 0;
    }
    const double size_cm = ts.object_size_cm > 0 ? ts.object_size_cm : train::median_size(set.sizes_cm);
    std::fprintf(stderr, "object size for the ground prior: %.2f cm (%s)\n", size_cm,
                 ts.object_size_cm > 0 ? "set" : (set.sizes_cm.empty() ? "no head poses: no ground prior" : "estimated"));
    // Box heights stray from the ground prior as far as the sizes do.
    const double spread = train::size_spread(set.sizes_cm, size_cm, 0.995);
    if (!set.sizes_cm.empty()) {
      std::fprintf(stderr, "size spread: 99.5 %% of %zu training objects within %.3f of the size\n", set.sizes_cm.size(), spread);
    }

    vision::CascadeTrainOptions o;
    o.window = g.window;
    o.stages = static_cast<int>(ts.stages);
    o.stage.min_hit_rate = ts.min_hit_rate;
    o.stage.max_false_alarm = ts.max_false_alarm;
    o.stage.max_weak = static_cast<int>(ts.max_weak);
    o.stage.threads = static_cast<int>(ts.threads);
    o.max_features = static_cast<int>(ts.max_features);
    o.negatives_per_stage = static_cast<int>(ts.negatives_per_stage);
    o.seed = ts.seed;
    std::vector<vision::StageReport> report;
    // svm: the cascade in --out stays; its stage statistics are kept from the manifest.
    std::string kept_stages;
    if (command == "svm") {
      std::ifstream old(fs::path(out) / "manifest.yaml");
      bool in = false;
      for (std::string line; std::getline(old, line);) {
        if (line == "stages:") in = true;
        else if (in && line.rfind("  - ", 0) == 0) kept_stages += line + "\n";
        else in = false;
      }
    }
    const vision::Cascade c = command == "svm" ? vision::read_cascade_xml((fs::path(out) / "cascade.xml").string())
                                               : vision::train_cascade(set.positives, set.backgrounds, o, &report, print_stage);
    fs::create_directories(out);
    if (command != "svm") vision::write_cascade_xml(c, (fs::path(out) / "cascade.xml").string());
    std::size_t svm_negatives = 0;
    vision::SvmStage::Report sr;
    if (command != "cascade") {
      auto cw = cascade_windows(c, set, ts);
      // Too few false alarms to learn the boundary from: the cascade less its
      // last stages adds the windows it nearly accepted.
      vision::Cascade shorter = c;
      while (cw.false_alarms.size() < ts.svm_negatives && shorter.stages.size() > c.stages.size() / 2 + 1) {
        shorter.stages.pop_back();
        std::fprintf(stderr, "svm: %zu false alarms; again with the first %zu stages\n", cw.false_alarms.size(),
                     shorter.stages.size());
        cw.false_alarms = cascade_windows(shorter, set, ts).false_alarms;
      }
      const auto& negatives = cw.false_alarms;
      if (negatives.empty()) throw std::runtime_error("the cascade has no false alarms in the training images to train an SVM on");
      // Positives: the cascade's own windows on objects, and the object crops
      // (objects the cascade missed in training still teach the SVM).
      std::vector<cv::Mat> positives = cw.hits;
      positives.insert(positives.end(), set.colour_positives.begin(), set.colour_positives.end());
      std::mt19937 rng(ts.seed);
      std::shuffle(positives.begin(), positives.end(), rng);
      if (positives.size() > ts.svm_positives) positives.resize(ts.svm_positives);
      std::fprintf(stderr, "svm: %zu positives (of %zu cascade windows on objects and %zu object crops), %zu negatives "
                   "(the cascade's false alarms)\n", positives.size(), cw.hits.size(), set.colour_positives.size(), negatives.size());
      vision::SvmStage svm(vision::feature_window(ts.window_aspect, static_cast<int>(ts.svm_window_px)),
                           static_cast<int>(ts.svm_grey_bins));
      sr = svm.train(positives, negatives, ts.svm_min_hit_rate);
      std::fprintf(stderr, "svm: held out: hit rate %.4f, false alarms %.3f at threshold %.3f\n", sr.held_out_hit_rate,
                   sr.held_out_false_alarm, sr.threshold);
      svm.save((fs::path(out) / "svm.yml.gz").string());
      svm_negatives = negatives.size();
      if (teams.size() >= 2) train_team(set, ts, out);
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::ofstream m(fs::path(out) / "manifest.yaml");
    m << "# percept-train " << kVersion << "\nclass: " << cls << "\nvoc_names: [";
    for (std::size_t i = 0; i < g.voc_names.size(); ++i) m << (i ? ", " : "") << g.voc_names[i];
    m << "]\nmargin: " << ts.margin << "\nobject_size_cm: " << size_cm << "\nsize_spread: " << spread << "\noutside: " << ts.outside << "\nchannel: " << ts.channel << "\nshape: " << ts.shape << "\nrefine: " << ts.refine << "\none_per_team: " << (ts.one_per_team ? "true" : "false") << "\nmarker_share: " << ts.marker_share << "\nteams: [";
    bool first = true;
    for (const auto& t : teams) {
      m << (first ? "" : ", ") << t;
      first = false;
    }
    m << "]\nmodel: " << (command == "cascade" ? "cascade" : "cascade+svm") << "\ndataset: " << dataset
      << "\nimages: " << set.images << "\npositives: " << set.positives.size() << "\ntraining_seconds: " << seconds
      << "\nstages_trained: " << c.stages.size() << "\nfeatures_used: " << c.features.size()
      << "\nsvm_negatives: " << svm_negatives << "\nsvm_threshold: " << sr.threshold
      << "\nsvm_held_out_hit_rate: " << sr.held_out_hit_rate << "\nsvm_held_out_false_alarm: " << sr.held_out_false_alarm
      << "\nsettings:\n";
    std::istringstream yaml(registry.to_yaml());
    for (std::string line; std::getline(yaml, line);) {
      if (line.find('#') == std::string::npos) m << "  " << line << "\n";
    }
    m << "stages:\n" << kept_stages;
    for (const auto& s : report) {
      m << "  - {stage: " << s.stage << ", positives: " << s.positives << ", negatives: " << s.negatives
        << ", stumps: " << s.stats.stumps << ", hit_rate: " << s.stats.hit_rate << ", false_alarm: " << s.stats.false_alarm
        << ", background_acceptance: " << s.background_acceptance << ", seconds: " << s.seconds << "}\n";
    }
    std::fprintf(stderr, "wrote %s (%zu stages) in %.1f s\n", out.c_str(), c.stages.size(), seconds);
  } catch (const std::exception& e) {
    std::cerr << "percept-train: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
