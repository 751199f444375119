// The C++ reference of tests/bench/python_bench.py: a scenario's Simulation stepped 2000 base ticks
// per call, as the Python module's sim.step(2000) does. Prints the best of the repeats, in CPU time
// of the stepping thread (the machine is shared: CPU time is less noisy than wall time).
//   step_bench SCENARIO [CALLS] [REPEATS]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "runtime/blocks/builtin.h"
#include "runtime/cli/library_kinds.h"
#include "runtime/scenario/simulation.h"

static double thread_cpu_s() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: step_bench SCENARIO [CALLS] [REPEATS]\n");
    return 2;
  }
  const int calls = argc > 2 ? std::atoi(argv[2]) : 20;
  const int repeats = argc > 3 ? std::atoi(argv[3]) : 5;
  vmsim::register_library_kinds(vmsim::default_registry());
  double best_s = 1e30;
  for (int r = 0; r < repeats; ++r) {
    vmsim::ScenarioOverrides o;
    o.duration_s = 1e6;
    o.out_dir = "/tmp/vmsim_step_bench";
    o.set.push_back("outputs.logs=[]");
    auto sim = vmsim::Simulation::load(argv[1], vmsim::default_registry(), o);
    sim->step(2000);  // start-up outside the timing
    const double t0 = thread_cpu_s();
    for (int c = 0; c < calls; ++c) sim->step(2000);
    const double s = thread_cpu_s() - t0;
    best_s = std::min(best_s, s / calls);
  }
  std::printf("{\"scenario\": \"%s\", \"step2000_s\": %.6e}\n", argv[1], best_s);
  return 0;
}
