// The strict scenario schema: every error names file, line, column and key path, states units,
// and nothing is created or started.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <string>

#include "runtime/blocks/builtin.h"
#include "runtime/core/config_node.h"
#include "runtime/scenario/kinds.h"
#include "runtime/scenario/simulation.h"
#include "support.h"

namespace vmsim {
namespace {

const char* kBase = "scenario: t\nduration_s: 1\nmodel: {name: vehicle}\n";

// Loads `text` as a scenario and returns the error message ("" when it loads).
std::string error_of(const std::string& text, const Registry& reg = default_registry()) {
  const auto dir = test::temp_dir("config");
  const std::string file = test::write_file(dir / "s.yaml", text);
  try {
    ScenarioOverrides ov;
    ov.out_dir = (dir / "out").string();
    Simulation::load(file, reg, ov);
  } catch (const ConfigError& e) {
    std::string m = e.what();
    // Report relative to the file name so the expectations read well.
    const auto p = m.find(file);
    if (p != std::string::npos) m.replace(p, file.size(), "s.yaml");
    return m;
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "out")) << "load() must not create the output folder";
  return "";
}

#define EXPECT_ERROR(text, expected)                                        \
  do {                                                                      \
    const std::string m_ = error_of(text);                                  \
    EXPECT_NE(m_.find(expected), std::string::npos) << "error was: " << m_; \
  } while (0)

TEST(ScenarioSchema, AValidMinimalScenarioLoads) { EXPECT_EQ(error_of(kBase), ""); }

TEST(ScenarioSchema, UnknownKeysAreRejectedWithLineColumnAndPath) {
  EXPECT_ERROR(std::string(kBase) + "outptus: {folder: x}\n",
               "s.yaml:4:1: outptus: unknown key 'outptus' (did you mean 'outputs'?) (known here:");
  EXPECT_ERROR("scenario: t\nduration_s: 1\nmodel:\n  name: vehicle\n  solver: {method: rk4, substep: 2}\n",
               "s.yaml:5:25: model.solver.substep: unknown key 'substep' (did you mean 'substeps'?) (known "
               "here: method, substeps)");
  EXPECT_ERROR(std::string(kBase) + "operator:\n  channels:\n    throttle: {constant: 0.5, nosie_std: 0.1}\n",
               "s.yaml:6:31: operator.channels.throttle.nosie_std: unknown key 'nosie_std'");
}

TEST(ScenarioSchema, WrongTypesAndMissingKeys) {
  EXPECT_ERROR("scenario: t\nduration_s: fast\nmodel: {name: vehicle}\n",
               "s.yaml:2:13: duration_s: expected a number, got 'fast'");
  EXPECT_ERROR("scenario: t\nmodel: {name: vehicle}\n", "s.yaml:1:1: (top level): missing key 'duration_s'");
  EXPECT_ERROR(std::string(kBase) + "outputs: {logs: {file: a.csv}}\n",
               "outputs.logs: expected a list, got a map");
  EXPECT_ERROR(std::string(kBase) + "realtime: {lock_memory: yes}\n",
               "realtime.lock_memory: expected true or false, got 'yes'");
  EXPECT_ERROR(std::string(kBase) + "mode: fast\n", "mode: expected one of sil, realtime, got 'fast'");
}

TEST(ScenarioSchema, OutOfRangeValuesStateTheRangeAndUnit) {
  EXPECT_ERROR("scenario: t\nduration_s: -3\nmodel: {name: vehicle}\n",
               "s.yaml:2:13: duration_s: -3 is out of range: must be in [0, 1e+07] s");
  EXPECT_ERROR("scenario: t\nduration_s: 1\nmodel: {name: vehicle, solver: {method: rk4, substeps: 0}}\n",
               "model.solver.substeps: 0 is out of range: must be in [1, 1000]");
  EXPECT_ERROR(std::string(kBase) + "operator: {channels: {throttle: 1.5}}\n",
               "s.yaml:4:33: operator.channels.throttle: 1.5 is out of range: must be in [0, 1]");
  EXPECT_ERROR(
      std::string(kBase) + "operator: {channels: {steering_wheel_angle_rad: {script: [[0, 0], [1, 20]]}}}\n",
      "operator.channels.steering_wheel_angle_rad.script[1][1]: 20 is out of range: must be in "
      "[-12.5664, 12.5664] rad");
  EXPECT_ERROR(std::string(kBase) + "operator: {channels: {brake: {script: [[0, 0], [0, 1]]}}}\n",
               "operator.channels.brake.script[1][0]: script times must increase strictly");
  EXPECT_ERROR(std::string(kBase) + "rates: {controller: 300}\n",
               "rates.controller: 300 Hz does not divide the base rate 2000 Hz");
  EXPECT_ERROR(std::string(kBase) + "realtime: {speed: 0}\n",
               "realtime.speed: 0 is out of range: must be in [0.01, 100] x real time");
}

TEST(ScenarioSchema, NamesAreCheckedAgainstTheModelAndTheBus) {
  EXPECT_ERROR(
      "scenario: t\nduration_s: 1\nmodel: {name: vehicel}\n",
      "s.yaml:3:15: model.name: no model 'vehicel' in this build (did you mean 'vehicle'?) (models: ");
  EXPECT_ERROR("scenario: t\nduration_s: 1\nmodel: {name: vehicel}\n", "vehicle; `vmsim models` lists them)");
  EXPECT_ERROR(std::string(kBase).replace(std::string(kBase).find("}"), 1, ", params: {chassis_mas_kg: 3}}"),
               "model.params.chassis_mas_kg: model 'vehicle' has no parameter 'chassis_mas_kg'; closest: "
               "chassis_mass_kg");
  EXPECT_ERROR(std::string(kBase) + "outputs:\n  logs:\n    - {file: a.csv, signals: [chasis_vx_B_mps]}\n",
               "s.yaml:6:7: outputs.logs[0]: task 'log': log '");
  EXPECT_ERROR(std::string(kBase) + "outputs:\n  logs:\n    - {file: a.csv, signals: [chasis_vx_B_mps]}\n",
               "no signal 'chasis_vx_B_mps' (closest: chassis_vx_B_mps");
  EXPECT_ERROR(std::string(kBase) + "controller: {drive: {mode: speed}}\n",
               "controller.drive: task 'drive': drive (speed mode): no signal 'ref.speed_mps'");
  EXPECT_ERROR(std::string(kBase) + "operator: {channels: {axis9: 0}}\n",
               "operator.channels.axis9: unknown key 'axis9' (did you mean 'axis0'?)");
}

TEST(ScenarioSchema, ParametersOutsideTheirRangeAreRefused) {
  EXPECT_ERROR("scenario: t\nduration_s: 1\nmodel: {name: vehicle, params: {chassis_mass_kg: 0}}\n",
               "s.yaml:3:50: model.params.chassis_mass_kg: chassis_mass_kg = 0 kg is outside its range "
               "(0, inf) kg");
  EXPECT_ERROR(
      "scenario: t\nduration_s: 1\nmodel:\n  name: plant\n  params:\n    boom_mass_kg: 0\n",
      "s.yaml:6:19: model.params.boom_mass_kg: boom_mass_kg = 0 kg is outside its range (0, inf) kg");
  EXPECT_ERROR(
      "scenario: t\nduration_s: 1\nmodel:\n  name: plant\n  params:\n    pump_pressure_setpoint_Pa: -1\n",
      "s.yaml:6:32: model.params.pump_pressure_setpoint_Pa: pump_pressure_setpoint_Pa = -1 Pa is outside "
      "its range [0, inf) Pa");
  // the second model of a list, a ratio
  EXPECT_ERROR(
      "scenario: t\nduration_s: 1\nmodel: [{name: plant}, {name: arm_controller, params: {flow_margin: "
      "1.5}}]\n",
      "model[1].params.flow_margin: flow_margin = 1.5 is outside its range (0, 1]");
  // values inside their ranges, the ends that belong to them included (as given: without gravity
  // the truck has no rest on its tires to solve for)
  EXPECT_EQ(
      error_of(
          "scenario: t\nduration_s: 1\nmodel:\n  name: plant\n  initial: as_given\n  params: {boom_mass_kg: "
          "450, pump_pressure_setpoint_Pa: 0, valve_overlap: 0, gravity_mps2: 0}\n"),
      "");
}

TEST(ScenarioSchema, SolverChoices) {
  EXPECT_EQ(error_of("scenario: t\nduration_s: 1\nmodel: {name: vehicle, solver: baked}\n"), "");
  EXPECT_EQ(
      error_of("scenario: t\nduration_s: 1\nrates: {plant: 1000}\nmodel: {name: vehicle, solver: baked}\n"),
      "");
  EXPECT_ERROR("scenario: t\nduration_s: 1\nbase_rate_hz: 3000\nmodel: {name: vehicle, solver: baked}\n",
               "model.solver: model 'vehicle': its baked-in step 0.0005 s does not divide the task period");
  EXPECT_ERROR("scenario: t\nduration_s: 1\nmodel: {name: vehicle, solver: ode9}\n", "unknown solver 'ode9'");
  EXPECT_ERROR("scenario: t\nduration_s: 1\nmodel: {name: arm_controller, solver: rk4}\n",
               "model.solver: model 'arm_controller' is discrete (updated every 0.001000 s); it has no "
               "solver to choose");
  EXPECT_ERROR("scenario: t\nduration_s: 1\nrates: {controller: 500}\nmodel: {name: arm_controller}\n",
               "model.name: model 'arm_controller' is discrete with a sample time of 0.001 s; its task "
               "period is 0.002 s");
  // The coupled plant slots in by name, its controller wired by signal names.
  EXPECT_EQ(
      error_of("scenario: t\nduration_s: 1\nmodel: [{name: plant, solver: baked}, {name: arm_controller}]\n"),
      "");
}

TEST(ScenarioSchema, PluggableKindsNotInThisBuildSayWhere) {
  EXPECT_ERROR(
      std::string(kBase) + "operator: {sources: {h: {kind: human}}}\n",
      "operator.sources.h.kind: unknown operator source kind 'human' in this build (replay; `vmsim schema` "
      "lists them)");
  EXPECT_ERROR(std::string(kBase) + "automation: {mode: cooperative}\n",
               "automation.mode: unknown automation mode 'cooperative' in this build (none; `vmsim schema`");
  EXPECT_ERROR(std::string(kBase) + "automation: {mode: nome}\n",
               "unknown automation mode 'nome' in this build (did you mean 'none'?)");
  EXPECT_ERROR(std::string(kBase) + "tasks: [{kind: dds_publish}]\n", "unknown task kind 'dds_publish'");
}

TEST(ScenarioSchema, SyntaxErrorsAndDuplicateKeys) {
  EXPECT_ERROR("scenario: t\nduration_s: [1\n", "s.yaml:3:1: YAML syntax error");
  EXPECT_ERROR("scenario: t\nduration_s: 1\nduration_s: 2\nmodel: {name: vehicle}\n",
               "s.yaml:3:1: duration_s: duplicate key 'duration_s'");
}

// The parts of an error as fields, for programs that report in their own form (Python's
// ScenarioError): the same as what() says, which stays as it was.
ConfigError error_from(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e;
  }
  ADD_FAILURE() << "no ConfigError";
  return ConfigError("none");
}

