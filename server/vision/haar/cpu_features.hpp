#pragma once
// Which vector paths the vision code may take. The AVX2 paths (the
// cascade's lockstep windows, the integral tables, the colour planes) run
// where the processor has AVX2, unless the environment variable
// PERCEPT_NO_AVX2 is set (to any value): then the plain paths run, which
// give the same results, so the two can be compared on one machine (the
// unit tests run the vision tests both ways).

namespace percept::vision {

bool avx2_enabled();  // read once, on first use

}  // namespace percept::vision
