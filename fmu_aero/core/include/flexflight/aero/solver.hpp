#pragma once
// Vertex-centred finite-volume Euler solver on moving grids (ALE): the facade that holds the
// pieces together. Geometry (positions, volumes and grid fluxes at three time levels), gas
// model, reconstruction (gradients + limiter), edge terms, boundary-condition objects, the
// linear solver (LU-SGS) and the drivers (local pseudo time for steady runs, dual time with
// variable-step BDF2 for unsteady ones) are separate; see docs/aero.md for the API.
#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "flexflight/aero/boundary.hpp"
#include "flexflight/aero/dual_mesh.hpp"
#include "flexflight/aero/edge_terms.hpp"
#include "flexflight/aero/flux.hpp"
#include "flexflight/aero/gas.hpp"
#include "flexflight/aero/geometry.hpp"
#include "flexflight/aero/linear_solver.hpp"
#include "flexflight/aero/mesh.hpp"
#include "flexflight/aero/parallel.hpp"
#include "flexflight/aero/reconstruction.hpp"
#include "flexflight/byte_stream.hpp"
#include "flexflight/errors.hpp"

namespace flexflight::aero {

/// Free-stream state (primitive): density [kg/m^3], velocity [m/s] (in the frame of the
/// reference grid, i.e. the air's velocity; zero for a vehicle flying through still air on a
/// moving grid), pressure [Pa].
struct FreeStream {
  double rho = 1.0;
  Vec3 V{0, 0, 0};
  double p = 1.0;
  /// From Mach number, flow angles (alpha about y in the x-z plane, beta sideslip) and p, T.
  static FreeStream fromMach(double Mach, double alpha, double beta, double p, double T, double gamma = 1.4,
                             double R_gas = 287.05);
};

/// How the edge loops of the residual avoid write conflicts between threads (both give
/// results independent of the thread count).
enum class EdgeLoop {
  Coloured,  ///< coloured edge groups accumulate directly into the nodes
  Gather,    ///< fluxes stored per edge, then gathered by each node (2 barriers, +40 B/edge)
};

/// Linear solver of the pseudo-time iterations.
enum class LinearSolverKind {
  LuSgs,          ///< matrix-free LU-SGS (spectral-radius diagonal), fixed CFL ramp
  BlockImplicit,  ///< first-order Jacobian blocks, ILU(0)-preconditioned FGMRES, adaptive CFL
};

/// How the pressure is integrated over each wall node's dual-face shares, by the slip-wall flux
/// of the scheme (SolverOptions::wall_pressure) and by Solver::loads.
/// Nodal: the node's pressure on every share.
/// Reconstructed: the second-order scheme's own linear reconstruction (least-squares gradient
/// of the last residual evaluation) to the centroid of each share, clipped to the pressures of
/// the node and its neighbours. At a sharp edge the node's control volume straddles the
/// attached shock or the expansion, and its pressure stands for both faces; the reconstruction
/// halves the drag error of the M 2 diamond airfoil there (docs/aero.md, "Drag at sharp edges").
/// First-order runs have no gradients: there it is Nodal.
enum class WallPressure { Nodal, Reconstructed };
const char* wallPressureName(WallPressure w);
/// "nodal" or "reconstructed"; throws ConfigurationError naming the choices.
WallPressure wallPressureFromName(const std::string& name);

struct SolverOptions {
  double gamma = 1.4;
  FluxScheme flux = FluxScheme::Roe;
  double entropy_fix = 0.1;
  double ausm_mach_cutoff = 0.1;  ///< lower bound of AUSM+-up's reference Mach number (M_inf = 0 at rest)
  int order = 2;                  ///< 1: first order; 2: MUSCL with least-squares gradients
  bool limiter = true;            ///< Venkatakrishnan limiter (second order only)
  double venkat_K = 5.0;
  double ref_length = 1.0;  ///< length scale of the limiter threshold eps^2 = (K h / L)^3 [m]
  double cfl = 5.0;         ///< steady: initial CFL, ramped geometrically to cfl_max
  double cfl_max = 200.0;
  double cfl_growth = 1.15;
  double cfl_inner = 100.0;  ///< pseudo-time CFL of the dual-time inner iterations
  double omega = 1.5;        ///< LU-SGS spectral-radius over-relaxation (1..2)
  int threads = 1;
  int edge_group_size = 64;
  SweepOrdering sweep = SweepOrdering::FrontColouring;  ///< LU-SGS level formation
  EdgeLoop edge_loop = EdgeLoop::Gather;
  SweepParallel sweep_parallel = SweepParallel::Levels;
  int sweep_blocks = 16;  ///< number of blocks of SweepParallel::Blocks (fixed, not the thread count)
  /// step(): a step whose inner iterations end without the asked decades throws StepFailure.
  bool fail_unconverged = false;
  LinearSolverKind linear_solver = LinearSolverKind::LuSgs;
  // Block-implicit solver (linear_solver = BlockImplicit):
  double krylov_tolerance = 0.05;  ///< relative residual of each FGMRES solve
  int krylov_max_iter = 40;        ///< FGMRES iterations per solve (all restarts)
  int krylov_restart = 10;         ///< Krylov vectors per cycle (memory: 2 restart + 2 vectors)
  /// Adaptive CFL: x cfl_growth while the residual falls, x cfl_cut when it rises by more than
  /// 10 % or a linear solve stops short of krylov_tolerance; within [cfl_min, cfl_max] (steady)
  /// and [cfl_min, cfl_inner_max] (dual-time inner iterations, from cfl_inner).
  double cfl_cut = 0.5;
  double cfl_min = 0.5;
  double cfl_inner_max = 1e4;
  /// The pressure of the slip-wall and symmetry fluxes on each dual-face share; Solver::loads
  /// without an explicit WallPressure integrates the same, so the loads are the force the
  /// scheme applies to the fluid. Reconstructed in the flux does not remove the first-order
  /// drag error at sharp edges (it lowers the diamond airfoil's drag; docs/aero.md), hence
  /// opt-in. (Moving walls: the work term takes the share-area mean of the correction.)
  WallPressure wall_pressure = WallPressure::Nodal;
};

/// Norms of a residual vector (kNVar per node, per control volume).
struct ResidualNorms {
  /// RMS over the nodes of each equation's residual per unit volume: mass [kg/(m^3 s)],
  /// momentum x, y, z [kg/(m^2 s^2)], energy [W/m^3].
  std::array<double, kNVar> rms{};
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
  std::array<double, kNVar> residuals{};  ///< ResidualNorms::rms, every equation
  int linear_iterations = 0;              ///< Krylov iterations of the update that led here
};

struct Loads {
  Vec3 force{0, 0, 0};           ///< integrated pressure force on the body [N]
  Vec3 moment{0, 0, 0};          ///< about the reference point [N m]
  std::vector<int> nodes;        ///< surface nodes (solver numbering)
  std::vector<Vec3> node_force;  ///< (p - p_ref) times the node's outward area vector [N]
};

class Solver {
 public:
  /// Takes the mesh (nodes are renumbered for locality); every marker needs a boundary
  /// condition (setBoundary) before solving. Invalid options throw ConfigurationError.
  Solver(Mesh mesh, const SolverOptions& opt, const FreeStream& inf);

