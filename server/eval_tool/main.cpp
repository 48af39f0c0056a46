// percept-eval calibration: seed 000's Tables 1-3 (calibration_command.cpp).
// percept-eval colour: the colour baseline's kernel comparison (colour_eval.hpp).
// percept-eval detection: how well a model folder finds the objects of a
// labelled dataset, per model and per illumination level: recall, the
// paper's classification rate, precision, false positives per frame, and
// the time each stage takes. The matching rule is in detection_eval.hpp.
//
// Illumination and head pose come from the dataset's manifest.jsonl
// (percept-sim writes it): with the head pose the detector searches only
// where objects can stand (vision.ground_prior, as in perceptd). Images without it are
// grouped as "unknown" lux and searched whole.
#include <algorithm>
#include <cstdio>
#include <iterator>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <tuple>
#include <sstream>
#include <string_view>

#include <opencv2/imgcodecs.hpp>

#include "camera/head_geometry.hpp"
#include "cli/standard_options.hpp"
#include "settings/list.hpp"
#include "eval_tool/calibration_command.hpp"
#include "eval_tool/colour_eval.hpp"
#include "eval_tool/detection_eval.hpp"
#include "eval_tool/explain.hpp"
#include "eval_tool/free_space_command.hpp"
#include "eval_tool/fusion_eval.hpp"
#include "eval_tool/track_eval_main.hpp"
#include "vision/dataset/sim_manifest.hpp"
#include "vision/detector/detect_settings.hpp"
#include "vision/detector/detector.hpp"

namespace po = boost::program_options;
namespace fs = std::filesystem;
using namespace percept;

