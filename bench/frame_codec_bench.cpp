// Writing and reading one frame of 1, 5 and 22 objects (22 = both full teams
// of 11 robots in view, the league's worst case plus a ball's worth of
// margin), as text (grouped dialect, all keys) and as length-delimited
// protobuf. Reports ns per frame and bytes per frame.

#include <benchmark/benchmark.h>

#include "delimited/delimited.hpp"
#include "frame_text/frame_text.hpp"
#include "support/random_frame.hpp"

namespace {

using namespace percept;

v1::Frame bench_frame(int objects) {
  testing::RandomFrameOptions opt;
  opt.objects = objects;
  return testing::random_frame(42, opt);
}

void BM_TextWrite(benchmark::State& state) {
  const auto frame = bench_frame(static_cast<int>(state.range(0)));
  std::string line;
  for (auto _ : state) {
    line.clear();
    frame_text::append(frame, {}, line);
    benchmark::DoNotOptimize(line.data());
  }
  state.counters["bytes"] = static_cast<double>(line.size());
}

void BM_TextRead(benchmark::State& state) {
  const std::string line = frame_text::write(bench_frame(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    auto frame = frame_text::read(line);
    if (!frame.ok()) state.SkipWithError("frame did not read back");
    benchmark::DoNotOptimize(frame);
  }
  state.counters["bytes"] = static_cast<double>(line.size());
}

void BM_ProtoWrite(benchmark::State& state) {
  v1::ServerMessage msg;
  *msg.mutable_frame() = bench_frame(static_cast<int>(state.range(0)));
  std::string bytes;
  for (auto _ : state) {
    bytes.clear();
    delimited::append(msg, bytes);
    benchmark::DoNotOptimize(bytes.data());
  }
  state.counters["bytes"] = static_cast<double>(bytes.size());
}

void BM_ProtoRead(benchmark::State& state) {
  v1::ServerMessage msg;
  *msg.mutable_frame() = bench_frame(static_cast<int>(state.range(0)));
  const std::string bytes = delimited::encode(msg);
  v1::ServerMessage out;
  for (auto _ : state) {
    delimited::Decoder dec;
    dec.feed(bytes);
    if (dec.next(out) != delimited::Decoder::Status::kMessage) state.SkipWithError("no message");
    benchmark::DoNotOptimize(out);
  }
  state.counters["bytes"] = static_cast<double>(bytes.size());
}

BENCHMARK(BM_TextWrite)->Arg(1)->Arg(5)->Arg(22);
BENCHMARK(BM_TextRead)->Arg(1)->Arg(5)->Arg(22);
BENCHMARK(BM_ProtoWrite)->Arg(1)->Arg(5)->Arg(22);
BENCHMARK(BM_ProtoRead)->Arg(1)->Arg(5)->Arg(22);

}  // namespace

BENCHMARK_MAIN();
