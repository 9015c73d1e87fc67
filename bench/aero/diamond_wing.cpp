// Peer benchmark (timed, not a test): steady Mach 2 inviscid flow past the diamond half wing of
// ../shared/bench/diamond-wing-m2 (OpenFOAM rhoCentralFoam measured there: 165 s serial until the
// drag stays within 0.1 % of its final value, Fx = 5.163e-3). Same non-dimensionalisation as the
// OpenFOAM case: p = 1, rho = 1.4 (c = 1), |U| = 2, drag = Fx on the half wing with p_ref = 1.
// Local pseudo-time stepping with LU-SGS and CFL ramping, second order; the run goes to a deep
// residual drop, then the iteration after which the drag stays within `tol` of its final value
// is found from the history and its wall time reported.
// usage: diamond_wing <mesh.msh> [--flux roe|ausm+up] [--max-iter N] [--orders X] [--cfl C]
//                     [--cfl-max C] [--growth G] [--tol T] [--csv file] [--threads 1,2]
//                     [--sweep levels|blocks] [--no-limiter] [--venkat-k K]
//                     [--linear lusgs|implicit] [--krylov-tol T] [--wall-csv file]
//                     [--wall-pressure reconstructed|nodal] [--wall-flux nodal|reconstructed]
// --wall-pressure: how the drag integrates the wall pressure (WallPressure in solver.hpp; the
// default, reconstructed, halves the first-order error at the sharp edges; nodal is the force
// the scheme's wall flux applies by default). Both drags are printed.
// --wall-flux: the pressure of the scheme's own slip-wall and symmetry fluxes
// (SolverOptions::wall_pressure; default nodal).
// --wall-csv writes the body's wall vertices (x, y, z, p, area vector S): the pressure behind the
// drag, e.g. at the sharp edges (docs/aero.md).
// --linear implicit: the block-implicit solver (ILU(0)/FGMRES) with its adaptive CFL from the
// same initial CFL; the CPU time (user + sys of the process, all threads) is reported beside the
// wall time, which a shared machine makes meaningless.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include "bench_process.hpp"
#include "flexflight/aero/sharp_edges.hpp"
#include "flexflight/aero/solver.hpp"

using namespace flexflight::aero;
using flexflight::bench::cpuSeconds;
using flexflight::bench::loadAverage;
using flexflight::bench::statusKiB;

namespace {
struct Sample {
  int iteration;
  double wall, cpu, residual, cfl, Fx, Fy, Fz;
};

struct RunResult {
  std::vector<Sample> hist;
  double setup_wall = 0;  // Solver construction (renumbering, dual metrics) + initial state
  long rss_growth_kib = 0;
  int iterations = 0;
  double residual_drop = 0;
};

const char* arg(int& k, int argc, char** argv) {
  if (k + 1 >= argc) {
    std::fprintf(stderr, "diamond_wing: option %s needs a value\n", argv[k]);
    std::exit(2);
  }
  return argv[++k];
}
}  // namespace

