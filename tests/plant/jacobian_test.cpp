// The generated Jacobians (ModelInfo::jacobian: d dx / d x, d dx / d u, d y / d x and d y / d u)
// against Richardson-extrapolated central differences of the generated derivatives and outputs, for
// 200 random states, inputs and parameter sets per continuous model. An entry agrees when its error,
// times a typical change of its variable, is within 1e-6 of the largest such contribution to its row
// (a relative error of the row's sensitivity: an entry that cannot change its row measurably is not
// held to digits the differences cannot resolve), and the structurally zero entries are zero in the
// differences too. The few entries whose differences are limited by the function's own rounding
// are counted and held to their spread (below).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "all_models.h"
#include "random_point.h"

namespace {

using vmsim::gen::ModelInfo;

using Point = vmsim::test::RandomPoint;
using vmsim::test::random_point;

/// The derivatives, then the outputs, at the point.
void evaluate(const ModelInfo& info, const Point& pt, double* f) {
  info.derivatives(0.0, pt.x.data(), pt.u.data(), pt.p.data(), f);
  info.outputs_fn(0.0, pt.x.data(), pt.u.data(), pt.p.data(), f + info.num_states);
}

/// d (dx, y) / d v_c by central differences with steps h and h/2, extrapolated (error O(h^4)).
std::vector<double> richardson(const ModelInfo& info, Point pt, bool input, int c, double h) {
  const auto rows = static_cast<std::size_t>(info.num_states + info.num_outputs);
  std::vector<double> fp(rows), fm(rows), d1(rows), d2(rows);
  double& v = input ? pt.u[static_cast<std::size_t>(c)] : pt.x[static_cast<std::size_t>(c)];
  const double v0 = v;
  for (int pass = 0; pass < 2; ++pass) {
    const double step = pass == 0 ? h : 0.5 * h;
    v = v0 + step;
    evaluate(info, pt, fp.data());
    v = v0 - step;
    evaluate(info, pt, fm.data());
    v = v0;
    for (std::size_t r = 0; r < rows; ++r) (pass == 0 ? d1 : d2)[r] = (fp[r] - fm[r]) / (2.0 * step);
  }
  for (std::size_t r = 0; r < rows; ++r) d1[r] = (4.0 * d2[r] - d1[r]) / 3.0;
  return d1;
}

class Jacobian : public ::testing::TestWithParam<int> {};

TEST_P(Jacobian, AgreesWithFiniteDifferencesOn200RandomStates) {
  const ModelInfo& info = vmsim::gen::model_info(GetParam());
  if (info.kind != vmsim::gen::ModelKind::kContinuous) {
    EXPECT_EQ(info.jacobian, nullptr) << info.name << ": a discrete model has no Jacobian";
    return;
  }
  ASSERT_NE(info.jacobian, nullptr) << info.name;
  const int n = info.num_states, nu = info.num_inputs, ny = info.num_outputs;
  const int rows = n + ny;  // the derivatives, then the outputs
  std::mt19937_64 rng(20261221);
  std::vector<double> jx(static_cast<std::size_t>(n * n)), ju(static_cast<std::size_t>(n * nu));
  std::vector<double> jyx(static_cast<std::size_t>(ny * n)), jyu(static_cast<std::size_t>(ny * nu));
  // the outputs' Jacobians are optional: asking for them leaves the derivatives' unchanged
  std::vector<double> jx_alone(jx.size()), ju_alone(ju.size());
  int bad = 0, checked = 0, rounding_limited = 0;
  std::string limited_report;
  double worst = 0.0;
  std::string report;
  for (int trial = 0; trial < 200; ++trial) {
    const Point pt = random_point(info, rng);
    info.jacobian(0.0, pt.x.data(), pt.u.data(), pt.p.data(), jx_alone.data(), ju_alone.data(), nullptr,
                  nullptr);
    info.jacobian(0.0, pt.x.data(), pt.u.data(), pt.p.data(), jx.data(), ju.data(), jyx.data(), jyu.data());
    ASSERT_EQ(jx, jx_alone) << info.name;
    ASSERT_EQ(ju, ju_alone) << info.name;
    // entry (r, c) of the stacked Jacobian: derivative rows, then output rows
    auto entry = [&](int r, int c) {
      const bool in = c >= n;
      const auto rr = static_cast<std::size_t>(r < n ? r : r - n);
      const auto cc = static_cast<std::size_t>(in ? c - n : c);
      if (r < n)
        return in ? ju[rr * static_cast<std::size_t>(nu) + cc] : jx[rr * static_cast<std::size_t>(n) + cc];
      return in ? jyu[rr * static_cast<std::size_t>(nu) + cc] : jyx[rr * static_cast<std::size_t>(n) + cc];
    };
    // columns: the states, then the inputs; scaled entries J_rc * s_c. Each entry is compared with
    // the differences of five step sizes and held to the closest: large steps lose the digits of
    // sharp smoothings (the slip denominator's smooth max), small ones those of rounding.
    constexpr int kSteps = 5;
    constexpr double kRel[kSteps] = {1e-3, 1e-4, 1e-5, 1e-6, 1e-7};
    const int cols = n + nu;
    const auto entries = static_cast<std::size_t>(rows * cols);
    std::vector<double> an(entries), scale(static_cast<std::size_t>(rows), 0.0);
    std::vector<double> d(entries * kSteps);  // d[k * kSteps + j]: the differences at step j, scaled
    for (int c = 0; c < cols; ++c) {
      const bool input = c >= n;
      const double s = input ? pt.su[static_cast<std::size_t>(c - n)] : pt.sx[static_cast<std::size_t>(c)];
      for (int r = 0; r < rows; ++r) {
        const auto k = static_cast<std::size_t>(r * cols + c);
        an[k] = entry(r, c) * s;
        scale[static_cast<std::size_t>(r)] = std::max(scale[static_cast<std::size_t>(r)], std::abs(an[k]));
      }
      for (int j = 0; j < kSteps; ++j) {
        const auto dj = richardson(info, pt, input, input ? c - n : c, kRel[j] * s);
        for (int r = 0; r < rows; ++r)
          d[static_cast<std::size_t>(r * cols + c) * kSteps + static_cast<std::size_t>(j)] =
              dj[static_cast<std::size_t>(r)] * s;
      }
    }
    for (int r = 0; r < rows; ++r) {
      for (int c = 0; c < cols; ++c) {
        const auto k = static_cast<std::size_t>(r * cols + c);
        const double tol = 1e-6 * scale[static_cast<std::size_t>(r)];
        double err = 1e300, fd = 0.0, beyond_spread = 1e300;
        for (int j = 0; j < kSteps; ++j) {
          const double dj = d[k * kSteps + static_cast<std::size_t>(j)];
          if (std::abs(an[k] - dj) < err) err = std::abs(an[k] - dj), fd = dj;
          if (j + 1 < kSteps)
            beyond_spread =
                std::min(beyond_spread, std::abs(an[k] - dj) -
                                            std::abs(dj - d[k * kSteps + static_cast<std::size_t>(j) + 1]));
        }
        const double rel = err / std::max(scale[static_cast<std::size_t>(r)], 1e-300);
        ++checked;
        // Where the differences are limited by the rounding of the function itself (a smoothed
        // relief valve far below its pressure: f = (a + sqrt(a^2 + e^2)) / 2 cancels), two
        // neighbouring steps disagree by more than the tolerance: the entry then agrees when it is
        // within that disagreement of one of them. Counted, and held to be rare.
        const bool noise_limited = !(err <= tol) && beyond_spread <= tol;
        const char* row_name = r < n ? info.states[r].name : info.outputs[r - n].name;
        const char* col_name = c < n ? info.states[c].name : info.inputs[c - n].name;
        if (noise_limited && ++rounding_limited <= 3) {
          char line[320];
          std::snprintf(line, sizeof line, "  state %d: d (%s %s) / d %s: %.3g of the row from the nearest\n",
                        trial, r < n ? "derivative of" : "output", row_name, col_name, rel);
          limited_report += line;
        }
        if (!noise_limited) worst = std::max(worst, std::isfinite(rel) ? rel : 1e300);
        if (!(err <= tol) && !noise_limited) {
          if (++bad <= 5) {
            char line[320];
            const double sc =
                c < n ? pt.sx[static_cast<std::size_t>(c)] : pt.su[static_cast<std::size_t>(c - n)];
            std::snprintf(
                line, sizeof line,
                "  state %d: d (%s %s) / d %s: generated %.9g, differences %.9g (%.2g of the row)\n", trial,
                r < n ? "derivative of" : "output", row_name, col_name, an[k] / sc, fd / sc, rel);
            report += line;
          }
        }
      }
    }
  }
  EXPECT_LE(rounding_limited, checked / 10000)
      << info.name << ": " << rounding_limited << " entries only within the differences' own spread:\n"
      << limited_report;
  if (rounding_limited > 0)
    std::printf("%s: %d entries agree only within the spread of the differences (rounding-limited), e.g.\n%s",
                info.name, rounding_limited, limited_report.c_str());
  EXPECT_EQ(bad, 0) << info.name << ": " << bad << " of " << checked << " entries differ (worst " << worst
                    << "):\n"
                    << report;
  std::printf(
      "%s: %d entries of d dx/dx, d dx/du, d y/dx and d y/du at 200 states agree; worst %.3g of the "
      "row's scale (rounding-limited ones aside)\n",
      info.name, checked, worst);
}

// ModelInfo::jacobian_pattern (what the FMUs declare as dependencies) is where the Jacobian writes:
// well-formed compressed rows, and at 50 random points every entry outside it exactly zero (the
// arrays filled with NaN before each call).
TEST_P(Jacobian, PatternIsWhereItWrites) {
  const ModelInfo& info = vmsim::gen::model_info(GetParam());
  if (info.kind != vmsim::gen::ModelKind::kContinuous) {
    EXPECT_EQ(info.jacobian_pattern, nullptr) << info.name;
    return;
  }
  ASSERT_NE(info.jacobian_pattern, nullptr) << info.name;
  const vmsim::gen::JacobianPattern& pat = *info.jacobian_pattern;
  const int n = info.num_states, nu = info.num_inputs, ny = info.num_outputs, cols = n + nu;
  // in[r * cols + c]: (r, c) in the pattern, derivative rows then output rows
  std::vector<char> in(static_cast<std::size_t>((n + ny) * cols), 0);
  int entries = 0;
  for (int block = 0; block < 2; ++block) {
    const int* begin = block == 0 ? pat.dx_begin : pat.y_begin;
    const int* columns = block == 0 ? pat.dx_columns : pat.y_columns;
    const int rows = block == 0 ? n : ny;
    ASSERT_EQ(begin[0], 0) << info.name;
    for (int r = 0; r < rows; ++r) {
      ASSERT_LE(begin[r], begin[r + 1]) << info.name << " row " << r;
      for (int k = begin[r]; k < begin[r + 1]; ++k) {
        ASSERT_GE(columns[k], 0) << info.name;
        ASSERT_LT(columns[k], cols) << info.name;
        if (k > begin[r]) {
          ASSERT_LT(columns[k - 1], columns[k]) << info.name << ": row " << r << " not ascending";
        }
        in[static_cast<std::size_t>((block * n + r) * cols + columns[k])] = 1;
        ++entries;
      }
    }
  }
  std::mt19937_64 rng(20261222);
  const double nan = std::nan("");
  std::vector<double> jx(static_cast<std::size_t>(n * n)), ju(static_cast<std::size_t>(n * nu));
  std::vector<double> jyx(static_cast<std::size_t>(ny * n)), jyu(static_cast<std::size_t>(ny * nu));
  int outside = 0, never = entries;
  std::vector<char> seen(in.size(), 0);
  for (int trial = 0; trial < 50; ++trial) {
    const Point pt = random_point(info, rng);
    for (auto* v : {&jx, &ju, &jyx, &jyu}) std::fill(v->begin(), v->end(), nan);
    info.jacobian(0.0, pt.x.data(), pt.u.data(), pt.p.data(), jx.data(), ju.data(), jyx.data(), jyu.data());
    for (int r = 0; r < n + ny; ++r) {
      for (int c = 0; c < cols; ++c) {
        const bool y = r >= n, input = c >= n;
        const auto rr = static_cast<std::size_t>(y ? r - n : r),
                   cc = static_cast<std::size_t>(input ? c - n : c);
        const auto& a = y ? (input ? jyu : jyx) : (input ? ju : jx);
        const double v = a[rr * static_cast<std::size_t>(input ? nu : n) + cc];
        const auto k = static_cast<std::size_t>(r * cols + c);
        if (!in[k] && v != 0.0) {
          if (++outside <= 5)
            ADD_FAILURE() << info.name << ": entry (" << r << ", " << c << ") = " << v
                          << " outside the pattern";
        } else if (in[k] && v != 0.0 && !seen[k]) {
          seen[k] = 1;
          --never;
        }
      }
    }
  }
  EXPECT_EQ(outside, 0) << info.name;
  std::printf("%s: the pattern holds %d entries (of %d); %d of them were zero at all 50 points\n", info.name,
              entries, (n + ny) * cols, never);
}

INSTANTIATE_TEST_SUITE_P(Models, Jacobian, ::testing::Range(0, vmsim::gen::kNumModels),
                         [](const ::testing::TestParamInfo<int>& p) {
                           return std::string(vmsim::gen::model_info(p.param).name);
                         });

}  // namespace
