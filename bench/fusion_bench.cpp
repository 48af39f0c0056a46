// The camera/IR fusion's speed (Google Benchmark): one rule-base evaluation,
// and the fusion of one frame of 10 objects with five IR ranges. Then, in the
// same run, the engine and Debian's `fuzzylite` program on the same FLL rule
// base (tests/oracle/fusion_rules.fll) over one file of --rows inputs
// (default a million): fuzzylite's process is timed and divided by the rows
// (its start-up, measured on a one-row file, taken off), and the two are
// printed side by side with their ratio.
//   fusion_bench [--rows N] [--json FILE] [benchmark flags]
#include <unistd.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "fusion/frame_fusion.hpp"
#include "support/fuzzylite_oracle.hpp"

using namespace percept;

namespace {

// Inputs spread over every set, sensor combination and angle.
std::vector<testsupport::OracleRow> random_rows(std::size_t n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-60, 60), dist(5, 100);
  std::vector<testsupport::OracleRow> rows(n);
  for (auto& r : rows) {
    const bool cam = rng() % 8 != 0, ir = rng() % 4 != 0;
    const double d = dist(rng);
    r = {cam ? angle(rng) : 0, cam ? d + 2 : 0, ir ? angle(rng) : 0, ir ? d : 0, d, cam ? 1.0 : 0.0, ir ? 1.0 : 0.0};
  }
  return rows;
}

fusion::RuleInputs inputs(const testsupport::OracleRow& r) {
  return {{r[0], r[1], r[5] > 0}, {r[2], r[3], r[6] > 0}, r[4]};
}

void BM_RuleBaseEvaluation(benchmark::State& state) {
  const auto rows = random_rows(4096);
  std::vector<fusion::RuleInputs> in;
  for (const auto& r : rows) in.push_back(inputs(r));
  const fusion::RuleBase rules({});
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(rules.evaluate(in[k]));
    k = (k + 1) & 4095;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RuleBaseEvaluation);

// Ten located objects on and between the beams; four beams see one each.
void BM_FuseFrameOf10Objects(benchmark::State& state) {
  const double bearings[10] = {-60, -45, -30, -15, 0, 10, 20, 30, 45, 60};
  v1::Frame frame;
  for (int i = 0; i < 10; ++i) {
    v1::Object* o = frame.add_objects();
    o->set_kind(v1::BALL);
    o->set_bearing_deg(static_cast<float>(bearings[i]));
    o->set_range_cm(static_cast<float>(20 + 7 * i));
    o->set_bearing_source(v1::CAMERA);
    o->set_range_source(v1::CAMERA);
  }
  fusion::IrRanges ir{};
  ir[0] = {74.0, true};  // S1 (60 deg): object 9, 83 cm from the mass centre (FAR)
  ir[2] = {39.0, true};  // S3 (0 deg): object 4, 48 cm (CLOSE/FAR)
  ir[3] = {25.0, true};  // S4 (-30 deg): object 2, 34 cm (VERYCLOSE/CLOSE)
  ir[4] = {11.0, true};  // S5 (-60 deg): object 0, 20 cm (SHADOW/VERYCLOSE)
  const fusion::FrameFusion fusion({}, {});
  fusion::FusionCounts counts;
  for (auto _ : state) {
    fusion.fuse(frame, ir, counts);
    frame.mutable_objects()->DeleteSubrange(10, frame.objects_size() - 10);  // the IR-only obstacles it added
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * 10);
}
BENCHMARK(BM_FuseFrameOf10Objects);

double seconds_of_fuzzylite(const std::string& in, const std::string& out) {
  const auto t0 = std::chrono::steady_clock::now();
  testsupport::run_fuzzylite(testsupport::fusion_fll_path(), in, out);
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The engine and fuzzylite on the same rows; prints and returns the JSON.
std::string compare_with_fuzzylite(std::size_t n) {
  const auto rows = random_rows(n);
  std::vector<fusion::RuleInputs> in;
  in.reserve(n);
  for (const auto& r : rows) in.push_back(inputs(r));
  const fusion::RuleBase rules({});
  double sink = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (const auto& x : in) sink += rules.evaluate(x).bearing.value;
  const double engine_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  benchmark::DoNotOptimize(sink);
  const double engine_ns = engine_s * 1e9 / static_cast<double>(n);

  const auto dir = std::filesystem::temp_directory_path() / ("fusion_bench_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string big = (dir / "rows.fld").string(), one = (dir / "one.fld").string(), out = (dir / "out.fld").string();
  testsupport::write_fld(big, rows);
  testsupport::write_fld(one, {rows.front()});
  const double start_s = seconds_of_fuzzylite(one, out);
  const double fl_s = seconds_of_fuzzylite(big, out);
  std::filesystem::remove_all(dir);
  const double fl_ns = (fl_s - start_s) * 1e9 / static_cast<double>(n);
  std::printf("\n%-34s %12s %14s\n", "rule base over the same inputs", "ns/eval", "evals/s");
  std::printf("%-34s %12.1f %14.3g\n", "percept_fusion (in process)", engine_ns, 1e9 / engine_ns);
  std::printf("%-34s %12.1f %14.3g\n", "fuzzylite (process, I/O included)", fl_ns, 1e9 / fl_ns);
  std::printf("rows %zu; fuzzylite %.2f s (start-up %.3f s taken off); percept_fusion %.1fx faster\n", n, fl_s, start_s,
              fl_ns / engine_ns);
  char js[512];
  std::snprintf(js, sizeof js,
                "{\"rows\": %zu, \"engine_ns_per_eval\": %.3f, \"fuzzylite_ns_per_eval\": %.3f, "
                "\"fuzzylite_seconds\": %.4f, \"fuzzylite_startup_seconds\": %.4f, \"ratio\": %.2f}",
                n, engine_ns, fl_ns, fl_s, start_s, fl_ns / engine_ns);
  return js;
}

}  // namespace

int main(int argc, char** argv) {
  std::size_t rows = 1000000;
  std::string json;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--help")) {
      std::printf("usage: fusion_bench [--rows N] [--json FILE] [Google Benchmark flags]\n");
      benchmark::PrintDefaultHelp();
      return 0;
    }
    if (!std::strcmp(argv[i], "--rows") && i + 1 < argc) {
      rows = std::strtoul(argv[++i], nullptr, 10);
    } else if (!std::strcmp(argv[i], "--json") && i + 1 < argc) {
      json = argv[++i];
    } else {
      rest.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  if (benchmark::ReportUnrecognizedArguments(n, rest.data())) return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (testsupport::fuzzylite_program().empty() || rows == 0) {
    std::printf("no fuzzylite program (scripts/bootstrap installs it): no comparison\n");
    return 0;
  }
  const std::string js = compare_with_fuzzylite(rows);
  if (!json.empty()) std::ofstream(json) << js << "\n";
  return 0;
}
