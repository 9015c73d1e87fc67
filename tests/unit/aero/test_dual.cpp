// Median-dual metrics, orderings, colouring and free-stream preservation.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "conservation_checks.hpp"
#include "flexflight/aero/dual_mesh.hpp"
#include "flexflight/aero/solver.hpp"

using namespace flexflight::aero;

namespace {
std::string meshPath(const std::string& name) {
  return std::string(AERO_MESH_DIR) + "/" + name;
}

double sum(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return s;
}
}  // namespace

class DualOnMesh : public ::testing::TestWithParam<std::pair<const char*, double>> {};

TEST_P(DualOnMesh, ClosedDualCellsAndVolumes) {
  const std::string f = GetParam().first;
  Mesh m = readGmsh(f[0] == '/' ? f : meshPath(f));
  const DualMesh d = buildDualMesh(m);
  EXPECT_LT(test::closureError(d), 1e-14) << f;
  EXPECT_NEAR(sum(d.volume), GetParam().second, 1e-13 * GetParam().second) << f;
  for (double v : d.volume) EXPECT_GT(v, 0);
}

INSTANTIATE_TEST_SUITE_P(Meshes, DualOnMesh,
                         ::testing::Values(std::make_pair("box.msh", 1.0), std::make_pair("hybrid.msh", 1.0),
                                           std::make_pair("stretched.msh", 1.0),
                                           std::make_pair(AERO_GEO_DIR "/pyramids.msh", 1.0),
                                           std::make_pair("wedge.msh", 0.025 * (1.5 - 0.5 * std::tan(M_PI / 18)))));

TEST(AeroDual, TetVolumesAreQuartersOfCells) {
  // In a tetrahedron the median dual gives each node exactly a quarter of the volume.
  Mesh m = readGmsh(meshPath("box.msh"));
  Mesh copy = m;
  const DualMesh d = buildDualMesh(m);
  std::vector<double> expect(m.nNodes(), 0.0);
  for (int c = 0; c < m.nCells(); ++c)
    for (int k = m.cell_ptr[c]; k < m.cell_ptr[c + 1]; ++k) expect[m.cell_nodes[k]] += cellVolume(m, c) / 4;
  for (int i = 0; i < m.nNodes(); ++i) EXPECT_NEAR(d.volume[i], expect[i], 1e-15);
}

TEST(AeroDual, LevelsAndColoursAreRaceFree) {
  Mesh m = readGmsh(meshPath("box_fine.msh"));
  const DualMesh d = buildDualMesh(m);
  std::vector<int> level(d.n_nodes);
  for (int l = 0; l < d.nLevels(); ++l)
    for (int i = d.level_ptr[l]; i < d.level_ptr[l + 1]; ++i) level[i] = l;
  for (int i = 0; i < d.n_nodes; ++i)
    for (int a = d.adj_ptr[i]; a < d.adj_ptr[i + 1]; ++a) {
      const int j = d.adj_node[a];
      EXPECT_NE(level[i], level[j]);
      EXPECT_EQ(j < i, level[j] < level[i]);
    }
  // Parallelism available to the sweeps: far fewer levels than nodes.
  EXPECT_LT(d.nLevels(), d.n_nodes / 4);
  for (int c = 0; c < d.nColours(); ++c) {
    std::vector<int> owner(d.n_nodes, -1);
    for (int g = d.colour_ptr[c]; g < d.colour_ptr[c + 1]; ++g)
      for (int e = d.group_ptr[g]; e < d.group_ptr[g + 1]; ++e)
        for (int v : {d.edge_i[e], d.edge_j[e]}) {
          EXPECT_TRUE(owner[v] == -1 || owner[v] == g) << "colour " << c;
          owner[v] = g;
        }
  }
  EXPECT_EQ(d.group_ptr.back(), d.n_edges);
}

