// Bitwise fingerprint of the aero core: runs a fixed set of short cases covering every scheme
// option (Roe / AUSM+-up, first / second order, limiter, the edge loops and sweeps, 1 and 2
// threads, steady and variable-step BDF2, perturbed node positions) and prints an FNV-1a hash
// of the final state and of the residual history of each. A refactoring that claims "same
// results bit for bit" must print the same lines before and after.
// usage: aero_fingerprint <directory with the test meshes (build/tests/unit/aero/meshes)>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "flexflight/aero/solver.hpp"

using namespace flexflight::aero;

namespace {
struct Hash {
  std::uint64_t h = 1469598103934665603ull;
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t k = 0; k < n; ++k) h = (h ^ b[k]) * 1099511628211ull;
  }
  void add(double v) { add(&v, sizeof v); }
  void add(const std::vector<double>& v) { add(v.data(), v.size() * sizeof(double)); }
};

std::string dir;

void report(const char* name, const Solver& s, const Hash& history) {
  Hash st;
  st.add(s.state());
  std::printf("%-36s state %016llx history %016llx rho[0] %.17g\n", name, static_cast<unsigned long long>(st.h),
              static_cast<unsigned long long>(history.h), s.state()[0]);
}

void wedge(FluxScheme flux, int order, SweepParallel sweep, int threads, const char* name) {
  SolverOptions opt;
  opt.flux = flux;
  opt.order = order;
  opt.sweep_parallel = sweep;
  opt.threads = threads;
  opt.cfl = 5;
  opt.cfl_max = 1e3;
  opt.cfl_growth = 1.2;
  FreeStream inf;
  inf.p = 1.0 / 1.4;
  inf.V = {2.0, 0, 0};
  Solver s(readGmsh(dir + "/wedge.msh"), opt, inf);
  s.setBoundary("inflow", BoundaryKind::SupersonicInflow);
  s.setBoundary("outflow", BoundaryKind::SupersonicOutflow);
  s.setBoundary("top", BoundaryKind::FarField);
  s.setBoundary("wall", BoundaryKind::SlipWall);
  s.setBoundary("symmetry", BoundaryKind::Symmetry);
  Hash h;
  s.solveSteady(60, 12, [&](const IterationRecord& r) {
    h.add(r.residual);
    h.add(r.cfl);
  });
  report(name, s, h);
  // Printed apart: the loads read the pressure through the gas model's conversion.
  const Loads L = s.loads({"wall"}, {0, 0, 0}, inf.p);
  std::printf("%-36s force %.17g %.17g\n", name, L.force[0], L.force[1]);
}

void box(EdgeLoop edges, SweepParallel sweep, int threads, bool moved, const char* name) {
  SolverOptions opt;
  opt.threads = threads;
  opt.edge_loop = edges;
  opt.sweep_parallel = sweep;
  const FreeStream inf = FreeStream::fromMach(0.7, 0.05, 0.02, 1e5, 300);
  Solver s(readGmsh(dir + "/box_fine.msh"), opt, inf);
  for (const char* b : {"xmin", "xmax", "ymin", "ymax"}) s.setBoundary(b, BoundaryKind::FarField);
  s.setBoundary("zmin", BoundaryKind::SlipWall);
  s.setBoundary("zmax", BoundaryKind::Symmetry);
  if (moved) {
    // Smooth interior displacement (boundary nodes stay on their planes).
    std::vector<double> x = s.dual().xyz;
    for (std::size_t i = 0; i < x.size() / 3; ++i) {
      const double a = x[3 * i], b = x[3 * i + 1], c = x[3 * i + 2];
      const double bump = 0.03 * std::sin(M_PI * a) * std::sin(M_PI * b) * std::sin(M_PI * c);
      x[3 * i] += bump;
      x[3 * i + 1] -= 0.5 * bump;
      x[3 * i + 2] += bump;
    }
    s.setNodePositions(x);
  }
  s.initialize([&](const Vec3& x, double* W) {
    const double b = std::exp(-20 * ((x[0] - 0.5) * (x[0] - 0.5) + (x[1] - 0.4) * (x[1] - 0.4)));
    W[0] = inf.rho * (1 + 0.2 * b);
    W[1] = inf.V[0] * (1 - 0.5 * b);
    W[2] = inf.V[1];
    W[3] = inf.V[2] + 30 * b;
    W[4] = inf.p * (1 + 0.3 * b);
  });
  Hash h;
  s.solveSteady(10, 12, [&](const IterationRecord& r) { h.add(r.residual); });
  s.startUnsteady();
  for (double dt : {1e-4, 1e-4, 5e-5}) {
    const auto r = s.step(dt, 5, 12);
    h.add(r.residual0);
    h.add(r.residual);
  }
  h.add(s.residual());
  report(name, s, h);
}

