// The detector's last stage, piece by piece: the window features (resize,
// HOG, colour histogram), the RBF SVM's decision and the team classifier
// (its features, and features and decision together),
// per shipped model, on crops of a simulated 640x480 frame. Google Benchmark; run from the
// repository root (or pass --models DIR first).
//   svm_stage_bench [--models DIR (models)] [benchmark flags]

#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "render/renderer.hpp"
#include "vision/detector/team_classifier.hpp"
#include "vision/haar/svm_stage.hpp"
#include "world/world_generator.hpp"

using namespace percept;

namespace {

std::string models_dir = "models";

const cv::Mat& frame() {
  static const cv::Mat image = [] {
    sim::RenderOptions o;
    o.threads = 1;
    return sim::Renderer({}, {}, sim::FieldSpec{}).render(sim::random_world(11), o, 11).image;
  }();
  return image;
}

// Crops the size of the model's feature window times 1.6, spread over the frame.
std::vector<cv::Mat> crops(cv::Size feature_window) {
  std::vector<cv::Mat> out;
  const cv::Size size(feature_window.width * 8 / 5, feature_window.height * 8 / 5);
  for (int i = 0; i < 16; ++i) {
    const cv::Point at((i * 37) % (frame().cols - size.width), (i * 53) % (frame().rows - size.height));
    out.push_back(frame()(cv::Rect(at, size)).clone());
  }
  return out;
}

std::string model_file(const std::string& model, const char* file) {
  return (std::filesystem::path(models_dir) / model / file).string();
}

// Times `look` on the windows, one after another.
template <typename Look>
void over_windows(benchmark::State& state, const std::vector<cv::Mat>& windows, Look look) {
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(look(windows[i++ % windows.size()]));
}

vision::SvmStage svm_of(const std::string& model) {
  vision::SvmStage svm;
  svm.load(model_file(model, "svm.yml.gz"));
  return svm;
}

void features(benchmark::State& state, const std::string& model) {
  const vision::SvmStage svm = svm_of(model);
  over_windows(state, crops(svm.window()), [&](const cv::Mat& w) { return svm.features(w); });
  state.SetLabel(std::to_string(svm.window().width) + "x" + std::to_string(svm.window().height));
}

void decision(benchmark::State& state, const std::string& model) {
  const vision::SvmStage svm = svm_of(model);
  over_windows(state, crops(svm.window()), [&](const cv::Mat& w) { return svm.decision(w); });
  state.SetLabel(std::to_string(svm.support_vectors()) + " support vectors");
}

vision::TeamClassifier team_of(const std::string& model) {
  vision::TeamClassifier t;
  t.load(model_file(model, "team.yml.gz"));
  return t;
}

void team_features(benchmark::State& state, const std::string& model) {
  const vision::TeamClassifier t = team_of(model);
  over_windows(state, crops({40, 40}), [&](const cv::Mat& w) { return t.features(w); });
}

void team(benchmark::State& state, const std::string& model) {
  const vision::TeamClassifier t = team_of(model);
  over_windows(state, crops({40, 40}), [&](const cv::Mat& w) { return t.classify(w); });
}

}  // namespace

int main(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--help") == 0) {
      std::printf("usage: svm_stage_bench [--models DIR (models)] [Google Benchmark flags, below]\n"
                  "Times the SVM stage's features and decision and the team classifier, per model, on one core.\n\n");
      break;
    }
  }
  if (argc > 2 && std::strcmp(argv[1], "--models") == 0) {
    models_dir = argv[2];
    argv[2] = argv[0];
    argv += 2;
    argc -= 2;
  }
  for (const std::string m : {"ball", "robot", "goal"}) {
    if (!std::filesystem::exists(model_file(m, "svm.yml.gz"))) continue;
    benchmark::RegisterBenchmark(("SvmFeatures/" + m).c_str(), features, m);
    benchmark::RegisterBenchmark(("SvmDecision/" + m).c_str(), decision, m);
    if (std::filesystem::exists(model_file(m, "team.yml.gz"))) {
      benchmark::RegisterBenchmark(("TeamFeatures/" + m).c_str(), team_features, m);
      benchmark::RegisterBenchmark(("TeamClassify/" + m).c_str(), team, m);
    }
  }
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
