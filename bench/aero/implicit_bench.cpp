// Block-implicit solver against LU-SGS (timed driver, not a test) on the AGARD 445.6 wing
// (tests/unit/aero/geo/agard445.geo; run_implicit.sh meshes it): steady M 0.96, alpha 1 deg, to 8
// decades, CPU time (user + sys of the process, all threads; the machine is shared, so wall time
// is not compared) for 1 and 2 threads; memory per cell; then the cost of one physical step of a
// flutter-like run (rigid pitching about the root quarter chord at the first torsion frequency
// 38.165 Hz, 0.5 deg, 200 steps per cycle): inner iterations to 3 decades x CPU each.
// --eigen: also solve one dual-time matrix of the converged state with Eigen's IncompleteLUT +
// BiCGSTAB on the same matrix as a scalar CSR (double), against block ILU(0) + FGMRES: time,
// iterations and memory of each.
// usage: implicit_bench <agard445.msh> [--threads 1,2] [--steps N] [--max-inner N] [--solvers lusgs,implicit]
//                       [--eigen 1]
#include <Eigen/IterativeLinearSolvers>
#include <Eigen/Sparse>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "bench_process.hpp"
#include "flexflight/aero/solver.hpp"

using namespace flexflight::aero;
using flexflight::bench::cpuSeconds;
using flexflight::bench::loadAverage;
using flexflight::bench::statusKiB;