int run(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: %s <mesh.msh> [--flux roe|ausm+up] [--max-iter N] [--orders X] [--cfl C] [--cfl-max C]"
                 " [--growth G] [--tol T] [--csv file] [--threads 1,2] [--sweep levels|blocks]"
                 " [--no-limiter] [--venkat-k K] [--linear lusgs|implicit] [--krylov-tol T] [--wall-csv file]"
                 " [--wall-pressure reconstructed|nodal] [--wall-flux nodal|reconstructed] [--sharp-edges DEG]\n",
                 argv[0]);
    return 2;
  }
  const std::string path = argv[1];
  SolverOptions opt;  // Roe, second order, Venkatakrishnan, LU-SGS
  int max_iter = 3000;
  double orders = 8, tol = 1e-3, sharp_deg = 0;
  std::string csv, wall_csv;
  WallPressure wall_pressure = WallPressure::Reconstructed;
  std::vector<int> threads{1, 2};
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    if (a == "--flux")
      opt.flux = fluxSchemeFromName(arg(k, argc, argv));
    else if (a == "--max-iter")
      max_iter = std::atoi(arg(k, argc, argv));
    else if (a == "--orders")
      orders = std::atof(arg(k, argc, argv));
    else if (a == "--cfl")
      opt.cfl = std::atof(arg(k, argc, argv));
    else if (a == "--cfl-max")
      opt.cfl_max = std::atof(arg(k, argc, argv));
    else if (a == "--growth")
      opt.cfl_growth = std::atof(arg(k, argc, argv));
    else if (a == "--tol")
      tol = std::atof(arg(k, argc, argv));
    else if (a == "--no-limiter")
      opt.limiter = false;
    else if (a == "--venkat-k")
      opt.venkat_K = std::atof(arg(k, argc, argv));
    else if (a == "--csv")
      csv = arg(k, argc, argv);
    else if (a == "--wall-csv")
      wall_csv = arg(k, argc, argv);
    else if (a == "--wall-pressure") {
      const std::string v = arg(k, argc, argv);
      if (v != "reconstructed" && v != "nodal") {
        std::fprintf(stderr, "diamond_wing: --wall-pressure '%s' unknown, use reconstructed or nodal\n", v.c_str());
        return 2;
      }
      wall_pressure = v == "nodal" ? WallPressure::Nodal : WallPressure::Reconstructed;
    } else if (a == "--wall-flux") {
      const std::string v = arg(k, argc, argv);
      if (v != "reconstructed" && v != "nodal") {
        std::fprintf(stderr, "diamond_wing: --wall-flux '%s' unknown, use nodal or reconstructed\n", v.c_str());
        return 2;
      }
      opt.wall_pressure = v == "nodal" ? WallPressure::Nodal : WallPressure::Reconstructed;
    } else if (a == "--krylov-tol")
      opt.krylov_tolerance = std::atof(arg(k, argc, argv));
    else if (a == "--linear") {
      const std::string v = arg(k, argc, argv);
      if (v != "lusgs" && v != "implicit") {
        std::fprintf(stderr, "diamond_wing: --linear '%s' unknown, use lusgs or implicit\n", v.c_str());
        return 2;
      }
      opt.linear_solver = v == "implicit" ? LinearSolverKind::BlockImplicit : LinearSolverKind::LuSgs;
      if (v == "implicit") opt.cfl_max = 1e5;  // the adaptive ramp's ceiling
    } else if (a == "--sweep") {
      const std::string v = arg(k, argc, argv);
      if (v != "levels" && v != "blocks") {
        std::fprintf(stderr, "diamond_wing: --sweep '%s' unknown, use levels or blocks\n", v.c_str());
        return 2;
      }
      opt.sweep_parallel = v == "blocks" ? SweepParallel::Blocks : SweepParallel::Levels;
    } else if (a == "--sharp-edges")
      sharp_deg = std::atof(arg(k, argc, argv));
    else if (a == "--threads") {
      threads.clear();
      for (const std::string& t : flexflight::bench::splitCommas(arg(k, argc, argv)))
        threads.push_back(std::atoi(t.c_str()));
    } else {
      std::fprintf(stderr, "diamond_wing: unknown option '%s'\n", a.c_str());
      return 2;
    }
  }

  const long rss0 = statusKiB("VmRSS:");
  const auto tr0 = std::chrono::steady_clock::now();
  Mesh mesh = readGmsh(path);
  const SharpEdgeSplit split = splitSharpEdges(mesh, {"body"}, sharp_deg * M_PI / 180);
  const double read_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - tr0).count();
  const int cells = mesh.nCells();
  // OpenFOAM case units: p = 1, T = 1 with the forwardStep gas -> rho = 1.4, c = 1; M = 2.
  FreeStream inf;
  inf.rho = 1.4;
  inf.V = {2.0, 0.0, 0.0};
  inf.p = 1.0;
  const double q = 0.5 * inf.rho * 4.0, S_ref = 0.5;

  std::printf("mesh %s: %d cells, %d nodes; read %.2f s\n", path.c_str(), cells, int(mesh.x.size()), read_wall);
  if (sharp_deg > 0)
    std::printf("sharp edges (> %g deg): %d nodes split, %d copies, %d split faces, %d left whole%s%s\n", sharp_deg,
                split.nodes, split.copies, split.faces, split.refused, split.refused ? ": " : "",
                split.why_refused.c_str());
  std::printf(
      "flux %s, order %d, limiter %s (K %g), %s, cfl %g -> %g (x%g), stop at %g decades or "
      "%d iterations, tolerance %g\n",
      opt.flux == FluxScheme::Roe ? "roe" : "ausm+up", opt.order, opt.limiter ? "on" : "off", opt.venkat_K,
      opt.linear_solver == LinearSolverKind::BlockImplicit
          ? "block-implicit ILU(0)/FGMRES"
          : (opt.sweep_parallel == SweepParallel::Blocks ? "LU-SGS sweeps blocks" : "LU-SGS sweeps levels"),
      opt.cfl, opt.cfl_max, opt.cfl_growth, orders, max_iter, tol);

  std::vector<RunResult> runs;
  for (int nt : threads) {
    RunResult rr;
    opt.threads = nt;
    const long rssa = statusKiB("VmRSS:");
    const auto t0 = std::chrono::steady_clock::now();
    Solver s(Mesh(mesh), opt, inf);
    s.setBoundary("inlet", BoundaryKind::SupersonicInflow);
    s.setBoundary("outlet", BoundaryKind::SupersonicOutflow);
    s.setBoundary("symmetry", BoundaryKind::Symmetry);
    // Sides and top: the bow waves leave through them (Mach angle 30 deg), so a characteristic
    // far field, not an imposed free stream that would reflect them.
    s.setBoundary("farfield", BoundaryKind::FarField);
    s.setBoundary("body", BoundaryKind::SlipWall);
    s.initializeFreeStream();
    const auto t1 = std::chrono::steady_clock::now();
    const double c1 = cpuSeconds();
    rr.setup_wall = std::chrono::duration<double>(t1 - t0).count();
    rr.rss_growth_kib = statusKiB("VmRSS:") - rssa;
    const auto res = s.solveSteady(max_iter, orders, [&](const IterationRecord& r) {
      const Loads L = s.loads({"body"}, {0, 0, 0}, inf.p, wall_pressure);
      const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - t1).count();
      rr.hist.push_back({r.iteration, w, cpuSeconds() - c1, r.residual, r.cfl, L.force[0], L.force[1], L.force[2]});
    });
    rr.iterations = res.iterations;
    rr.residual_drop = std::log10(res.residual0 / res.residual);
    const double D = rr.hist.back().Fx;
    // First iteration after which |D_i - D| <= tol |D| for every later i.
    std::size_t k = rr.hist.size();
    while (k > 0 && std::fabs(rr.hist[k - 1].Fx - D) <= tol * std::fabs(D)) --k;
    const Sample& settled = rr.hist[k < rr.hist.size() ? k : rr.hist.size() - 1];
    std::printf(
        "threads %d: setup %.2f s; %d iterations (%.2f decades, converged %s) in %.2f s = %.3f us/cell/it;\n"
        "  drag Fx = %.6e (Cd = %.6e, Fy = %.2e, Fz = %.4e); settled within %.2g %% at iteration %d, "
        "%.2f s solve (%.2f s incl. read + setup)\n",
        nt, rr.setup_wall, rr.iterations, rr.residual_drop, res.converged ? "yes" : "no", rr.hist.back().wall,
        1e6 * rr.hist.back().wall / (rr.iterations > 0 ? rr.iterations : 1) / cells, D, D / (q * S_ref),
        rr.hist.back().Fy, rr.hist.back().Fz, 100 * tol, settled.iteration, settled.wall,
        settled.wall + rr.setup_wall + read_wall);
    std::printf("  CPU (user+sys, all threads): %.2f s to the end, %.2f s to the settled drag; load %s\n",
                rr.hist.back().cpu, settled.cpu, loadAverage().c_str());
    std::printf("  wall pressure: nodal Fx = %.6e, reconstructed Fx = %.6e\n",
                s.loads({"body"}, {0, 0, 0}, inf.p, WallPressure::Nodal).force[0],
                s.loads({"body"}, {0, 0, 0}, inf.p, WallPressure::Reconstructed).force[0]);
    std::printf("  memory: solver+mesh copy RSS growth %.0f B per cell (at set-up); linear solver %.0f B per cell\n",
                1024.0 * rr.rss_growth_kib / cells, double(s.linearSolverBytes()) / cells);
    std::fflush(stdout);
    if (!csv.empty() && runs.empty()) {
      std::ofstream f(csv);
      f << "iteration,wall_s,residual,cfl,Fx,Fy,Fz\n";
      f.precision(12);
      for (const Sample& h : rr.hist)
        f << h.iteration << ',' << h.wall << ',' << h.residual << ',' << h.cfl << ',' << h.Fx << ',' << h.Fy << ','
          << h.Fz << '\n';
    }
    if (!wall_csv.empty() && runs.empty()) {
      std::ofstream f(wall_csv);
      f << "x,y,z,p,Sx,Sy,Sz\n";
      f.precision(12);
      const DualMesh& d = s.dual();
      const int body = s.geometry().mesh().marker("body");
      for (int b = 0; b < d.n_bvert; ++b) {
        if (d.bv_marker[b] != body) continue;
        const int i = d.bv_node[b];
        f << d.xyz[3 * i] << ',' << d.xyz[3 * i + 1] << ',' << d.xyz[3 * i + 2] << ',' << s.pressure(i) << ','
          << d.bv_S[3 * b] << ',' << d.bv_S[3 * b + 1] << ',' << d.bv_S[3 * b + 2] << '\n';
      }
    }
    runs.push_back(std::move(rr));
  }
  for (std::size_t r = 1; r < runs.size(); ++r) {
    const double a = runs[0].hist.back().Fx, b = runs[r].hist.back().Fx;
    std::printf("drag threads %d vs %d: relative difference %.3e (%s)\n", threads[0], threads[r],
                std::fabs(a - b) / std::fabs(a), a == b ? "bitwise equal" : "differs");
  }
  std::printf("memory: process peak RSS %.0f B per cell (baseline before mesh read %ld KiB)\n",
              1024.0 * statusKiB("VmHWM:") / cells, rss0);
  return 0;
}

// A rejected mesh (MeshError naming the file and byte) or a solver error ends the driver with
// its message and exit 1, as flexflight does, not with an uncaught exception (SIGABRT).
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", "aero_diamond_wing", e.what());
    return 1;
  }
}
