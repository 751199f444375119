// ------------------------------------------------------------------------------------------------
// GENERATED FILE: do NOT modify by hand.
// Generator: vmsimgen 0.1.0 (codegen_in/generate.py)
// Regenerate with: cmake --build <build dir> --target regenerate  (see codegen_in/README.md)
// ------------------------------------------------------------------------------------------------
#pragma once

#include <cmath>
#include <limits>

#if defined(VMSIM_LIBMVEC) && defined(__AVX2__)
#include <immintrin.h>
// glibc's libmvec, x86_64 vector ABI: four doubles in a ymm register (AVX2).
extern "C" __m256d _ZGVdN4v_sin(__m256d) noexcept;
extern "C" __m256d _ZGVdN4v_cos(__m256d) noexcept;
#endif

/// Interface shared by every generated model: signal tables and raw entry points.
namespace vmsim::gen {

/// Name (with its unit as a suffix), unit and description of a state, input or output.
struct SignalInfo {
  const char* name;
  const char* unit;
  const char* description;
};

/// An unbounded end of a parameter's range.
inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// A tunable parameter: SignalInfo plus where its default value comes from ([S], [D], [A], [R] ...)
/// and the values it may take: min_value..max_value, each end excluded when its flag says so
/// (infinite ends are excluded). The default lies in the range.
struct ParamInfo {
  const char* name;
  const char* unit;
  const char* description;
  const char* source;
  double default_value;
  double min_value;    ///< [unit] lower end of the range, -kInfinity when unbounded
  double max_value;    ///< [unit] upper end of the range, kInfinity when unbounded
  bool min_exclusive;  ///< true: min_value itself is outside the range
  bool max_exclusive;  ///< true: max_value itself is outside the range

  /// True when v lies in the range (never for NaN).
  constexpr bool admits(double v) const noexcept {
    return (min_exclusive ? v > min_value : v >= min_value) && (max_exclusive ? v < max_value : v <= max_value);
  }
};

using InitialStatesFn = void (*)(const double* p, double* x) noexcept;
using DerivativesFn = void (*)(double t, const double* x, const double* u, const double* p, double* dx) noexcept;
using OutputsFn = void (*)(double t, const double* x, const double* u, const double* p, double* y) noexcept;
using UpdateFn = void (*)(double t, const double* x, const double* u, const double* p, double* x_next) noexcept;
using DerivedFn = void (*)(double* p) noexcept;
using OutputsDxFn = void (*)(double t, const double* x, const double* u, const double* p, const double* dx,
                             double* y) noexcept;
using StepFn = void (*)(double t, double* x, const double* u, const double* p, double* y) noexcept;
using JacobianFn = void (*)(double t, const double* x, const double* u, const double* p, double* jx,
                            double* ju, double* jyx, double* jyu) noexcept;

/// The structurally non-zero entries of a continuous model's Jacobians (the entries its JacobianFn
/// writes; all others are zero at every point), in compressed rows. Column c < num_states is state
/// c, column num_states + k is input k. Row r of d dx / d(x, u) has the columns
/// dx_columns[dx_begin[r]] .. dx_columns[dx_begin[r + 1] - 1], ascending; likewise row o of
/// d y / d(x, u) with y_begin and y_columns.
struct JacobianPattern {
  const int* dx_begin;  ///< num_states + 1 offsets into dx_columns
  const int* dx_columns;
  const int* y_begin;   ///< num_outputs + 1 offsets into y_columns
  const int* y_columns;
  bool time_dependent;  ///< some derivative or output reads the time t
};

/// Continuous models have derivatives (integrated by the runtime or their baked-in step);
/// discrete models have an update at their sample time (baked_step_s).
enum class ModelKind { kContinuous, kDiscrete };

/// Everything the runtime needs to wrap a generated model without knowing its C++ types.
struct ModelInfo {
  const char* name;
  const char* description;
  const char* sources;       ///< model sources in codegen_in/
  const char* generator;     ///< generator name and version
  const char* baked_solver;  ///< solver of the model's own step() ("ode4" ...)
  double baked_step_s;       ///< [s] fixed step of the model's own step()
  int num_states;
  int num_inputs;
  int num_outputs;
  int num_params;
  const SignalInfo* states;
  const SignalInfo* inputs;
  const SignalInfo* outputs;
  const ParamInfo* params;
  const double* default_inputs;
  InitialStatesFn initial_states;
  DerivativesFn derivatives;  ///< nullptr for discrete models
  OutputsFn outputs_fn;
  ModelKind kind;
  UpdateFn update;  ///< nullptr for continuous models
  /// Length of every parameter array p: num_params tunable values, then derived values that
  /// update_derived(p) computes from them. Call it after changing a parameter, before using p.
  int num_param_slots;
  DerivedFn update_derived;
  /// Continuous models: outputs from derivatives dx already evaluated at (t, x, u), e.g. the first
  /// Runge-Kutta stage of the next step (nullptr for discrete models).
  OutputsDxFn outputs_dx;
  /// Continuous models: one base step of baked_step_s with the baked-in solver, the model's own
  /// step() on arrays. Writes the outputs at (t, x) into y (unless y is nullptr) from the first
  /// stage's derivatives, then advances x in place to t + baked_step_s with u held; non-finite
  /// states stay in x for the caller to diagnose (nullptr for discrete models).
  StepFn step_raw;
  /// Continuous models: the batched forms of derivatives, outputs_fn, outputs_dx and step_raw, four
  /// instances at once with instance-minor arrays (a4[4 * i + k]: element i of instance k), each
  /// instance's results equal to the scalar forms' (nullptr for discrete models).
  DerivativesFn derivatives_batch4;
  OutputsFn outputs_batch4;
  OutputsDxFn outputs_dx_batch4;
  StepFn step_batch4;
  /// Continuous models: the Jacobians of the derivatives at (t, x, u), generated as sparse
  /// straight-line code: jx[r * num_states + c] = d dx_r / d x_c and ju[r * num_inputs + k] =
  /// d dx_r / d u_k; unless jyx is null, the outputs' too: jyx[o * num_states + c] = d y_o / d x_c
  /// and jyu[o * num_inputs + k] = d y_o / d u_k. Zero where structurally zero (nullptr for
  /// discrete models).
  JacobianFn jacobian;
  /// Continuous models: where jacobian writes, the dependencies of each derivative and output on
  /// the states and inputs (nullptr for discrete models).
  const JacobianPattern* jacobian_pattern;
};

namespace detail {

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for N values (N a multiple of 4, x 32-byte aligned).
/// With VMSIM_LIBMVEC defined on an AVX2 target, glibc's vector math library (libmvec, link with
/// -lmvec; at most 4 ulp) computes four lanes per call; otherwise std::sin and std::cos.
template <int N>
inline void sin_cos(const double* x, double* s, double* c) noexcept {
  static_assert(N % 4 == 0, "sin_cos works on groups of four");
#if defined(VMSIM_LIBMVEC) && defined(__AVX2__)
  for (int i = 0; i < N; i += 4) {
    const __m256d v = _mm256_load_pd(x + i);
    _mm256_store_pd(s + i, _ZGVdN4v_sin(v));
    _mm256_store_pd(c + i, _ZGVdN4v_cos(v));
  }
#else
  for (int i = 0; i < N; ++i) {
    s[i] = std::sin(x[i]);
    c[i] = std::cos(x[i]);
  }
#endif
}

}  // namespace detail
}  // namespace vmsim::gen
