// vmsim: the command-line front end.
#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

#include "runtime/cli/maneuver.h"
#include "runtime/model/model_instance.h"

namespace {

// Exit codes (documented in `vmsim --help` and the README).
constexpr int kExitOk = 0;
constexpr int kExitFailure = 1;  // the simulation failed (non-finite state, I/O error)
constexpr int kExitUsage = 2;    // bad command line

const char* kExitCodes = "Exit codes: 0 success, 1 simulation or I/O failure, 2 bad command line or input.";

int list_models(const std::string& name) {
  for (const auto* m : vmsim::builtin_models()) {
    if (!name.empty() && name != m->name) continue;
    std::printf("%s: %s\n  sources: %s\n  generator: %s; baked-in solver %s at %g s\n", m->name,
                m->description, m->sources, m->generator, m->baked_solver, m->baked_step_s);
    if (name.empty()) {
      std::printf("  %d states, %d inputs, %d outputs, %d parameters (vmsim models %s lists them)\n\n",
                  m->num_states, m->num_inputs, m->num_outputs, m->num_params, m->name);
      continue;
    }
    std::printf("\nstates (%d):\n%s", m->num_states,
                vmsim::describe_signals(m->states, m->num_states).c_str());
    std::printf("\ninputs (%d):\n%s", m->num_inputs,
                vmsim::describe_signals(m->inputs, m->num_inputs).c_str());
    std::printf("\noutputs (%d):\n%s", m->num_outputs,
                vmsim::describe_signals(m->outputs, m->num_outputs).c_str());
    std::printf("\nparameters (%d):\n", m->num_params);
    for (int i = 0; i < m->num_params; ++i) {
      const auto& p = m->params[i];
      std::printf("  %-36s %14.6g %-10s %s  (%s)\n", p.name, p.default_value, p.unit, p.description,
                  p.source);
    }
    return kExitOk;
  }
  if (!name.empty()) {
    std::fprintf(stderr, "vmsim models: no model named '%s' (vmsim models lists them)\n", name.c_str());
    return kExitUsage;
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vmsim: real-time simulator of large vehicle manipulators"};
  app.footer(kExitCodes);
  app.require_subcommand(1);

  vmsim::ManeuverOptions mo;
  std::string solver = "rk4";
  auto* man =
      app.add_subcommand("maneuver", "run the vehicle through a built-in manoeuvre and print a summary");
  man->add_option("--solver", solver, "integrator: euler, heun, rk3, rk4, dopri5, rosenbrock (or ode1..ode5)")
      ->capture_default_str();
  man->add_option("--substeps", mo.substeps, "inner integration steps per tick")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  man->add_option("--step", mo.step_s, "tick [s]")->check(CLI::Range(1e-6, 0.1))->capture_default_str();
  man->add_option("--duration", mo.duration_s, "simulated time [s]")
      ->check(CLI::Range(0.0, 1e6))
      ->capture_default_str();
  man->add_option("--speed", mo.speed_mps, "cruise speed [m/s]")
      ->check(CLI::Range(0.0, 30.0))
      ->capture_default_str();
  man->add_option("--steer", mo.steer_deg, "steering-wheel angle in the curve [deg]")
      ->check(CLI::Range(-720.0, 720.0))
      ->capture_default_str();
  man->add_option("--csv", mo.csv_path,
                  "write inputs and outputs to this CSV file (written as FILE.part, renamed at the end)");
  man->add_option("--log-every", mo.log_every, "log every N-th tick")
      ->check(CLI::Range(1, 1000000))
      ->capture_default_str();
  std::vector<std::string> param_args;
  man->add_option("--param", param_args,
                  "override a model parameter, NAME=VALUE (repeatable; vmsim models vehicle lists them)");
  man->footer(kExitCodes);

  std::string model_name;
  auto* models =
      app.add_subcommand("models", "list the generated models, or one model's signals and parameters");
  models->add_option("model", model_name, "model name");
  models->footer(kExitCodes);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? kExitOk : kExitUsage;
  }

  try {
    if (*models) return list_models(model_name);
    if (*man) {
      auto method = vmsim::parse_method(solver);
      if (!method) {
        std::fprintf(
            stderr,
            "vmsim maneuver: --solver: unknown integrator '%s' (euler, heun, rk3, rk4, dopri5, rosenbrock)\n",
            solver.c_str());
        return kExitUsage;
      }
      mo.method = *method;
      for (const auto& a : param_args) {
        const auto eq = a.find('=');
        char* end = nullptr;
        const double v = eq == std::string::npos ? 0.0 : std::strtod(a.c_str() + eq + 1, &end);
        if (eq == std::string::npos || end == a.c_str() + eq + 1 || *end != '\0' || !std::isfinite(v)) {
          std::fprintf(stderr, "vmsim maneuver: --param '%s': expected NAME=VALUE with a finite number\n",
                       a.c_str());
          return kExitUsage;
        }
        mo.params.emplace_back(a.substr(0, eq), v);
      }
      const auto s = vmsim::run_vehicle_maneuver(mo);
      vmsim::print_summary(mo, s, stdout);
      if (!mo.csv_path.empty() && s.failure.empty()) std::printf("  log: %s\n", mo.csv_path.c_str());
      return s.failure.empty() ? kExitOk : kExitFailure;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "vmsim: %s\n", e.what());
    return kExitFailure;
  }
  return kExitUsage;
}