  void setBoundary(const std::string& marker, BoundaryKind kind);
  /// The same with a condition object of one's own (e.g. one with strong rows).
  void setBoundary(const std::string& marker, std::unique_ptr<BoundaryCondition> bc);
  /// This rank's share of a distributed mesh (nodes in the solver's numbering: [0, n_owned)
  /// owned, the rest halo copies) and the communicator its exchanges and reductions go through
  /// (parallel.hpp). Serial by default.
  void setPartition(Partition part, std::shared_ptr<const Communicator> comm);
  /// A changing flight condition: the far-field and inflow states, AUSM+-up's reference Mach
  /// number and the limiter's reference values follow (the state is not touched).
  void setFreeStream(const FreeStream& inf);
  /// Options that can change during a run (schemes, CFL, threads, loops); the orderings
  /// (edge_group_size, sweep) are fixed at construction and must not differ.
  void setOptions(const SolverOptions& opt);
  /// Uniform free-stream initial state.
  void initializeFreeStream();
  /// Initial state from a function of position returning primitive (rho, u, v, w, p).
  void initialize(const std::function<void(const Vec3& x, double* W)>& f);
  /// Conservative state, kNVar per node (solver numbering).
  void setState(const std::vector<double>& U);

  struct SteadyResult {
    int iterations = 0;
    double residual0 = 0, residual = 0;  ///< ResidualNorms::max, first and last
    ResidualNorms norms;                 ///< every equation, last iteration
    bool converged = false;
    int linear_iterations = 0;  ///< Krylov iterations in all (block-implicit solver)
  };
  /// Local pseudo-time stepping with LU-SGS and CFL ramping until the residual
  /// (ResidualNorms::max) falls by `orders` decades or max_iter iterations.
  SteadyResult solveSteady(int max_iter, double orders,
                           const std::function<void(const IterationRecord&)>& monitor = {});

