// Method of manufactured solutions for the 3D Euler equations: a smooth analytic flow W_ex(x),
// the source q = div F(W_ex) (derivatives by forward-mode automatic differentiation, so exact
// to round-off) integrated over the dual cells, on gmsh grid sequences of tetrahedra and of
// mixed hexahedra/prisms/pyramids/tetrahedra. Observed orders of the truncation error (the
// residual of the discrete operator at the exact solution) and of the converged solution's
// error, in the volume-weighted L2 norm, for the first- and second-order schemes.
// The perturbation vanishes on the boundary of the unit cube, so the characteristic far field
// with the constant free stream is exact there and only the interior scheme is measured.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "flexflight/aero/solver.hpp"

using namespace flexflight::aero;

namespace {
std::string meshPath(const std::string& name) { return std::string(AERO_MESH_DIR) + "/" + name; }
constexpr double kGamma = 1.4;

// Value and gradient (forward-mode automatic differentiation in three directions).
struct Ad {
  double v = 0;
  std::array<double, 3> d{};
};
Ad operator+(Ad a, const Ad& b) {
  a.v += b.v;
  for (int k = 0; k < 3; ++k) a.d[k] += b.d[k];
  return a;
}
Ad operator-(Ad a, const Ad& b) {
  a.v -= b.v;
  for (int k = 0; k < 3; ++k) a.d[k] -= b.d[k];
  return a;
}
Ad operator*(const Ad& a, const Ad& b) {
  Ad r;
  r.v = a.v * b.v;
  for (int k = 0; k < 3; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
  return r;
}
Ad operator/(const Ad& a, const Ad& b) {
  Ad r;
  r.v = a.v / b.v;
  for (int k = 0; k < 3; ++k) r.d[k] = (a.d[k] * b.v - a.v * b.d[k]) / (b.v * b.v);
  return r;
}
Ad operator+(double c, Ad a) {
  a.v += c;
  return a;
}
Ad operator+(const Ad& a, double c) { return c + a; }
Ad operator*(double c, Ad a) {
  a.v *= c;
  for (double& g : a.d) g *= c;
  return a;
}
Ad operator*(const Ad& a, double c) { return c * a; }
Ad operator-(double c, const Ad& a) { return c + (-1.0) * a; }
Ad operator-(const Ad& a, double c) { return a + (-c); }
Ad sin(const Ad& a) {
  Ad r;
  r.v = std::sin(a.v);
  for (int k = 0; k < 3; ++k) r.d[k] = std::cos(a.v) * a.d[k];
  return r;
}

// Free stream M ~ 0.55 oblique (c = 1) plus a perturbation of 20-30 % that vanishes with its
// first derivatives on the faces of the unit cube.
constexpr double kV[3] = {0.5, 0.2, 0.1};
constexpr double kP = 1 / kGamma;

template <class T>
void exactPrimitive(const T& x, const T& y, const T& z, T* W) {
  using std::sin;
  const double pi = M_PI;
  const T sx = sin(pi * x), sy = sin(pi * y), sz = sin(pi * z);
  const T s3 = sx * sy * sz;
  const T b = s3 * s3 * s3;
  W[0] = 1.0 + 0.2 * b * (1.0 + 0.4 * x - 0.3 * y + 0.2 * z);
  W[1] = kV[0] + 0.25 * b * (1.0 - 2.0 * y);
  W[2] = kV[1] + 0.2 * b * (2.0 * z - 1.0);
  W[3] = kV[2] + 0.2 * b * (2.0 * x - 1.0);
  W[4] = kP * (1.0 + 0.3 * b * (1.0 + 0.5 * (x - z)));
}

void exactW(const Vec3& x, double* W) { exactPrimitive<double>(x[0], x[1], x[2], W); }

// q = div F(W_ex): the conservative fluxes in the three directions, differentiated exactly.
void source(const Vec3& x, double* q) {
  Ad X, Y, Z;
  X.v = x[0];
  Y.v = x[1];
  Z.v = x[2];
  X.d[0] = Y.d[1] = Z.d[2] = 1;
  Ad W[5];
  exactPrimitive<Ad>(X, Y, Z, W);
  const Ad &rho = W[0], &p = W[4];
  const Ad vel[3] = {W[1], W[2], W[3]};
  const Ad E = p / (rho * (kGamma - 1)) + 0.5 * (vel[0] * vel[0] + vel[1] * vel[1] + vel[2] * vel[2]);
  const Ad H = E + p / rho;
  for (int k = 0; k < 5; ++k) q[k] = 0;
  for (int j = 0; j < 3; ++j) {  // d/dx_j of the flux in direction j
    const Ad m = rho * vel[j];
    q[0] += m.d[j];
    for (int i = 0; i < 3; ++i) q[1 + i] += (m * vel[i] + (i == j ? p : Ad{})).d[j];
    q[4] += (m * H).d[j];
  }
}

struct Sequence {
  std::string label;
  std::vector<std::string> meshes;
};
// gmsh grid sequences (tests/unit/aero/CMakeLists.txt): uniform structured cubes of one cell
// kind (every node sees the same stencil), unstructured tetrahedra, and unstructured mixed
// hexahedra/prisms/pyramids/tetrahedra (geo/mixed.geo).
Sequence uniform(const std::string& kind, std::initializer_list<int> N) {
  Sequence q{"uniform " + kind, {}};
  for (int n : N) q.meshes.push_back("mms_" + kind + "_" + std::to_string(n) + ".msh");
  return q;
}
const Sequence kTets{"unstructured tetrahedra", {"mms_tet_1.msh", "mms_tet_2.msh", "mms_tet_3.msh", "mms_tet_4.msh"}};
const Sequence kMixed{"unstructured hex/prism/pyramid/tet",
                      {"mms_mixed_1.msh", "mms_mixed_2.msh", "mms_mixed_3.msh", "mms_mixed_4.msh"}};

Solver mmsSolver(const std::string& mesh, int order) {
  SolverOptions opt;
  opt.order = order;
  opt.limiter = false;  // smooth solution: the design order of the unlimited scheme
  opt.cfl = 10;
  opt.cfl_max = 1e3;
  opt.cfl_growth = 1.3;
  FreeStream inf;
  inf.rho = 1;
  inf.V = {kV[0], kV[1], kV[2]};
  inf.p = kP;
  Solver s(readGmsh(meshPath(mesh)), opt, inf);
  for (const char* b : {"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"}) s.setBoundary(b, BoundaryKind::FarField);
  s.setSource(integrateOverDualCells(s.mesh(), s.dual(), 5, source));
  s.initialize(exactW);
  return s;
}

// Volume-weighted L2 norm over the nodes of v_i (5 per node), the largest over the equations.
template <class F>
double l2(const Solver& s, F value) {
  double sum[5] = {}, vol = 0;
  for (int i = 0; i < s.dual().n_nodes; ++i) {
    double v[5];
    value(i, v);
    for (int k = 0; k < 5; ++k) sum[k] += v[k] * v[k] * s.dual().volume[i];
    vol += s.dual().volume[i];
  }
  double worst = 0;
  for (double x : sum) worst = std::max(worst, std::sqrt(x / vol));
  return worst;
}

struct Errors {
  double h = 0;         // (volume / nodes)^(1/3)
  double tau = 0;       // truncation error: residual at the exact solution per unit volume
  double solution = 0;  // converged solution minus exact, primitive variables
};

double truncationError(Solver& s) {
  const std::vector<double> R = s.residual();
  return l2(s, [&](int i, double* v) {
    for (int k = 0; k < 5; ++k) v[k] = R[5 * i + k] / s.dual().volume[i];
  });
}

Errors errors(const std::string& mesh, int order) {
  Solver s = mmsSolver(mesh, order);
  Errors e;
  e.h = std::cbrt(1.0 / s.dual().n_nodes);
  e.tau = truncationError(s);
  // From the exact state the residual is the truncation error; 5 decades less leaves an
  // iteration error far below the discretization error.
  const auto r = s.solveSteady(1000, 5);
  EXPECT_TRUE(r.converged) << mesh << " order " << order << ": residual ratio " << r.residual / r.residual0;
  e.solution = l2(s, [&](int i, double* v) {
    double W[5], We[5];
    s.primitive(i, W);
    exactW({s.dual().xyz[3 * i], s.dual().xyz[3 * i + 1], s.dual().xyz[3 * i + 2]}, We);
    for (int k = 0; k < 5; ++k) v[k] = W[k] - We[k];
  });
  std::printf("  %s order %d: %d nodes, h %.4f, tau %.4e, solution error %.4e (%d iterations)\n", mesh.c_str(),
              order, s.dual().n_nodes, e.h, e.tau, e.solution, r.iterations);
  return e;
}

// Least-squares slope of log(error) against log(h) over a sequence (the unstructured sequences
// are not nested, so ratios of consecutive meshes are noisy).
double slope(const std::vector<Errors>& e, double Errors::*f) {
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  const double n = static_cast<double>(e.size());
  for (const Errors& x : e) {
    const double lx = std::log(x.h), ly = std::log(x.*f);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  return (n * sxy - sx * sy) / (n * sxx - sx * sx);
}

// Observed orders of the truncation error and of the converged solution's error.
struct Orders {
  double tau = 0, solution = 0;
};
Orders observedOrders(const Sequence& seq, int order) {
  std::vector<Errors> e;
  for (const auto& m : seq.meshes) e.push_back(errors(m, order));
  const Orders p{slope(e, &Errors::tau), slope(e, &Errors::solution)};
  std::printf("%s, scheme order %d: observed order of tau %.2f, of the solution %.2f\n", seq.label.c_str(), order,
              p.tau, p.solution);
  return p;
}

// Truncation-error orders only (one residual per mesh and scheme): {second, first order}.
std::array<double, 2> truncationOrders(const Sequence& seq) {
  std::vector<Errors> e2, e1;
  for (const auto& m : seq.meshes) {
    Solver s = mmsSolver(m, 2);
    Errors e;
    e.h = std::cbrt(1.0 / s.dual().n_nodes);
    e.tau = truncationError(s);
    e2.push_back(e);
    SolverOptions first = s.options();
    first.order = 1;
    s.setOptions(first);
    e.tau = truncationError(s);
    e1.push_back(e);
    std::printf("  %s: %d nodes, h %.4f, tau %.4e (order 2), %.4e (order 1)\n", m.c_str(), s.dual().n_nodes, e.h,
                e2.back().tau, e.tau);
  }
  const std::array<double, 2> p{slope(e2, &Errors::tau), slope(e1, &Errors::tau)};
  std::printf("%s: observed order of tau %.2f (scheme order 2), %.2f (scheme order 1)\n", seq.label.c_str(), p[0], p[1]);
  return p;
}
}  // namespace

TEST(AeroMms, SourceIntegralIsExactForQuadratics) {
  // The dual-cell quadrature integrates a constant to the dual volume and a quadratic exactly
  // (sum over the cells = integral over the cube), on all four cell kinds.
  Mesh m = readGmsh(meshPath("mms_mixed_1.msh"));
  const DualMesh d = buildDualMesh(m);
  const auto q = integrateOverDualCells(m, d, 2, [](const Vec3& x, double* f) {
    f[0] = 1;
    f[1] = x[0] * x[0] + 2 * x[1] * x[2] - x[2];
  });
  double v = 0, I = 0;
  for (int i = 0; i < d.n_nodes; ++i) {
    EXPECT_NEAR(q[2 * i], d.volume[i], 1e-15);
    v += q[2 * i];
    I += q[2 * i + 1];
  }
  EXPECT_NEAR(v, 1.0, 1e-13);
  EXPECT_NEAR(I, 1.0 / 3, 1e-13);
}

TEST(AeroMms, TruncationErrorOrderOnUniformGrids) {
  // Residual of the discrete operator at the exact solution, N = 8, 16, 32 cells per side.
  // On grids where every node has the same stencil the second-order scheme's truncation error
  // is O(h^2) and the first-order one's O(h); a first-order scheme set as second gives ~1.
  for (const char* kind : {"tet", "prism", "hex"}) {
    const auto p = truncationOrders(uniform(kind, {8, 16, 32}));
    EXPECT_GE(p[0], 1.8) << kind;
    EXPECT_GE(p[1], 0.9) << kind;
    EXPECT_LT(p[1], 1.3) << kind;  // the 1.8 bound separates the schemes
  }
}

// Converged solutions on the unstructured sequences. Second order: >= 1.8 for the truncation
// error and the solution. First order: the truncation error converges at ~0.8-0.9 here (on
// irregular grids it need not converge pointwise at all, while the solution still does), and
// the solution error's slope is 0.65-0.72 on these coarse meshes, rising towards 1 with
// refinement (the opt-in AeroMmsFine tests).
TEST(AeroMms, SolutionOrderOnUnstructuredTetrahedra) {
  const Orders p2 = observedOrders(kTets, 2), p1 = observedOrders(kTets, 1);
  EXPECT_GE(p2.tau, 1.8);
  EXPECT_GE(p2.solution, 1.8);
  EXPECT_GE(p1.tau, 0.8);
  EXPECT_GE(p1.solution, 0.65);
  EXPECT_LT(p1.solution, 1.3);  // a first-order scheme set as second fails the 1.8 bound
}

TEST(AeroMms, SolutionOrderOnUnstructuredMixedCells) {
  const Orders p2 = observedOrders(kMixed, 2), p1 = observedOrders(kMixed, 1);
  EXPECT_GE(p2.tau, 1.8);
  EXPECT_GE(p2.solution, 1.8);
  EXPECT_GE(p1.tau, 0.75);
  EXPECT_GE(p1.solution, 0.6);
  EXPECT_LT(p1.solution, 1.3);
}

#ifdef AERO_MMS_FINE
// Opt-in (-DFLEXFLIGHT_AERO_MMS_FINE=ON): finer sequences, minutes of CPU.
TEST(AeroMmsFine, FirstOrderSolutionOnUniformHexahedra) {
  const Orders p1 = observedOrders(uniform("hex", {24, 32, 48}), 1);
  EXPECT_GE(p1.tau, 0.9);
  EXPECT_GE(p1.solution, 0.85);
}

TEST(AeroMmsFine, FirstOrderSolutionOnFinerUnstructuredTetrahedra) {
  // 4,010-27,438 nodes: 0.83 (consecutive pairs 0.82, 0.85), against 0.72 on the CI sequence
  // (682-4,010 nodes): still rising towards 1 (docs/theory.md).
  const Sequence q{"finer unstructured tetrahedra", {"mms_tet_4.msh", "mms_tet_5.msh", "mms_tet_6.msh"}};
  const Orders p1 = observedOrders(q, 1);
  EXPECT_GE(p1.solution, 0.8);
  EXPECT_LT(p1.solution, 1.3);
}

TEST(AeroMmsFine, SecondOrderOnFinerUnstructuredTetrahedra) {
  const Sequence q{"finer unstructured tetrahedra", {"mms_tet_4.msh", "mms_tet_5.msh", "mms_tet_6.msh"}};
  const Orders p2 = observedOrders(q, 2);
  EXPECT_GE(p2.solution, 1.8);
}
#endif
