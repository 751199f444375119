// Shared control's part of the `vmsim` command (issue 5): the `human` operator source kind, the
// `road` task kind and the automation modes `non-cooperative` and `cooperative`.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cerrno>
#include <climits>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "hal/human/human_source.h"
#include "runtime/cli/extension.h"
#include "runtime/scenario/registry.h"
#include "runtime/shared/register.h"
#include "runtime/shared/shared_tasks.h"

namespace vmsim::shared {
namespace {

void read_profile(const ConfigNode& n, LateralProfile& p) {
  p.base_m = n.number("base_m", -100, 100, "m", p.base_m);
  if (auto steps = n.get("steps")) {
    p.steps.clear();
    for (const auto& st : steps->items()) {
      SmoothStep s;
      s.at_m = st.number("at_m", -1e4, 1e4, "m");
      s.width_m = st.number("width_m", 0.01, 1e4, "m", 1.0);
      s.amplitude_m = st.number("amplitude_m", -100, 100, "m");
      st.done();
      p.steps.push_back(s);
    }
  }
  n.done();
}

/// The linear game of one `game:` section (shared by the human and the automation, e.g. through a
/// YAML anchor): model, nominal human weights and both automation designs [R].
struct Game {
  control::ArmGameModel model;
  control::HumanWeights human;
  control::AutomationWeights non_cooperative, cooperative;
};

control::HumanWeights read_human_weights(const ConfigNode& n, control::HumanWeights w) {
  w.q_ee = n.number("q_ee", 0, 1e9, "1/m^2", w.q_ee);
  w.r_hh = n.number("r_hh", 1e-9, 1e9, "s^2/m^2", w.r_hh);
  w.r_ha = n.number("r_ha", 0, 1e9, "s^2/rad^2", w.r_ha);
  n.done();
  return w;
}

control::AutomationWeights read_automation_weights(const ConfigNode& n, control::AutomationWeights w) {
  w.q_v = n.number("q_v", 0, 1e9, "1/m^2", w.q_v);
  w.q_psi = n.number("q_psi", 0, 1e9, "1/rad^2", w.q_psi);
  w.q_delta = n.number("q_delta", 0, 1e9, "1/rad^2", w.q_delta);
  w.q_ee = n.number("q_ee", 0, 1e9, "1/m^2", w.q_ee);
  w.r_aa = n.number("r_aa", 1e-9, 1e9, "s^2/rad^2", w.r_aa);
  w.r_ah = n.number("r_ah", 0, 1e9, "s^2/m^2", w.r_ah);
  n.done();
  return w;
}

Game read_game(const ConfigNode& g) {
  Game game;
  game.model.speed_mps = g.number("speed_mps", 0.05, 20, "m/s", game.model.speed_mps);
  game.model.wheelbase_m = g.number("wheelbase_m", 0.5, 20, "m", game.model.wheelbase_m);
  game.model.ee_ahead_m = g.number("ee_ahead_m", -20, 20, "m", game.model.ee_ahead_m);
  game.human = read_human_weights(g.at("human"), game.human);
  game.non_cooperative = read_automation_weights(g.at("non_cooperative"), {});
  control::AutomationWeights coop;
  coop.q_v = 5.0;
  coop.q_ee = 200.0;
  game.cooperative = read_automation_weights(g.at("cooperative"), coop);
  g.done();
  return game;
}

std::unique_ptr<hal::OperatorSource> make_human(const ConfigNode& c, const BuildContext& ctx) {
  const Game game = read_game(c.at("game"));
  control::HumanWeights w = game.human;
  if (auto n = c.get("weights")) w = read_human_weights(*n, w);
  hal::HumanSource::Config cfg;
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
  const TaskSpec& op = ctx.rate("operator");
  cfg.period_s = op.divisor / ctx.base_rate_hz;
  cfg.ee_ahead_m = game.model.ee_ahead_m;
  cfg.delay_s = c.number("delay_s", 0, 2, "s", 0.0);
  cfg.lag_s = c.number("lag_s", 0, 2, "s", 0.0);
  cfg.motor_noise_mps = c.number("motor_noise_mps", 0, 1, "m/s", 0.0);
  cfg.observation_noise_m = c.number("observation_noise_m", 0, 1, "m", 0.0);
  cfg.max_speed_mps = c.number("max_speed_mps", 0.001, 5, "m/s", cfg.max_speed_mps);
  cfg.reach_speed_mps = c.number("reach_speed_mps", 0.001, 5, "m/s", cfg.reach_speed_mps);
  cfg.reach_axis = static_cast<int>(c.integer("reach_axis", 0, 3, 0));
  cfg.axis_max = c.number("axis_max", 0.01, 1, "1", 1.0);
  cfg.dead_band = c.number("dead_band", 0, 0.5, "1", 0.0);
  cfg.reach_min_m = c.number("reach_min_m", 0, 50, "m", 0.0);
  cfg.reach_max_m = c.number("reach_max_m", 0, 50, "m", 50.0);
  if (cfg.reach_min_m >= cfg.reach_max_m) c.at("reach_max_m").fail("must be above reach_min_m");
  cfg.seed = ctx.seed ^ 0x68756d616eULL;  // "human"
  return std::make_unique<hal::HumanSource>(cfg);
}

BuiltTask make_road(const ConfigNode& c, const BuildContext& ctx) {
  RoadTask::Config cfg;
  if (auto s = c.get("shape")) {
    RoadShape& r = cfg.shape;
    r.curve_start_m = s->number("curve_start_m", -1e4, 1e4, "m", r.curve_start_m);
    r.clothoid_m = s->number("clothoid_m", 0, 1e4, "m", r.clothoid_m);
    r.arc_m = s->number("arc_m", 0, 1e4, "m", r.arc_m);
    r.radius_m = s->number("radius_m", -1e6, 1e6, "m", r.radius_m);
    if (std::abs(r.radius_m) < 1.0) s->at("radius_m").fail("|radius| must be at least 1 m");
    r.length_m = s->number("length_m", 1, 1e5, "m", r.length_m);
    r.origin_x_W_m = s->number("origin_x_W_m", -1e6, 1e6, "m", 0.0);
    r.origin_y_W_m = s->number("origin_y_W_m", -1e6, 1e6, "m", 0.0);
    r.origin_heading_rad = s->number("origin_heading_rad", -10, 10, "rad", 0.0);
    s->done();
  }
  if (auto v = c.get("vehicle_reference")) read_profile(*v, cfg.vehicle_ref);
  if (auto e = c.get("ee_reference")) read_profile(*e, cfg.ee_ref);
  cfg.settle_s = c.number("settle_s", 0, 1e6, "s", cfg.settle_s);
  cfg.preview_m = c.number("preview_m", 0, 1000, "m", cfg.preview_m);
  cfg.wheelbase_m = c.number("wheelbase_m", 0.5, 20, "m", cfg.wheelbase_m);
  if (auto obstacles = c.get("obstacles")) {
    for (const auto& n : obstacles->items()) {
      Obstacle o;
      o.at_m = n.number("at_m", -1e5, 1e5, "m");
      o.length_m = n.number("length_m", 0, 1e5, "m", 0.0);
      o.lateral_m = n.number("lateral_m", -100, 100, "m");
      o.radius_m = n.number("radius_m", 0.01, 100, "m", o.radius_m);
      n.done();
      cfg.obstacles.push_back(o);
    }
  }
  return {std::make_unique<RoadTask>(cfg), ctx.rate("reference")};
}

TaskFactory make_automation(bool cooperative) {
  return [cooperative](const ConfigNode& c, const BuildContext& ctx) {
    const Game game = read_game(c.at("game"));
    AutomationTask::Config cfg;
    cfg.cooperative = cooperative;
    cfg.model = game.model;
    cfg.human = game.human;
    cfg.weights = cooperative ? game.cooperative : game.non_cooperative;
    cfg.speed_mps = c.number("speed_mps", 0, 30, "m/s", game.model.speed_mps);
    cfg.accel_mps2 = c.number("accel_mps2", 0.01, 10, "m/s^2", cfg.accel_mps2);
    cfg.steering_ratio = c.number("steering_ratio", 1, 100, "1", cfg.steering_ratio);
    cfg.max_road_wheel_rad = c.number("max_road_wheel_rad", 0.01, 1.5, "rad", cfg.max_road_wheel_rad);
    try {
      return BuiltTask{std::make_unique<AutomationTask>(cfg), ctx.rate("automation")};
    } catch (const std::exception& e) {
      c.fail(std::string("the automation's game has no usable equilibrium: ") + e.what());
    }
  };
}

}  // namespace
}  // namespace vmsim::shared