TEST(AeroDual, RigidMotionLeavesVolumesAndRotatesNormals) {
  Mesh m = readGmsh(meshPath("hybrid.msh"));
  DualMesh d = buildDualMesh(m);
  const DualMesh d0 = d;
  const double a = 0.3, c = std::cos(a), s = std::sin(a);
  std::vector<double> x(d.xyz.size());
  for (int i = 0; i < d.n_nodes; ++i) {
    const double* p = &d0.xyz[3 * i];
    x[3 * i] = c * p[0] - s * p[1] + 2.0;
    x[3 * i + 1] = s * p[0] + c * p[1] - 1.0;
    x[3 * i + 2] = p[2] + 0.5;
  }
  computeMetrics(m, x, d);
  for (int i = 0; i < d.n_nodes; ++i) EXPECT_NEAR(d.volume[i], d0.volume[i], 1e-14);
  for (int e = 0; e < d.n_edges; ++e) {
    const double* n0 = &d0.S[3 * e];
    EXPECT_NEAR(d.S[3 * e], c * n0[0] - s * n0[1], 1e-14);
    EXPECT_NEAR(d.S[3 * e + 1], s * n0[0] + c * n0[1], 1e-14);
    EXPECT_NEAR(d.S[3 * e + 2], n0[2], 1e-14);
  }
}

namespace {
// Residual of the uniform state relative to the flux magnitude through each control surface.
double freeStreamResidual(FluxScheme scheme, int order, bool perturb) {
  Mesh m = readGmsh(meshPath("stretched.msh"));
  SolverOptions opt;
  opt.flux = scheme;
  opt.order = order;
  const FreeStream inf = FreeStream::fromMach(0.8, 0.1, 0.05, 101325.0, 288.15);
  Solver s(std::move(m), opt, inf);
  for (const char* b : {"bottom", "top", "sides"}) s.setBoundary(b, BoundaryKind::FarField);
  if (perturb) {
    // Skew the interior nodes randomly by up to 30 % of the local (tiny) spacing in z.
    std::vector<double> x = s.dual().xyz;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<char> boundary(s.dual().n_nodes, 0);
    for (int b = 0; b < s.dual().n_bvert; ++b) boundary[s.dual().bv_node[b]] = 1;
    for (int i = 0; i < s.dual().n_nodes; ++i)
      if (!boundary[i]) {
        const double z = x[3 * i + 2];
        x[3 * i] += 0.03 * u(rng);
        x[3 * i + 1] += 0.03 * u(rng);
        x[3 * i + 2] += 0.1 * z * z * u(rng);
      }
    s.setNodePositions(x);
  }
  s.initializeFreeStream();
  const std::vector<double>& R = s.residual();
  const DualMesh& d = s.dual();
  const double V = std::sqrt(inf.V[0] * inf.V[0] + inf.V[1] * inf.V[1] + inf.V[2] * inf.V[2]);
  const double scale = inf.rho * V * V + inf.p;
  std::vector<double> area(d.n_nodes, 0.0);
  for (int e = 0; e < d.n_edges; ++e) {
    const double a =
        std::sqrt(d.S[3 * e] * d.S[3 * e] + d.S[3 * e + 1] * d.S[3 * e + 1] + d.S[3 * e + 2] * d.S[3 * e + 2]);
    area[d.edge_i[e]] += a;
    area[d.edge_j[e]] += a;
  }
  double worst = 0;
  for (int i = 0; i < d.n_nodes; ++i)
    for (int k = 0; k < 5; ++k) {
      const double sc = k == 4 ? scale * (V + std::sqrt(1.4 * inf.p / inf.rho)) : scale;
      worst = std::max(worst, std::fabs(R[5 * i + k]) / (sc * area[i]));
    }
  return worst;
}
}  // namespace

TEST(AeroFreeStream, PreservedOnStretchedMeshRoe) {
  EXPECT_LT(freeStreamResidual(FluxScheme::Roe, 2, false), 1e-12);
  EXPECT_LT(freeStreamResidual(FluxScheme::Roe, 2, true), 1e-12);
  EXPECT_LT(freeStreamResidual(FluxScheme::Roe, 1, true), 1e-12);
}

TEST(AeroFreeStream, PreservedOnStretchedMeshAusm) {
  EXPECT_LT(freeStreamResidual(FluxScheme::AusmPlusUp, 2, true), 1e-12);
}