namespace {

struct Row {
  std::string label;  // "cascade+svm" or "cascade"
  std::string model, lux;
};
bool operator<(const Row& a, const Row& b) {
  return std::tie(a.label, a.model, a.lux) < std::tie(b.label, b.model, b.lux);
}

double ratio(long a, long b) { return b ? static_cast<double>(a) / static_cast<double>(b) : 0.0; }

void print(const std::map<Row, eval::Tally>& tally, std::ostream& js) {
  std::printf("%-12s %-7s %6s %6s %6s %8s %9s %9s %9s %8s %10s %8s\n", "stages", "model", "lux", "images", "must", "recall",
              "classif.", "mark seen", "precision", "fp/frame", "cascade ms", "svm ms");
  bool first = true;
  for (const auto& [key, t] : tally) {
    const double recall = ratio(t.found, t.must), cls = ratio(t.classified, t.must);
    const double cls_seen = ratio(t.classified_marker_seen, t.must_marker_seen);
    const double precision = t.found + t.false_alarms ? ratio(t.found, t.found + t.false_alarms) : 1.0;
    const double fpf = ratio(t.false_alarms, t.images);
    const double n = static_cast<double>(std::max<long>(1, t.images));
    std::printf("%-12s %-7s %6s %6ld %6ld %7.2f%% %8.2f%% %8.2f%% %8.2f%% %8.3f %10.2f %8.2f\n", key.label.c_str(),
                key.model.c_str(), key.lux.c_str(), t.images, t.must, 100 * recall, 100 * cls, 100 * cls_seen, 100 * precision,
                fpf, t.cascade_ms / n, t.svm_ms / n);
    js << (first ? "" : ",\n  ") << "{\"stages\": \"" << key.label << "\", \"model\": \"" << key.model << "\", \"lux\": \""
       << key.lux << "\", \"images\": " << t.images << ", \"must_find\": " << t.must << ", \"recall\": " << recall
       << ", \"classification_rate\": " << cls << ", \"classification_rate_marker_seen\": " << cls_seen
       << ", \"team_unknown\": " << t.team_unknown
       << ", \"false_positives_per_frame_with_a_team\": " << ratio(t.false_alarms - t.false_alarms_team_unknown, t.images)
       << ", \"false_alarms\": " << t.false_alarms << ", \"false_alarms_on_hidden_objects\": " << t.false_alarms_on_hidden
       << ", \"precision\": " << precision
       << ", \"false_positives_per_frame\": " << fpf << ", \"cascade_ms_per_frame\": " << t.cascade_ms / n
       << ", \"svm_ms_per_frame\": " << t.svm_ms / n << ", \"windows_per_frame\": " << static_cast<double>(t.windows) / n
       << ", \"recall_by_height_px\": {";
    bool f2 = true;
    for (const auto& [edge, mf] : t.by_height) {
      js << (f2 ? "" : ", ") << "\"" << edge << "\": [" << mf.second << ", " << mf.first << "]";
      f2 = false;
    }
    js << "}}";
    first = false;
  }
}

void print_details(const std::map<Row, eval::Tally>& tally) {
  for (const auto& [key, t] : tally) {
    if (key.lux != "all" || key.label.rfind("conf", 0) == 0) continue;  // the stages' rows; a confidence row repeats them
    std::printf("%s %s: found/must by box height:", key.label.c_str(), key.model.c_str());
    for (const auto& [edge, mf] : t.by_height) std::printf("  >=%d px %ld/%ld", edge, mf.second, mf.first);
    if (t.must_marker_seen < t.must || t.team_unknown > 0) {
      std::printf("\n  team: %ld of %ld with the marker out of view; %ld found reported as team unknown", t.must - t.must_marker_seen,
                  t.must, t.team_unknown);
      std::printf("\n  false alarms: %ld, %ld of them with their team unknown (perceptd: OBSTACLE): %.3f per frame as a "
                  "teammate or opponent", t.false_alarms, t.false_alarms_team_unknown,
                  ratio(t.false_alarms - t.false_alarms_team_unknown, t.images));
    }
    if (t.false_alarms > 0) {
      std::printf("\n  false alarms on objects under half in view (their part in view boxed): %ld of %ld",
                  t.false_alarms_on_hidden, t.false_alarms);
    }
    const double n = static_cast<double>(std::max<long>(1, t.images));
    std::printf("\n  per frame: %.0f windows, rejected by stage:", static_cast<double>(t.windows) / n);
    for (long r : t.rejected_at) std::printf(" %.0f", static_cast<double>(r) / n);
    std::printf("; %.1f accepted by the cascade", static_cast<double>(t.cascade_accepted) / n);
    if (t.edge_candidates > 0) std::printf(" and %.2f regions at the image's edge", static_cast<double>(t.edge_candidates) / n);
    if (t.marker_candidates > 0) std::printf(" and %.2f windows under markers", static_cast<double>(t.marker_candidates) / n);
    std::printf(", %.1f of them rejected by the SVM\n", static_cast<double>(t.svm_rejected) / n);
    std::printf("  cascade %.2f ms per frame: ground prior %.2f, channel %.2f, resizing %.2f, integral tables %.2f, "
                "windows %.2f (%.2f Mpx of bands)\n",
                t.cascade_ms / n, t.prior_ms / n, t.channel_ms / n, t.resize_ms / n, t.integral_ms / n, t.windows_ms / n,
                static_cast<double>(t.band_pixels) / n / 1e6);
  }
}

// percept-eval fusion: camera, IR and fused errors per distance band.
int run_fusion(const vision::DetectSettings& detect, const std::string& models, const camera::Intrinsics& intrinsics,
               const camera::HeadGeometry& head, const fusion::FusionConfig& fusion, const robot::IrGeometry& mounts,
               const eval::FusionEvalOptions& options, const std::string& json) {
  vision::VisionConfig vision;
  vision.detect = detect;
  if (!models.empty()) vision.models_dir = models;
  eval::FusionStages stages = eval::make_fusion_stages(vision, intrinsics, head, fusion, mounts);
  const auto result = eval::run_fusion_eval(options, stages, intrinsics, head, mounts, [](int done, int total) {
    if (done == total || done % std::max(1, total / 10) == 0) std::fprintf(stderr, "fusion: %d/%d scenes\n", done, total);
  });
  std::fputs(eval::fusion_table(result).c_str(), stdout);
  if (!json.empty()) std::ofstream(json) << eval::fusion_json(result, options);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "calibration") return eval::calibration_main(argc - 1, argv + 1);
  if (argc > 1 && std::string_view(argv[1]) == "tracks") return eval::tracks_main(argc - 1, argv + 1);
  if (argc > 1 && std::string_view(argv[1]) == "free-space") return eval::free_space_main(argc - 1, argv + 1);
  settings::Registry registry;
  vision::DetectSettings detect_settings;  // as perceptd's
  camera::Intrinsics intrinsics;
  camera::HeadGeometry head;
  detect_settings.register_all(registry, "vision.");
  intrinsics.register_all(registry, "camera.");
  head.register_all(registry, "head.");
  cli::StandardOptions standard;
  std::string command, dataset, models, classes, json, misses, draw, train, kernels = "linear,rbf,sigmoid,poly3", confidences,
      explain_image;
  bool compare = false;
  std::uint32_t colour_images = 200;
  registry.add("colour.train_images", &colour_images, "colour: training images sampled for pixels");
  fusion::FusionConfig fusion_config;
  robot::IrGeometry ir_mounts;
  fusion_config.register_all(registry, "fusion.");
  ir_mounts.register_all(registry, "robot.ir_mount.");
  std::uint32_t fusion_seed = 1, fusion_scenes = 300;
  po::options_description desc("Options");
  cli::add_standard_options(desc, standard);
  desc.add_options()("command", po::value(&command), "detection | colour | fusion | tracks | calibration | free-space")
      ("seed", po::value(&fusion_seed)->default_value(fusion_seed), "fusion: seed of the simulated scenes")
      ("scenes", po::value(&fusion_scenes)->default_value(fusion_scenes), "fusion: how many scenes to render")
      ("dataset", po::value(&dataset)->value_name("DIR"), "PASCAL VOC dataset (held out from training)")
      ("models", po::value(&models)->value_name("DIR"), "model folder (one sub-folder per model)")
      ("classes", po::value(&classes)->default_value("ball,robot,goal"), "comma-separated models to evaluate")
      ("compare-svm", po::bool_switch(&compare), "also score the cascade alone, without its SVM stage, on the same frames")
      ("confidences", po::value(&confidences)->value_name("LIST"),
       "detection: also score only the detections at least this sure, for each of these (e.g. 0.6,0.7,0.8): "
       "recall against false alarms, to choose vision.min_confidence")
      ("train", po::value(&train)->value_name("DIR"), "colour: the dataset to train the baseline on")
      ("kernels", po::value(&kernels)->default_value(kernels), "colour: SVM kernels to compare (linear, rbf, sigmoid, poly3)")
      ("errors", po::value(&misses)->value_name("FILE"), "detection: write each missed object, false alarm and robot of the wrong team (image, model, lux, box) as CSV")
      ("draw", po::value(&draw)->value_name("DIR"), "detection: write each image with an error into DIR, boxes drawn "
       "(white: found, red: missed, magenta: false alarm, yellow: wrong team; thin: what the detector reported)")
      ("explain", po::value(&explain_image)->value_name("IMAGE"),
       "detection: score only this image of the dataset (its file name, with or without the extension) and print "
       "each model's candidates: where each came from, the SVM stage's decision, whether the suppression kept it, "
       "its refined box and the labelled object it lies on")
      ("json", po::value(&json)->value_name("FILE"), "also write the figures as JSON");
  po::positional_options_description pos;
  pos.add("command", 1);
  po::variables_map vm;
  if (auto code = cli::parse(argc, argv, "percept-eval",
                             "Evaluates detection models on a labelled dataset: recall, classification rate,\n"
                             "precision, false positives per frame and stage timing, per model and lux.\n"
                             "Usage: percept-eval detection --dataset DIR --models DIR [--classes ball,robot,goal]\n"
                             "       percept-eval colour --train DIR --dataset DIR [--kernels linear,rbf,...]\n"
                             "       percept-eval fusion [--seed N] [--scenes N] [--models DIR] [--json FILE]: range and\n"
                             "         bearing errors of camera, IR and their fusion per distance band on simulated scenes\n"
                             "       percept-eval tracks [--seed N] [--frames N] [--json FILE]  (tracks --help)\n"
                             "       percept-eval calibration --map DIR [--json FILE]  (calibration --help)",
                             desc, standard, registry, vm, &pos)) {
    return *code;
  }
  try {
    if (command == "colour") {
      if (train.empty() || dataset.empty()) throw std::invalid_argument("colour needs --train and --dataset");
      return eval::run_colour(train, dataset, settings::split_list(kernels), static_cast<int>(colour_images), json);
    }
    if (command == "fusion") {
      return run_fusion(detect_settings, models, intrinsics, head, fusion_config, ir_mounts,
                        {fusion_seed, static_cast<int>(fusion_scenes), 780}, json);
    }
    if (command != "detection") {
      throw std::invalid_argument("unknown command '" + command + "' (detection | colour | fusion)");
    }
    if (dataset.empty() || models.empty()) throw std::invalid_argument("--dataset and --models are required");
    vision::Detector detector = vision::Detector::load(models, settings::split_list(classes));
    detector.set_camera(camera::CameraModel(intrinsics));
    auto images = vision::read_voc(dataset);
    if (!explain_image.empty()) {
      const auto named = [&](const vision::VocImage& img) {
        const fs::path p(img.image_path);
        return p.filename() == explain_image || p.stem() == explain_image;
      };
      images.erase(std::remove_if(images.begin(), images.end(), [&](const auto& img) { return !named(img); }), images.end());
      if (images.empty()) throw std::invalid_argument("--explain: no image " + explain_image + " in " + dataset);
    }
    const auto facts = vision::read_sim_manifest(dataset);
    const vision::DetectOptions detect = detect_settings.options();
    std::map<Row, eval::Tally> tally;
    std::vector<std::pair<std::string, bool>> variants{{"cascade+svm", true}};
    if (compare) variants.emplace_back("cascade", false);
    std::vector<double> sweep;
    for (const auto& c : settings::split_list(confidences)) {
      sweep.push_back(std::stod(c));
      if (!(sweep.back() >= 0 && sweep.back() <= 1)) throw std::invalid_argument("--confidences: " + c + " is not in 0..1");
    }
    long n = 0;
    std::ofstream miss_csv;
    if (!misses.empty()) {
      miss_csv.open(misses);
      miss_csv << "image,model,lux,error,x,y,width,height\n";
    }
    for (const auto& img : images) {
      const cv::Mat bgr = cv::imread(img.image_path, cv::IMREAD_COLOR);
      if (bgr.empty()) throw std::runtime_error(img.image_path + ": cannot read the image");
      const auto it = facts.find(fs::path(img.image_path).filename().string());
      const std::string lux = it == facts.end() ? "unknown" : it->second.lux;
      std::optional<Eigen::Isometry3d> pose;
      if (it != facts.end() && it->second.tilt_deg) pose = head.camera_in_robot(it->second.pan_deg.value_or(0), *it->second.tilt_deg);
      cv::Mat drawn;
      if (!draw.empty()) drawn = bgr.clone();
      bool any_error = false;
      for (const auto& [label, svm] : variants) {
        vision::DetectOptions o = detect;
        o.svm_stage = svm;
        o.candidates = !explain_image.empty();
        std::vector<vision::ModelStats> stats;
        const auto dets = detector.detect(bgr, o, pose ? &*pose : nullptr, &stats);
        if (o.candidates) {
          const std::string heading = img.image_path + " (" + lux + " lux, " + label + ")";
          std::printf("%s\n", eval::explain(heading, img.objects, detector.models(), stats, dets).c_str());
        }
        if (svm) {
          for (const double c : sweep) {  // the same detections, the less sure dropped (as DetectOptions::min_confidence)
            std::vector<vision::Detection> sure;
            std::copy_if(dets.begin(), dets.end(), std::back_inserter(sure), [c](const auto& d) { return d.confidence >= c; });
            char row[32];
            std::snprintf(row, sizeof row, "conf>=%.2f", c);
            for (std::size_t m = 0; m < detector.models().size(); ++m) {
              const auto& info = detector.models()[m].info;
              eval::score(info, img.objects, sure, stats[m], tally[{row, info.cls, lux}]);
              eval::score(info, img.objects, sure, stats[m], tally[{row, info.cls, "all"}]);
            }
          }
        }
        for (std::size_t m = 0; m < detector.models().size(); ++m) {
          const auto& info = detector.models()[m].info;
          eval::score(info, img.objects, dets, stats[m], tally[{label, info.cls, lux}]);
          eval::Tally& all = tally[{label, info.cls, "all"}];
          eval::score(info, img.objects, dets, stats[m], all);
          for (const auto& e : eval::errors_of(all)) any_error = any_error || (svm && !e.boxes->empty());
          if (!draw.empty() && svm) eval::draw_errors(drawn, all, dets, info.cls);
          if (miss_csv.is_open() && svm) {
            for (const auto& e : eval::errors_of(all)) {
              for (const auto& b : *e.boxes) {
                miss_csv << img.image_path << "," << info.cls << "," << lux << "," << e.kind << "," << b.x << "," << b.y << ","
                         << b.width << "," << b.height << "\n";
              }
            }
          }
        }
      }
      if (!draw.empty() && any_error) {
        fs::create_directories(draw);
        cv::imwrite((fs::path(draw) / fs::path(img.image_path).filename()).replace_extension(".png").string(), drawn);
      }
      if (++n % 50 == 0 || n == static_cast<long>(images.size())) std::fprintf(stderr, "evaluated %ld/%zu images\n", n, images.size());
    }
    std::ostringstream js;
    js << "{\"dataset\": \"" << dataset << "\", \"models\": \"" << models << "\", \"results\": [\n  ";
    print(tally, js);
    js << "\n]}\n";
    print_details(tally);
    std::printf("(the paper, Tables 4 and 6: 88-94%% of objects classified correctly over 570-970 lux)\n");
    if (!json.empty()) std::ofstream(json) << js.str();
  } catch (const std::exception& e) {
    std::cerr << "percept-eval: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
