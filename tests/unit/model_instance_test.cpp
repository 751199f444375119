// The runtime's wrapper of generated models: defaults, lookup by name, errors, the raw entry points.
#include "runtime/model/model_instance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "arm_controller/arm_controller_signals.h"
#include "plant/plant_signals.h"
#include "vehicle/vehicle.h"
#include "vehicle/vehicle_signals.h"

namespace vmsim {
namespace {

namespace veh = gen::vehicle;

TEST(ModelInstance, DefaultsMatchTheGeneratedStructs) {
  ModelInstance m(veh::info());
  const veh::Params p;
  const veh::Inputs u;
  ASSERT_EQ(m.params().size(), static_cast<size_t>(veh::kNumParams));
  ASSERT_EQ(static_cast<size_t>(veh::kNumParamSlots), sizeof(veh::Params) / sizeof(double));
  ASSERT_EQ(m.inputs().size(), sizeof(veh::Inputs) / sizeof(double));
  EXPECT_EQ(m.params()[static_cast<size_t>(m.require_param("chassis_mass_kg"))], p.chassis_mass_kg);
  EXPECT_EQ(m.inputs()[static_cast<size_t>(m.require_input("steering_wheel_angle_rad"))],
            u.steering_wheel_angle_rad);
  // initial states come from the parameters: the chassis stands at its design height
  EXPECT_DOUBLE_EQ(m.state("z_W_m"), p.cog_height_m);
}

TEST(ModelInstance, SignalTablesCarryUnitsAndSources) {
  const auto& info = veh::info();
  for (int i = 0; i < info.num_params; ++i) {
    const std::string src = info.params[i].source;
    EXPECT_TRUE(src.rfind("[S]", 0) == 0 || src.rfind("[D]", 0) == 0 || src.rfind("[A]", 0) == 0 ||
                src.rfind("[K]", 0) == 0 || src.rfind("[R]", 0) == 0 || src.rfind("[V]", 0) == 0)
        << info.params[i].name << ": " << src;
    EXPECT_STRNE(info.params[i].unit, "") << info.params[i].name;
  }
  for (int i = 0; i < info.num_outputs; ++i) EXPECT_STRNE(info.outputs[i].unit, "") << info.outputs[i].name;
  EXPECT_STREQ(info.baked_solver, "ode4");
  EXPECT_DOUBLE_EQ(info.baked_step_s, 0.0005);
}

TEST(ModelInstance, UnknownNamesGiveHelpfulErrors) {
  ModelInstance m(veh::info());
  try {
    m.set_param("chassis_mas_kg", 1.0);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("model 'vehicle' has no parameter 'chassis_mas_kg'"), std::string::npos) << what;
    EXPECT_NE(what.find("chassis_mass_kg"), std::string::npos) << what;
  }
  EXPECT_EQ(m.output_index("no_such_output"), -1);
  EXPECT_THROW(m.require_input("steering"), std::invalid_argument);
}

TEST(ParamRanges, EveryDefaultLiesInItsRange) {
  for (const auto* info : builtin_models()) {
    ASSERT_GT(info->num_params, 0) << info->name;
    for (int i = 0; i < info->num_params; ++i) {
      const auto& p = info->params[i];
      EXPECT_TRUE(std::isfinite(p.default_value)) << info->name << "." << p.name;
      EXPECT_TRUE(p.admits(p.default_value))
          << info->name << "." << p.name << " = " << p.default_value << " outside " << format_range(p);
      EXPECT_EQ(ModelInstance(*info).param_range_error(i, p.default_value), "") << p.name;
      EXPECT_LT(p.min_value, p.max_value) << p.name;
      // an infinite end is never part of the range, a finite one only when it says so
      EXPECT_TRUE(!std::isinf(p.min_value) || p.min_exclusive) << p.name;
      EXPECT_TRUE(!std::isinf(p.max_value) || p.max_exclusive) << p.name;
      EXPECT_EQ(p.admits(p.min_value), !p.min_exclusive) << p.name;
      EXPECT_EQ(p.admits(p.max_value), !p.max_exclusive) << p.name;
      EXPECT_FALSE(p.admits(std::nan(""))) << p.name;
    }
  }
}

TEST(ParamRanges, PhysicalQuantitiesHaveTheirPhysicalRanges) {
  const auto& info = *find_model("plant");
  const ModelInstance m(info);
  auto range = [&](const char* name) { return format_range(info.params[m.require_param(name)]); };
  EXPECT_EQ(range("chassis_mass_kg"), "(0, inf)");
  EXPECT_EQ(range("oil_bulk_modulus_Pa"), "(0, inf)");  // divides the pressure rates
  EXPECT_EQ(range("tank_pressure_Pa"), "[0, inf)");
  EXPECT_EQ(range("pump_volumetric_efficiency"), "(0, 1]");
  EXPECT_EQ(range("valve_overlap"), "[0, 1)");  // at 1 a valve would never open
  EXPECT_EQ(range("boom_min_rad"), "[-3.1416, 3.1416]");
  EXPECT_EQ(range("slew_bearing_x_m"), "(-inf, inf)");
}

TEST(ParamRanges, OutOfRangeOverridesAreRefusedNamingKeyValueAndRange) {
  ModelInstance m(*find_model("plant"));
  const int boom = m.require_param("boom_mass_kg");
  EXPECT_EQ(m.param_range_error(boom, 0.0), "boom_mass_kg = 0 kg is outside its range (0, inf) kg");
  EXPECT_EQ(m.param_range_error(boom, 600.5), "");
  EXPECT_EQ(m.param_range_error(m.require_param("valve_overlap"), 1.0),
            "valve_overlap = 1 is outside its range [0, 1)");  // dimensionless: no unit
  EXPECT_EQ(m.param_range_error(m.require_param("pump_pressure_setpoint_Pa"), -1.0),
            "pump_pressure_setpoint_Pa = -1 Pa is outside its range [0, inf) Pa");
  EXPECT_NE(m.param_range_error(boom, std::nan("")), "");
  EXPECT_NE(m.param_range_error(boom, std::numeric_limits<double>::infinity()), "");
  // set_param refuses and leaves the value as it was
  const double before = m.params()[static_cast<size_t>(boom)];
  try {
    m.set_param("boom_mass_kg", -3.0);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "model 'plant': boom_mass_kg = -3 kg is outside its range (0, inf) kg");
  }
  EXPECT_EQ(m.params()[static_cast<size_t>(boom)], before);
  m.set_param("boom_mass_kg", 650.0);
  EXPECT_EQ(m.params()[static_cast<size_t>(boom)], 650.0);
}

