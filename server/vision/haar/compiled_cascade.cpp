#include "vision/haar/compiled_cascade.hpp"

#include "vision/haar/cpu_features.hpp"

#ifdef PERCEPT_AVX2_CODE
#include <immintrin.h>
#endif

namespace percept::vision {
namespace {

// A rectangle's sum from its four corners' table entries:
// (bottom-right - bottom-left) - (top-right - top-left), no step leaving
// the table's type (sums of squares wrap modulo 2^32 alike).
template <class T>
T corner_sum(const T* base, const std::array<std::int32_t, 4>& c) {
  return (base[c[3]] - base[c[2]]) - (base[c[1]] - base[c[0]]);
}

}  // namespace

CompiledCascade::CompiledCascade(const Cascade& c, int stride, bool vectorise) : stride_(stride) {
  const auto corners = [stride](const cv::Rect& r) {
    const std::int32_t top = r.y * stride, bottom = (r.y + r.height) * stride;
    return std::array<std::int32_t, 4>{top + r.x, top + r.x + r.width, bottom + r.x, bottom + r.x + r.width};
  };
  const cv::Rect inner(1, 1, c.window.width - 2, c.window.height - 2);
  inner_ = corners(inner);
  inner_area_ = inner.area();
  for (const Stage& st : c.stages) {
    for (const vision::Stump& s : st.stumps) {
      const HaarFeature& f = c.features[static_cast<std::size_t>(s.feature)];
      Stump out{};
      out.count = f.count;
      out.threshold = s.threshold;
      out.left = s.left;
      out.right = s.right;
      for (int i = 0; i < f.count; ++i) {
        out.rects[static_cast<std::size_t>(i)] = {corners(f.rects[static_cast<std::size_t>(i)].rect),
                                                  f.rects[static_cast<std::size_t>(i)].weight};
      }
      stumps_.push_back(out);
    }
    stage_end_threshold_.emplace_back(stumps_.size(), st.threshold);
  }
#ifdef PERCEPT_AVX2_CODE
  // The lockstep path reads sums of squares as signed 32-bit lanes.
  vectorised_ = vectorise && avx2_enabled() && inner_area_ * 255.0 * 255.0 < 2147483647.0;
#else
  (void)vectorise;
#endif
}

int CompiledCascade::stages_passed(const IntegralImage& ii, cv::Point o, float norm) const {
  CV_DbgAssert(ii.stride() == stride_);
  const std::int32_t* base = ii.sum_row(o.y) + o.x;
  std::size_t k = 0;
  int passed = 0;
  for (const auto& [end, threshold] : stage_end_threshold_) {
    double sum = 0;
    for (; k < end; ++k) {
      const Stump& s = stumps_[k];
      const auto rect_sum = [base](const Rect& r) { return static_cast<float>(corner_sum(base, r.corner)); };
      // Haar features have two rectangles or three (a missing one weighs 0): no loop.
      float v = s.rects[0].weight * rect_sum(s.rects[0]) + s.rects[1].weight * rect_sum(s.rects[1]);
      if (s.count == 3) v += s.rects[2].weight * rect_sum(s.rects[2]);
      sum += v * norm < s.threshold ? s.left : s.right;
    }
    if (sum < threshold) return passed;
    ++passed;
  }
  return passed;
}

void CompiledCascade::block_one_by_one(const IntegralImage& ii, cv::Point o, int step, int count, int* passed) const {
  for (int j = 0; j < count; ++j) {
    const cv::Point w(o.x + step * j, o.y);
    const std::int32_t* s = ii.sum_row(w.y) + w.x;
    const std::uint32_t* q = ii.squared_sum_row(w.y) + w.x;
    const float norm = Cascade::norm_factor_of(inner_area_, corner_sum(s, inner_), corner_sum(q, inner_));
    passed[j] = norm == 0 ? -1 : stages_passed(ii, w, norm);
  }
}

#ifdef PERCEPT_AVX2_CODE
namespace {

// Eight windows' entries of one table cell: at step 1 the next eight
// entries; at step 2 every second of the next sixteen, in the order one
// shuffle gives (lane l holds window kLaneWindow[l]).
constexpr std::array<int, 8> kLaneWindow1{0, 1, 2, 3, 4, 5, 6, 7}, kLaneWindow2{0, 1, 4, 5, 2, 3, 6, 7};
template <int Step>
PERCEPT_AVX2 inline __m256i lanes(const std::int32_t* p) {
  if constexpr (Step == 1) {
    return _mm256_loadu_si256(reinterpret_cast<const __m256i*>(p));
  } else {
    const __m256 a = _mm256_castsi256_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p)));
    const __m256 b = _mm256_castsi256_ps(_mm256_loadu_si256(reinterpret_cast<const __m256i*>(p + 8)));
    return _mm256_castps_si256(_mm256_shuffle_ps(a, b, 0x88));  // per 128-bit half: a0 a2 b0 b2
  }
}

template <int Step>
PERCEPT_AVX2 inline __m256i rect_sums(const std::int32_t* base, const std::array<std::int32_t, 4>& c) {
  return _mm256_sub_epi32(_mm256_sub_epi32(lanes<Step>(base + c[3]), lanes<Step>(base + c[2])),
                          _mm256_sub_epi32(lanes<Step>(base + c[1]), lanes<Step>(base + c[0])));
}

