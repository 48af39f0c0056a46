// Fuzzes the camera/IR fusion. The first byte picks: even, one rule-base
// evaluation on arbitrary doubles (NaN, infinities and huge values
// included); odd, a whole frame of objects with five IR ranges, or with the
// link down. Never NaN; every value lies between the sensors' values it came
// from; an object with an IR source lies within the beams' span of bearings.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>

#include "fusion/frame_fusion.hpp"

namespace {

using namespace percept;

struct Bytes {
  const std::uint8_t* p;
  std::size_t n;
  double number() {
    double d = 0;
    if (n >= sizeof d) {
      std::memcpy(&d, p, sizeof d);
      p += sizeof d;
      n -= sizeof d;
    }
    return d;
  }
  bool flag() { return n ? (--n, (*p++ & 1) != 0) : false; }
};

void within(double v, double a, double b) {
  const double lo = std::min(a, b), hi = std::max(a, b);
  const double slack = 1e-9 * (1 + std::max(std::fabs(lo), std::fabs(hi)));
  if (std::isnan(v) || v < lo - slack || v > hi + slack) std::abort();
}

void check_value(const fusion::FusedValue& f, const fusion::Reading& cam, const fusion::Reading& ir, bool angle) {
  if (std::isnan(f.value)) std::abort();
  const double c = angle ? cam.bearing_deg : cam.range_cm, i = angle ? ir.bearing_deg : ir.range_cm;
  switch (f.origin) {
    case fusion::Origin::camera: within(f.value, c, c); break;
    case fusion::Origin::ir: within(f.value, i, i); break;
    case fusion::Origin::fused: within(f.value, c, i); break;
    case fusion::Origin::none: break;
  }
}

void one_evaluation(Bytes& b) {
  const fusion::RuleBase rules({});
  fusion::RuleInputs in{{b.number(), b.number(), b.flag()}, {b.number(), b.number(), b.flag()}, b.number()};
  const fusion::Fused f = rules.evaluate(in);
  check_value(f.bearing, in.camera, in.ir, true);
  check_value(f.range, in.camera, in.ir, false);
}

void one_frame(Bytes& b) {
  const fusion::FrameFusion fusion({}, {});
  v1::Frame frame;
  const int objects = b.n ? (--b.n, *b.p++ % 12) : 0;
  for (int k = 0; k < objects; ++k) {
    v1::Object* o = frame.add_objects();
    o->set_bearing_deg(static_cast<float>(b.number()));
    o->set_range_cm(static_cast<float>(b.number()));
    if (b.flag()) o->set_bearing_source(v1::CAMERA);
    if (b.flag()) o->set_range_source(v1::CAMERA);
  }
  std::optional<fusion::IrRanges> ir;
  if (b.flag()) {  // else the link is down
    ir.emplace();
    for (auto& r : *ir) r = {b.number(), b.flag()};
  }
  fusion::FusionCounts counts;
  fusion.fuse(frame, ir, counts);
  for (const v1::Object& o : frame.objects()) {
    if (o.bearing_source() != v1::SOURCE_UNSPECIFIED && !std::isfinite(o.bearing_deg())) std::abort();
    if (o.range_source() != v1::SOURCE_UNSPECIFIED && std::isnan(o.range_cm())) std::abort();
    if (o.ir_sensor() > 5) std::abort();
    if (o.bearing_source() == v1::IR && (o.bearing_deg() < -60.001f || o.bearing_deg() > 60.001f)) std::abort();
    if (o.bearing_source() == v1::IR && o.ir_sensor() == 0) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  Bytes b{data + 1, size - 1};
  if (data[0] & 1) {
    one_frame(b);
  } else {
    one_evaluation(b);
  }
  return 0;
}
