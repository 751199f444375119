// The exported plant FMU's cost against the native model, in one process (docs/fmi.md,
// docs/benchmarks.md): a Co-Simulation doStep of 0.5 ms (one RK4 step inside the FMU, loaded with
// dlopen as a tool loads it) and the same RK4 step of the native model through the runtime's
// integrator, each followed by reading the outputs. Both start from the parameters' initial state.
#include <benchmark/benchmark.h>
#include <dlfcn.h>

#include <algorithm>
#include <cstdarg>
#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "plant/plant.h"
#include "runtime/fmi/abi/fmi2.h"
#include "runtime/fmi/layout.h"
#include "runtime/integrate/integrator.h"
#include "runtime/model/model_instance.h"

namespace {

constexpr double kStep_s = 0.0005;

void logger(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...) {}

template <class F>
F sym(void* lib, const char* name) {
  void* p = dlsym(lib, name);
  if (!p) std::abort();
  return reinterpret_cast<F>(p);
}

void BM_PlantFmuDoStep(benchmark::State& state) {
  void* lib = dlopen(VMSIM_FMU_BINARY_DIR "/fmi2-cs/plant.so", RTLD_NOW | RTLD_LOCAL);
  if (!lib) {
    state.SkipWithError(dlerror());
    return;
  }
  const auto instantiate = sym<fmi2InstantiateTYPE>(lib, "fmi2Instantiate");
  const auto setup = sym<fmi2SetupExperimentTYPE>(lib, "fmi2SetupExperiment");
  const auto enter = sym<fmi2EnterInitializationModeTYPE>(lib, "fmi2EnterInitializationMode");
  const auto exit_init = sym<fmi2ExitInitializationModeTYPE>(lib, "fmi2ExitInitializationMode");
  const auto do_step = sym<fmi2DoStepTYPE>(lib, "fmi2DoStep");
  const auto get_real = sym<fmi2GetRealTYPE>(lib, "fmi2GetReal");
  const auto free_instance = sym<fmi2FreeInstanceTYPE>(lib, "fmi2FreeInstance");
  const fmi2CallbackFunctions cb{logger, std::calloc, std::free, nullptr, nullptr};
  const std::string token = vmsim::fmi::instantiation_token(vmsim::gen::plant::info(), 2);
  fmi2Component c = instantiate("bench", fmi2CoSimulation, token.c_str(), "", &cb, fmi2False, fmi2False);
  if (!c || setup(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK || enter(c) != fmi2OK ||
      exit_init(c) != fmi2OK) {
    state.SkipWithError("the FMU did not initialise");
    return;
  }
  const int ny = vmsim::gen::plant::info().num_outputs;
  std::vector<fmi2ValueReference> vr(static_cast<size_t>(ny));
  for (int i = 0; i < ny; ++i) vr[static_cast<size_t>(i)] = vmsim::fmi::kVrOutput + static_cast<unsigned>(i);
  std::vector<double> y(static_cast<size_t>(ny));
  double t = 0.0;
  for (auto _ : state) {
    if (do_step(c, t, kStep_s, fmi2True) != fmi2OK || get_real(c, vr.data(), vr.size(), y.data()) != fmi2OK) {
      state.SkipWithError("doStep failed");
      break;
    }
    t += kStep_s;
    benchmark::DoNotOptimize(y.data());
  }
  free_instance(c);
  dlclose(lib);
}

void BM_PlantNativeRk4Step(benchmark::State& state) {
  vmsim::ModelInstance mi(vmsim::gen::plant::info());
  vmsim::Integrator rk4(*vmsim::parse_method("rk4"), mi.size());
  double t = 0.0;
  for (auto _ : state) {
    rk4.step(mi, t, kStep_s, mi.states().data());
    t += kStep_s;
    mi.set_time(t);
    mi.compute_outputs();
    benchmark::DoNotOptimize(mi.outputs().data());
  }
}

double fastest(const std::vector<double>& v) { return *std::min_element(v.begin(), v.end()); }
BENCHMARK(BM_PlantFmuDoStep)->ComputeStatistics("min", fastest);
BENCHMARK(BM_PlantNativeRk4Step)->ComputeStatistics("min", fastest);

}  // namespace

BENCHMARK_MAIN();
