// Shared control (issue 5): the linear game's gains, the road geometry, the simulated human's
// options, and the validation scenario's real-time path (no allocation) and determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "hal/human/human_source.h"
#include "runtime/blocks/builtin.h"
#include "runtime/control/arm_game.h"
#include "runtime/scenario/kinds.h"
#include "runtime/scenario/lockstep.h"
#include "runtime/scenario/simulation.h"
#include "runtime/shared/register.h"
#include "runtime/shared/road.h"
#include "tests/support/alloc_counter.h"

namespace vmsim {
namespace {

using control::ArmGameModel;
using control::AutomationWeights;
using control::HumanWeights;

TEST(ArmGame, NonCooperativeAutomationIsTheVehicleLqrAndTheHumanItsBestResponse) {
  const ArmGameModel m{1.0, 4.5, 4.5};
  const HumanWeights h;
  const AutomationWeights a;  // q_ee = 0
  const auto g = control::solve_arm_game(m, h, a);
  Eigen::MatrixXd Qv = Eigen::MatrixXd::Zero(3, 3);
  Qv.diagonal() << a.q_v, a.q_psi, a.q_delta;
  const Eigen::MatrixXd Kv = control::lqr_gain(m.A().topLeftCorner(3, 3), m.B_automation().topRows(3), Qv,
                                               Eigen::MatrixXd::Constant(1, 1, a.r_aa));
  EXPECT_LT((g.K_automation.leftCols(3) - Kv).norm(), 1e-8);
  EXPECT_NEAR(g.K_automation(3), 0.0, 1e-10);
  // Nash: each gain is the best response to the other
  EXPECT_LT((control::human_best_response(m, h, g.K_automation) - g.K_human).norm(), 1e-7);
  EXPECT_LT(g.spectral_abscissa, 0.0);
  EXPECT_LT(g.residual, 1e-9);
}

TEST(ArmGame, CooperativeAutomationHelpsTheEndEffectorAndIsANashEquilibrium) {
  const ArmGameModel m{1.0, 4.5, 4.5};
  const HumanWeights h;
  AutomationWeights a;
  a.q_v = 5;
  a.q_ee = 200;
  const auto g = control::solve_arm_game(m, h, a);
  EXPECT_GT(std::abs(g.K_automation(3)), 0.1) << "the cooperative automation reacts to the EE error";
  EXPECT_LT((control::human_best_response(m, h, g.K_automation) - g.K_human).norm(), 1e-6);
  // With the automation helping, the human needs less gain on z than against the non-cooperative one.
  const auto nc = control::solve_arm_game(m, h, AutomationWeights{});
  EXPECT_LT(g.K_human(3), nc.K_human(3));
  EXPECT_NEAR(control::human_arm_only_gain(h), std::sqrt(h.q_ee / h.r_hh), 1e-15);
}

TEST(Road, ProjectsOntoStraightsAndTheArc) {
  shared::RoadShape shape;  // straight to 60 m, clothoids of 10 m, arc R = 100 m to 100 m
  const shared::Road road(shape);
  int hint = 0;
  auto f = road.project(30.0, 0.7, hint);
  EXPECT_NEAR(f.s_m, 30.0, 1e-9);
  EXPECT_NEAR(f.lateral_m, 0.7, 1e-9);
  // before the start the line continues straight
  int h0 = 0;
  f = road.project(-2.5, -0.2, h0);
  EXPECT_NEAR(f.s_m, -2.5, 1e-9);
  EXPECT_NEAR(f.lateral_m, -0.2, 1e-9);
  // on the arc: a point 3 m outside (to the right of) the line at s = 85 m
  double x, y, psi;
  road.point(85.0, x, y, psi);
  EXPECT_NEAR(psi, 10.0 / 2 / 100 + 15.0 / 100, 1e-4);  // half a clothoid plus 15 m of arc
  for (int i = 0; i < 2000; ++i) road.project(30.0 + i * 0.03, 0.0, hint);  // walk there
  f = road.project(x + 3.0 * std::sin(psi), y - 3.0 * std::cos(psi), hint);
  EXPECT_NEAR(f.s_m, 85.0, 2e-3);
  EXPECT_NEAR(f.lateral_m, -3.0, 2e-3);
  EXPECT_NEAR(road.curvature(85.0), 0.01, 1e-12);
  EXPECT_NEAR(road.curvature(65.0), 0.005, 1e-12);
  EXPECT_NEAR(road.curvature_slope(65.0), 0.001, 1e-12);
}

TEST(Road, ObstacleIsShownOnTheRoadAtItsStationAndOffset) {
  shared::RoadShape shape;  // straight to 60 m, clothoids of 10 m, arc R = 100 m to 100 m
  const shared::Road road(shape);
  const std::vector<shared::Obstacle> obstacles = {{80.0, 10.0, 2.0, 0.5}, {20.0, 0.0, -5.0, 0.3}};
  int hint = 0;
  auto expect_on_road = [&](const shared::ObstacleView& v, double s_m, double lateral_m, double radius_m) {
    ASSERT_TRUE(v.present);
    for (int i = 0; i < 4000 && hint * 0.05 < s_m - 1.0; ++i)
      road.project(i * 0.05, 0.0, hint);  // walk there
    const shared::Frenet f = road.project(v.x_W_m, v.y_W_m, hint);
    EXPECT_NEAR(f.s_m, s_m, 2e-3);
    EXPECT_NEAR(f.lateral_m, lateral_m, 2e-3);
    EXPECT_EQ(v.radius_m, radius_m);
  };
  // on the straight: the post ahead of the machine, whatever the end effector's station
  expect_on_road(shared::nearest_obstacle(road, obstacles, 0.0, 5.0), 20.0, -5.0, 0.3);
  expect_on_road(shared::nearest_obstacle(road, obstacles, 20.0, 26.0), 20.0, -5.0, 0.3);
  // past the post: the long one, at its near end until the end effector comes alongside (clothoid)
  expect_on_road(shared::nearest_obstacle(road, obstacles, 20.1, 26.0), 80.0, 2.0, 0.5);
  // beside the end effector on the arc, then held at its far end
  expect_on_road(shared::nearest_obstacle(road, obstacles, 80.0, 86.0), 86.0, 2.0, 0.5);
  expect_on_road(shared::nearest_obstacle(road, obstacles, 88.0, 94.0), 90.0, 2.0, 0.5);
  // the world point of the arc, from the road's own geometry
  double x, y, psi;
  road.point(86.0, x, y, psi);
  const auto v = shared::nearest_obstacle(road, obstacles, 80.0, 86.0);
  EXPECT_NEAR(v.x_W_m, x - 2.0 * std::sin(psi), 1e-9);
  EXPECT_NEAR(v.y_W_m, y + 2.0 * std::cos(psi), 1e-9);
  EXPECT_GT(psi, 0.1);  // really on the curve
  // all behind the machine: none
  EXPECT_FALSE(shared::nearest_obstacle(road, obstacles, 90.1, 96.0).present);
  EXPECT_FALSE(shared::nearest_obstacle(road, {}, 0.0, 0.0).present);
}

TEST(Road, SmoothStepsAreQuintic) {
  shared::LateralProfile p;
  p.base_m = -5.0;
  p.steps = {{20.0, 10.0, 0.3}};
  EXPECT_DOUBLE_EQ(p.at(10.0), -5.0);
  EXPECT_NEAR(p.at(20.0), -5.0 + 0.15, 1e-12);
  EXPECT_NEAR(p.at(30.0), -4.7, 1e-12);
  EXPECT_LT(std::abs(p.at(15.001) - p.at(15.0)), 1e-9) << "zero slope at its start";
}

// The human's observation vector (order of HumanSource::Obs).
struct Obs {
  double v[hal::HumanSource::kNumObs] = {1, 0, 0, 0, 0, -1.3, 6.0, 1.0};
};

hal::HumanSource::Config human_config() {
  hal::HumanSource::Config c;
  c.gains[hal::HumanSource::kNonCooperative] = {0.0, 0.0, 0.0, 1.0};  // u = -z
  c.gains[hal::HumanSource::kNone] = {2.0, 0, 0, 0};
  c.period_s = 0.01;
  c.ee_ahead_m = 4.5;
  return c;
}

// Runs n polls with e_E stepping to `step_m` at poll k0; returns the reach axis after each poll.
std::vector<double> respond(hal::HumanSource& h, int n, int k0, double step_m, Obs o = {}) {
  std::vector<double> axis;
  hal::OperatorInputs in;
  for (int k = 0; k < n; ++k) {
    o.v[hal::HumanSource::kEE] = k >= k0 ? step_m : 0.0;
    h.observe(o.v);
    h.poll(k * 0.01, in);
    axis.push_back(in.axes[0]);
  }
  return axis;
}

TEST(Human, LqLawThroughTheJoystickWithDelaySaturationAndDeadBand) {
  auto c = human_config();
  hal::HumanSource ideal(c);
  auto a = respond(ideal, 20, 5, 0.1);
  // u = -0.1 m/s lateral; reach rate = u / sin(slew) (arm to the right: out is -y); axis = rate / 0.3
  EXPECT_DOUBLE_EQ(a[4], 0.0);
  EXPECT_NEAR(a[5], -0.1 / std::sin(-1.3) / 0.3, 1e-12);
  c.delay_s = 0.2;
  hal::HumanSource delayed(c);
  a = respond(delayed, 40, 5, 0.1);
  EXPECT_DOUBLE_EQ(a[24], 0.0) << "nothing before the reaction delay";
  EXPECT_GT(a[25], 0.3);
  c.delay_s = 0;
  c.max_speed_mps = 0.05;
  hal::HumanSource limited(c);
  a = respond(limited, 10, 0, 1.0);
  EXPECT_NEAR(a[5], 0.05 / std::sin(1.3) / 0.3, 1e-12);
  c.max_speed_mps = 10;
  c.axis_max = 0.5;
  hal::HumanSource saturated(c);
  EXPECT_DOUBLE_EQ(respond(saturated, 10, 0, 1.0)[5], 0.5);
  c.dead_band = 0.2;
  hal::HumanSource dead(c);
  EXPECT_DOUBLE_EQ(respond(dead, 10, 0, 0.01)[5], 0.0);  // 0.035 of a stick: inside the dead band
  c.lag_s = 0.1;
  c.dead_band = 0;
  c.axis_max = 1;
  hal::HumanSource lagged(c);
  a = respond(lagged, 100, 0, 0.1);
  const double alpha = 1 - std::exp(-0.01 / 0.1);  // first-order lag of 0.1 s, sampled at 10 ms
  EXPECT_NEAR(a[0] / a[99], alpha / (1 - std::pow(1 - alpha, 100)), 1e-12);
}

TEST(Human, KeepsTheArmInItsWorkingRangeAndWaitsForTheRoad) {
  auto c = human_config();
  c.reach_max_m = 6.0;
  hal::HumanSource h(c);
  Obs o;
  o.v[hal::HumanSource::kReach] = 6.0;
  EXPECT_DOUBLE_EQ(respond(h, 10, 0, 0.1, o)[5], 0.0) << "at the limit it does not reach further out";
  EXPECT_LT(respond(h, 10, 0, -0.1, o)[5], 0.0) << "but pulls in";
  o.v[hal::HumanSource::kActive] = 0.0;
  hal::HumanSource idle(human_config());
  EXPECT_DOUBLE_EQ(respond(idle, 10, 0, 0.1, o)[5], 0.0);
  o.v[hal::HumanSource::kActive] = 1.0;
  o.v[hal::HumanSource::kDesign] = std::nan("");  // no automation: the arm-only gain on e_E
  hal::HumanSource alone(human_config());
  EXPECT_NEAR(respond(alone, 10, 0, 0.1, o)[5], -2.0 * 0.1 / std::sin(-1.3) / 0.3, 1e-12);
}

TEST(Human, NoiseIsSeededAndPollAllocatesNothing) {
  auto c = human_config();
  c.motor_noise_mps = 0.01;
  c.observation_noise_m = 0.01;
  c.delay_s = 0.3;
  c.lag_s = 0.1;
  c.seed = 7;
  hal::HumanSource a(c), b(c);
  std::vector<double> ra, rb;
  {
    ra.reserve(200);
    rb.reserve(200);
    test::Counting count;
    hal::OperatorInputs in;
    Obs o;
    for (int k = 0; k < 200; ++k) {
      a.observe(o.v);
      a.poll(k * 0.01, in);
      ra.push_back(in.axes[0]);
      b.observe(o.v);
      b.poll(k * 0.01, in);
      rb.push_back(in.axes[0]);
    }
    EXPECT_EQ(count.allocations(), 0);
  }
  EXPECT_EQ(ra, rb);
  c.seed = 8;
  hal::HumanSource other(c);
  EXPECT_NE(respond(other, 200, 0, 0.0), ra);
}

// The validation scenario's text with `what` replaced by `with`, written to a temporary file.
std::string validation_variant(const std::string& name, const std::string& what, const std::string& with) {
  std::ifstream in(std::string(VMSIM_SOURCE_DIR) + "/scenarios/validation.yaml");
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const auto at = s.find(what);
  if (at == std::string::npos) throw std::runtime_error("validation.yaml has no '" + what + "'");
  s.replace(at, what.size(), with);
  const auto dir = std::filesystem::temp_directory_path() / ("vmsim_shared_" + name);
  std::filesystem::create_directories(dir);
  const auto file = (dir / (name + ".yaml")).string();
  std::ofstream(file) << s;
  return file;
}

Registry& registry() {
  static Registry r = [] {
    Registry reg = default_registry();
    shared::register_kinds(reg);
    return reg;
  }();
  return r;
}

TEST(ValidationScenario, RealTimePathAllocatesNothing) {
  for (const std::string mode : {"cooperative", "non-cooperative"}) {
    const std::string file = validation_variant("alloc_" + mode, "  mode: cooperative", "  mode: " + mode);
    ScenarioOverrides ov;
    ov.out_dir = file + ".out";
    auto sim = Simulation::load(file, registry(), ov);
    Scheduler& sched = sim->scheduler();
    for (int i = 0; i < sched.size(); ++i) sched.task(i).start();
    MonotonicClock clock;
    Loop loop(sched, clock);
    // from the start at rest into driving with the human and the automation active
    const auto ticks = static_cast<std::uint64_t>(12.0 * sched.base_rate_hz());
    long n = 0;
    {
      test::Counting count;
      const RunOutcome o = loop.run_sil(ticks);
      n = count.allocations();
      EXPECT_EQ(o.reason, StopReason::kCompleted);
    }
    sched.finish();
    EXPECT_EQ(n, 0) << mode;
  }
}

// Lockstep lanes (vmsim run --batch-set): the batched plant (baked, and rk4 through the runtime's
// integrator over four lanes), the simulated human, the automation and the logs of each lane.
TEST(ValidationScenario, LockstepLanesAllocateNothing) {
  const std::string validation = std::string(VMSIM_SOURCE_DIR) + "/scenarios/validation.yaml";
  for (const std::string solver : {"baked", "rk4"}) {
    std::vector<std::unique_ptr<Simulation>> sims;
    std::vector<Simulation*> lanes;
    for (int k = 0; k < 3; ++k) {
      ScenarioOverrides ov;
      ov.duration_s = 0.5;
      ov.seed = static_cast<std::uint64_t>(k + 1);
      ov.out_dir =
          (std::filesystem::temp_directory_path() / ("vmsim_alloc_lockstep_" + solver + std::to_string(k)))
              .string();
      ov.set = {"model[0].solver=" + solver};
      sims.push_back(Simulation::load(validation, registry(), ov));
      lanes.push_back(sims.back().get());
    }
    LockstepRun run(lanes);
    ASSERT_EQ(run.batched_tasks(), 1) << solver;
    run.start();
    int rounds = 1;
    test::Counting counting;
    while (run.step()) ++rounds;
    counting.stop();
    EXPECT_EQ(counting.allocations(), 0) << solver;
    EXPECT_EQ(rounds, 1000) << solver;  // 0.5 s at 2 kHz
    for (const auto& lane : run.finish(nullptr, false)) EXPECT_EQ(lane.report.status, "completed") << solver;
  }
}

TEST(ValidationScenario, BadGameIsAClearError) {
  const std::string file = validation_variant("bad", "r_hh: 4", "r_hh: -4");
  try {
    Simulation::load(file, registry(), {});
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("r_hh"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bad.yaml:"), std::string::npos) << msg;
  }
}

TEST(ValidationScenario, ObstacleIsInformationNotPhysics) {
  // The obstacle's signals are published, and every other signal is bit-identical without it.
  const std::string item = "\n      - {at_m: 45.5, length_m: 47, lateral_m: -5.95, radius_m: 0.3}";
  const std::string with = validation_variant("with_obstacle", item, item);
  const std::string without =
      validation_variant("without_obstacle", "    obstacles:" + item, "    obstacles: []");
  ScenarioOverrides ov;
  ov.out_dir = with + ".out";
  auto a = Simulation::load(with, registry(), ov);
  ov.out_dir = without + ".out";
  auto b = Simulation::load(without, registry(), ov);
  SignalBus& bus_a = a->scheduler().bus();
  const SignalBus& bus_b = b->scheduler().bus();
  const SignalId ox = bus_a.find("obstacle.x_W_m"), oy = bus_a.find("obstacle.y_W_m");
  const SignalId orad = bus_a.find("obstacle.radius_m");
  ASSERT_GE(ox, 0);
  ASSERT_GE(orad, 0);
  EXPECT_LT(bus_b.find("obstacle.x_W_m"), 0);
  for (auto* sim : {a.get(), b.get()})
    for (int i = 0; i < sim->scheduler().size(); ++i) sim->scheduler().task(i).start();
  MonotonicClock clock_a, clock_b;
  Loop loop_a(a->scheduler(), clock_a), loop_b(b->scheduler(), clock_b);
  // 40 s: the machine drives up to the obstacle (the truck starts near s = 0, 1 m/s from 5 s)
  const auto ticks = static_cast<std::uint64_t>(40.0 * a->scheduler().base_rate_hz());
  EXPECT_EQ(loop_a.run_sil(ticks).reason, StopReason::kCompleted);
  EXPECT_EQ(loop_b.run_sil(ticks).reason, StopReason::kCompleted);
  a->scheduler().finish();
  b->scheduler().finish();
  int compared = 0;
  for (SignalId i = 0; i < bus_b.size(); ++i) {
    const SignalId j = bus_a.find(bus_b.name(i));
    ASSERT_GE(j, 0) << bus_b.name(i);
    if (std::isnan(bus_b.read(i))) continue;
    EXPECT_EQ(bus_a.read(j), bus_b.read(i)) << bus_b.name(i);
    ++compared;
  }
  EXPECT_GT(compared, 100);
  // ahead of the machine: at its near end (s = 45.5 m) on the old verge line (-5.95 m)
  EXPECT_EQ(bus_a.read(orad), 0.3);
  shared::RoadShape shape;
  shape.curve_start_m = 60;
  const shared::Road road(shape);
  int hint = 0;
  for (int i = 0; i < 1000; ++i) road.project(i * 0.05, 0.0, hint);
  const shared::Frenet f = road.project(bus_a.read(ox), bus_a.read(oy), hint);
  EXPECT_NEAR(f.s_m, 45.5, 2e-3);
  EXPECT_NEAR(f.lateral_m, -5.95, 2e-3);
}

TEST(ValidationScenario, BadObstacleIsAClearError) {
  const std::string file =
      validation_variant("bad_obstacle", "lateral_m: -5.95, radius_m: 0.3", "lateral_m: -5.95, radius_m: -2");
  try {
    Simulation::load(file, registry(), {});
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("radius_m"), std::string::npos) << msg;
    EXPECT_NE(msg.find("-2"), std::string::npos) << msg;
    EXPECT_NE(msg.find("bad_obstacle.yaml:"), std::string::npos) << msg;
  }
}

}  // namespace
}  // namespace vmsim