template <int Step>
PERCEPT_AVX2 inline __m256 weighted_sums(const std::int32_t* base, const std::array<std::int32_t, 4>& c, float weight) {
  return _mm256_mul_ps(_mm256_set1_ps(weight), _mm256_cvtepi32_ps(rect_sums<Step>(base, c)));
}

// Lanes 0..3 and 4..7 of a as doubles.
PERCEPT_AVX2 inline __m256d low_half(__m256i a) { return _mm256_cvtepi32_pd(_mm256_castsi256_si128(a)); }
PERCEPT_AVX2 inline __m256d high_half(__m256i a) { return _mm256_cvtepi32_pd(_mm256_extracti128_si256(a, 1)); }

// Cascade::norm_factor_of for four windows: their factors, and a bit per
// window that is not flat.
PERCEPT_AVX2 inline __m128 norm_factors(__m256d sum, __m256d squares, double area, int& not_flat) {
  const __m256d a = _mm256_set1_pd(area);
  const __m256d nf = _mm256_sub_pd(_mm256_mul_pd(a, squares), _mm256_mul_pd(sum, sum));
  const __m256d contrast = _mm256_cmp_pd(nf, _mm256_set1_pd(99.0 * area * area), _CMP_GE_OQ);
  const __m128 f = _mm256_cvtpd_ps(_mm256_div_pd(_mm256_set1_pd(1.0), _mm256_sqrt_pd(nf)));
  const __m256d enough = _mm256_cmp_pd(_mm256_mul_pd(a, _mm256_cvtps_pd(f)), _mm256_set1_pd(1e-1), _CMP_LT_OQ);
  not_flat = _mm256_movemask_pd(_mm256_and_pd(contrast, enough));
  return f;
}

}  // namespace

template <int Step>
PERCEPT_AVX2 void CompiledCascade::block_lockstep(const IntegralImage& ii, cv::Point o, int count, int* passed) const {
  constexpr const std::array<int, 8>& window_of = Step == 1 ? kLaneWindow1 : kLaneWindow2;
  const std::int32_t* base = ii.sum_row(o.y) + o.x;
  const auto* squares_base = reinterpret_cast<const std::int32_t*>(ii.squared_sum_row(o.y) + o.x);
  const __m256i sum = rect_sums<Step>(base, inner_), squares = rect_sums<Step>(squares_base, inner_);
  int low = 0, high = 0;
  const __m128 f_low = norm_factors(low_half(sum), low_half(squares), inner_area_, low);
  const __m128 f_high = norm_factors(high_half(sum), high_half(squares), inner_area_, high);
  const __m256 norm = _mm256_set_m128(f_high, f_low);
  unsigned alive = static_cast<unsigned>(low | high << 4);
  for (int l = 0; l < kBlock; ++l) {
    if (window_of[static_cast<std::size_t>(l)] >= count) alive &= ~(1u << l);
  }
  for (int l = 0; l < kBlock; ++l) passed[window_of[static_cast<std::size_t>(l)]] = alive >> l & 1 ? 0 : -1;
  int stage = 0;
  std::size_t k = 0;
  const int stages = static_cast<int>(stage_end_threshold_.size());
  while (stage < stages && alive) {
    const auto& [end, threshold] = stage_end_threshold_[static_cast<std::size_t>(stage)];
    __m256d sum_low = _mm256_setzero_pd(), sum_high = _mm256_setzero_pd();
    for (; k < end; ++k) {
      const Stump& s = stumps_[k];
      const auto& r = s.rects;
      __m256 v = _mm256_add_ps(weighted_sums<Step>(base, r[0].corner, r[0].weight),
                               weighted_sums<Step>(base, r[1].corner, r[1].weight));
      if (s.count == 3) v = _mm256_add_ps(v, weighted_sums<Step>(base, r[2].corner, r[2].weight));
      const __m256 below = _mm256_cmp_ps(_mm256_mul_ps(v, norm), _mm256_set1_ps(s.threshold), _CMP_LT_OQ);
      const __m256 add = _mm256_blendv_ps(_mm256_set1_ps(s.right), _mm256_set1_ps(s.left), below);
      sum_low = _mm256_add_pd(sum_low, _mm256_cvtps_pd(_mm256_castps256_ps128(add)));
      sum_high = _mm256_add_pd(sum_high, _mm256_cvtps_pd(_mm256_extractf128_ps(add, 1)));
    }
    const __m256d t = _mm256_set1_pd(static_cast<double>(threshold));
    const unsigned pass = static_cast<unsigned>(_mm256_movemask_pd(_mm256_cmp_pd(sum_low, t, _CMP_GE_OQ)) |
                                                _mm256_movemask_pd(_mm256_cmp_pd(sum_high, t, _CMP_GE_OQ)) << 4);
    alive &= pass;
    ++stage;
    for (unsigned rest = alive; rest; rest &= rest - 1) passed[window_of[static_cast<std::size_t>(__builtin_ctz(rest))]] = stage;
  }
}

#endif

void CompiledCascade::stages_passed_block(const IntegralImage& ii, cv::Point o, int step, int count, int* passed) const {
  CV_DbgAssert(ii.stride() == stride_ && count > 0 && count <= kBlock && (step == 1 || step == 2));
#ifdef PERCEPT_AVX2_CODE
  if (vectorised_) {
    if (step == 1) {
      block_lockstep<1>(ii, o, count, passed);
    } else {
      block_lockstep<2>(ii, o, count, passed);
    }
    return;
  }
#endif
  block_one_by_one(ii, o, step, count, passed);
}

}  // namespace percept::vision
