#pragma once
// Vertex-centred finite-volume Euler solver: edge-based residual (Roe or AUSM+-up, MUSCL
// with least-squares gradients and Venkatakrishnan's limiter), characteristic boundary
// conditions, LU-SGS in pseudo time for steady runs and for the inner iterations of dual
// time stepping (BDF2 in physical time). Grid-velocity fluxes and volumes at three time
// levels are carried so that the moving-grid (ALE) part only has to supply them.
#include <array>
#include <functional>
#include <string>
#include <vector>

#include "flexflight/aero/dual_mesh.hpp"
#include "flexflight/aero/flux.hpp"
#include "flexflight/aero/mesh.hpp"

namespace flexflight::aero {

enum class BoundaryKind { FarField, SlipWall, Symmetry, SupersonicInflow, SupersonicOutflow };
BoundaryKind boundaryKindFromName(const std::string& name);

/// Free-stream state (primitive): density [kg/m^3], velocity [m/s], pressure [Pa].
struct FreeStream {
  double rho = 1.0;
  Vec3 V{0, 0, 0};
  double p = 1.0;
  /// From Mach number, flow angles (alpha about y in the x-z plane, beta sideslip) and p, T.
  static FreeStream fromMach(double Mach, double alpha, double beta, double p, double T,
                             double gamma = 1.4, double R_gas = 287.05);
};

/// How the edge loops of the residual avoid write conflicts between threads (both give
/// results independent of the thread count).
enum class EdgeLoop {
  Coloured,  ///< coloured edge groups accumulate directly into the nodes
  Gather,    ///< fluxes stored per edge, then gathered by each node (2 barriers, +40 B/edge)
};

/// How the LU-SGS sweeps are parallelised.
enum class SweepParallel {
  Levels,  ///< level-scheduled exact Gauss-Seidel sweep (Sharov-Nakahashi ordering)
  Blocks,  ///< fixed node blocks swept independently, couplings between blocks lagged
};

struct SolverOptions {
  double gamma = 1.4;
  FluxScheme flux = FluxScheme::Roe;
  double entropy_fix = 0.1;
  double ausm_mach_cutoff = 0.1;  ///< lower bound of AUSM+-up's reference Mach number (M_inf = 0 at rest)
  int order = 2;              ///< 1: first order; 2: MUSCL with least-squares gradients
  bool limiter = true;        ///< Venkatakrishnan limiter (second order only)
  double venkat_K = 5.0;
  double ref_length = 1.0;    ///< length scale of the limiter threshold eps^2 = (K h / L)^3 [m]
  double cfl = 5.0;           ///< steady: initial CFL, ramped geometrically to cfl_max
  double cfl_max = 200.0;
  double cfl_growth = 1.15;
  double cfl_inner = 100.0;   ///< pseudo-time CFL of the dual-time inner iterations
  double omega = 1.5;         ///< LU-SGS spectral-radius over-relaxation (1..2)
  int threads = 1;
  int edge_group_size = 64;
  SweepOrdering sweep = SweepOrdering::FrontColouring;  ///< LU-SGS level formation
  EdgeLoop edge_loop = EdgeLoop::Gather;
  SweepParallel sweep_parallel = SweepParallel::Levels;
  int sweep_blocks = 16;  ///< number of blocks of SweepParallel::Blocks (fixed, not the thread count)
};

/// Norms of a residual vector (5 per node, per control volume).
struct ResidualNorms {
  /// RMS over the nodes of each equation's residual per unit volume: mass [kg/(m^3 s)],
  /// momentum x, y, z [kg/(m^2 s^2)], energy [W/m^3].
  std::array<double, 5> rms{};
  /// max_k rms[k] / ref_k with ref = rho_inf, rho_inf c_inf (x3), rho_inf c_inf^2: every
  /// equation in the same unit [1/s] (c_inf, not |V_inf|, so that it holds at rest). The
  /// convergence tests of solveSteady and step use this norm.
  double max = 0;
};

/// Convergence record of one pseudo-time or physical-time iteration.
struct IterationRecord {
  int iteration = 0;
  double time = 0;
  double residual = 0;  ///< ResidualNorms::max [1/s]
  double cfl = 0;
  std::array<double, 5> residuals{};  ///< ResidualNorms::rms, every equation
};

struct Loads {
  Vec3 force{0, 0, 0};   ///< integrated pressure force on the body [N]
  Vec3 moment{0, 0, 0};  ///< about the reference point [N m]
  std::vector<int> nodes;            ///< surface nodes (solver numbering)
  std::vector<Vec3> node_force;      ///< (p - p_ref) times the node's outward area vector [N]
};

class Solver {
 public:
  /// Takes the mesh (nodes are renumbered for locality); every marker needs a boundary kind
  /// from `boundaries` (marker name -> kind) before solving.
  Solver(Mesh mesh, const SolverOptions& opt, const FreeStream& inf);

