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
#if defined(VMSIM_LIBMVEC) && defined(__AVX2__)
// glibc's libmvec, x86_64 vector ABI: four doubles in a ymm register (AVX2).
extern "C" __m256d _ZGVdN4v_exp(__m256d) noexcept;
#endif

// Without AVX, GCC notes that a 32-byte vector is passed differently than with it. The vectors
// never cross an ABI boundary (inline helpers, locals of the model's functions), so the note is
// off for the rest of the translation unit: a generated model's .cpp, this header's only includer.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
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

/// Lane-wise e^x: glibc's libmvec with VMSIM_LIBMVEC on AVX2 (at most 4 ulp), else std::exp.
inline v4d v4_exp(v4d x) noexcept {
#if defined(VMSIM_LIBMVEC) && defined(__AVX2__)
  return _ZGVdN4v_exp(x);
#else
  return v4d{std::exp(x[0]), std::exp(x[1]), std::exp(x[2]), std::exp(x[3])};
#endif
}

}  // namespace vmsim::gen::detail
