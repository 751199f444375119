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

// --- the batched forms (<model>_batch4.cpp): four instances, one per lane ------------------------

/// Four doubles of a caller's instance-minor array (8-byte aligned): read as a v4d, written from one.
struct v4du {
  double d[4];
  operator v4d() const noexcept {
    v4d r;
    __builtin_memcpy(&r, d, sizeof r);
    return r;
  }
  v4du& operator=(v4d v) noexcept {
    __builtin_memcpy(d, &v, sizeof v);
    return *this;
  }
};
static_assert(sizeof(v4du) == 4 * sizeof(double));

/// An instance-minor array of doubles as groups of four.
inline const v4du* lanes_of(const double* a) noexcept { return reinterpret_cast<const v4du*>(a); }
inline v4du* lanes_of(double* a) noexcept { return reinterpret_cast<v4du*>(a); }

/// A double in all four lanes.
inline v4d bc(double x) noexcept { return v4d{x, x, x, x}; }
inline v4d bc(v4d x) noexcept { return x; }

/// A lane group's value for four instances: v[g] holds group lane g of instances 0..3.
struct v4x4 {
  v4d v[4];
  v4x4() = default;
  /// The group lanes a..d, each a double (the same for every instance) or a v4d.
  template <class A, class B, class C, class D>
  v4x4(A a, B b, C c, D d) noexcept : v{bc(a), bc(b), bc(c), bc(d)} {}
  /// The group lanes of results computed lane by lane.
  static v4x4 of(v4d a, v4d b, v4d c, v4d d) noexcept {
    v4x4 r;
    r.v[0] = a;
    r.v[1] = b;
    r.v[2] = c;
    r.v[3] = d;
    return r;
  }
  /// Group lane g of the four instances.
  v4d operator[](int g) const noexcept { return v[g]; }
};

inline v4x4 operator-(const v4x4& a) noexcept { return v4x4::of(-a.v[0], -a.v[1], -a.v[2], -a.v[3]); }
inline v4x4 operator+(const v4x4& a, const v4x4& b) noexcept { return v4x4::of(a.v[0] + b.v[0], a.v[1] + b.v[1], a.v[2] + b.v[2], a.v[3] + b.v[3]); }
inline v4x4 operator+(const v4x4& a, v4d b) noexcept { return v4x4::of(a.v[0] + b, a.v[1] + b, a.v[2] + b, a.v[3] + b); }
inline v4x4 operator+(v4d a, const v4x4& b) noexcept { return v4x4::of(a + b.v[0], a + b.v[1], a + b.v[2], a + b.v[3]); }
inline v4x4 operator+(const v4x4& a, double b) noexcept { return v4x4::of(a.v[0] + b, a.v[1] + b, a.v[2] + b, a.v[3] + b); }
inline v4x4 operator+(double a, const v4x4& b) noexcept { return v4x4::of(a + b.v[0], a + b.v[1], a + b.v[2], a + b.v[3]); }
inline v4x4 operator-(const v4x4& a, const v4x4& b) noexcept { return v4x4::of(a.v[0] - b.v[0], a.v[1] - b.v[1], a.v[2] - b.v[2], a.v[3] - b.v[3]); }
inline v4x4 operator-(const v4x4& a, v4d b) noexcept { return v4x4::of(a.v[0] - b, a.v[1] - b, a.v[2] - b, a.v[3] - b); }
inline v4x4 operator-(v4d a, const v4x4& b) noexcept { return v4x4::of(a - b.v[0], a - b.v[1], a - b.v[2], a - b.v[3]); }
inline v4x4 operator-(const v4x4& a, double b) noexcept { return v4x4::of(a.v[0] - b, a.v[1] - b, a.v[2] - b, a.v[3] - b); }
inline v4x4 operator-(double a, const v4x4& b) noexcept { return v4x4::of(a - b.v[0], a - b.v[1], a - b.v[2], a - b.v[3]); }
inline v4x4 operator*(const v4x4& a, const v4x4& b) noexcept { return v4x4::of(a.v[0] * b.v[0], a.v[1] * b.v[1], a.v[2] * b.v[2], a.v[3] * b.v[3]); }
inline v4x4 operator*(const v4x4& a, v4d b) noexcept { return v4x4::of(a.v[0] * b, a.v[1] * b, a.v[2] * b, a.v[3] * b); }
inline v4x4 operator*(v4d a, const v4x4& b) noexcept { return v4x4::of(a * b.v[0], a * b.v[1], a * b.v[2], a * b.v[3]); }
inline v4x4 operator*(const v4x4& a, double b) noexcept { return v4x4::of(a.v[0] * b, a.v[1] * b, a.v[2] * b, a.v[3] * b); }
inline v4x4 operator*(double a, const v4x4& b) noexcept { return v4x4::of(a * b.v[0], a * b.v[1], a * b.v[2], a * b.v[3]); }
inline v4x4 operator/(const v4x4& a, const v4x4& b) noexcept { return v4x4::of(a.v[0] / b.v[0], a.v[1] / b.v[1], a.v[2] / b.v[2], a.v[3] / b.v[3]); }
inline v4x4 operator/(const v4x4& a, v4d b) noexcept { return v4x4::of(a.v[0] / b, a.v[1] / b, a.v[2] / b, a.v[3] / b); }
inline v4x4 operator/(v4d a, const v4x4& b) noexcept { return v4x4::of(a / b.v[0], a / b.v[1], a / b.v[2], a / b.v[3]); }
inline v4x4 operator/(const v4x4& a, double b) noexcept { return v4x4::of(a.v[0] / b, a.v[1] / b, a.v[2] / b, a.v[3] / b); }
inline v4x4 operator/(double a, const v4x4& b) noexcept { return v4x4::of(a / b.v[0], a / b.v[1], a / b.v[2], a / b.v[3]); }