void tube(int order, bool limiter, FluxScheme flux, const char* name) {
  SolverOptions opt;
  opt.order = order;
  opt.limiter = limiter;
  opt.flux = flux;
  opt.cfl_inner = 1e3;
  FreeStream inf;
  inf.V = {0.3, 0, 0};  // AUSM+-up's low-Mach scaling needs M_inf > 0
  Solver s(readGmsh(dir + "/tube_50.msh"), opt, inf);
  for (const char* b : {"left", "right", "sides"}) s.setBoundary(b, BoundaryKind::SlipWall);
  s.initialize([](const Vec3& x, double* W) {
    W[0] = x[0] < 0.5 ? 1.0 : 0.125;
    W[1] = W[2] = W[3] = 0;
    W[4] = x[0] < 0.5 ? 1.0 : 0.1;
  });
  s.startUnsteady();
  Hash h;
  for (int k = 0; k < 8; ++k) {
    const auto r = s.step(k % 3 == 2 ? 0.002 : 0.004, 12, 3);
    h.add(r.residual0);
    h.add(r.residual);
    h.add(double(r.inner));
  }
  report(name, s, h);
}

void bump(FluxScheme flux, const char* name) {
  SolverOptions opt;
  opt.flux = flux;
  opt.limiter = false;
  opt.cfl = 10;
  opt.cfl_max = 1e3;
  opt.cfl_growth = 1.2;
  FreeStream inf;
  inf.p = 1 / 1.4;
  inf.V = {0.5, 0, 0};
  Solver s(readGmsh(dir + "/bump_1.msh"), opt, inf);
  for (const char* b : {"inlet", "outlet", "top"}) s.setBoundary(b, BoundaryKind::FarField);
  s.setBoundary("wall", BoundaryKind::SlipWall);
  s.setBoundary("symmetry", BoundaryKind::Symmetry);
  Hash h;
  s.solveSteady(80, 12, [&](const IterationRecord& r) { h.add(r.residual); });
  report(name, s, h);
}
}  // namespace

int run(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s <mesh directory>\n", argv[0]);
    return 2;
  }
  dir = argv[1];
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  wedge(FluxScheme::Roe, 2, SweepParallel::Levels, 1, "wedge roe o2 levels t1");
  wedge(FluxScheme::AusmPlusUp, 2, SweepParallel::Levels, 2, "wedge ausm o2 levels t2");
  wedge(FluxScheme::Roe, 1, SweepParallel::Blocks, 1, "wedge roe o1 blocks t1");
  box(EdgeLoop::Gather, SweepParallel::Levels, 1, false, "box gather levels t1");
  box(EdgeLoop::Coloured, SweepParallel::Levels, 2, false, "box coloured levels t2");
  box(EdgeLoop::Gather, SweepParallel::Blocks, 2, true, "box gather blocks t2 moved");
  tube(2, true, FluxScheme::Roe, "tube roe o2 limited bdf2");
  tube(2, false, FluxScheme::AusmPlusUp, "tube ausm o2 bdf2");
  tube(1, false, FluxScheme::Roe, "tube roe o1 bdf2");
  bump(FluxScheme::Roe, "bump roe o2 unlimited");
  bump(FluxScheme::AusmPlusUp, "bump ausm o2 unlimited");
  return 0;
}

// A rejected mesh (MeshError naming the file and byte) or a solver error ends the driver with
// its message and exit 1, as flexflight does, not with an uncaught exception (SIGABRT).
int main(int argc, char** argv) {
  try {
    return run(argc, argv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: %s\n", "aero_fingerprint", e.what());
    return 1;
  }
}
