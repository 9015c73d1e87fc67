// Timed driver: cost of one dual-time inner iteration (residual, second order with
// least-squares gradients and Venkatakrishnan limiter, Roe flux, plus one LU-SGS forward and
// backward sweep) per cell and per node, for 1 and 2 threads; memory per cell; on a moving
// grid, the cost of a physical step split into metrics/GCL (setNextPositions: metrics, volumes,
// least-squares matrices, swept volumes; setNextRigidTransform) and inner iterations.
// usage: aero_bench <mesh.msh> [iterations=20] [threads...=1 2]; env AERO_BENCH_VARIANTS
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "bench_process.hpp"
#include "flexflight/aero/solver.hpp"

using namespace flexflight::aero;
using flexflight::bench::cpuSeconds;
using flexflight::bench::statusKiB;

int run(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <mesh.msh> [iterations] [threads...]\n", argv[0]);
    return 2;
  }
  const std::string path = argv[1];
  const int iters = argc > 2 ? std::atoi(argv[2]) : 20;
  std::vector<int> threads;
  for (int k = 3; k < argc; ++k) threads.push_back(std::atoi(argv[k]));
  if (threads.empty()) threads = {1, 2};

  const long rss0 = statusKiB("VmRSS:");
  Mesh mesh = readGmsh(path);
  const int cells = mesh.nCells();
  const FreeStream inf = FreeStream::fromMach(0.8, 0.04, 0.0, 1e5, 288.15);
  SolverOptions opt;
  opt.cfl_inner = 50;
  Solver s(std::move(mesh), opt, inf);
  s.setBoundary("wall", BoundaryKind::SlipWall);
  s.setBoundary("farfield", BoundaryKind::FarField);
  // A smooth disturbance so that limiter and fluxes do real work.
  s.initialize([&](const Vec3& x, double* W) {
    const double b = std::exp(-20 * ((x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.5) * (x[1] - 0.5) + x[2] * x[2]));
    W[0] = inf.rho * (1 + 0.1 * b);
    W[1] = inf.V[0] * (1 - 0.3 * b);
    W[2] = inf.V[1];
    W[3] = inf.V[2] + 20 * b;
    W[4] = inf.p * (1 + 0.15 * b);
  });
  s.startUnsteady();
  const long rss1 = statusKiB("VmRSS:");
  const int nodes = s.dual().n_nodes;
  std::printf("mesh %s: %d cells, %d nodes, %d edges, %d colours, %d LU-SGS levels\n", path.c_str(), cells, nodes,
              s.dual().n_edges, s.dual().nColours(), s.dual().nLevels());
  std::printf("memory: %.0f B per cell (%.0f B per node), RSS growth %ld KiB\n", 1024.0 * (rss1 - rss0) / cells,
              1024.0 * (rss1 - rss0) / nodes, rss1 - rss0);
  const std::vector<double> U0 = s.state();
  struct Variant {
    const char* name;
    EdgeLoop edges;
    SweepParallel sweep;
  };
  const Variant variants[] = {{"gather+levels", EdgeLoop::Gather, SweepParallel::Levels},
                              {"coloured+levels", EdgeLoop::Coloured, SweepParallel::Levels},
                              {"gather+blocks", EdgeLoop::Gather, SweepParallel::Blocks}};
  // AERO_BENCH_VARIANTS=gather+blocks,... restricts the variants (large meshes).
  const char* only = std::getenv("AERO_BENCH_VARIANTS");
  for (const Variant& v : variants) {
    if (only && !std::strstr(only, v.name)) continue;
    SolverOptions o = s.options();
    o.edge_loop = v.edges;
    o.sweep_parallel = v.sweep;
    double t1 = 0;
    for (int nt : threads) {
      o.threads = nt;
      s.setOptions(o);
      s.setState(U0);
      s.startUnsteady();
      s.step(1e-4, 3, 100);  // warm-up
      // Best of three timed runs (wall clock): the machine is shared.
      double per_it = 1e300, cpu_it = 0;
      int inner = 0;
      for (int rep = 0; rep < 3; ++rep) {
        s.setState(U0);
        s.startUnsteady();
        const double c0 = cpuSeconds();
        const auto a = std::chrono::steady_clock::now();
        const auto r = s.step(1e-4, iters, 100);
        const auto b = std::chrono::steady_clock::now();
        const double wall = std::chrono::duration<double>(b - a).count() / r.inner;
        if (wall < per_it) {
          per_it = wall;
          cpu_it = (cpuSeconds() - c0) / r.inner;
        }
        inner = r.inner;
      }
      if (nt == threads.front()) t1 = per_it * nt;
      std::printf(
          "%-16s threads %d: %d inner its, %.4f s/it, %.3f us/cell, %.3f us/node, efficiency %.0f %%, "
          "CPU %.3f us/cell\n",
          v.name, nt, inner, per_it, 1e6 * per_it / cells, 1e6 * per_it / nodes, 100.0 * t1 / (per_it * nt),
          1e6 * cpu_it / cells);
    }
  }
  // Moving grid (1 thread): metrics/GCL of a deforming and of a rigidly moving grid, then a
  // physical step of 10 inner iterations on the deforming grid.
  {
    SolverOptions o = s.options();
    o.threads = 1;
    o.edge_loop = EdgeLoop::Gather;
    o.sweep_parallel = SweepParallel::Levels;
    s.setOptions(o);
    const std::vector<double> x0 = s.geometry().x();
    std::vector<double> x(x0.size());
    auto deform = [&](double t) {
      for (std::size_t i = 0; i < x0.size() / 3; ++i) {
        const double w = 1e-3 * t * std::sin(3 * x0[3 * i]) * std::sin(3 * x0[3 * i + 1]) * std::sin(3 * x0[3 * i + 2]);
        x[3 * i] = x0[3 * i] + w;
        x[3 * i + 1] = x0[3 * i + 1] - w;
        x[3 * i + 2] = x0[3 * i + 2] + 0.5 * w;
      }
      return x;
    };
    auto best = [&](auto&& f) {
      double wall = 1e300, cpu = 0;
      for (int rep = 0; rep < 3; ++rep) {
        const double c0 = cpuSeconds();
        const auto a = std::chrono::steady_clock::now();
        f(rep);
        const double w = std::chrono::duration<double>(std::chrono::steady_clock::now() - a).count();
        if (w < wall) {
          wall = w;
          cpu = cpuSeconds() - c0;
        }
      }
      return std::make_pair(wall, cpu);
    };
    s.setState(U0);
    s.startUnsteady();
    // One untimed call each first: the moving pass's cell copy and spare arrays, the rigid
    // steps' face moments are built once per run.
    s.setNextPositions(deform(0.5));
    s.setNextRigidTransform(RigidTransform::about({0.5, 0.5, 0.5}, {0, 0, 1}, 5e-4, {1e-3, 0, 0}));
    s.startUnsteady();
    const auto def = best([&](int rep) { s.setNextPositions(deform(rep + 1)); });
    const auto rig = best([&](int rep) {
      s.setNextRigidTransform(RigidTransform::about({0.5, 0.5, 0.5}, {0, 0, 1}, 1e-3 * (rep + 1), {1e-3, 0, 0}));
    });
    s.setState(U0);
    s.startUnsteady();
    s.setNextPositions(deform(1));
    const auto stp = best([&](int) {
      s.setState(U0);
      s.step(1e-4, 10, 100);
    });
    const double inner = stp.second / 10;
    std::printf(
        "moving grid, 1 thread: metrics+GCL (setNextPositions) %.4f s, %.3f us/cell (CPU); rigid "
        "(setNextRigidTransform) %.4f s, %.3f us/cell (CPU); inner iteration %.3f us/cell (CPU); "
        "metrics+GCL = %.1f %% of a 10-inner-iteration step (rigid %.1f %%)\n",
        def.first, 1e6 * def.second / cells, rig.first, 1e6 * rig.second / cells, 1e6 * inner / cells,
        100 * def.second / (def.second + stp.second), 100 * rig.second / (rig.second + stp.second));
  }
  return 0;
}

// A rejected mesh (MeshError naming the file and byte) or a solver error ends the driver with
// its message and exit 1, as flexflight does, not with an uncaught exception (SIGABRT).
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", "aero_bench", e.what());
    return 1;
  }
}
