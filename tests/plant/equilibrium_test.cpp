// The static equilibrium a run starts from (runtime/model/equilibrium.h): every acceleration of
// the solved state vanishes, the wheel loads balance the machine's weight about its centre of
// gravity, a symmetric pose does not roll, the vehicle alone stands at its design position, the
// solution agrees with where the dynamics settle, and an unholdable pose is refused with its
// residual.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <utility>
#include <vector>

#include "plant/plant_signals.h"
#include "runtime/blocks/builtin.h"
#include "runtime/core/config_node.h"
#include "runtime/model/equilibrium.h"
#include "runtime/model/model_instance.h"
#include "runtime/scenario/simulation.h"

namespace vmsim::test {
namespace {

namespace st = gen::plant::signals::state;
namespace out = gen::plant::signals::out;

ModelInstance make(const char* name) {
  const gen::ModelInfo* info = find_model(name);
  EXPECT_NE(info, nullptr) << name;
  return ModelInstance(*info);
}

void set_params(ModelInstance& m, std::initializer_list<std::pair<const char*, double>> values) {
  for (const auto& [k, v] : values) m.set_param(k, v);
  m.reset();
}

// The validation scenario's pose: the arm ahead-sideways over the verge, the truck rolled onto it.
void validation_pose(ModelInstance& m) {
  set_params(m, {{"initial_slew_rad", -1.15}, {"initial_arm_rad", -1.3}});
}

// No leakage anywhere: then the chamber pressures are at rest too.
void no_leakage(ModelInstance& m) {
  set_params(m, {{"valve_leak_opening", 0.0},
                 {"cylinder_internal_leakage_m3psPa", 0.0},
                 {"cylinder_external_leakage_m3psPa", 0.0}});
}

std::vector<double> rates(ModelInstance& m) {
  std::vector<double> dx(m.states().size());
  m.derivatives(m.time(), m.states().data(), dx.data());
  return dx;
}

// The derivative vector in solver units (pressure rates in MPa/s), its norm and largest entry.
struct Norms {
  double norm = 0.0, largest = 0.0;
  std::string where;
};
Norms scaled(const ModelInstance& m, const std::vector<double>& dx, bool with_chambers) {
  Norms r;
  for (size_t i = 0; i < dx.size(); ++i) {
    const auto& s = m.info().states[i];
    const std::string name = s.name;
    const bool chamber = name.rfind("p_A_", 0) == 0 || name.rfind("p_B_", 0) == 0;
    if (chamber && !with_chambers) continue;
    const double v = std::abs(dx[i]) / (std::string_view(s.unit) == "Pa" ? 1e6 : 1.0);
    r.norm += v * v;
    if (v >= r.largest) {
      r.largest = v;
      r.where = name;
    }
  }
  r.norm = std::sqrt(r.norm);
  return r;
}

double total_mass_kg(const ModelInstance& m) {
  double M = 0.0;
  for (const char* p : {"chassis_mass_kg", "front_axle_mass_kg", "rear_axle_mass_kg", "slew_mass_kg",
                        "boom_mass_kg", "arm_mass_kg", "tool_mass_kg"}) {
    const int i = m.param_index(p);
    if (i >= 0) M += m.params()[static_cast<size_t>(i)];
  }
  return M;
}

// Statics of the whole machine from its outputs alone: the four wheel loads (vertical, at the
// contact points below the wheel centres) carry its weight and have no moment about its centre of
// gravity. Returns the force error relative to the weight and the moment errors in metres of
// centre-of-gravity offset.
struct Statics {
  double force_rel, x_m, y_m;
};
Statics wheel_statics(const ModelInstance& m) {
  const double W = total_mass_kg(m) * m.params()[static_cast<size_t>(m.require_param("gravity_mps2"))];
  double F = 0.0, Mx = 0.0, My = 0.0;
  for (const std::string w : {"fl", "fr", "rl", "rr"}) {
    const double Fz = m.output("wheel_load_" + w + "_N");
    F += Fz;
    Mx += Fz * (m.output("wheel_centre_" + w + "_x_W_m") - m.output(out::machine_com_x_W_m));
    My += Fz * (m.output("wheel_centre_" + w + "_y_W_m") - m.output(out::machine_com_y_W_m));
  }
  return {(F - W) / W, Mx / W, My / W};
}

TEST(Equilibrium, EveryStateHasARoleAndEveryVelocityStartsAtZero) {
  for (const char* name : {"plant", "vehicle"}) {
    const gen::ModelInfo& info = *find_model(name);
    const auto rows = equilibrium_rows(info);
    ASSERT_EQ(rows.size(), static_cast<size_t>(info.num_states)) << name;
    int solved = 0, pressures = 0, balanced = 0;
    for (const auto& r : rows) {
      const std::string s = info.states[r.state].name, unit = info.states[r.state].unit;
      if ((unit == "m/s" || unit == "rad/s") && s != st::pump_motor_speed_radps) {
        EXPECT_EQ(r.role, EquilibriumRole::kZero) << name << ": " << s << " is a velocity";
      }
      if (r.role == EquilibriumRole::kSolved || r.role == EquilibriumRole::kPressure) {
        ASSERT_GE(r.residual, 0) << s;
        const std::string ru = info.states[r.residual].unit;
        EXPECT_TRUE(ru == "m/s" || ru == "rad/s") << s << ": its equation is the rate of a velocity";
      }
      solved += r.role == EquilibriumRole::kSolved;
      pressures += r.role == EquilibriumRole::kPressure;
      balanced += r.role == EquilibriumRole::kBalanced;
    }
    // z, roll, pitch and the two axles' heave and roll; the plant adds 4 actuators' chambers and the supply
    EXPECT_EQ(solved, 7) << name;
    EXPECT_EQ(pressures, std::string(name) == "plant" ? 8 : 0) << name;
    EXPECT_EQ(balanced, std::string(name) == "plant" ? 1 : 0) << name;
  }
  EXPECT_FALSE(equilibrium_supported(*find_model("arm_controller"))) << "a discrete model has no chassis";
}

// The closed valves and the seals still pass oil: with the pistons at rest each chamber's pressure
// moves only by that leakage, beta/V (Q_valve - Q_internal - Q_external), bounded by the dead
// volume's beta0/V0. Returns the largest |dp/dt| over that bound (<= 1 when leakage explains it).
double pressure_rates_by_leakage(ModelInstance& m) {
  auto P = [&](const char* name) { return m.params()[static_cast<size_t>(m.require_param(name))]; };
  const double k = P("oil_bulk_modulus_Pa") / P("chamber_dead_volume_m3");
  const double c_li = P("cylinder_internal_leakage_m3psPa"), c_le = P("cylinder_external_leakage_m3psPa");
  const std::vector<double> dx = rates(m);
  double worst = 0.0;
  for (const std::string j : {"slew", "boom", "arm", "tool"}) {
    const double pA = m.state("p_A_" + j + "_Pa"), pB = m.state("p_B_" + j + "_Pa");
    const double qA = std::abs(m.output("Q_A_" + j + "_m3ps")), qB = std::abs(m.output("Q_B_" + j + "_m3ps"));
    const double li = c_li * std::abs(pA - pB);
    const double bound_A = k * (qA + li + c_le * pA), bound_B = k * (qB + li + c_le * pB);
    const double rA = std::abs(dx[static_cast<size_t>(m.require_state("p_A_" + j + "_Pa"))]);
    const double rB = std::abs(dx[static_cast<size_t>(m.require_state("p_B_" + j + "_Pa"))]);
    worst = std::max({worst, rA / bound_A, rB / bound_B});
  }
  return worst;
}

TEST(Equilibrium, TheSolvedStateIsAtRestAndTheWheelsCarryTheMachine) {
  for (const bool leakage : {false, true}) {
    ModelInstance m = make("plant");
    validation_pose(m);
    if (!leakage) no_leakage(m);
    const Norms before = scaled(m, rates(m), false);
    const double q_boom = m.state(st::joint_boom_rad), q_slew = m.state(st::joint_slew_rad);
    const EquilibriumResult r = solve_equilibrium(m);
    ASSERT_TRUE(r.converged) << r.text;
    const Norms after = scaled(m, rates(m), false);
    const double by_leakage = pressure_rates_by_leakage(m);
    std::printf(
        "validation pose, %s: %s\n  %d evaluations in %.2f ms; |dx/dt| but the chambers' %.3g -> %.3g "
        "(largest: "
        "rate of %s); chamber pressure rates up to %.3g Pa/s, %.3f of the leakage's bound; eigenvalues <= "
        "%.3g "
        "1/s^2\n",
        leakage ? "default leakage" : "no leakage", r.text.c_str(), r.evaluations, r.seconds * 1e3,
        before.norm, after.norm, after.where.c_str(), r.pressure_rate_Paps, by_leakage,
        r.max_eigenvalue_1ps2);
    EXPECT_GT(before.norm, 1.0) << "the as-given state is not at rest (it rings)";
    EXPECT_LT(after.norm, 1e-8) << "every acceleration vanishes; largest: " << after.where;
    EXPECT_LT(r.rest_residual, 1e-8);
    EXPECT_LE(by_leakage, 1.0 + 1e-9) << "the chamber pressures move by leakage alone";
    EXPECT_LT(r.max_eigenvalue_1ps2, 0.0) << "a stable rest";
    EXPECT_EQ(m.state(st::joint_boom_rad), q_boom) << "joint angles are held";
    EXPECT_EQ(m.state(st::joint_slew_rad), q_slew);
    for (auto v : {st::wx_B_radps, st::vz_B_mps, st::joint_boom_rate_radps, st::wheel_speed_fl_radps})
      EXPECT_EQ(m.state(v), 0.0) << v;
    // the arm out to the right rolls the truck onto its right side (positive roll), in the lower
    // part of the paper's 0.2-0.4 rad
    EXPECT_GT(m.state(st::roll_rad), 0.15);
    EXPECT_LT(m.state(st::roll_rad), 0.4);
    const Statics s = wheel_statics(m);
    std::printf(
        "  wheel loads vs weight %.2e, moment about the centre of gravity %.2e m / %.2e m of weight\n",
        s.force_rel, s.x_m, s.y_m);
    EXPECT_LT(std::abs(s.force_rel), 1e-6);
    EXPECT_LT(std::abs(s.x_m), 1e-6);
    EXPECT_LT(std::abs(s.y_m), 1e-6);
    // the loaded chambers hold the arm, the others stay at the given rod-side pressure: the boom's
    // piston side carries the weight; the slew holds the roll's pull downhill on whichever port
    const double p0 = m.params()[static_cast<size_t>(m.require_param("initial_rod_pressure_Pa"))];
    EXPECT_GT(m.state(st::p_A_boom_Pa), 5e6);
    for (const std::string j : {"slew", "boom", "arm", "tool"}) {
      const double pA = m.state("p_A_" + j + "_Pa"), pB = m.state("p_B_" + j + "_Pa");
      EXPECT_EQ(std::min(pA, pB), p0) << j << ": the chamber that does not carry the load";
      EXPECT_GT(std::max(pA, pB), p0) << j;
    }
  }
}

TEST(Equilibrium, ASymmetricPoseDoesNotRollAndTheVehicleStandsAtItsDesignPosition) {
  ModelInstance m = make("plant");
  set_params(m, {{"initial_slew_rad", 0.0}});  // the arm straight ahead, in the chassis' plane of symmetry
  const EquilibriumResult r = solve_equilibrium(m);
  ASSERT_TRUE(r.converged) << r.text;
  std::printf("arm ahead: %s\n", r.text.c_str());
  EXPECT_LT(std::abs(m.state(st::roll_rad)), 1e-9);
  EXPECT_LT(std::abs(m.state(st::front_axle_roll_rad)), 1e-9);
  EXPECT_LT(std::abs(m.state(st::rear_axle_roll_rad)), 1e-9);
  EXPECT_NEAR(m.output(out::wheel_load_fl_N), m.output(out::wheel_load_fr_N), 1e-4);
  EXPECT_NEAR(m.output(out::wheel_load_rl_N), m.output(out::wheel_load_rr_N), 1e-4);
  // the arm's mass ahead of the slew bearing (where the design position puts it) pitches the nose
  // down a little
  EXPECT_GT(m.state(st::pitch_rad), 0.0);
  EXPECT_LT(m.state(st::pitch_rad), 0.05);
  const Statics s = wheel_statics(m);
  EXPECT_LT(std::abs(s.force_rel), 1e-6);
  EXPECT_LT(std::abs(s.x_m), 1e-6);

  // The vehicle alone on flat ground: its springs and tires are preloaded for its design
  // position, so that is the equilibrium, up to the smoothing of the wheel-load kink.
  ModelInstance v = make("vehicle");
  const double z_design = v.state(st::z_W_m);
  const EquilibriumResult rv = solve_equilibrium(v);
  ASSERT_TRUE(rv.converged) << rv.text;
  std::printf("vehicle: %s (%.3g at its design position)\n", rv.text.c_str(), rv.initial_residual);
  EXPECT_LT(std::abs(v.state(st::roll_rad)), 1e-9);
  EXPECT_LT(std::abs(v.state(st::pitch_rad)), 1e-6);
  EXPECT_NEAR(v.state(st::z_W_m), z_design, 1e-5);
  EXPECT_NEAR(v.state(st::front_axle_heave_m), 0.0, 1e-5);
  EXPECT_NEAR(v.state(st::rear_axle_heave_m), 0.0, 1e-5);
}

TEST(Equilibrium, AgreesWithWhereTheDynamicsSettle) {
  // An independent route to the same state: start as given (not at rest), let the damped dynamics
  // ring out with the valves closed, then solve for the equilibrium at the joint angles the arm
  // settled at. The chassis' and axles' pose depends on the mass distribution only (not on how
  // oil and friction share the load), so both must agree.
  ModelInstance m = make("plant");
  validation_pose(m);
  no_leakage(m);
  const double settle_s = 40.0;
  m.baked_steps(static_cast<int>(settle_s / m.info().baked_step_s));
  ASSERT_LT(m.first_nonfinite_state(), 0);
  ModelInstance solved = m;
  const EquilibriumResult r = solve_equilibrium(solved);
  ASSERT_TRUE(r.converged) << r.text;
  double worst = 0.0;
  for (auto s : {st::roll_rad, st::pitch_rad, st::z_W_m, st::front_axle_heave_m, st::front_axle_roll_rad,
                 st::rear_axle_heave_m, st::rear_axle_roll_rad}) {
    const double d = std::abs(solved.state(s) - m.state(s));
    std::printf("  %-22s settled %+.7f, solved %+.7f, difference %.2e\n", std::string(s).c_str(), m.state(s),
                solved.state(s), d);
    worst = std::max(worst, d);
    EXPECT_LT(d, 2e-5) << s;
  }
  std::printf("after %.0f s of ringing: largest difference %.2e (m or rad)\n", settle_s, worst);
}

TEST(Equilibrium, APoseTheTiresCannotHoldIsRefusedWithItsResidual) {
  ModelInstance m = make("plant");
  // the arm stretched out sideways with a 6 t tool: the truck tips over
  set_params(m, {{"initial_boom_rad", 0.0},
                 {"initial_arm_rad", 0.0},
                 {"initial_tool_rad", 0.0},
                 {"tool_mass_kg", 6000.0}});
  const std::vector<double> x0(m.states().begin(), m.states().end());
  const EquilibriumResult r = solve_equilibrium(m);
  EXPECT_FALSE(r.converged);
  std::printf("tipping pose: %s\n", r.text.c_str());
  EXPECT_NE(r.text.find("no stable static equilibrium"), std::string::npos) << r.text;
  EXPECT_NE(r.text.find("residual"), std::string::npos) << r.text;
  EXPECT_EQ(std::vector<double>(m.states().begin(), m.states().end()), x0) << "left as given";

  // in a scenario: an error naming the scenario, the file and key, and the way out
  const std::string text =
      "scenario: tipping\nduration_s: 1\nmodel:\n  name: plant\n  solver: baked\n  params:\n"
      "    initial_boom_rad: 0\n    initial_arm_rad: 0\n    initial_tool_rad: 0\n    tool_mass_kg: 6000\n";
  try {
    (void)Simulation::load(ConfigNode::parse_string(text, "tipping.yaml"), default_registry());
    ADD_FAILURE() << "the scenario must not load";
  } catch (const ConfigError& e) {
    const std::string w = e.what();
    std::printf("%s\n", w.c_str());
    for (const char* part :
         {"tipping.yaml:", "scenario 'tipping'", "model 'plant'", "residual", "initial: as_given"})
      EXPECT_NE(w.find(part), std::string::npos) << part << " in: " << w;
  }
  // the same scenario as given loads (and would ring and tip)
  EXPECT_NO_THROW((void)Simulation::load(
      ConfigNode::parse_string(text + "  initial: as_given\n", "tipping.yaml"), default_registry()));
}

}  // namespace
}  // namespace vmsim::test
