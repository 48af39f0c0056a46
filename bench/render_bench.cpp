// Rendered frames per second at 640x480 on one core (and on all cores), for
// the demo world at 780 lux with every effect on, and the cost of the
// camera pipeline alone.
#include <benchmark/benchmark.h>

#include "render/renderer.hpp"
#include "world/world_generator.hpp"

namespace {

using namespace percept::sim;

void BM_Render(benchmark::State& state) {
  const Renderer r({}, {}, FieldSpec{});
  const World w = demo_world();
  RenderOptions o;
  o.threads = static_cast<int>(state.range(0));
  std::uint64_t seed = 0;
  for (auto _ : state) {
    auto f = r.render(w, o, ++seed);
    benchmark::DoNotOptimize(f.image.data);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_RenderRandomWorlds(benchmark::State& state) {
  const Renderer r({}, {}, FieldSpec{});
  std::uint64_t seed = 0;
  RenderOptions o;
  for (auto _ : state) {
    state.PauseTiming();
    const World w = random_world(++seed);
    state.ResumeTiming();
    auto f = r.render(w, o, seed);
    benchmark::DoNotOptimize(f.image.data);
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

BENCHMARK(BM_Render)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_RenderRandomWorlds)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
