// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------
#pragma once

// Four doubles as one value, for the lane groups of the generated model code (the four wheels
// ...): included by the models' .cpp files only, which are built with the models' flags.

#include <cmath>

#if defined(__AVX__)
#include <immintrin.h>
#endif

namespace vmsim::gen::detail {

/// Four lanes of doubles (GCC and Clang vector extension): + - * / act lane by lane, and a
/// double in an expression stands for four copies of itself.
typedef double v4d __attribute__((vector_size(32)));

/// Lane-wise square root: one vector instruction with AVX.
inline v4d v4_sqrt(v4d x) noexcept {
#if defined(__AVX__)
  return _mm256_sqrt_pd(x);
#else
  return v4d{std::sqrt(x[0]), std::sqrt(x[1]), std::sqrt(x[2]), std::sqrt(x[3])};
#endif
}

}  // namespace vmsim::gen::detail