TEST(SignalConstants, NameTheModelsSignalsInTheirIndexSetsOrder) {
  namespace ps = gen::plant::signals;
  const ModelInstance m(*find_model("plant"));
  ASSERT_EQ(std::size(ps::index::joint), 4u);
  for (size_t j = 0; j < std::size(ps::index::joint); ++j) {
    const std::string joint(ps::index::joint[j]);
    EXPECT_EQ(ps::out::joint_rad[j], "joint_" + joint + "_rad");
    EXPECT_EQ(ps::out::joint_torque_Nm[j], joint + "_joint_torque_Nm");
    EXPECT_EQ(ps::param::min_rad[j], joint + "_min_rad");
    EXPECT_GE(m.output_index(ps::out::joint_rad[j]), 0);
    EXPECT_GE(m.state_index(ps::state::joint_rad[j]), 0);
    EXPECT_GE(m.input_index(ps::in::valve_cmd[j]), 0);
    EXPECT_GE(m.param_index(ps::param::max_rad[j]), 0);
  }
  for (size_t w = 0; w < std::size(ps::index::wheel); ++w)
    EXPECT_EQ(gen::vehicle::signals::out::wheel_load_N[w],
              "wheel_load_" + std::string(ps::index::wheel[w]) + "_N");
  EXPECT_EQ(m.output_index(ps::out::chassis_vx_B_mps), m.output_index("chassis_vx_B_mps"));
  EXPECT_EQ(m.param_index(ps::param::boom_mass_kg), m.param_index("boom_mass_kg"));
  static_assert(gen::arm_controller::signals::out::valve_cmd_boom == ps::in::valve_cmd_boom,
                "the controller's outputs feed the plant's inputs by name");
}

TEST(ModelInstance, RawAndStructEntryPointsAgree) {
  veh::Model s;
  veh::initialize(s);
  s.X.vx_B_mps = 3.0;
  s.U.steering_wheel_angle_rad = 0.5;
  veh::States dx;
  veh::derivatives(s, dx);
  ModelInstance m(veh::info());
  m.set_state("vx_B_mps", 3.0);
  m.set_input("steering_wheel_angle_rad", 0.5);
  std::vector<double> d(static_cast<size_t>(m.size()));
  m.derivatives(0.0, m.states().data(), d.data());
  const double* dxs = reinterpret_cast<const double*>(&dx);
  for (int i = 0; i < m.size(); ++i)
    EXPECT_EQ(d[static_cast<size_t>(i)], dxs[i]) << veh::info().states[i].name;
}

TEST(ModelInstance, BuiltinModelRegistry) {
  ASSERT_NE(find_model("vehicle"), nullptr);
  EXPECT_EQ(find_model("nope"), nullptr);
  EXPECT_FALSE(builtin_models().empty());
}

