// The generated models' batched forms (four instances, one per vector lane) against their scalar
// forms: for 200 random states, inputs and parameter sets per model, every derivative, output and
// baked step of each instance equals the scalar result bit for bit; a broken instance leaves the
// others untouched.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "all_models.h"
#include "random_point.h"

namespace {

using vmsim::gen::ModelInfo;

/// Four instances of model `info` near its initial state, each with its own parameters, inputs and
/// state, in the batched forms' instance-minor layout.
struct Batch {
  int n, nu, np, ny;
  std::vector<double> x4, u4, p4;
  Batch(const ModelInfo& info, std::mt19937_64& rng)
      : n(info.num_states), nu(info.num_inputs), np(info.num_param_slots), ny(info.num_outputs) {
    x4.resize(4 * static_cast<std::size_t>(n));
    u4.resize(4 * static_cast<std::size_t>(nu));
    p4.resize(4 * static_cast<std::size_t>(np));
    for (int k = 0; k < 4; ++k) {
      const vmsim::test::RandomPoint pt = vmsim::test::random_point(info, rng);
      const auto lane_k = [k](std::vector<double>& a4, const std::vector<double>& a) {
        for (std::size_t i = 0; i < a.size(); ++i) a4[4 * i + static_cast<std::size_t>(k)] = a[i];
      };
      lane_k(p4, pt.p);
      lane_k(x4, pt.x);
      lane_k(u4, pt.u);
    }
  }
  /// Instance k's elements of an instance-minor array.
  static std::vector<double> lane(const std::vector<double>& a4, int k) {
    std::vector<double> a(a4.size() / 4);
    for (std::size_t i = 0; i < a.size(); ++i) a[i] = a4[4 * i + static_cast<std::size_t>(k)];
    return a;
  }
};

/// Mismatches between instance k of `batched` and `scalar`, bit for bit; the first few described.
int compare(const char* what, const std::vector<double>& batched, int k, const std::vector<double>& scalar,
            const vmsim::gen::SignalInfo* names, std::string& report) {
  int bad = 0;
  for (std::size_t i = 0; i < scalar.size(); ++i) {
    const double b = batched[4 * i + static_cast<std::size_t>(k)];
    if (std::bit_cast<std::uint64_t>(b) != std::bit_cast<std::uint64_t>(scalar[i])) {
      if (++bad <= 3) {
        char line[256];
        std::snprintf(line, sizeof line, "%s %s (instance %d): batched %.17g, scalar %.17g\n", what,
                      names[i].name, k, b, scalar[i]);
        report += line;
      }
    }
  }
  return bad;
}

int finite_count(const std::vector<double>& a) {
  int c = 0;
  for (double v : a) c += std::isfinite(v) ? 1 : 0;
  return c;
}

void check_model(const ModelInfo& info) {
  ASSERT_NE(info.derivatives_batch4, nullptr) << info.name;
  std::mt19937_64 rng(20261221);
  const double t = 0.37;
  int mismatches = 0;
  std::string report;
  long finite = 0, values = 0;
  for (int batch = 0; batch < 50; ++batch) {  // 50 batches of four: 200 states
    Batch b(info, rng);
    std::vector<double> dx4(b.x4.size()), y4(4 * static_cast<std::size_t>(b.ny)), ydx4(y4.size());
    std::vector<double> xs4 = b.x4, ys4(y4.size());
    info.derivatives_batch4(t, b.x4.data(), b.u4.data(), b.p4.data(), dx4.data());
    info.outputs_batch4(t, b.x4.data(), b.u4.data(), b.p4.data(), y4.data());
    info.outputs_dx_batch4(t, b.x4.data(), b.u4.data(), b.p4.data(), dx4.data(), ydx4.data());
    info.step_batch4(t, xs4.data(), b.u4.data(), b.p4.data(), ys4.data());
    for (int k = 0; k < 4; ++k) {
      const std::vector<double> x = Batch::lane(b.x4, k), u = Batch::lane(b.u4, k), p = Batch::lane(b.p4, k);
      std::vector<double> dx(x.size()), y(static_cast<std::size_t>(b.ny)), ydx(y.size()), xs = x,
                                                                                          ys(y.size());
      info.derivatives(t, x.data(), u.data(), p.data(), dx.data());
      info.outputs_fn(t, x.data(), u.data(), p.data(), y.data());
      info.outputs_dx(t, x.data(), u.data(), p.data(), dx.data(), ydx.data());
      info.step_raw(t, xs.data(), u.data(), p.data(), ys.data());
      mismatches += compare("derivative of", dx4, k, dx, info.states, report);
      mismatches += compare("output", y4, k, y, info.outputs, report);
      mismatches += compare("output (from dx)", ydx4, k, ydx, info.outputs, report);
      mismatches += compare("stepped state", xs4, k, xs, info.states, report);
      mismatches += compare("output of the step", ys4, k, ys, info.outputs, report);
      finite += finite_count(dx) + finite_count(y) + finite_count(xs);
      values += static_cast<long>(dx.size() + y.size() + xs.size());
    }
  }
  EXPECT_EQ(mismatches, 0) << info.name << ":\n" << report;
  // The states are near the model's operating point: its results are numbers, not NaN everywhere.
  EXPECT_EQ(finite, values) << info.name << ": non-finite scalar results at the random states";
}

// A lane whose states are not finite (a run that blew up) leaves the other three untouched: the
// batched code has no operation across lanes.
void check_lane_independence(const ModelInfo& info) {
  std::mt19937_64 rng(7);
  Batch b(info, rng);
  for (int i = 0; i < b.n; i += 3) {
    b.x4[static_cast<std::size_t>(4 * i + 2)] =
        (i % 2) != 0 ? std::numeric_limits<double>::quiet_NaN() : std::numeric_limits<double>::infinity();
  }
  std::vector<double> xs4 = b.x4, ys4(4 * static_cast<std::size_t>(b.ny)), dx4(b.x4.size());
  info.step_batch4(0.0, xs4.data(), b.u4.data(), b.p4.data(), ys4.data());
  info.derivatives_batch4(0.0, b.x4.data(), b.u4.data(), b.p4.data(), dx4.data());
  std::string report;
  int mismatches = 0;
  for (int k : {0, 1, 3}) {
    const std::vector<double> x = Batch::lane(b.x4, k), u = Batch::lane(b.u4, k), p = Batch::lane(b.p4, k);
    std::vector<double> xs = x, ys(static_cast<std::size_t>(b.ny)), dx(x.size());
    info.step_raw(0.0, xs.data(), u.data(), p.data(), ys.data());
    info.derivatives(0.0, x.data(), u.data(), p.data(), dx.data());
    mismatches += compare("stepped state", xs4, k, xs, info.states, report);
    mismatches += compare("output of the step", ys4, k, ys, info.outputs, report);
    mismatches += compare("derivative of", dx4, k, dx, info.states, report);
    EXPECT_EQ(finite_count(xs), b.n) << info.name << ", instance " << k;
  }
  EXPECT_EQ(mismatches, 0) << info.name << ":\n" << report;
  EXPECT_LT(finite_count(Batch::lane(xs4, 2)), b.n) << info.name << ": the broken instance stays broken";
}

TEST(Batch4, ANonFiniteInstanceLeavesTheOthersIntact) {
  for (int i = 0; i < vmsim::gen::kNumModels; ++i) {
    const ModelInfo& info = vmsim::gen::model_info(i);
    if (info.kind == vmsim::gen::ModelKind::kContinuous) check_lane_independence(info);
  }
}

TEST(Batch4, ContinuousModelsEqualTheirScalarFormsBitForBit) {
  int continuous = 0;
  for (int i = 0; i < vmsim::gen::kNumModels; ++i) {
    const ModelInfo& info = vmsim::gen::model_info(i);
    if (info.kind != vmsim::gen::ModelKind::kContinuous) {
      EXPECT_EQ(info.step_batch4, nullptr) << info.name;
      continue;
    }
    ++continuous;
    SCOPED_TRACE(info.name);
    check_model(info);
  }
  EXPECT_GE(continuous, 2);  // the vehicle and the coupled plant
}

}  // namespace
