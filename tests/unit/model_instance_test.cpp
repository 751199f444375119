// The runtime's wrapper of generated models: defaults, lookup by name, errors, the raw entry points.
#include "runtime/model/model_instance.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "vehicle/vehicle.h"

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