// Random states around the model's initial ones: angles, rates, speeds, pressures and spools of
// plausible size, so that every part of the equations is exercised. The chassis and the axles
// stay within millimetres of their design attitude: a wheel lifting off keeps a load of a fraction
// of a newton, what is left of a smoothed max(0, F) of tens of kilonewtons, whose last bits any
// reordering of the arithmetic changes.
void randomise(ModelInstance& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  const auto& info = m.info();
  auto x = m.states();
  for (int i = 0; i < info.num_states; ++i) {
    const std::string_view unit = info.states[i].unit, name = info.states[i].name;
    const bool attitude = name.find("roll") != name.npos || name.find("pitch") != name.npos;
    double& v = x[static_cast<size_t>(i)];
    if (unit == "rad") v += (attitude ? 0.002 : 0.1) * r(rng);
    if (unit == "rad/s") v += 0.5 * r(rng);
    if (unit == "m/s") v += r(rng);
    if (unit == "m") v += 0.002 * r(rng);
    if (unit == "Pa") v *= 1.0 + 0.2 * r(rng);
    if (unit == "1") v = 0.5 * r(rng);
  }
  for (double& u : m.inputs()) u += 0.2 * r(rng) * (1.0 + std::abs(u));
}

// The generated baked step (step_raw) against the runtime's RK4 and a separate outputs call at
// the start of the step: the same method in other code, equal to rounding (FMA contraction).
TEST(BakedStep, EqualsTheRuntimesRk4AndOutputsOnRandomStates) {
  std::mt19937 rng(7);
  for (const char* name : {"vehicle", "plant"}) {
    const gen::ModelInfo& info = *find_model(name);
    ASSERT_NE(info.step_raw, nullptr) << name;
    ModelInstance m(info);
    Integrator rk4(Method::kRk4, m.size());
    double worst_x = 0.0, worst_y = 0.0;
    for (int trial = 0; trial < 20; ++trial) {
      m.reset();
      randomise(m, rng);
      const double t = 0.37 + trial;
      std::vector<double> x(m.states().begin(), m.states().end()), y(m.outputs().size());
      info.step_raw(t, x.data(), m.inputs().data(), m.param_slots().data(), y.data());
      m.set_time(t);
      m.compute_outputs();
      rk4.step(m, t, info.baked_step_s, m.states().data());
      for (size_t i = 0; i < x.size(); ++i) {
        ASSERT_TRUE(std::isfinite(x[i])) << name << " " << info.states[i].name;
        worst_x = std::max(worst_x, std::abs(x[i] - m.states()[i]) / (1.0 + std::abs(m.states()[i])));
      }
      for (size_t i = 0; i < y.size(); ++i) {
        const double e = std::abs(y[i] - m.outputs()[i]) / (1.0 + std::abs(m.outputs()[i]));
        worst_y = std::max(worst_y, e);
      }
    }
    EXPECT_LT(worst_x, 1e-12) << name;
    EXPECT_LT(worst_y, 1e-12) << name;
    std::printf(
        "%s: baked step vs runtime RK4 + outputs, worst relative difference: states %.2g, outputs %.2g\n",
        name, worst_x, worst_y);
  }
}

TEST(BakedStep, StepRawWithoutOutputsAndTheStructStepAgree) {
  veh::Model s;
  veh::initialize(s);
  s.U.steering_wheel_angle_rad = 0.4;
  s.U.drive_torque_rl_Nm = s.U.drive_torque_rr_Nm = 800.0;
  std::vector<double> x(reinterpret_cast<const double*>(&s.X),
                        reinterpret_cast<const double*>(&s.X) + veh::kNumStates);
  for (int k = 0; k < 100; ++k) {
    veh::step_raw(s.t_s, x.data(), reinterpret_cast<const double*>(&s.U),
                  reinterpret_cast<const double*>(&s.P), nullptr);
    veh::step(s);
  }
  const double* xs = reinterpret_cast<const double*>(&s.X);
  for (int i = 0; i < veh::kNumStates; ++i) EXPECT_EQ(x[static_cast<size_t>(i)], xs[i]) << i;
  EXPECT_EQ(find_model("arm_controller")->step_raw, nullptr) << "discrete models have no baked step";
}

TEST(BakedStep, SetsErrorStatusOnNonFiniteState) {
  veh::Model s;
  veh::initialize(s);
  s.X.vx_B_mps = std::numeric_limits<double>::infinity();
  veh::step(s);
  ASSERT_NE(s.error_status, nullptr);
  const auto tick = s.tick;
  veh::step(s);
  EXPECT_EQ(s.tick, tick) << "a failed model must not advance";
}

TEST(BakedStep, AdvancesTimeByTicks) {
  veh::Model s;
  veh::initialize(s);
  for (int i = 0; i < 2000; ++i) veh::step(s);
  EXPECT_EQ(s.tick, 2000u);
  EXPECT_DOUBLE_EQ(s.t_s, 1.0);
  EXPECT_EQ(s.error_status, nullptr);
}

}  // namespace
}  // namespace vmsim