  /// Begin physical-time stepping from the current state and grid (levels n, n-1 := current).
  void startUnsteady(double t0 = 0);
  struct StepResult {
    int inner = 0;
    double residual0 = 0, residual = 0;  ///< ResidualNorms::max of the unsteady residual
    ResidualNorms norms;                 ///< every equation, last inner iteration
    int linear_iterations = 0;           ///< Krylov iterations in all (block-implicit solver)
  };
  /// One physical step of dual time stepping (BDF1 on the first step, variable-step BDF2
  /// afterwards) to the grid set by setNextPositions/setNextRigidTransform (or the grid of
  /// level n if none was set); inner LU-SGS iterations until the unsteady residual falls by
  /// `orders` decades or max_inner iterations. Throws flexflight::StepFailure (non-finite
  /// residual, non-physical state that no CFL reduction cures, unconverged inner iterations
  /// with fail_unconverged) naming the node, with the state and grid of before the step kept.
  StepResult step(double dt, int max_inner, double orders);
  double time() const { return time_; }

  /// Places the grid at new node positions (3 per node, solver numbering) at every time level:
  /// a different grid, not a motion (no grid velocity).
  void setNodePositions(const std::vector<double>& x);
  /// Moving grid: node positions at the end of the next step (level n+1). Metrics, volumes,
  /// least-squares matrices and swept volumes are recomputed; the grid fluxes of the step
  /// follow from the swept volumes (discrete GCL exact). A tangled grid throws StepFailure.
  void setNextPositions(const std::vector<double>& x);
  /// Moving grid, rigid: level n+1 is T applied to the reference grid (Mesh::x in solver
  /// numbering, or the last setNodePositions); metrics are rotated, not recomputed.
  void setNextRigidTransform(const RigidTransform& T);

  /// Volume source q of V dU/dt + R(U) = q: kNVar values per node, already integrated over the
  /// control volume (e.g. by integrateOverDualCells); R(U) then includes -q. Empty: no source.
  /// Not moved with the grid: set it again after the grid changes. Manufactured-solution tests
  /// use it.
  void setSource(std::vector<double> q);

  /// Residual of the spatial operator at the current state (kNVar per node, per control volume).
  const std::vector<double>& residual();
  ResidualNorms residualNorms(const std::vector<double>& R) const;

  /// Pressure force and moment on the markers, integrated as the scheme's wall flux does
  /// (SolverOptions::wall_pressure): the force the fluid feels, with p_ref subtracted.
  Loads loads(const std::vector<std::string>& markers, const Vec3& ref_point, double p_ref) const {
    return loads(markers, ref_point, p_ref, opt_.wall_pressure);
  }
  /// The same, integrated another way (e.g. to compare both).
  Loads loads(const std::vector<std::string>& markers, const Vec3& ref_point, double p_ref,
              WallPressure wall_pressure) const;