TEST(ScenarioSchema, ErrorsCarryFileLineColumnKeyAndMessage) {
  const auto dir = test::temp_dir("config_fields");
  const std::string file = test::write_file(
      dir / "s.yaml", "scenario: t\nduration_s: 1\nmodel:\n  name: vehicle\n  solver: {substeps: -1}\n");
  const ConfigError e = error_from([&] { Simulation::load(file, default_registry()); });
  EXPECT_EQ(e.file(), file);
  EXPECT_TRUE(e.has_position());
  EXPECT_EQ(e.line(), 5);
  EXPECT_EQ(e.column(), 22);
  ASSERT_NE(e.key(), nullptr);
  EXPECT_EQ(*e.key(), "model.solver.substeps");
  EXPECT_EQ(e.message(), "-1 is out of range: must be in [1, 1000]");
  EXPECT_TRUE(e.origin().empty());
  EXPECT_EQ(std::string(e.what()), file + ":5:22: model.solver.substeps: " + e.message());

  // A value given as an override: its origin instead of a position.
  ScenarioOverrides ov;
  ov.set = {"model.solver.substeps=0"};
  const std::string good = test::write_file(dir / "g.yaml", kBase);
  const ConfigError o = error_from([&] { Simulation::load(good, default_registry(), ov); });
  EXPECT_EQ(o.origin(), "--set model.solver.substeps=0");
  EXPECT_FALSE(o.has_position());
  EXPECT_EQ(o.file(), good);
  ASSERT_NE(o.key(), nullptr);
  EXPECT_EQ(*o.key(), "model.solver.substeps");
  EXPECT_EQ(std::string(o.what()), "--set model.solver.substeps=0: model.solver.substeps: " + o.message());

  // A syntax error has a position and no key; a missing file neither.
  const std::string bad = test::write_file(dir / "b.yaml", "scenario: t\nduration_s: [1\n");
  const ConfigError y = error_from([&] { Simulation::load(bad, default_registry()); });
  EXPECT_TRUE(y.has_position());
  EXPECT_EQ(y.line(), 3);
  EXPECT_EQ(y.key(), nullptr);
  EXPECT_EQ(std::string(y.what()), bad + ":3:1: " + y.message());
  const ConfigError m =
      error_from([&] { Simulation::load((dir / "none.yaml").string(), default_registry()); });
  EXPECT_FALSE(m.has_position());
  EXPECT_EQ(m.key(), nullptr);
  EXPECT_EQ(m.message(), "cannot open the file");
  EXPECT_EQ(std::string(m.what()), (dir / "none.yaml").string() + ": cannot open the file");
  // An assignment that is not one names itself.
  const ConfigError a = error_from([&] { ConfigNode::parse_string("a: 1", "f.yaml", {"a"}); });
  EXPECT_EQ(a.origin(), "--set a");
  EXPECT_EQ(a.message(), "expected KEY=VALUE");
  EXPECT_EQ(std::string(a.what()), "--set a: expected KEY=VALUE");
}

