// The Embedded Coder adapter on fixtures written in Embedded Coder's form (tests/ert/fixtures):
// the config's checks, the four entry-point shapes, the ode4 mass-spring-damper against its
// analytic solution (fourth order), multi-rate scheduling, sub-stepping and the refused step, and
// several models with the same global names in one process with vmsim's own plant.
#include <gtest/gtest.h>

#include "tests/support/error_of.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "runtime/blocks/builtin.h"
#include "runtime/core/config_node.h"
#include "runtime/ert/ert_config.h"
#include "runtime/ert/ert_model.h"
#include "runtime/ert/ert_task.h"
#include "runtime/ert/kinds.h"
#include "runtime/scenario/simulation.h"

namespace vmsim::ert {
namespace {

namespace fs = std::filesystem;

std::string fixture(const std::string& name) {
  return std::string(VMSIM_ERT_FIXTURES) + "/" + name + ".yaml";
}

std::unique_ptr<ErtModel> load(const std::string& name) {
  return std::make_unique<ErtModel>(load_config(fixture(name)));
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vmsim_ert_test_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string write(const fs::path& p, const std::string& text) {
  std::ofstream(p) << text;
  return p.string();
}

using test::error_of;

// m x'' + c x' + k x = F from rest: m 1 kg, k 100 N/m, c 2 N s/m (the fixture's parameters).
double msd_position_m(double t_s, double force_N) {
  const double k = 100.0, m = 1.0, c = 2.0;
  const double wn = std::sqrt(k / m), zeta = c / (2.0 * std::sqrt(k * m));
  const double wd = wn * std::sqrt(1.0 - zeta * zeta);
  return force_N / k *
         (1.0 - std::exp(-zeta * wn * t_s) *
                    (std::cos(wd * t_s) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t_s)));
}

// Largest position error over 2 s of a 10 N step response, sampled at every major step.
double msd_max_error(const std::string& variant, double h_s) {
  auto m = load(variant);
  const auto& cfg = m->config();
  EXPECT_DOUBLE_EQ(cfg.base_step_s, h_s);
  m->initialize();
  const int in = cfg.inputs.find("msd_force_N"), x = cfg.outputs.find("msd_x_m");
  m->set_input(in, 10.0);
  double worst = 0.0;
  const int n = static_cast<int>(std::lround(2.0 / h_s));
  for (int k = 0; k <= n; ++k) {
    m->output_phase();  // the outputs of the major step at t = k h
    worst = std::max(worst, std::abs(m->output(x) - msd_position_m(k * h_s, 10.0)));
    m->update_phase();
  }
  EXPECT_EQ(m->base_steps(), static_cast<std::uint64_t>(n + 1));
  return worst;
}

TEST(ErtPhysics, MassSpringDamperOde4MatchesTheAnalyticSolutionToFourthOrder) {
  const double e10 = msd_max_error("msd_10ms", 0.01);
  const double e5 = msd_max_error("msd_5ms", 0.005);
  // RK4's global error is O(h^4): halving the step divides it by 16. With omega_n h = 0.1 the
  // error is far below the 0.1 m steady deflection but well above rounding.
  EXPECT_LT(e10, 1e-5) << "ode4 at omega h = 0.1";
  EXPECT_GT(e10, 1e-12) << "an error this small means the test does not see the solver";
  const double ratio = e10 / e5;
  std::printf(
      "ode4 mass-spring-damper, max |x - x_exact| over 2 s: h 10 ms %.3g m, h 5 ms %.3g m, ratio %.2f\n", e10,
      e5, ratio);
  EXPECT_GT(ratio, 13.0) << "e(10 ms) = " << e10 << ", e(5 ms) = " << e5;
  EXPECT_LT(ratio, 19.0) << "e(10 ms) = " << e10 << ", e(5 ms) = " << e5;
}

TEST(ErtPhysics, AccelerationOutputIsConsistentWithTheMajorStep) {
  auto m = load("msd_5ms");
  m->initialize();
  const auto& cfg = m->config();
  m->set_input(0, 10.0);
  for (int k = 0; k < 100; ++k) {
    m->output_phase();
    const double x = m->output(cfg.outputs.find("msd_x_m"));
    const double v = m->output(cfg.outputs.find("msd_v_mps"));
    const double a = m->output(cfg.outputs.find("msd_a_mps2"));
    // read between output and update: no minor-step (stage) values leak into the outputs
    EXPECT_NEAR(a, 10.0 - 2.0 * v - 100.0 * x, 1e-12) << "step " << k;
    m->update_phase();
  }
}

void check_multitasking(const std::string& fixture_name) {
  SCOPED_TRACE(fixture_name);
  auto m = load(fixture_name);
  const auto& cfg = m->config();
  ASSERT_EQ(cfg.rates.size(), 2u);
  EXPECT_EQ(cfg.rates[1].ratio, 10);
  m->initialize();
  m->set_input(0, 2.0);
  const int integral = cfg.outputs.find("mr_integral"), slow = cfg.outputs.find("mr_slow_integral");
  const int hits = cfg.outputs.find("mr_slow_hits"), tick = cfg.outputs.find("mr_slow_tick");
  for (int k = 0; k < 45; ++k) {
    m->output_phase();
    EXPECT_NEAR(m->output(integral), 2.0 * 0.0005 * k, 1e-12);
    // the 5 ms rate ran at base steps 0, 10, 20 ...: its hits so far, and the integral it sampled
    EXPECT_EQ(m->output(hits), k / 10 + 1) << "step " << k;
    EXPECT_NEAR(m->output(slow), 2.0 * 0.0005 * (k / 10 * 10), 1e-12) << "step " << k;
    EXPECT_EQ(m->output(tick), (k / 10) % 2 == 0 ? 1.0 : 0.0) << "boolean output, step " << k;
    m->update_phase();
  }
}

TEST(ErtPhysics, TheCombinedStepLeavesMinorStepValuesInTheOutputs) {
  // The same model and step through its combined step: after msd_step() returns, rtY holds the
  // values of the solver's last stage (x + h f2 at t + h), not of a major step.
  const auto d = temp_dir("combined");
  const std::string f =
      write(d / "c.yaml",
            "name: msd_combined\nlibrary: " + std::string(VMSIM_ERT_FIXTURES) +
                "/libert_msd_5ms.so\nbase_step_s: 0.005\nentry_points: {initialize: msd_initialize, "
                "step: msd_step}\ninputs: {symbol: rtU, fields: [{name: Force, unit: N}]}\noutputs: "
                "{symbol: rtY, fields: [{name: Position, unit: m}, {name: Velocity, unit: m/s}, {name: "
                "Acceleration, unit: m/s^2}]}\n");
  auto m = std::make_unique<ErtModel>(load_config(f));
  m->initialize();
  m->set_input(0, 10.0);
  double worst_t = 0.0, worst_t_plus_h = 0.0;
  for (int k = 0; k < 400; ++k) {
    m->output_phase();
    worst_t = std::max(worst_t, std::abs(m->output(0) - msd_position_m(k * 0.005, 10.0)));
    worst_t_plus_h = std::max(worst_t_plus_h, std::abs(m->output(0) - msd_position_m((k + 1) * 0.005, 10.0)));
    m->update_phase();
  }
  m.reset();  // the library keeps its data in globals: one model at a time
  const double split = msd_max_error("msd_5ms", 0.005);
  std::printf("combined step: max |y - x(t)| %.3g m, |y - x(t + h)| %.3g m; split output/update %.3g m\n",
              worst_t, worst_t_plus_h, split);
  EXPECT_GT(worst_t_plus_h, 20.0 * split) << "the stage value is not the ode4 solution at t + h";
  EXPECT_GT(worst_t, 20.0 * split) << "nor the outputs at t";
}

TEST(ErtEntryPoints, MultitaskingRatesRunAtTheirPeriodsBaseRateFirst) {
  check_multitasking("mr");      // mr_step0(), mr_step1()
  check_multitasking("mr_tid");  // mr_step(int_T tid)
}

TEST(ErtEntryPoints, ReusableCodeRunsTwoIndependentInstances) {
  auto a = load("lag");
  auto b = load("lag");  // the same library: allowed, each instance has its own RT_MODEL
  a->initialize();
  b->initialize();
  a->set_input(0, 1.0);
  b->set_input(0, -3.0);
  for (int k = 0; k < 50; ++k) {
    a->output_phase();
    b->output_phase();
    const double expect = 1.0 - std::pow(0.95, k);  // y[k] = (1 - (1 - Ts/tau)^k) u
    EXPECT_NEAR(a->output(0), expect, 1e-12);
    EXPECT_NEAR(b->output(0), -3.0 * expect, 1e-12);
    a->update_phase();
    b->update_phase();
  }
  a->terminate();  // lag_terminate frees the instance
  EXPECT_FALSE(a->initialized());
}

TEST(ErtEntryPoints, CustomPrototypeGetsScalarsByValueAndReturnsAnOutput) {
  auto m = load("gain");
  const auto& cfg = m->config();
  m->initialize();
  const int u = cfg.inputs.find("gain_u"), mode = cfg.inputs.find("gain_mode");
  const int y = cfg.outputs.find("gain_y"), yd = cfg.outputs.find("gain_y_delayed");
  struct Case {
    double u, mode, y;
  };
  const Case cases[] = {{2.0, 0, 6.0}, {-1.0, 0, -3.0}, {5.0, 0, 10.0}, {2.0, 1, -6.0}, {-7.0, 2, 10.0}};
  double prev = 0.0;
  for (const auto& c : cases) {
    m->set_input(u, c.u);
    m->set_input(mode, c.mode);
    m->output_phase();
    EXPECT_DOUBLE_EQ(m->output(y), c.y) << "u " << c.u << " mode " << c.mode;
    EXPECT_DOUBLE_EQ(m->output(yd), prev);
    prev = c.y;
    m->update_phase();
  }
  m->set_input(mode, 1e12);  // int32 input: saturated, not wrapped
  EXPECT_EQ(m->input(mode), 2147483647.0);
}

TEST(ErtEntryPoints, CppClassThroughTheBridgeRunsTwoObjects) {
  auto a = load("integ");
  auto b = load("integ");
  const auto& cfg = a->config();
  const int u = cfg.inputs.find("integ_u"), reset = cfg.inputs.find("integ_reset");
  const int y = cfg.outputs.find("integ_y"), steps = cfg.outputs.find("integ_steps");
  a->initialize();
  b->initialize();
  a->set_input(u, 1.0);
  b->set_input(u, -2.0);
  for (int k = 0; k < 30; ++k) {
    if (k == 20) a->set_input(reset, 1.0);
    if (k == 21) a->set_input(reset, 0.0);
    a->output_phase();
    b->output_phase();
    // y[k] = Ts k_gain u k = 0.002 u k; a is reset at step 20
    const int ka = k >= 20 ? k - 20 : k;
    EXPECT_NEAR(a->output(y), 0.002 * ka, 1e-12) << "step " << k;
    EXPECT_NEAR(b->output(y), -0.004 * k, 1e-12) << "step " << k;
    EXPECT_EQ(a->output(steps), k) << "uint32 output";
    a->update_phase();
    b->update_phase();
  }
  a->terminate();  // terminate, then the bridge's delete
  b->terminate();
}

TEST(ErtIsolation, ModelsWithTheSameGlobalNamesKeepTheirOwn) {
  auto msd = load("msd_5ms");
  auto mr = load("mr");
  // both libraries export rtU and rtY (Embedded Coder's default names): two distinct objects
  ASSERT_NE(msd->symbol("rtU"), nullptr);
  ASSERT_NE(mr->symbol("rtU"), nullptr);
  EXPECT_NE(msd->symbol("rtU"), mr->symbol("rtU"));
  EXPECT_NE(msd->symbol("rtY"), mr->symbol("rtY"));
  // their shared utilities (rt_nonfinite, rt_ertODEUpdateContinuousStates) are hidden
  EXPECT_EQ(msd->symbol("rtInf"), nullptr);
  EXPECT_EQ(mr->symbol("rt_InitInfAndNaN"), nullptr);
  EXPECT_EQ(msd->symbol("rt_ertODEUpdateContinuousStates"), nullptr);
  msd->initialize();
  mr->initialize();
  msd->set_input(0, 10.0);
  mr->set_input(0, 4.0);
  for (int k = 0; k < 200; ++k) {
    msd->output_phase();
    mr->output_phase();
    EXPECT_NEAR(msd->output(0), msd_position_m(k * 0.005, 10.0), 1e-6);
    EXPECT_NEAR(mr->output(0), 4.0 * 0.0005 * k, 1e-12);
    msd->update_phase();
    mr->update_phase();
  }
}

TEST(ErtIsolation, AModelWithGlobalsLoadsOncePerProcess) {
  auto a = load("mr");
  const std::string e = error_of([] { load("mr"); });
  EXPECT_NE(e.find("already loaded by model 'mr'"), std::string::npos) << e;
  EXPECT_NE(e.find("globals"), std::string::npos) << e;
}

TEST(ErtConfig, ErrorsNameFileLineAndKey) {
  const auto d = temp_dir("config");
  const std::string lib = std::string(VMSIM_ERT_FIXTURES) + "/libert_msd.so";
  const std::string good_head = "name: m\nlibrary: " + lib + "\nbase_step_s: 0.001\n";
  auto err = [&](const std::string& body) {
    const std::string f = write(d / "m.yaml", good_head + body);
    return error_of([&] { ErtModel m(load_config(f)); });
  };
  std::string e = err("entry_points: {initialize: msd_initialize, step: msd_output, update: msd_update}\n");
  EXPECT_NE(e.find("m.yaml:4:"), std::string::npos) << e;
  EXPECT_NE(e.find("exactly one of"), std::string::npos) << e;
  e =
      err("entry_points: {initialize: msd_initialize, step: msd_output}\noutputs: {symbol: rtY, fields: "
          "[{name: Position, unit: m, typo: 1}]}\n");
  EXPECT_NE(e.find("m.yaml:5:"), std::string::npos) << e;
  EXPECT_NE(e.find("typo"), std::string::npos) << e;
  e =
      err("entry_points: {initialize: msd_initialize, step: msd_output}\noutputs: {symbol: rtY, fields: "
          "[{name: Position, unit: m, type: float}]}\n");
  EXPECT_NE(e.find("float"), std::string::npos) << e;
  e = err("entry_points: {initialize: msd_initialize, step: {symbol: msd_output, args: [in.Nope]}}\n");
  EXPECT_NE(e.find("no field 'Nope'"), std::string::npos) << e;
  e = err("entry_points: {initialize: msd_initialize, step: {symbol: msd_output, args: [instance]}}\n");
  EXPECT_NE(e.find("instance.create"), std::string::npos) << e;
  // loading: a missing function, and a struct whose fields do not add up to the library's object
  e = err("entry_points: {initialize: msd_initialise, step: msd_output}\n");
  EXPECT_NE(e.find("no function 'msd_initialise'"), std::string::npos) << e;
  EXPECT_NE(e.find("m.yaml:4:"), std::string::npos) << e;
  e =
      err("entry_points: {initialize: msd_initialize, step: msd_output}\noutputs: {symbol: rtY, fields: "
          "[{name: Position, unit: m}, {name: Velocity, unit: m/s}]}\n");
  EXPECT_NE(e.find("'rtY' is 24 bytes"), std::string::npos) << e;
  EXPECT_NE(e.find("make 16 bytes"), std::string::npos) << e;
  e =
      err("entry_points: {initialize: msd_initialize, step: msd_output}\noutputs: {symbol: rtY, fields: "
          "[{name: Position, unit: m}, {name: Velocity, unit: m/s}, {name: A, unit: '1', type: int32}]}\n");
  EXPECT_EQ(e, "(no error)") << "natural alignment pads the int32 to the struct's 24 bytes";
  // a size_symbol (the C++ bridge's sizeof) that disagrees with the fields
  e = error_of([&] {
    ErtModel m(
        load_config(write(d / "s.yaml", "name: m\nlibrary: " + std::string(VMSIM_ERT_FIXTURES) +
                                            "/libert_integ.so\nbase_step_s: 0.001\n"
                                            "entry_points: {initialize: integ_new, step: integ_new}\n"
                                            "inputs: {size_symbol: integ_sizeof_ExtU, fields: [{name: u, "
                                            "unit: '1'}]}\n")));
  });
  EXPECT_NE(e.find("integ_sizeof_ExtU says 16 bytes but the fields listed make 8"), std::string::npos) << e;
  e = error_of([&] {
    ErtModel m(load_config(write(d / "n.yaml",
                                 "name: m\nlibrary: nowhere.so\nbase_step_s: 0.001\n"
                                 "entry_points: {initialize: a, step: b}\n")));
  });
  EXPECT_NE(e.find("n.yaml:2:10: library: no file " + (d / "nowhere.so").string()), std::string::npos) << e;
  EXPECT_NE(e.find("relative to the folder of"), std::string::npos) << e;
  e = error_of([&] {
    ErtModel m(load_config(
        write(d / "x.yaml", "name: m\nlibrary: " + std::string(VMSIM_ERT_FIXTURES) +
                                "/msd.yaml\nbase_step_s: 0.001\nentry_points: {initialize: a, step: b}\n")));
  });
  EXPECT_NE(e.find("cannot load"), std::string::npos) << "a file that is no library: " << e;
}

TEST(ErtConfig, LayoutUsesNaturalAlignment) {
  const auto d = temp_dir("layout");
  const std::string f =
      write(d / "l.yaml",
            "name: l\nlibrary: x.so\nbase_step_s: 0.001\nentry_points: {initialize: a, step: b}\n"
            "inputs: {fields: [{name: a, type: boolean, unit: '1'}, {name: b, type: double, unit: "
            "'1'}, {name: c, type: int16, unit: '1'}, {name: d, type: single, unit: '1'}, {name: "
            "e, type: uint8, unit: '1'}]}\n");
  const Config c = load_config(f);
  // struct { boolean_T a; real_T b; int16_T c; real32_T d; uint8_T e; }: 0, 8, 16, 20, 24; size 32
  ASSERT_EQ(c.inputs.fields.size(), 5u);
  EXPECT_EQ(c.inputs.fields[0].offset, 0u);
  EXPECT_EQ(c.inputs.fields[1].offset, 8u);
  EXPECT_EQ(c.inputs.fields[2].offset, 16u);
  EXPECT_EQ(c.inputs.fields[3].offset, 20u);
  EXPECT_EQ(c.inputs.fields[4].offset, 24u);
  EXPECT_EQ(c.inputs.size, 32u);
}

// Scenarios in-process with the `ert` task kind registered as the vmsim command does.
Registry registry_with_ert() {
  Registry r = default_registry();
  register_kinds(r);
  return r;
}

RunReport run(const std::string& scenario, const fs::path& out) {
  const Registry reg = registry_with_ert();
  ScenarioOverrides ov;
  ov.out_dir = out.string();
  auto sim = Simulation::load(scenario, reg, ov);
  MonotonicClock clock;
  RunControl ctl;
  FILE* devnull = std::fopen("/dev/null", "w");
  ctl.report = devnull;
  RunReport r = sim->run(clock, ctl);
  std::fclose(devnull);
  return r;
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::ifstream f(p);
  std::vector<std::vector<std::string>> rows;
  std::string line;
  while (std::getline(f, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

int column(const std::vector<std::string>& header, const std::string& name) {
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name || header[i].rfind(name + " [", 0) == 0)
      return static_cast<int>(i);  // "name [unit]"
  }
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(ErtScenario, TwoModelsWithTheSameGlobalsAndThePlantRunInOneProcess) {
  const auto out = temp_dir("demo");
  const RunReport r = run(std::string(VMSIM_ERT_FIXTURES) + "/ert_demo.yaml", out);
  ASSERT_EQ(r.status, "completed") << r.failure;
  const auto rows = read_csv(out / "ert.csv");
  ASSERT_GT(rows.size(), 3000u);
  const auto& h = rows[0];
  const int t = 0, x = column(h, "msd_x_m"), hits = column(h, "mr_slow_hits"),
            integral = column(h, "mr_integral");
  const int la = column(h, "a.lag_y"), gy = column(h, "gain_y");
  double worst = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double ts = std::stod(rows[i][static_cast<std::size_t>(t)]);
    // msd at 0.25 ms runs two steps per 0.5 ms tick; its logged outputs are those at the tick
    worst =
        std::max(worst, std::abs(std::stod(rows[i][static_cast<std::size_t>(x)]) - msd_position_m(ts, 10.0)));
    EXPECT_NEAR(std::stod(rows[i][static_cast<std::size_t>(integral)]), 2.0 * ts, 1e-9) << "t " << ts;
    EXPECT_EQ(std::stod(rows[i][static_cast<std::size_t>(hits)]), std::floor(ts / 0.005 + 1e-9) + 1)
        << "t " << ts;
    EXPECT_EQ(std::stod(rows[i][static_cast<std::size_t>(gy)]), -1.5);
  }
  EXPECT_LT(worst, 1e-9) << "ode4 at 0.25 ms, input held from t = 0";
  EXPECT_GT(std::stod(rows.back()[static_cast<std::size_t>(la)]), 0.5) << "the lag follows 10 * msd_x_m ~ 1";
}

TEST(ErtScenario, TheModelStepMustDivideTheTick) {
  const auto d = temp_dir("step");
  auto scenario = [&](const std::string& cfg, const std::string& rate) {
    return write(d / "s.yaml",
                 "scenario: s\nduration_s: 0.1\nmodel: []\ntasks:\n  - kind: ert\n    config: " +
                     std::string(VMSIM_ERT_FIXTURES) + "/" + cfg + ".yaml\n    rate: " + rate + "\n");
  };
  const Registry reg = registry_with_ert();
  // 1 ms model, 0.5 ms plant tick: refused, naming the scenario line and both steps
  std::string e = error_of([&] { Simulation::load(scenario("msd", "plant"), reg); });
  EXPECT_NE(e.find("s.yaml:7:"), std::string::npos) << e;
  EXPECT_NE(e.find("fixed step 1 ms"), std::string::npos) << e;
  EXPECT_NE(e.find("tick 0.5 ms"), std::string::npos) << e;
  EXPECT_NE(e.find("give the task `rate: 1000`"), std::string::npos) << "how to get such a rate: " << e;
  EXPECT_NE(e.find("`rate: 500`"), std::string::npos) << e;
  EXPECT_EQ(error_of([&] { Simulation::load(scenario("msd", "1000"), reg); }), "(no error)")
      << "the advice works";
  // 1 ms model at the 1 kHz controller rate: one step per tick
  EXPECT_EQ(error_of([&] { Simulation::load(scenario("msd", "controller"), reg); }), "(no error)");
  // 0.25 ms model at 0.5 ms: two steps per tick; at 1 kHz: four
  for (const auto& [rate, n] : {std::pair<std::string, int>{"plant", 2}, {"controller", 4}}) {
    auto sim = Simulation::load(scenario("msd_250us", rate), reg);
    const int i = sim->scheduler().find("msd_250us");
    ASSERT_GE(i, 0);
    auto* task = dynamic_cast<ErtTask*>(&sim->scheduler().task(i));
    ASSERT_NE(task, nullptr);
    EXPECT_EQ(task->substeps(), n) << rate;
  }
  e = error_of([&] { Simulation::load(scenario("msd", "nonsense"), reg); });
  EXPECT_NE(e.find("s.yaml:7:"), std::string::npos) << e;
  // A model at a rate of its own (200 Hz, 10 Hz), without touching any rate class: its 1 ms step
  // runs 5 or 100 times per tick, and the other tasks keep their classes.
  for (const auto& [rate, n] :
       {std::pair<std::string, int>{"200", 5}, {"10", 100}, {"{period_s: 0.005}", 5}}) {
    auto sim = Simulation::load(scenario("msd", rate), reg);
    const int i = sim->scheduler().find("msd");
    ASSERT_GE(i, 0) << rate;
    EXPECT_EQ(sim->scheduler().spec(i).divisor, 2000 / (1000 / n)) << rate;
    EXPECT_EQ(dynamic_cast<ErtTask*>(&sim->scheduler().task(i))->substeps(), n) << rate;
    EXPECT_EQ(sim->scheduler().spec(sim->scheduler().find("operator")).divisor, 20)
        << "the operator class is untouched";
    sim->run_until(0.1);
    EXPECT_TRUE(sim->done());
    sim->finish();
  }
  e = error_of([&] { Simulation::load(scenario("msd", "300"), reg); });
  EXPECT_NE(e.find("s.yaml:7:11: tasks[0].rate: 300 Hz does not divide the base rate 2000 Hz"),
            std::string::npos)
      << e;
}

TEST(ErtScenario, TheRateForAStepIsTheFastestWhosePeriodIsAWholeMultiple) {
  EXPECT_EQ(rate_for_step(0.001, 2000), "1000");
  EXPECT_EQ(rate_for_step(0.00025, 2000), "2000") << "two steps per tick";
  EXPECT_EQ(rate_for_step(0.005, 2000), "200");
  EXPECT_EQ(rate_for_step(0.1, 2000), "10");
  EXPECT_EQ(rate_for_step(0.0003, 2000), "{period_s: 0.0015}") << "5 steps in 3 ticks: 666.7 Hz";
  EXPECT_EQ(rate_for_step(1.0 / 3.0 * 1e-3, 1000), "1000") << "three steps per tick";
  EXPECT_EQ(rate_for_step(std::sqrt(2.0) * 1e-3, 2000), "") << "no period of the base rate fits";
}

TEST(ErtScenario, InputsAreWiredCheckedAndSignalsNamedLikeVmsimModels) {
  const auto d = temp_dir("wiring");
  const std::string cfg = std::string(VMSIM_ERT_FIXTURES) + "/lag.yaml";
  auto scenario = [&](const std::string& inputs) {
    return write(d / "w.yaml",
                 "scenario: w\nduration_s: 0.1\nmodel: []\ntasks:\n  - kind: ert\n    config: " + cfg +
                     "\n    rate: controller\n    inputs: " + inputs + "\n");
  };
  const Registry reg = registry_with_ert();
  std::string e = error_of([&] { Simulation::load(scenario("{nope: 1}"), reg); });
  EXPECT_NE(e.find("w.yaml:8:"), std::string::npos) << e;
  EXPECT_NE(e.find("no input 'nope' (inputs: lag_u)"), std::string::npos) << e;
  e = error_of([&] { Simulation::load(scenario("{lag_u: no_such_signal}"), reg); });
  EXPECT_NE(e.find("no_such_signal"), std::string::npos) << e;
  auto sim = Simulation::load(scenario("{lag_u: 2}"), reg);
  const SignalBus& bus = sim->scheduler().bus();
  const SignalId y = bus.find("lag_y");
  ASSERT_GE(y, 0);
  EXPECT_EQ(bus.unit(y), "1");
  EXPECT_EQ(bus.writer(y), "lag");
  auto* task = dynamic_cast<ErtTask*>(&sim->scheduler().task(sim->scheduler().find("lag")));
  ASSERT_NE(task, nullptr);
  EXPECT_NE(task->wiring().find("lag_u = 2 (held)"), std::string::npos) << task->wiring();
  EXPECT_EQ(task->describe(), task->wiring()) << "what vmsim validate -v prints";
  EXPECT_NE(sim->describe().find("model lag (Embedded Coder, "), std::string::npos) << sim->describe();
  EXPECT_NE(sim->describe().find("  lag_u = 2 (held)"), std::string::npos) << sim->describe();
  sim = Simulation::load(scenario("{lag_u: {signal: operator.throttle, gain: 2}}"), reg);
  task = dynamic_cast<ErtTask*>(&sim->scheduler().task(sim->scheduler().find("lag")));
  EXPECT_NE(task->wiring().find("lag_u <- 2 * operator.throttle"), std::string::npos) << task->wiring();
}

TEST(ErtScenario, ANumberGivenForAnInputIsThatInputWhateverWritesASignalOfItsName) {
  // The lag's input reads the signal mr_integral by default (mr writes it); held at 2, it is 2.
  const auto d = temp_dir("held");
  const std::string lag = write(d / "lag_on_mr.yaml",
                                "name: lag\nlibrary: " + std::string(VMSIM_ERT_FIXTURES) +
                                    "/libert_lag.so\nbase_step_s: 0.001\ninstance: {create: lag}\n"
                                    "entry_points:\n  initialize: {symbol: lag_initialize, args: [instance, "
                                    "inputs, outputs]}\n  step: {symbol: lag_step, args: [instance, inputs, "
                                    "outputs]}\n  terminate: {symbol: lag_terminate, args: [instance]}\n"
                                    "inputs: {fields: [{name: u, signal: mr_integral, unit: '1'}]}\n"
                                    "outputs: {fields: [{name: y, signal: lag_y, unit: '1'}]}\n");
  auto scenario = [&](const std::string& inputs) {
    return write(d / "h.yaml", "scenario: h\nduration_s: 0.5\nmodel: []\ntasks:\n  - {kind: ert, config: " +
                                   std::string(VMSIM_ERT_FIXTURES) + "/mr.yaml, inputs: {mr_rate_1ps: 1}}\n" +
                                   "  - {kind: ert, config: " + lag + ", rate: 1000" + inputs + "}\n");
  };
  const Registry reg = registry_with_ert();
  auto sim = Simulation::load(scenario(""), reg);
  EXPECT_NE(sim->describe().find("mr_integral <- mr_integral"), std::string::npos) << sim->describe();
  sim.reset();  // mr keeps its data in globals: one instance at a time
  sim = Simulation::load(scenario(", inputs: {mr_integral: 2}"), reg);
  EXPECT_NE(sim->describe().find("mr_integral = 2 (held)"), std::string::npos) << sim->describe();
  sim->run_until(0.5);
  EXPECT_NEAR(sim->get("lag_y"), 2.0 * (1.0 - std::pow(0.95, 500)), 1e-9) << "the lag follows the held 2";
  EXPECT_NEAR(sim->get("mr_integral"), 0.5, 1e-3) << "while mr_integral is about 0.5";
  sim->finish();
}

// The damped second-order response of the fixture 'swing' to a step of its command from rest.
double swing_angle_rad(double t_s, double cmd_rad) {
  const double w = 3.0, zeta = 0.2, wd = w * std::sqrt(1.0 - zeta * zeta);
  return cmd_rad *
         (1.0 - std::exp(-zeta * w * t_s) * (std::cos(wd * t_s) + zeta * w / wd * std::sin(wd * t_s)));
}

// The fixture 'tank' from empty with a constant pump flow: p = R q (1 - e^(-t / (R C))), R C = 1 s.
double tank_pressure_Pa(double t_s, double flow_m3ps) { return 2e10 * flow_m3ps * (1.0 - std::exp(-t_s)); }

TEST(ErtTiming, TheCombinedStepLeavesOde5OutputsAtTheEndOfTheStep) {
  // After swing_step() returns, ports computed in the solver's stages hold the last stage's values,
  // at t + h for ode5; the port computed at the major step (steps) holds the value at t.
  auto m = load("swing");
  const auto& cfg = m->config();
  m->initialize();
  m->set_input(0, 0.5);
  const int angle = cfg.outputs.find("slew_angle_rad"), envelope = cfg.outputs.find("envelope_rad");
  const int steps = cfg.outputs.find("steps");
  const double h = 0.005;
  double at_t = 0.0, at_t_plus_h = 0.0;
  for (int k = 0; k < 600; ++k) {
    m->output_phase();
    const double t = k * h;
    EXPECT_NEAR(m->output(envelope), 0.5 * std::exp(-0.6 * (t + h)), 1e-15)
        << "the stage's time t + h, step " << k;
    EXPECT_EQ(m->output(steps), k) << "the major step's port";
    at_t = std::max(at_t, std::abs(m->output(angle) - swing_angle_rad(t, 0.5)));
    at_t_plus_h = std::max(at_t_plus_h, std::abs(m->output(angle) - swing_angle_rad(t + h, 0.5)));
    m->update_phase();
  }
  std::printf(
      "swing (ode5, 5 ms, combined step), max |angle - theta|: against theta(t) %.3g rad, "
      "theta(t + h) %.3g rad\n",
      at_t, at_t_plus_h);
  EXPECT_GT(at_t, 100.0 * at_t_plus_h) << "the angle belongs to t + h";
  EXPECT_LT(at_t_plus_h, 1e-6);
}

TEST(ErtTiming, TheCombinedStepLeavesOde3OutputsAtThreeQuartersOfTheStep) {
  auto m = load("tank");
  const auto& cfg = m->config();
  m->initialize();
  m->set_input(cfg.inputs.find("pump_flow_m3ps"), 1e-4);  // 6 L/min, 20 bar at rest [A]
  const int p = cfg.outputs.find("tank_pressure_Pa"), sampled = cfg.outputs.find("pressure_sampled_Pa");
  const int clock = cfg.outputs.find("clock_s"), relief = cfg.outputs.find("relief_open");
  const double h = 0.1;
  double ode3 = 0.0, stage_vs_t = 0.0, stage_vs_3q = 0.0;
  for (int k = 0; k < 80; ++k) {
    m->output_phase();
    const double t = k * h;
    EXPECT_NEAR(m->output(clock), t + 0.75 * h, 1e-12) << "the last stage's time, step " << k;
    ode3 = std::max(ode3, std::abs(m->output(sampled) - tank_pressure_Pa(t, 1e-4)));
    stage_vs_t = std::max(stage_vs_t, std::abs(m->output(p) - tank_pressure_Pa(t, 1e-4)));
    stage_vs_3q = std::max(stage_vs_3q, std::abs(m->output(p) - tank_pressure_Pa(t + 0.75 * h, 1e-4)));
    EXPECT_EQ(m->output(relief), m->output(sampled) > 1.8e6 ? 1.0 : 0.0) << "step " << k;
    m->update_phase();
  }
  std::printf(
      "tank (ode3, 100 ms, combined step), max error: sampled port (ode3 at t) %.3g Pa; stage port "
      "against p(t) %.3g Pa, against p(t + 0.75 h) %.3g Pa\n",
      ode3, stage_vs_t, stage_vs_3q);
  EXPECT_LT(ode3, 2e-3 * 2e6) << "third order at h / tau = 0.1";
  EXPECT_GT(ode3, 1e-9 * 2e6) << "an error this small means the test does not see the solver";
  EXPECT_GT(stage_vs_t, 10.0 * stage_vs_3q) << "the stage port belongs to t + 0.75 h";
}

TEST(ErtTiming, StepEndPutsThePortsOfTheLastStageAtTheTimeTheyBelongTo) {
  const auto out = temp_dir("step_end");
  const std::string scen =
      write(out / "s.yaml",
            "scenario: s\nduration_s: 3\nmodel: []\ntasks:\n  - {kind: ert, config: " +
                std::string(VMSIM_ERT_FIXTURES) +
                "/swing.yaml, rate: 200, inputs: {slew_cmd_rad: 0.5}}\n"
                "outputs:\n  logs: [{file: s.csv, signals: [slew_*, envelope_rad, steps], rate: 200}]\n");
  const RunReport r = run(scen, out);
  ASSERT_EQ(r.status, "completed") << r.failure;
  const auto rows = read_csv(out / "s.csv");
  ASSERT_EQ(rows.size(), 601u);
  const int angle = column(rows[0], "slew_angle_rad"), env = column(rows[0], "envelope_rad");
  const int steps = column(rows[0], "steps");
  double worst = 0.0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double t = std::stod(rows[i][0]);
    const double e = std::stod(rows[i][static_cast<std::size_t>(env)]);
    // step_end: the row at t holds the value of t (at t = 0 what initialize() left: 0)
    EXPECT_NEAR(e, i == 1 ? 0.0 : 0.5 * std::exp(-0.6 * t), 1e-15) << "t " << t;
    EXPECT_EQ(std::stod(rows[i][static_cast<std::size_t>(steps)]), static_cast<double>(i - 1)) << "tick port";
    worst = std::max(worst,
                     std::abs(std::stod(rows[i][static_cast<std::size_t>(angle)]) - swing_angle_rad(t, 0.5)));
  }
  std::printf("swing logged with timing: step_end, max |angle - theta(t)| %.3g rad\n", worst);
  EXPECT_LT(worst, 1e-6);
}

TEST(ErtTiming, AnInputWrittenAtATickReachesTheModelAtItsNextRun) {
  // The pump starts at t = 1 s (a reference at 100 Hz writes it in the tick of t = 1); the tank at
  // 10 Hz reads it in its run at t = 1.1 s.
  const auto out = temp_dir("input_timing");
  const std::string scen =
      write(out / "s.yaml",
            "scenario: s\nduration_s: 1.5\nmodel: []\nreferences:\n  flow_m3ps: {script: [[0, 0], "
            "[1, 1e-4]], interpolate: hold}\ntasks:\n  - {kind: ert, config: " +
                std::string(VMSIM_ERT_FIXTURES) +
                "/tank.yaml, rate: 10, inputs: {pump_flow_m3ps: ref.flow_m3ps}}\n"
                "outputs:\n  logs: [{file: s.csv, signals: [ref.flow_m3ps, tank_pressure_Pa, "
                "pressure_sampled_Pa], rate: 100}]\n");
  const RunReport r = run(scen, out);
  ASSERT_EQ(r.status, "completed") << r.failure;
  const auto rows = read_csv(out / "s.csv");
  const int ref = column(rows[0], "ref.flow_m3ps"), p = column(rows[0], "tank_pressure_Pa");
  const int sampled = column(rows[0], "pressure_sampled_Pa");
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const double t = std::stod(rows[i][0]);
    const auto at = [&](int c) { return std::stod(rows[i][static_cast<std::size_t>(c)]); };
    EXPECT_EQ(at(ref) > 0, t >= 1.0 - 1e-9) << "t " << t;
    // the run at 1.1 s is the first with the flow: its stages (t + 0.75 h) see it, its major step not
    EXPECT_EQ(at(p) > 0, t >= 1.1 - 1e-9) << "t " << t;
    EXPECT_EQ(at(sampled) > 0, t >= 1.2 - 1e-9) << "t " << t;
  }
}

}  // namespace
}  // namespace vmsim::ert