  /// Where the solver's messages go (CFL cuts of the adaptive ramp); default: stderr.
  void setLog(std::function<void(const std::string&)> log) { log_ = std::move(log); }
  /// The block-implicit solver's matrix at the current state with c_volume V_i on the diagonal
  /// and no pseudo-time term (for c_volume = 0 the first-order Jacobian dR/dU), into A built on
  /// BlockPattern::fromGraph of dual()'s node graph: for checks and benchmarks of the matrix.
  void assembleJacobian(double c_volume, BlockMatrix& A) const;
  /// Bytes the linear solver holds (block matrix, ILU factors, Krylov vectors).
  std::size_t linearSolverBytes() const { return linear_->bytes(); }

  /// Everything that evolves in time (for FMU state get/set and implicit-coupling rollback):
  /// U at three levels, the geometry's positions, volumes, swept volumes and grid fluxes.
  struct TimeState {
    std::vector<double> U, U_n, U_nm1;
    Geometry::Levels geometry;
    double time = 0, dt_prev = 0;
    int n_steps = 0;
    /// Bytes of the state (same binary, same platform), e.g. for fmi2SerializeFMUstate.
    void write(ByteWriter& w) const;
    static TimeState read(ByteReader<ConfigurationError>& r);
  };
  TimeState saveState() const;
  /// Restores a saved state bitwise (node positions and grid velocities included).
  void loadState(const TimeState& st);

  const Mesh& mesh() const { return geom_.mesh(); }
  const Geometry& geometry() const { return geom_; }
  const DualMesh& dual() const { return geom_.dual(); }
  const SolverOptions& options() const { return opt_; }
  const FreeStream& freeStream() const { return inf_; }
  const IdealGas& gas() const { return gas_; }
  const Partition& partition() const { return part_; }
  /// Conservative state (rho, rho u, rho v, rho w, rho E), kNVar per node.
  const std::vector<double>& state() const { return U_; }
  void primitive(int node, double* W) const;
  double pressure(int node) const;

 private:
  void applyOptions();
  ImplicitSystem implicitSystem(double cfl, double c_volume) const;
  std::vector<const BoundaryCondition*> bc_view_;
  void computePrimitives(const double* U);
  void computeResidual(const double* U, double* R);
  void assembleEdges(double* R);
  void addBoundaryFluxes(double* R);
  /// WallPressure::Reconstructed's correction per boundary vertex of the marked markers:
  /// sum over its face shares of (p_share - p_node) S_share (3 values) and the area-weighted
  /// mean of p_share - p_node (1 value), into dp (4 per boundary vertex; 0 elsewhere).
  void wallPressureCorrection(const std::vector<char>& use_marker, std::vector<double>& dp) const;
  /// U += dU unless a node would get a non-positive density or pressure (returns its index).
  int applyUpdate();
  std::string describeNode(int node) const;
  /// Message naming the first node whose residual is not finite, with its position and state.
  std::string nonFiniteResidual(const std::vector<double>& R) const;

  Geometry geom_;
  SolverOptions opt_;
  IdealGas gas_;
  FreeStream inf_;
  FluxParams fpar_;
  double W_inf_[kNVar];
  double W_ref_[kNVar];  // limiter reference magnitudes (rho, c, c, c, p) of the free stream
  std::vector<std::unique_ptr<BoundaryCondition>> bc_;  // per marker
  bool any_strong_ = false;
  Reconstruction rec_;
  std::vector<std::unique_ptr<EdgeTerm>> edge_terms_;
  std::unique_ptr<LinearSolver> linear_;
  Partition part_;
  std::shared_ptr<const Communicator> comm_;

  std::vector<double> U_, R_, dU_, W_;
  std::vector<double> lam_edge_, lam_node_, flux_edge_;
  std::vector<char> wall_use_;   ///< markers whose flux takes the reconstructed pressure (slip wall, symmetry)
  std::vector<double> wall_dp_;  ///< wallPressureCorrection of the residual evaluation
  std::vector<double> U_n_, U_nm1_, Rt_, U_start_;
  std::vector<double> source_;  // integrated volume source, kNVar per node (empty: none)
  double time_ = 0, dt_prev_ = 0;
  int n_steps_ = 0;
  std::function<void(const std::string&)> log_;
};

}  // namespace flexflight::aero