  void setBoundary(const std::string& marker, BoundaryKind kind);
  /// Uniform free-stream initial state.
  void initializeFreeStream();
  /// Initial state from a function of position returning primitive (rho, u, v, w, p).
  void initialize(const std::function<void(const Vec3& x, double* W)>& f);

  struct SteadyResult {
    int iterations = 0;
    double residual0 = 0, residual = 0;  ///< ResidualNorms::max, first and last
    ResidualNorms norms;                 ///< every equation, last iteration
    bool converged = false;
  };
  /// Local pseudo-time stepping with LU-SGS and CFL ramping until the residual
  /// (ResidualNorms::max) falls by `orders` decades or max_iter iterations.
  SteadyResult solveSteady(int max_iter, double orders,
                           const std::function<void(const IterationRecord&)>& monitor = {});

  /// Begin physical-time stepping from the current state (time levels n, n-1 := current).
  void startUnsteady(double t0 = 0);
  struct StepResult {
    int inner = 0;
    double residual0 = 0, residual = 0;  ///< ResidualNorms::max of the unsteady residual
    ResidualNorms norms;                 ///< every equation, last inner iteration
  };
  /// One physical step of dual time stepping (BDF1 on the first step, variable-step BDF2
  /// afterwards); inner LU-SGS iterations until the unsteady residual falls by `orders`
  /// decades or max_inner iterations.
  StepResult step(double dt, int max_inner, double orders);
  double time() const { return time_; }

  /// Moving-grid entry point: new node positions (3 per node, solver numbering); grid
  /// velocity fluxes (dual-face and boundary) may be set in dual() afterwards.
  void setNodePositions(const std::vector<double>& x);

  /// Residual of the spatial operator at the current state (5 per node, per control volume).
  const std::vector<double>& residual();
  ResidualNorms residualNorms(const std::vector<double>& R) const;

  Loads loads(const std::vector<std::string>& markers, const Vec3& ref_point, double p_ref) const;

  /// Everything that evolves in time (for FMU state get/set and implicit-coupling rollback).
  struct TimeState {
    std::vector<double> U, U_n, U_nm1, vol_n, vol_nm1, xyz, vg_n, bv_vg_n;
    double time = 0, dt_prev = 0;
    int n_steps = 0;
  };
  TimeState saveState() const;
  /// Restores a saved state bitwise (node positions and grid velocities included).
  void loadState(const TimeState& st);

  const Mesh& mesh() const { return mesh_; }
  const DualMesh& dual() const { return dual_; }
  DualMesh& dual() { return dual_; }
  const SolverOptions& options() const { return opt_; }
  SolverOptions& options() { return opt_; }
  const FreeStream& freeStream() const { return inf_; }
  /// Conservative state (rho, rho u, rho v, rho w, rho E), 5 per node.
  const std::vector<double>& state() const { return U_; }
  std::vector<double>& state() { return U_; }
  void primitive(int node, double* W) const;
  double pressure(int node) const;

 private:
  void updateGeometry();
  void computePrimitives(const double* U);
  void computeGradients();
  void computeLimiter();
  void computeResidual(const double* U, double* R);
  void edgeFlux(int e, bool second, bool limited, double* F);
  void boundaryFlux(int bv, const double* W, double* F, double& lambda) const;
  /// LU-SGS sweeps: solves (D + L + U) dU = -R with D = V/dtau + omega/2 sum(lambda) + diag_extra*V.
  void lusgs(double cfl, const double* R, double diag_extra);
  /// Message naming the first node whose residual is not finite, with its position and state.
  std::string nonFiniteResidual(const std::vector<double>& R) const;
  bool applyUpdate();

  Mesh mesh_;
  DualMesh dual_;
  SolverOptions opt_;
  FreeStream inf_;
  FluxParams fpar_;
  double W_inf_[5];
  std::vector<BoundaryKind> marker_kind_;
  std::vector<char> marker_set_;

  std::vector<double> U_, R_, dU_, W_, grad_, phi_, Wmin_, Wmax_;
  std::vector<double> lsq_inv_;          // 6 per node: symmetric inverse of sum d d^T
  std::vector<double> lam_edge_, lam_node_, flux_edge_;
  std::vector<double> U_n_, U_nm1_, vol_n_, vol_nm1_, Rt_;
  double time_ = 0, dt_prev_ = 0;
  int n_steps_ = 0;
};

}  // namespace flexflight::aero