void vmsim::shared::register_kinds(Registry& registry) {
  registry.add_source_kind("human",
                           "the simulated human: LQ optimal control of the end effector (keys: game, "
                           "weights, delay_s, lag_s, motor_noise_mps, observation_noise_m, ...)",
                           make_human);
  registry.add_task_kind("road",
                         "road (Frenet) coordinates, references and errors for shared control (keys: "
                         "shape, vehicle_reference, ee_reference, obstacles, settle_s, preview_m, ...)",
                         make_road);
  registry.add_automation("non-cooperative", "LQ automation that follows only the vehicle's reference",
                          make_automation(false));
  registry.add_automation("cooperative",
                          "feedback-Nash LQ-game automation that also helps the end effector's task",
                          make_automation(true));
}

namespace {

// `vmsim sweep` and `vmsim validation` hand over to runtime/tools/shared_control.py (metrics and
// plots live there, in one place), with this vmsim binary.
int exec_tool(const std::string& command, std::vector<std::string> args) {
  char self[PATH_MAX];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) {
    std::fprintf(stderr, "vmsim %s: cannot find this binary: %s\n", command.c_str(), std::strerror(errno));
    return 1;
  }
  self[n] = '\0';
  const std::string tool = VMSIM_SHARED_CONTROL_TOOL;
  std::vector<std::string> all = {"/usr/bin/python3", tool, command, "--vmsim", self};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  execv(argv[0], argv.data());
  std::fprintf(stderr, "vmsim %s: cannot run %s with /usr/bin/python3: %s (ci/setup installs it)\n",
               command.c_str(), tool.c_str(), std::strerror(errno));
  return 1;
}