namespace {
SolverOptions options(bool implicit, int threads) {
  SolverOptions opt;  // Roe, second order, Venkatakrishnan
  opt.threads = threads;
  opt.ref_length = 0.558698;
  if (implicit) {  // as tests/unit/aero/test_implicit.cpp
    opt.linear_solver = LinearSolverKind::BlockImplicit;
    opt.cfl = 10;
    opt.cfl_max = 1e5;
    opt.cfl_growth = 1.5;
  }
  return opt;
}
// One matrix of the pitching run (V c0/dt on the diagonal, no pseudo-time term) at the state of
// s, solved for the right-hand side -R by both solvers.
void eigenComparison(const Solver& s, const Mesh& mesh, double dt) {
  const DualMesh& d = s.dual();
  const int n = d.n_nodes;
  const FreeStream& f = s.freeStream();
  const BlockPattern p = BlockPattern::fromGraph(n, d.adj_ptr, d.adj_node);
  BlockMatrix A(&p);
  s.assembleJacobian(1.5 / dt, A);
  // Right-hand side: a smooth field in free-stream units.
  const int N = kNVar * n;
  std::vector<double> b(N), x(N);
  for (int k = 0; k < N; ++k) b[k] = std::sin(0.01 * k) * (k % kNVar == 4 ? f.p : f.rho * 300);
  auto seconds = [](auto t0) { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
  {
    const double c0 = cpuSeconds();
    BlockIlu0 ilu;
    ilu.factor(A, d.level_ptr, 1);
    const BlockOperator op(A, 1);
    const BlockOperator pc(ilu, 1);
    const double c1 = cpuSeconds();
    Fgmres g;
    KrylovOptions ko;
    ko.tolerance = 1e-6;
    ko.max_iterations = 200;
    const KrylovResult r = g.solve(op, pc, N, b.data(), x.data(), ko);
    const double c2 = cpuSeconds();
    std::printf(
        "block ILU(0) + FGMRES(10), float blocks: factor %.3f s, solve to 1e-6 %.3f s CPU, %d iterations; "
        "matrix %.0f B/cell, ILU %.0f B/cell, Krylov %.0f B/cell\n",
        c1 - c0, c2 - c1, r.iterations, double(A.bytes()) / mesh.nCells(), double(ilu.bytes()) / mesh.nCells(),
        double(g.bytes()) / mesh.nCells());
  }
  {
    using Sp = Eigen::SparseMatrix<double, Eigen::RowMajor>;
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(static_cast<std::size_t>(kBlock) * p.nBlocks());
    for (int i = 0; i < n; ++i)
      for (int a = p.row_ptr[i]; a < p.row_ptr[i + 1]; ++a)
        for (int r = 0; r < kNVar; ++r)
          for (int c = 0; c < kNVar; ++c)
            t.emplace_back(kNVar * i + r, kNVar * p.col[a] + c, A.block(a)[kNVar * r + c]);
    const long rss0 = statusKiB("VmRSS:");
    Sp M(N, N);
    M.setFromTriplets(t.begin(), t.end());
    t.clear();
    t.shrink_to_fit();
    const std::size_t mat_bytes = M.nonZeros() * (sizeof(double) + sizeof(int)) + (N + 1) * sizeof(int);
    const double c0 = cpuSeconds();
    const auto w0 = std::chrono::steady_clock::now();
    Eigen::BiCGSTAB<Sp, Eigen::IncompleteLUT<double>> solver;
    solver.setTolerance(1e-6);
    solver.setMaxIterations(200);
    solver.compute(M);
    const double c1 = cpuSeconds();
    const long rss1 = statusKiB("VmRSS:");
    Eigen::VectorXd xe = solver.solve(Eigen::Map<const Eigen::VectorXd>(b.data(), N));
    const double c2 = cpuSeconds();
    std::printf(
        "Eigen IncompleteLUT (defaults) + BiCGSTAB, double scalar CSR: factor %.3f s, solve %.3f s CPU "
        "(%.2f s wall), %ld iterations, error %.2e; matrix %.0f B/cell, ILUT RSS growth %.0f B/cell\n",
        c1 - c0, c2 - c1, seconds(w0), long(solver.iterations()), solver.error(), double(mat_bytes) / mesh.nCells(),
        1024.0 * std::max(0L, rss1 - rss0) / mesh.nCells() - double(mat_bytes) / mesh.nCells());
  }
}
}  // namespace

int run(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr,
                 "usage: %s <agard445.msh> [--threads 1,2] [--steps N] [--max-inner N] [--solvers lusgs,implicit]\n",
                 argv[0]);
    return 2;
  }
  std::vector<int> threads{1, 2};
  std::vector<std::string> solvers{"lusgs", "implicit"};
  int steps = 6, max_inner = 200, max_iter = 5000;
  bool eigen = false;
  for (int k = 2; k < argc; ++k) {
    const std::string a = argv[k];
    if (k + 1 >= argc) {
      std::fprintf(stderr, "implicit_bench: option %s needs a value\n", a.c_str());
      return 2;
    }
    const std::string v = argv[++k];
    if (a == "--threads") {
      threads.clear();
      for (const auto& t : flexflight::bench::splitCommas(v)) threads.push_back(std::atoi(t.c_str()));
    } else if (a == "--solvers") {
      solvers = flexflight::bench::splitCommas(v);
    } else if (a == "--steps") {
      steps = std::atoi(v.c_str());
    } else if (a == "--max-inner") {
      max_inner = std::atoi(v.c_str());
    } else if (a == "--eigen") {
      eigen = v == "1";
    } else if (a == "--max-iter") {
      max_iter = std::atoi(v.c_str());
    } else {
      std::fprintf(stderr, "implicit_bench: unknown option '%s'\n", a.c_str());
      return 2;
    }
  }
  const Mesh mesh = readGmsh(argv[1]);
  const int cells = mesh.nCells();
  const FreeStream inf = FreeStream::fromMach(0.96, M_PI / 180, 0, 1e5, 288.15);
  std::printf("mesh %s: %d cells, %zu nodes; load %s\n", argv[1], cells, mesh.x.size(), loadAverage().c_str());
  for (const std::string& name : solvers) {
    if (name != "lusgs" && name != "implicit") {
      std::fprintf(stderr, "implicit_bench: solver '%s' unknown, use lusgs or implicit\n", name.c_str());
      return 2;
    }
    for (int nt : threads) {
      const long rss0 = statusKiB("VmRSS:");
      Solver s(Mesh(mesh), options(name == "implicit", nt), inf);
      s.setBoundary("farfield", BoundaryKind::FarField);
      s.setBoundary("symmetry", BoundaryKind::Symmetry);
      s.setBoundary("wing", BoundaryKind::SlipWall);
      const double c0 = cpuSeconds();
      const auto r = s.solveSteady(max_iter, 8);
      const double c1 = cpuSeconds();
      const long rss1 = statusKiB("VmRSS:");
      std::printf(
          "%-8s threads %d: steady %d iterations (%d FGMRES), %.2f decades, CPU %.2f s = %.3f us/cell/it; "
          "load %s\n",
          name.c_str(), nt, r.iterations, r.linear_iterations, std::log10(r.residual0 / r.residual), c1 - c0,
          1e6 * (c1 - c0) / cells / std::max(1, r.iterations), loadAverage().c_str());
      std::printf(
          "         memory: solver RSS growth %.0f B/cell (linear solver %.0f B/cell), process peak %.0f B/cell\n",
          1024.0 * (rss1 - rss0) / cells, double(s.linearSolverBytes()) / cells, 1024.0 * statusKiB("VmHWM:") / cells);
      const double f = 38.165, dt = 1 / (200 * f), amp = 0.5 * M_PI / 180;
      if (eigen && name == "implicit" && nt == threads.front()) eigenComparison(s, mesh, dt);
      // Physical steps of the pitching wing from the steady state.
      s.startUnsteady();
      int inner = 0, lin = 0;
      double worst = 1e9;
      const double c2 = cpuSeconds();
      for (int n = 1; n <= steps; ++n) {
        s.setNextRigidTransform(
            RigidTransform::about({0.25 * 0.558698, 0, 0}, {0, 1, 0}, amp * std::sin(2 * M_PI * f * n * dt)));
        const auto st = s.step(dt, max_inner, 3);
        inner += st.inner;
        lin += st.linear_iterations;
        worst = std::min(worst, std::log10(st.residual0 / st.residual));
      }
      const double c3 = cpuSeconds();
      std::printf(
          "         dual time dt = T/200: %.1f inner iterations per step (%.1f FGMRES), >= %.2f decades, "
          "CPU %.3f s per step = %.1f ms per inner iteration; load %s\n",
          double(inner) / steps, double(lin) / steps, worst, (c3 - c2) / steps, 1e3 * (c3 - c2) / inner,
          loadAverage().c_str());
      std::fflush(stdout);
    }
  }
  return 0;
}

int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "implicit_bench: %s\n", e.what());
    return 1;
  }
}
