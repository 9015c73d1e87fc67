// One fmi2DoStep of the structure FMU (8 modes of the packaged pendulum model, 10 RK4
// sub-steps, coupling on) through the C API, and an FMU-state get/set pair; one fmi2DoStep with
// geometric stiffening on and off (16 modes, the FMU's maximum, of a free-free beam whose modal
// file, format 2, the benchmark writes first; 10 RK4 sub-steps; rigid motion changing every step).
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "flexflight/structure/modal_analysis.hpp"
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

namespace {
namespace st = flexflight::structure;

// 16 elastic modes (and their geometric stiffness) of a free-free 10 m beam, 200 elements.
const std::string& beamModel16() {
  static const std::string path = [] {
    st::FeModel m;
    const int mat = m.addMaterial({70e9, 70e9 / 2.6, 2700});
    st::Section s;
    s.A = 2e-4;
    s.Iy = 0.02 * 1e-6 / 12;
    s.Iz = 0.01 * 8e-6 / 12;
    s.J = 1.4e-9;
    m.addLine(Eigen::Vector3d::Zero(), Eigen::Vector3d(10, 0, 0), 200, mat, m.addSection(s));
    const std::string file = (std::filesystem::temp_directory_path() / "bench_structure_beam16.modal").string();
    st::writeModalModel(st::makeModalModel(m, st::modalAnalysis(m, {16}), 0.02), file);
    return file;
  }();
  return path;
}
}  // namespace

// argument: geometric_stiffening (0 off, 1 on). Body rates and their derivatives change every
// step, so that the stiffening k_G(t) is formed anew each time.
static void bench_structure_fmu_dostep16(benchmark::State& state) {
  fmi2CallbackFunctions cb{quiet, nullptr, nullptr, nullptr, nullptr};
  const std::string uri = std::string("file://") + FLEXFLIGHT_STRUCTURE_RESOURCES;
  fmi2Component c = fmi2Instantiate("bench16", fmi2CoSimulation, vr::kGuid, uri.c_str(), &cb, fmi2False, fmi2False);
  fmi2SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0);
  fmi2EnterInitializationMode(c);
  const fmi2ValueReference rs = vr::model_file;
  const fmi2String file = beamModel16().c_str();
  fmi2SetString(c, &rs, 1, &file);
  const fmi2ValueReference ri[] = {vr::n_modes, vr::n_substeps};
  const fmi2Integer iv[] = {16, 10};
  fmi2SetInteger(c, ri, 2, iv);
  const fmi2ValueReference rb = vr::geometric_stiffening;
  const fmi2Boolean on = state.range(0) != 0;
  fmi2SetBoolean(c, &rb, 1, &on);
  const fmi2ValueReference e = vr::eta_dot0_1;
  const double ed = 1e-3;
  fmi2SetReal(c, &e, 1, &ed);
  if (fmi2ExitInitializationMode(c) != fmi2OK) state.SkipWithError("initialization failed");
  const fmi2ValueReference in[] = {vr::u, vr::p, vr::q, vr::p_dot, vr::q_dot, vr::g_body_z};
  double t = 0;
  const double h = 1e-3;
  for (auto _ : state) {
    const double u[] = {250, 0.1, 0.2 + 0.1 * std::sin(t), 0.0, 0.5, 9.81};
    fmi2SetReal(c, in, 6, u);
    if (fmi2DoStep(c, t, h, fmi2True) != fmi2OK) state.SkipWithError("doStep failed");
    t += h;
  }
  fmi2FreeInstance(c);
}
BENCHMARK(bench_structure_fmu_dostep16)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
