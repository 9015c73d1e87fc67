// Timed driver (not a test): what one fmi2DoStep of the aero FMU costs.
//   piston: doStep on the packaged wing with changing modal inputs (the macro-step cost of the
//           aero side of a coupled run);
//   euler:  doStep (one dual-time physical step, a fixed number of inner iterations) against the
//           core's Solver::step on an identical solver, interleaved; the difference is the FMU's
//           overhead (placing the grid, loads transfer, outputs). Thread CPU time, median of the steps
//           (threads = 1; with more threads the CPU time is that of the calling thread only).
//   euler, deforming: the same with the packaged 4 modes driven every step (eta_1 changing):
//           FMU doStep against the core's sequence (MeshDeformation::positions, checkMeshQuality,
//           Solver::setNextPositions, Solver::step), each part timed.
// usage: bench_aero_fmu [mesh.msh] [--inner N] [--steps N] [--threads N]
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "aero_variables.hpp"
#include "flexflight/aero/aero_model.hpp"
#include "flexflight/aero/deformation.hpp"
#include "flexflight/aero/mesh_quality.hpp"
#include "flexflight/aero/solver.hpp"
#include "flexflight/aero/wall.hpp"
#include "fmi2/fmi2Functions.h"

namespace vr = flexflight::fmu::aero::vr;
namespace ae = flexflight::aero;
// CPU time of this thread: the machine is shared, and wall time counts the other processes.
struct Clock {
  using time_point = double;
  static double now() {
    timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
  }
};

namespace {
void quietLogger(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...) {}

double seconds(double a, double b) {
  return b - a;
}

struct Fmu {
  fmi2CallbackFunctions cb{quietLogger, nullptr, nullptr, nullptr, nullptr};
  fmi2Component c;
  Fmu() {
    const std::string uri = std::string("file://") + FLEXFLIGHT_AERO_RESOURCES;
    c = fmi2Instantiate("bench", fmi2CoSimulation, vr::kGuid, uri.c_str(), &cb, fmi2False, fmi2False);
    fmi2SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0);
    fmi2EnterInitializationMode(c);
  }
  ~Fmu() { fmi2FreeInstance(c); }
  void str(fmi2ValueReference r, const std::string& v) {
    const char* s = v.c_str();
    fmi2SetString(c, &r, 1, &s);
  }
  void integer(fmi2ValueReference r, int v) { fmi2SetInteger(c, &r, 1, &v); }
  void real(fmi2ValueReference r, double v) { fmi2SetReal(c, &r, 1, &v); }
};
}  // namespace

