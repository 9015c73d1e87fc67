// One fmi2DoStep of the structure FMU (16 modes of the packaged pendulum model, 10 RK4
// sub-steps, coupling on) through the C API, and an FMU-state get/set pair.
#include <benchmark/benchmark.h>

#include <string>

#include "fmi2/fmi2Functions.h"
#include "structure_variables.hpp"

namespace vr = flexflight::fmu::structure::vr;

namespace {
void quiet(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...) {}

struct Instance {
  fmi2CallbackFunctions cb{quiet, nullptr, nullptr, nullptr, nullptr};
  fmi2Component c = nullptr;
  Instance() {
    const std::string uri = std::string("file://") + FLEXFLIGHT_STRUCTURE_RESOURCES;
    c = fmi2Instantiate("bench", fmi2CoSimulation, vr::kGuid, uri.c_str(), &cb, fmi2False, fmi2False);
    fmi2SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0);
    fmi2EnterInitializationMode(c);
    const fmi2ValueReference r[] = {vr::n_modes, vr::n_substeps};
    const fmi2Integer v[] = {8, 10};
    fmi2SetInteger(c, r, 2, v);
    const fmi2ValueReference e = vr::eta_dot0_1;
    const double ed = 0.01;
    fmi2SetReal(c, &e, 1, &ed);
    fmi2ExitInitializationMode(c);
    const fmi2ValueReference in[] = {vr::q, vr::q_dot, vr::g_body_z};
    const double u[] = {-1.0, -3.0, 9.81};
    fmi2SetReal(c, in, 3, u);
  }
  ~Instance() { fmi2FreeInstance(c); }
};
}  // namespace

static void bench_structure_fmu_dostep(benchmark::State& state) {
  Instance f;
  double t = 0;
  const double h = 1e-4;
  for (auto _ : state) {
    if (fmi2DoStep(f.c, t, h, fmi2True) != fmi2OK) state.SkipWithError("doStep failed");
    t += h;
  }
}
BENCHMARK(bench_structure_fmu_dostep)->Unit(benchmark::kMicrosecond);

static void bench_structure_fmu_state(benchmark::State& state) {
  Instance f;
  fmi2FMUstate s = nullptr;
  for (auto _ : state) {
    fmi2GetFMUstate(f.c, &s);
    fmi2SetFMUstate(f.c, s);
  }
  fmi2FreeFMUstate(f.c, &s);
}
BENCHMARK(bench_structure_fmu_state)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