inline v4x4 v4_sqrt(const v4x4& x) noexcept {
  return v4x4::of(v4_sqrt(x.v[0]), v4_sqrt(x.v[1]), v4_sqrt(x.v[2]), v4_sqrt(x.v[3]));
}
inline v4x4 v4_exp(const v4x4& x) noexcept {
  return v4x4::of(v4_exp(x.v[0]), v4_exp(x.v[1]), v4_exp(x.v[2]), v4_exp(x.v[3]));
}

/// std::max and std::min lane by lane (a < b ? b : a and b < a ? b : a), a double in every lane.
inline v4d max(v4d a, v4d b) noexcept { return a < b ? b : a; }
inline v4d max(double a, v4d b) noexcept { return max(bc(a), b); }
inline v4d max(v4d a, double b) noexcept { return max(a, bc(b)); }
inline v4d min(v4d a, v4d b) noexcept { return b < a ? b : a; }
inline v4d min(double a, v4d b) noexcept { return min(bc(a), b); }
inline v4d min(v4d a, double b) noexcept { return min(a, bc(b)); }
/// Correctly rounded, as std::sqrt.
inline v4d sqrt(v4d x) noexcept { return v4_sqrt(x); }
/// std::asinh on each lane (the scalar forms call std::asinh).
inline v4d asinh(v4d x) noexcept { return v4d{std::asinh(x[0]), std::asinh(x[1]), std::asinh(x[2]), std::asinh(x[3])}; }
/// std::atan on each lane (the scalar forms call std::atan).
inline v4d atan(v4d x) noexcept { return v4d{std::atan(x[0]), std::atan(x[1]), std::atan(x[2]), std::atan(x[3])}; }
/// std::sin on each lane (the scalar forms call std::sin).
inline v4d sin(v4d x) noexcept { return v4d{std::sin(x[0]), std::sin(x[1]), std::sin(x[2]), std::sin(x[3])}; }
/// std::cos on each lane (the scalar forms call std::cos).
inline v4d cos(v4d x) noexcept { return v4d{std::cos(x[0]), std::cos(x[1]), std::cos(x[2]), std::cos(x[3])}; }
/// std::exp on each lane (the scalar forms call std::exp).
inline v4d exp(v4d x) noexcept { return v4d{std::exp(x[0]), std::exp(x[1]), std::exp(x[2]), std::exp(x[3])}; }

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for N values of four instances each: what sin_cos<N> on
/// doubles (vmsim_model.h) computes for each instance, libmvec's four lanes or std::sin and std::cos.
template <int N>
inline void sin_cos(const v4d* x, v4d* s, v4d* c) noexcept {
  for (int i = 0; i < N; ++i) {
#if defined(VMSIM_LIBMVEC) && defined(__AVX2__)
    s[i] = _ZGVdN4v_sin(x[i]);
    c[i] = _ZGVdN4v_cos(x[i]);
#else
    s[i] = v4d{std::sin(x[i][0]), std::sin(x[i][1]), std::sin(x[i][2]), std::sin(x[i][3])};
    c[i] = v4d{std::cos(x[i][0]), std::cos(x[i][1]), std::cos(x[i][2]), std::cos(x[i][3])};
#endif
  }
}

}  // namespace vmsim::gen::detail
