// Shared control's scenario kinds, for every front end (the vmsim command, the Python module): the
// `human` operator source kind, the `road` task kind and the automation modes `non-cooperative` and
// `cooperative`.
#include <memory>
#include <string>

#include "hal/human/human_source.h"
#include "runtime/scenario/kinds.h"
#include "runtime/shared/game.h"
#include "runtime/shared/register.h"
#include "runtime/shared/shared_tasks.h"

namespace vmsim::shared {
namespace {

// --- schemas ------------------------------------------------------------------------------------

Schema human_weights_schema(const control::HumanWeights& d) {
  Schema s("J_h = 1/2 int q_ee e_E^2 + r_hh u_h^2 + r_ha u_a^2 dt [R]");
  s.key("q_ee").number("1/m^2", Range::between(0, 1e9)).def(d.q_ee).doc("weight of the end-effector error");
  s.key("r_hh")
      .number("s^2/m^2", Range::between(1e-9, 1e9))
      .def(d.r_hh)
      .doc("weight of the human's own effort");
  s.key("r_ha")
      .number("s^2/rad^2", Range::between(0, 1e9))
      .def(d.r_ha)
      .doc("weight of the automation's effort");
  return s;
}

Schema automation_weights_schema(const control::AutomationWeights& d) {
  Schema s(
      "J_a = 1/2 int q_v e1^2 + q_psi e_psi^2 + q_delta delta~^2 + q_ee e_E^2 + r_aa u_a^2 + r_ah u_h^2 dt "
      "[R]");
  s.key("q_v").number("1/m^2", Range::between(0, 1e9)).def(d.q_v).doc("lateral vehicle error");
  s.key("q_psi").number("1/rad^2", Range::between(0, 1e9)).def(d.q_psi).doc("heading error");
  s.key("q_delta")
      .number("1/rad^2", Range::between(0, 1e9))
      .def(d.q_delta)
      .doc("road-wheel angle beyond the road's curvature");
  s.key("q_ee")
      .number("1/m^2", Range::between(0, 1e9))
      .def(d.q_ee)
      .doc("end-effector error (0: non-cooperative)");
  s.key("r_aa").number("s^2/rad^2", Range::between(1e-9, 1e9)).def(d.r_aa).doc("the automation's own effort");
  s.key("r_ah").number("s^2/m^2", Range::between(0, 1e9)).def(d.r_ah).doc("the human's effort");
  return s;
}

control::AutomationWeights cooperative_defaults() {
  control::AutomationWeights w;
  w.q_v = 5.0;
  w.q_ee = 200.0;
  return w;
}

}  // namespace

Schema game_schema() {
  const control::ArmGameModel m;
  Schema s(
      "the linear shared-control game (shared-control.md), shared by the human and the automation (e.g. a "
      "YAML anchor)");
  s.key("speed_mps")
      .number("m/s", Range::between(0.05, 20))
      .def(m.speed_mps)
      .doc("forward speed of the linear model [R]");
  s.key("wheelbase_m").number("m", Range::between(0.5, 20)).def(m.wheelbase_m).doc("the vehicle's wheelbase");
  s.key("ee_ahead_m")
      .number("m", Range::between(-20, 20))
      .def(m.ee_ahead_m)
      .doc("end effector ahead of the vehicle reference point");
  s.key("human").map(human_weights_schema({})).required().doc("the human's weights [R]");
  s.key("non_cooperative")
      .map(automation_weights_schema({}))
      .required()
      .doc("the non-cooperative automation's weights [R]");
  s.key("cooperative")
      .map(automation_weights_schema(cooperative_defaults()))
      .required()
      .doc("the cooperative automation's weights [R]");
  return s;
}

namespace {

Schema human_schema() {
  const hal::HumanSource::Config d;
  Schema s(
      "the simulated human: LQ optimal control of the end effector through the joystick, best response to "
      "the automation");
  s.key("game").map(game_schema()).required().doc("the linear game");
  s.key("weights")
      .map(human_weights_schema({}))
      .doc("the human's own weights, instead of the game's nominal ones");
  s.key("delay_s").number("s", Range::between(0, 2)).def(0.0).doc("reaction delay [A] (0.15-0.3 s)");
  s.key("lag_s").number("s", Range::between(0, 2)).def(0.0).doc("neuromuscular first-order lag [A]");
  s.key("motor_noise_mps")
      .number("m/s", Range::between(0, 1))
      .def(0.0)
      .doc("std of white noise on the commanded velocity");
  s.key("observation_noise_m")
      .number("m", Range::between(0, 1))
      .def(0.0)
      .doc("std of white noise on the observed error");
  s.key("max_speed_mps")
      .number("m/s", Range::between(0.001, 5))
      .def(d.max_speed_mps)
      .doc("largest lateral end-effector speed it commands");
  s.key("reach_speed_mps")
      .number("m/s", Range::between(0.001, 5))
      .def(d.reach_speed_mps)
      .doc("reach speed of a full stick (the scenario's axis gain)");
  s.key("reach_axis").integer(Range::between(0, 3)).def(0).doc("joystick axis of the reach");
  s.key("axis_max").number("1", Range::between(0.01, 1)).def(1.0).doc("joystick saturation");
  s.key("dead_band").number("1", Range::between(0, 0.5)).def(0.0).doc("deflections below this give nothing");
  s.key("reach_min_m")
      .number("m", Range::between(0, 50))
      .def(0.0)
      .doc("it keeps the tool's reach at or above this");
  s.key("reach_max_m").number("m", Range::between(0, 50)).def(50.0).doc("and at or below this");
  return s;
}

Schema profile_schema(const char* what) {
  Schema step;
  step.key("at_m").number("m", Range::between(-1e4, 1e4)).required().doc("station of the step's middle");
  step.key("width_m").number("m", Range::between(0.01, 1e4)).def(1.0).doc("length over which it rises");
  step.key("amplitude_m").number("m", Range::between(-100, 100)).required().doc("its height, + left");
  Schema s(std::string("the ") + what +
           " reference: a base offset plus smooth steps, + left of the road line");
  s.key("base_m").number("m", Range::between(-100, 100)).def(0.0).doc("offset before the first step");
  s.key("steps").list(std::move(step)).doc("smooth steps along the road");
  return s;
}

Schema road_schema() {
  const RoadShape r;
  const RoadTask::Config d;
  Schema shape("straight, clothoid, arc, clothoid back, straight");
  shape.key("curve_start_m")
      .number("m", Range::between(-1e4, 1e4))
      .def(r.curve_start_m)
      .doc("start of the first clothoid [R]");
  shape.key("clothoid_m")
      .number("m", Range::between(0, 1e4))
      .def(r.clothoid_m)
      .doc("length of each clothoid [R]");
  shape.key("arc_m").number("m", Range::between(0, 1e4)).def(r.arc_m).doc("length of the arc [R]");
  shape.key("radius_m")
      .number("m", Range::between(-1e6, 1e6))
      .def(r.radius_m)
      .doc("arc radius, > 0 curves left; |R| >= 1 m [R]");
  shape.key("length_m")
      .number("m", Range::between(1, 1e5))
      .def(r.length_m)
      .doc("tabulated length (straight beyond)");
  shape.key("origin_x_W_m").number("m", Range::between(-1e6, 1e6)).def(0.0).doc("where s = 0 is, world x");
  shape.key("origin_y_W_m").number("m", Range::between(-1e6, 1e6)).def(0.0).doc("world y");
  shape.key("origin_heading_rad")
      .number("rad", Range::between(-10, 10))
      .def(0.0)
      .doc("the road's heading there");
  Schema obstacle;
  obstacle.key("at_m").number("m", Range::between(-1e5, 1e5)).required().doc("station of its near end");
  obstacle.key("length_m")
      .number("m", Range::between(0, 1e5))
      .def(0.0)
      .doc("extent along the road (0: a post)");
  obstacle.key("lateral_m")
      .number("m", Range::between(-100, 100))
      .required()
      .doc("offset of its axis, + left");
  obstacle.key("radius_m")
      .number("m", Range::between(0.01, 100))
      .def(Obstacle{}.radius_m)
      .doc("half its width");
  Schema s(
      "road (Frenet) coordinates of the vehicle and the end effector, their references and errors (road.*, "
      "ref.*, err.*)");
  s.key("shape").map(std::move(shape)).doc("the road's line");
  s.key("vehicle_reference").map(profile_schema("vehicle's")).doc("where the vehicle should be");
  s.key("ee_reference").map(profile_schema("end effector's")).doc("where the end effector should be");
  s.key("settle_s")
      .number("s", Range::between(0, 1e6))
      .def(d.settle_s)
      .doc("road.active is 0 before: a pause before anyone acts (the machine starts at rest without one)");
  s.key("preview_m")
      .number("m", Range::between(0, 1000))
      .def(d.preview_m)
      .doc("what the human sees ahead of the end effector");
  s.key("wheelbase_m")
      .number("m", Range::between(0.5, 20))
      .def(d.wheelbase_m)
      .doc("for delta~ = delta - l kappa");
  s.key("obstacles").list(std::move(obstacle)).doc("shown by the viewer (obstacle.*); no effect on the run");
  return s;
}

Schema automation_schema(bool cooperative) {
  const AutomationTask::Config d;
  Schema s(cooperative ? "feedback-Nash LQ-game automation that also helps the end effector's task"
                       : "LQ automation that follows only the vehicle's reference");
  s.key("game")
      .map(game_schema())
      .required()
      .see("human")
      .doc("the linear game, the same as the human's (e.g. by a YAML anchor)");
  s.key("speed_mps").number("m/s", Range::between(0, 30)).doc("speed once active (default: the game's)");
  s.key("accel_mps2")
      .number("m/s^2", Range::between(0.01, 10))
      .def(d.accel_mps2)
      .doc("speed ramp once road.active is 1");
  s.key("steering_ratio")
      .number("1", Range::between(1, 100))
      .def(d.steering_ratio)
      .doc("steering-wheel angle per road-wheel angle");
  s.key("max_road_wheel_rad")
      .number("rad", Range::between(0.01, 1.5))
      .def(d.max_road_wheel_rad)
      .doc("largest road-wheel angle");
  return s;
}

// --- readers ------------------------------------------------------------------------------------

void read_profile(const ConfigNode& n, LateralProfile& p) {
  p.base_m = n.number("base_m");
  if (auto steps = n.get("steps")) {
    p.steps.clear();
    for (const auto& st : steps->items())
      p.steps.push_back({st.number("at_m"), st.number("width_m"), st.number("amplitude_m")});
  }
}

control::HumanWeights read_human_weights(const ConfigNode& n) {
  return {n.number("q_ee"), n.number("r_hh"), n.number("r_ha")};
}

control::AutomationWeights read_automation_weights(const ConfigNode& n) {
  control::AutomationWeights w;
  w.q_v = n.number("q_v");
  w.q_psi = n.number("q_psi");
  w.q_delta = n.number("q_delta");
  w.q_ee = n.number("q_ee");
  w.r_aa = n.number("r_aa");
  w.r_ah = n.number("r_ah");
  return w;
}

}  // namespace

Game read_game(const ConfigNode& g) {
  Game game;
  game.model.speed_mps = g.number("speed_mps");
  game.model.wheelbase_m = g.number("wheelbase_m");
  game.model.ee_ahead_m = g.number("ee_ahead_m");
  game.human = read_human_weights(g.at("human"));
  game.non_cooperative = read_automation_weights(g.at("non_cooperative"));
  game.cooperative = read_automation_weights(g.at("cooperative"));
  return game;
}

namespace {

void human_gains(const ConfigNode& c, const Game& game, const control::HumanWeights& w,
                 hal::HumanSource::Config& cfg) {
  try {
    cfg.gains[hal::HumanSource::kNone] = {control::human_arm_only_gain(w), 0, 0, 0};
    const auto K_nc = control::solve_arm_game(game.model, game.human, game.non_cooperative).K_automation;
    const auto K_c = control::solve_arm_game(game.model, game.human, game.cooperative).K_automation;
    const auto Kh_nc = control::human_best_response(game.model, w, K_nc);
    const auto Kh_c = control::human_best_response(game.model, w, K_c);
    for (int i = 0; i < 4; ++i) {
      cfg.gains[hal::HumanSource::kNonCooperative][static_cast<size_t>(i)] = Kh_nc(i);
      cfg.gains[hal::HumanSource::kCooperative][static_cast<size_t>(i)] = Kh_c(i);
    }
  } catch (const std::exception& e) {
    c.fail(std::string("the human's LQ design failed: ") + e.what());
  }
}

std::unique_ptr<hal::OperatorSource> make_human(const ConfigNode& c, const BuildContext& ctx) {
  const Game game = read_game(c.at("game"));
  const control::HumanWeights w = c.get("weights") ? read_human_weights(c.at("weights")) : game.human;
  hal::HumanSource::Config cfg;
  human_gains(c, game, w, cfg);
  cfg.period_s = ctx.rate().divisor / ctx.base_rate_hz;  // the operator task polls it
  cfg.ee_ahead_m = game.model.ee_ahead_m;
  cfg.delay_s = c.number("delay_s");
  cfg.lag_s = c.number("lag_s");
  cfg.motor_noise_mps = c.number("motor_noise_mps");
  cfg.observation_noise_m = c.number("observation_noise_m");
  cfg.max_speed_mps = c.number("max_speed_mps");
  cfg.reach_speed_mps = c.number("reach_speed_mps");
  cfg.reach_axis = static_cast<int>(c.integer("reach_axis"));
  cfg.axis_max = c.number("axis_max");
  cfg.dead_band = c.number("dead_band");
  cfg.reach_min_m = c.number("reach_min_m");
  cfg.reach_max_m = c.number("reach_max_m");
  if (cfg.reach_min_m >= cfg.reach_max_m) c.at("reach_max_m").fail("must be above reach_min_m");
  cfg.seed = ctx.seed ^ 0x68756d616eULL;  // "human"
  return std::make_unique<hal::HumanSource>(cfg);
}

BuiltTask make_road(const ConfigNode& c, const BuildContext& ctx) {
  RoadTask::Config cfg;
  if (auto s = c.get("shape")) {
    RoadShape& r = cfg.shape;
    r.curve_start_m = s->number("curve_start_m");
    r.clothoid_m = s->number("clothoid_m");
    r.arc_m = s->number("arc_m");
    r.radius_m = s->number("radius_m");
    if (std::abs(r.radius_m) < 1.0) s->at("radius_m").fail("|radius| must be at least 1 m");
    r.length_m = s->number("length_m");
    r.origin_x_W_m = s->number("origin_x_W_m");
    r.origin_y_W_m = s->number("origin_y_W_m");
    r.origin_heading_rad = s->number("origin_heading_rad");
  }
  if (auto v = c.get("vehicle_reference")) read_profile(*v, cfg.vehicle_ref);
  if (auto e = c.get("ee_reference")) read_profile(*e, cfg.ee_ref);
  cfg.settle_s = c.number("settle_s");
  cfg.preview_m = c.number("preview_m");
  cfg.wheelbase_m = c.number("wheelbase_m");
  if (auto obstacles = c.get("obstacles")) {
    for (const auto& n : obstacles->items())
      cfg.obstacles.push_back(
          {n.number("at_m"), n.number("length_m"), n.number("lateral_m"), n.number("radius_m")});
  }
  return {std::make_unique<RoadTask>(cfg), ctx.rate()};
}

TaskFactory make_automation(bool cooperative) {
  return [cooperative](const ConfigNode& c, const BuildContext& ctx) {
    const Game game = read_game(c.at("game"));
    AutomationTask::Config cfg;
    cfg.cooperative = cooperative;
    cfg.model = game.model;
    cfg.human = game.human;
    cfg.weights = cooperative ? game.cooperative : game.non_cooperative;
    cfg.speed_mps = c.get("speed_mps") ? c.number("speed_mps") : game.model.speed_mps;
    cfg.accel_mps2 = c.number("accel_mps2");
    cfg.steering_ratio = c.number("steering_ratio");
    cfg.max_road_wheel_rad = c.number("max_road_wheel_rad");
    try {
      return BuiltTask{std::make_unique<AutomationTask>(cfg), ctx.rate()};
    } catch (const std::exception& e) {
      c.fail(std::string("the automation's game has no usable equilibrium: ") + e.what());
    }
  };
}

}  // namespace
}  // namespace vmsim::shared

void vmsim::shared::register_kinds(Registry& registry) {
  add_source_kind(registry, "human", "the simulated human: LQ optimal control of the end effector",
                  human_schema(), make_human);
  add_task_kind(registry, category::kTask, "road",
                "road (Frenet) coordinates, references and errors for shared control", "reference",
                road_schema(), make_road);
  add_task_kind(registry, category::kAutomation, "non-cooperative",
                "LQ automation that follows only the vehicle's reference", "automation",
                automation_schema(false), make_automation(false));
  add_task_kind(registry, category::kAutomation, "cooperative",
                "feedback-Nash LQ-game automation that also helps the end effector's task", "automation",
                automation_schema(true), make_automation(true));
}