// A kind registered by another library: its own keys, checked strictly after its factory returns.
class FakeSource final : public hal::OperatorSource {
 public:
  explicit FakeSource(double gain) : gain_(gain) {}
  std::string_view name() const noexcept override { return "fake"; }
  bool open() override { return true; }
  const hal::SourceStatus& poll(double now_s, hal::OperatorInputs& out) noexcept override {
    out = {};
    out.throttle = gain_ * now_s;
    out.valid = true;
    return st_;
  }
  const hal::SourceStatus& status() const noexcept override { return st_; }

 private:
  double gain_;
  hal::SourceStatus st_;
};

TEST(ScenarioSchema, ExtensionSourceKindsReadTheirOwnKeysStrictly) {
  Registry reg = default_registry();
  Schema fake;
  fake.key("gain").number("1/s", Range::between(0, 10)).required().doc("the fake's gain");
  add_source_kind(reg, "fake", "a test source", fake, [](const ConfigNode& c, const BuildContext&) {
    return std::make_unique<FakeSource>(c.number("gain"));
  });
  const std::string ok =
      std::string(kBase) +
      "operator:\n  sources: {f: {kind: fake, gain: 2}}\n  channels: {throttle: {source: f}}\n";
  EXPECT_EQ(error_of(ok, reg), "");
  const std::string m =
      error_of(std::string(kBase) + "operator:\n  sources: {f: {kind: fake, gain: 2, gian: 3}}\n", reg);
  EXPECT_NE(m.find("s.yaml:5:38: operator.sources.f.gian: unknown key 'gian' (did you mean 'gain'?) (known "
                   "here: kind, gain)"),
            std::string::npos)
      << m;
  EXPECT_NE(error_of(std::string(kBase) + "operator:\n  channels: {throttle: {source: nowhere}}\n", reg)
                .find("no operator source named 'nowhere'"),
            std::string::npos);
}

}  // namespace
}  // namespace vmsim