int main(int argc, char** argv) {
  std::string mesh = std::string(FLEXFLIGHT_AERO_RESOURCES) + "/plate_wing.msh";
  int inner = 10, steps = 20, threads = 1;
  for (int k = 1; k < argc; ++k) {
    if (!std::strcmp(argv[k], "--inner") && k + 1 < argc)
      inner = std::atoi(argv[++k]);
    else if (!std::strcmp(argv[k], "--steps") && k + 1 < argc)
      steps = std::atoi(argv[++k]);
    else if (!std::strcmp(argv[k], "--threads") && k + 1 < argc)
      threads = std::atoi(argv[++k]);
    else
      mesh = argv[k];
  }

  // --- piston: the default FMU, modal inputs changing every step ---
  {
    Fmu f;
    if (fmi2ExitInitializationMode(f.c) != fmi2OK) return 1;
    const int n = 2000;
    const double h = 1e-3;
    const auto t0 = Clock::now();
    for (int s = 0; s < n; ++s) {
      f.real(vr::eta_1, 1e-3 * s);
      f.real(vr::eta_dot_1, 0.1);
      fmi2DoStep(f.c, s * h, h, fmi2True);
    }
    const double dt = seconds(t0, Clock::now()) / n;
    std::printf("piston: doStep %.1f us (packaged wing, 4 modes); 1 s of simulated time at h = 1 ms: %.3f s\n",
                1e6 * dt, 1000 * dt);
  }

  // --- euler: FMU doStep against the core's Solver::step ---
  Fmu f;
  f.str(vr::model, "euler");
  f.str(vr::mesh_file, mesh);
  f.integer(vr::n_modes, 0);
  f.integer(vr::numerics_steady_iterations, 100);
  f.integer(vr::numerics_max_inner_iterations, inner);
  f.real(vr::numerics_residual_drop, 30.0);  // never reached: exactly `inner` iterations per step
  f.integer(vr::numerics_threads, threads);
  if (fmi2ExitInitializationMode(f.c) != fmi2OK) {
    std::fprintf(stderr, "bench_aero_fmu: euler initialization failed\n");
    return 1;
  }
  // The core alone, as the model sets it up: grid in body axes (A = diag(-1, 1, -1)), the air
  // streaming at -V along body x.
  ae::AeroConfig cfg;
  const ae::Air air = cfg.air();
  ae::SolverOptions opt;
  opt.ref_length = 0.3;
  opt.threads = threads;
  ae::FreeStream inf;
  inf.rho = air.rho;
  inf.p = air.p;
  inf.V = {-air.V, 0.0, 0.0};
  ae::Solver s(ae::readGmsh(mesh), opt, inf);
  s.setBoundary("wall", ae::BoundaryKind::SlipWall);
  s.setBoundary("farfield", ae::BoundaryKind::FarField);
  s.setBoundary("symmetry", ae::BoundaryKind::Symmetry);
  std::vector<double> xb;
  for (const ae::Vec3& x : s.mesh().x) xb.insert(xb.end(), {-x[0], x[1], -x[2]});
  s.setNodePositions(xb);
  s.initializeFreeStream();
  s.solveSteady(100, 6);
  s.startUnsteady(0);
  const double h = 1e-4;
  std::vector<double> t_fmu, t_core;
  for (int k = 0; k < steps; ++k) {
    auto a = Clock::now();
    if (fmi2DoStep(f.c, k * h, h, fmi2True) != fmi2OK) return 1;
    auto b = Clock::now();
    s.setNextRigidTransform(ae::RigidTransform{});  // what the model does for a vehicle at rest
    s.step(h, inner, 30.0);
    auto c = Clock::now();
    t_fmu.push_back(seconds(a, b));
    t_core.push_back(seconds(b, c));
  }
  std::sort(t_fmu.begin(), t_fmu.end());
  std::sort(t_core.begin(), t_core.end());
  const double fmu = t_fmu[t_fmu.size() / 2], core = t_core[t_core.size() / 2];
  const int cells = s.mesh().nCells(), nodes = s.mesh().nNodes();
  std::printf("euler: %d cells, %d nodes, %d inner iterations per step, %d thread(s), median of %d steps\n", cells,
              nodes, inner, threads, steps);
  std::printf("euler: FMU doStep %.3f ms, core Solver::step %.3f ms; per cell %.3f us (FMU) %.3f us (core)\n",
              1e3 * fmu, 1e3 * core, 1e6 * fmu / cells, 1e6 * core / cells);
  std::printf("euler: FMU overhead %.2f %% of the step\n", 100 * (fmu - core) / fmu);

  // --- euler on a deforming grid: the packaged modes, eta_1 changing every step ---
  Fmu g;
  g.str(vr::model, "euler");
  g.str(vr::mesh_file, mesh);
  g.integer(vr::n_modes, 4);
  g.integer(vr::numerics_steady_iterations, 100);
  g.integer(vr::numerics_max_inner_iterations, inner);
  g.real(vr::numerics_residual_drop, 30.0);
  g.integer(vr::numerics_threads, threads);
  if (fmi2ExitInitializationMode(g.c) != fmi2OK) {
    std::fprintf(stderr, "bench_aero_fmu: euler (deforming) initialization failed\n");
    return 1;
  }
  ae::Solver d(ae::readGmsh(mesh), opt, inf);
  d.setBoundary("wall", ae::BoundaryKind::SlipWall);
  d.setBoundary("farfield", ae::BoundaryKind::FarField);
  d.setBoundary("symmetry", ae::BoundaryKind::Symmetry);
  d.setNodePositions(xb);
  d.initializeFreeStream();
  d.solveSteady(100, 6);
  d.startUnsteady(0);
  ae::WallSpec spec;
  spec.mesh_file = mesh;
  spec.modal_file = std::string(FLEXFLIGHT_AERO_RESOURCES) + "/plate_wing.modal";
  spec.n_modes = 4;
  spec.axes = "-x +y -z";
  spec.c_ref = 0.3;
  const ae::Wall wall(d.mesh(), spec);
  const ae::MeshDeformation def(d.mesh(), {"wall"}, {"symmetry"});
  std::vector<double> t_gfmu, t_def, t_qual, t_move, t_step;
  for (int k = 0; k < steps; ++k) {
    const double eta1 = 1e-3 * (k + 1);
    g.real(vr::eta_1, eta1);
    auto a = Clock::now();
    if (fmi2DoStep(g.c, k * h, h, fmi2True) != fmi2OK) return 1;
    auto b = Clock::now();
    std::vector<ae::Vec3> dw(d.mesh().nNodes(), ae::Vec3{0, 0, 0});
    const Eigen::MatrixXd& phi = wall.modeShapes();
    for (int i = 0; i < wall.nNodes(); ++i)
      dw[wall.meshNode(i)] = {-phi(3 * i, 0) * eta1, phi(3 * i + 1, 0) * eta1, -phi(3 * i + 2, 0) * eta1};
    const std::vector<ae::Vec3> x = def.positions(dw);
    auto c = Clock::now();
    ae::checkMeshQuality(d.mesh(), x);
    auto e = Clock::now();
    std::vector<double> xg;
    for (const ae::Vec3& p : x) xg.insert(xg.end(), {-p[0], p[1], -p[2]});
    d.setNextPositions(xg);
    auto q = Clock::now();
    d.step(h, inner, 30.0);
    auto r = Clock::now();
    t_gfmu.push_back(seconds(a, b));
    t_def.push_back(seconds(b, c));
    t_qual.push_back(seconds(c, e));
    t_move.push_back(seconds(e, q));
    t_step.push_back(seconds(q, r));
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  std::vector<double> t_core_all;
  for (int k = 0; k < steps; ++k) t_core_all.push_back(t_def[k] + t_qual[k] + t_move[k] + t_step[k]);
  const double gf = median(t_gfmu), gc = median(t_core_all);
  std::printf(
      "euler, deforming (4 modes, eta_1 changing): FMU doStep %.3f ms, core %.3f ms = deformation %.3f + quality "
      "%.3f + setNextPositions %.3f + step %.3f ms; per cell %.3f us (FMU) %.3f us (core)\n",
      1e3 * gf, 1e3 * gc, 1e3 * median(t_def), 1e3 * median(t_qual), 1e3 * median(t_move), 1e3 * median(t_step),
      1e6 * gf / cells, 1e6 * gc / cells);
  std::printf("euler, deforming: FMU overhead %.2f %% of the step\n", 100 * (gf - gc) / gf);
  return 0;
}