struct ToolArgs {
  std::string scenario, out;
  std::vector<std::string> grid;
  int jobs = 0;
  std::string seed;
};

}  // namespace

void vmsim_extension_shared(vmsim::Extension& ext) {
  vmsim::shared::register_kinds(ext.registry);
  auto a = std::make_shared<ToolArgs>();
  auto* sweep = ext.app.add_subcommand(
      "sweep",
      "run a scenario over a grid of parameters in parallel, with a metrics summary (shared control)");
  sweep->add_option("scenario", a->scenario, "scenario file")->required();
  sweep
      ->add_option("--grid", a->grid,
                   "KEY=V1,V2,... (KEY a dotted path, e.g. operator.sources.human.delay_s)")
      ->required();
  sweep->add_option("--out", a->out, "output folder (default out/sweep)");
  sweep->add_option("-j,--jobs", a->jobs, "runs at a time (default: all cores)");
  ext.add_command(sweep, [a] {
    std::vector<std::string> args = {a->scenario, "--out", a->out.empty() ? "out/sweep" : a->out};
    for (const auto& g : a->grid) args.insert(args.end(), {"--grid", g});
    if (a->jobs > 0) args.insert(args.end(), {"-j", std::to_string(a->jobs)});
    return exec_tool("sweep", args);
  });
  auto* val = ext.app.add_subcommand(
      "validation",
      "run a scenario for both automations: metrics table and the paper's figures (shared control)");
  val->add_option("scenario", a->scenario, "scenario file (scenarios/validation.yaml)")->required();
  val->add_option("--out", a->out, "output folder (default out/validation)");
  val->add_option("--seed", a->seed, "seed of both runs");
  ext.add_command(val, [a] {
    std::vector<std::string> args = {a->scenario, "--out", a->out.empty() ? "out/validation" : a->out};
    if (!a->seed.empty()) args.insert(args.end(), {"--seed", a->seed});
    return exec_tool("run", args);
  });
}
