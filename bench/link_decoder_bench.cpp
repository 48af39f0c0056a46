// Throughput of the serial link decoder (the shared C code) on a stream of
// SENSORS frames: frames per second, and bytes per second, on one core.
#include <benchmark/benchmark.h>

#include <vector>

#include "link_protocol.h"

namespace {

std::vector<std::uint8_t> sensors_stream(int frames) {
  std::vector<std::uint8_t> out;
  std::uint8_t wire[PL_MAX_WIRE];
  for (int i = 0; i < frames; ++i) {
    const pl_sensors s{static_cast<std::uint32_t>(i) * 20000u,
                       {static_cast<std::uint16_t>(i & 0x3FF), 100, 200, 300, 400}, 1500, 1500, 0};
    const std::size_t n = pl_encode_sensors(&s, static_cast<std::uint8_t>(i), wire);
    out.insert(out.end(), wire, wire + n);
  }
  return out;
}

void BM_LinkDecodeSensors(benchmark::State& state) {
  const auto stream = sensors_stream(1000);
  std::uint64_t frames = 0;
  for (auto _ : state) {
    pl_decoder d;
    pl_decoder_init(&d);
    pl_frame f;
    for (auto b : stream) frames += pl_decoder_push(&d, b, &f);
    benchmark::DoNotOptimize(f);
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(frames), benchmark::Counter::kIsRate);
}

void BM_LinkEncodeSensors(benchmark::State& state) {
  std::uint8_t wire[PL_MAX_WIRE];
  const pl_sensors s{123456u, {1, 2, 3, 4, 5}, 1500, 1500, 0};
  std::uint8_t seq = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(pl_encode_sensors(&s, seq++, wire));
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
}

BENCHMARK(BM_LinkDecodeSensors);
BENCHMARK(BM_LinkEncodeSensors);

}  // namespace

BENCHMARK_MAIN();
