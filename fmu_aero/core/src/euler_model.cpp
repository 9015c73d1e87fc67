// The Euler model: Solver set-up from the configuration, rigid placement of the grid, steady
// initialization, dual-time steps, loads on the wall, FMU state and restart files.
#include "flexflight/aero/euler_model.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iterator>

#include "flexflight/aero/output.hpp"
#include "flexflight/aero/sharp_edges.hpp"
#include "flexflight/byte_stream.hpp"
#include "flexflight/errors.hpp"

namespace flexflight::aero {

namespace {
constexpr char kRestartMagic[] = "flexflight-aero-restart 1\n";
using Reader = ByteReader<ConfigurationError>;

void putInputs(ByteWriter& w, const AeroInputs& in) {
  for (const Vec3* v : {&in.R, &in.euler, &in.V_c, &in.omega}) w.put(*v);
  w.put(in.eta);
  w.put(in.eta_dot);
  w.put(in.delta);
}
AeroInputs getInputs(Reader& r) {
  AeroInputs in;
  for (Vec3* v : {&in.R, &in.euler, &in.V_c, &in.omega}) r.get(*v);
  r.get(in.eta);
  r.get(in.eta_dot);
  r.get(in.delta);
  return in;
}
Eigen::Matrix3d matrix(const RigidTransform& T) {
  Eigen::Matrix3d R;
  for (int i = 0; i < 9; ++i) R(i / 3, i % 3) = T.R[i];
  return R;
}
RigidTransform transform(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  RigidTransform T;
  for (int i = 0; i < 9; ++i) T.R[i] = R(i / 3, i % 3);
  T.t = {t(0), t(1), t(2)};
  return T;
}
}  // namespace

EulerModel::EulerModel(const AeroConfig& cfg, Mesh mesh) : AeroModel(cfg, nullptr), mesh_(std::move(mesh)) {
  const EulerOptions& e = cfg.euler;
  if (e.linear_solver != "lusgs" && e.linear_solver != "implicit")
    throw ConfigurationError("parameter 'numerics.linear_solver' = '" + e.linear_solver +
                             "' is unknown; use lusgs or implicit");
  if (e.order != 1 && e.order != 2)
    throw ConfigurationError("parameter 'numerics.order' = " + std::to_string(e.order) + " must be 1 or 2");
  if (e.threads < 1)
    throw ConfigurationError("parameter 'numerics.threads' = " + std::to_string(e.threads) + " must be >= 1");
  if (e.max_inner < 1) throw ConfigurationError("parameter 'numerics.max_inner_iterations' must be >= 1");
  if (e.steady_iterations < 0) throw ConfigurationError("parameter 'numerics.steady_iterations' must be >= 0");
  if (!(e.cfl > 0) || !(e.cfl_inner > 0))
    throw ConfigurationError("parameters 'numerics.cfl' and 'numerics.cfl_inner' must be > 0");
  if (!(e.residual_drop > 0) || !(e.steady_residual_drop > 0))
    throw ConfigurationError("parameters 'numerics.residual_drop' and 'numerics.steady_residual_drop' must be > 0");
  try {
    fluxSchemeFromName(e.flux);
  } catch (const std::exception& x) {
    throw ConfigurationError(std::string("parameter 'numerics.flux': ") + x.what());
  }
  try {
    wallPressureFromName(e.wall_pressure);
  } catch (const ConfigurationError& x) {
    throw ConfigurationError(std::string("parameter 'numerics.wall_pressure': ") + x.what());
  }
  if (!(e.sharp_edge_angle >= 0 && e.sharp_edge_angle < M_PI))
    throw ConfigurationError("parameter 'numerics.sharp_edge_angle' = " + std::to_string(e.sharp_edge_angle) +
                             " rad must be in [0, pi) (0: no splitting)");
  // Every marker of the mesh needs a boundary condition; every named marker must exist.
  wall_markers_ = cfg.wall.markers;
  for (const ControlSpec& c : cfg.wall.controls)
    if (!c.marker.empty()) wall_markers_.push_back(c.marker);
  std::vector<int> kind(mesh_.marker_names.size(), -1);
  const auto assign = [&](const std::vector<std::string>& names, const char* param, int k) {
    for (const std::string& n : names) {
      try {
        kind[mesh_.marker(n)] = k;
      } catch (const MeshError& x) {
        throw ConfigurationError(std::string("parameter '") + param + "': " + x.what());
      }
    }
  };
  assign(cfg.farfield_markers, "markers.farfield", 1);
  assign(cfg.symmetry_markers, "markers.symmetry", 2);
  assign(wall_markers_, "markers.wall", 0);
  for (std::size_t m = 0; m < kind.size(); ++m) {
    if (kind[m] < 0)
      throw ConfigurationError(
          "mesh '" + mesh_.source + "': marker '" + mesh_.marker_names[m] +
          "' has no boundary condition; list it in markers.wall, markers.farfield or markers.symmetry");
    kinds_.push_back(kind[m] == 0   ? BoundaryKind::SlipWall
                     : kind[m] == 1 ? BoundaryKind::FarField
                                    : BoundaryKind::Symmetry);
  }
  // Sharp edges split before anything maps wall nodes: the Solver, the Wall (its transfer and
  // control surfaces) and the MeshDeformation all see the copies, which move with their parent.
  if (e.sharp_edge_angle > 0) {
    const SharpEdgeSplit split = splitSharpEdges(mesh_, wall_markers_, e.sharp_edge_angle);
    note("euler: sharp edges (wall faces turning by more than " + std::to_string(e.sharp_edge_angle * 180 / M_PI) +
         " deg): " + std::to_string(split.nodes) + " nodes split into " + std::to_string(split.copies) +
         " more control volumes (" + std::to_string(split.faces) + " split faces)");
    if (split.refused > 0)
      warn("euler: sharp edges: " + std::to_string(split.refused) +
           " sharp nodes left whole; the first: " + split.why_refused);
  }
}

SolverOptions EulerModel::solverOptions() const {
  const EulerOptions& e = cfg_.euler;
  SolverOptions opt;
  opt.flux = fluxSchemeFromName(e.flux);
  opt.order = e.order;
  opt.cfl = e.cfl;
  opt.cfl_inner = e.cfl_inner;
  opt.threads = e.threads;
  opt.ref_length = cfg_.reference.c;
  opt.linear_solver = e.linear_solver == "implicit" ? LinearSolverKind::BlockImplicit : LinearSolverKind::LuSgs;
  opt.wall_pressure = wallPressureFromName(e.wall_pressure);
  return opt;
}

RigidTransform EulerModel::placement(const AeroInputs& in) const {
  // x_G = R + C_gb r_b = R + C_gb A (x_geo - origin).
  const modal::GeometryFrame g = geometryFrame(cfg_.wall.origin, cfg_.wall.axes);
  const Eigen::Matrix3d CA = attitude(in.euler) * g.A;
  return transform(CA, Eigen::Vector3d(in.R[0], in.R[1], in.R[2]) - CA * g.origin);
}

void EulerModel::prepare(const AeroInputs& in) {
  initial_ = current_ = in;
  // The steady initialization sees the air relative to the body at its initial velocity (the
  // grid does not move in pseudo time); the unsteady steps see the wind, the grid moving.
  const Eigen::Vector3d Vb = attitude(in.euler) * Eigen::Vector3d(in.V_c[0], in.V_c[1], in.V_c[2]);
  const Eigen::Vector3d V = windVelocity() - Vb;
  FreeStream inf;
  inf.rho = air_.rho;
  inf.p = air_.p;
  inf.V = {V(0), V(1), V(2)};
  solver_ = std::make_unique<Solver>(mesh_, solverOptions(), inf);
  for (std::size_t m = 0; m < kinds_.size(); ++m) solver_->setBoundary(mesh_.marker_names[m], kinds_[m]);
  // The wall of the solver's (renumbered) mesh, so that wall node i is solver node meshNode(i).
  wall_ = std::make_shared<const Wall>(solver_->mesh(), cfg_.wall);
  const Mesh& mesh = solver_->mesh();
  deform_.reset();
  bool controls = false;
  for (const ControlSpec& c : cfg_.wall.controls) controls = controls || !c.marker.empty();
  // Walls (and control surfaces) move, symmetry planes slide, the far field stays.
  if (wall_->nModes() > 0 || controls) {
    try {
      deform_ = std::make_unique<MeshDeformation>(mesh, wall_markers_, cfg_.symmetry_markers);
    } catch (const std::exception& x) {
      throw ConfigurationError(std::string("euler: mesh deformation: ") + x.what());
    }
  }
  const MeshQuality q0 = meshQuality(mesh, mesh.x);
  flat0_ = M_PI - q0.max_dihedral;
  T0_ = placement(in);
  std::vector<Vec3> x = mesh.x;
  quality_ = 1.0;
  if (deform_) {
    try {
      x = deformedGrid(in, quality_);
    } catch (const StepFailure& e) {
      throw ConfigurationError(std::string("euler: the initial eta and delta deform the grid too much: ") + e.what());
    }
  }
  quality0_ = quality_;
  solver_->setNodePositions(placed(x, in));
  solver_->initializeFreeStream();
}

bool EulerModel::initialShape(const AeroInputs& in) const {
  return in.eta == initial_.eta && in.delta == initial_.delta;
}

std::vector<Vec3> EulerModel::deformedGrid(const AeroInputs& in, double& quality) const {
  const Mesh& mesh = solver_->mesh();
  if (!deform_) {
    quality = 1.0;
    return mesh.x;
  }
  // The wall displacement in body axes, by the Wall both models share; geometry frame by A^T.
  const std::vector<Vec3> d_body = wall_->displacement(in.eta, in.delta);
  const Eigen::Matrix3d At = wall_->frame().A.transpose();
  std::vector<Vec3> d(mesh.nNodes(), Vec3{0, 0, 0});
  for (int i = 0; i < wall_->nNodes(); ++i) {
    const Eigen::Vector3d g = At * Eigen::Vector3d(d_body[i][0], d_body[i][1], d_body[i][2]);
    d[wall_->meshNode(i)] = {g(0), g(1), g(2)};
  }
  // MeshDeformation gives the copies of nodes split at sharp edges their parent's displacement.
  std::vector<Vec3> x = deform_->positions(d);
  MeshQuality q;
  try {
    q = checkMeshQuality(mesh, x);
  } catch (const StepFailure& e) {
    // Say which inputs did it: the importer retries with a smaller step or deflection.
    std::string what;
    for (std::size_t k = 0; k < in.delta.size(); ++k)
      if (in.delta[k] != 0) what += " delta[" + std::to_string(k + 1) + "] = " + std::to_string(in.delta[k]) + " rad,";
    double eta_max = 0;
    for (double v : in.eta) eta_max = std::max(eta_max, std::fabs(v));
    throw StepFailure(std::string(e.what()) + " (inputs:" + what + " max |eta| = " + std::to_string(eta_max) + ")");
  }
  quality = (M_PI - q.max_dihedral) / flat0_;
  return x;
}

std::vector<double> EulerModel::placed(const std::vector<Vec3>& x, const AeroInputs& in) const {
  const RigidTransform T = placement(in);
  std::vector<double> xg(3 * x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const Vec3 y = T.apply(x[i]);
    for (int k = 0; k < 3; ++k) xg[3 * i + k] = y[k];
  }
  return xg;
}

AeroOutputs EulerModel::initialize(double t0, const AeroInputs& in) {
  prepare(in);
  steps_ = 0;
  const EulerOptions& e = cfg_.euler;
  if (!e.restart_file.empty()) {
    std::ifstream f(e.restart_file, std::ios::binary);
    if (!f) throw ConfigurationError("restart_file '" + e.restart_file + "' cannot be opened");
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(f)), std::istreambuf_iterator<char>());
    const std::size_t nm = sizeof(kRestartMagic) - 1;
    if (bytes.size() < nm || std::memcmp(bytes.data(), kRestartMagic, nm) != 0)
      throw ConfigurationError("restart_file '" + e.restart_file + "' is not a FlexFlight aero restart file");
    Reader r(bytes.data() + nm, bytes.size() - nm, "restart_file '" + e.restart_file + "'");
    try {
      solver_->loadState(Solver::TimeState::read(r));
    } catch (const std::invalid_argument& x) {
      throw ConfigurationError("restart_file '" + e.restart_file + "': " + x.what());
    }
    last_inner_ = 0;
    last_drop_ = 0;
  } else {
    Solver::SteadyResult r;
    try {
      r = solver_->solveSteady(e.steady_iterations, e.steady_residual_drop);
    } catch (const std::runtime_error& x) {
      throw ConfigurationError(std::string("euler: steady initialization failed: ") + x.what());
    }
    last_inner_ = r.iterations;
    last_drop_ = r.residual > 0 && r.residual0 > 0 ? std::log10(r.residual0 / r.residual) : 0.0;
    if (!r.converged)
      warn("euler: the steady initialization stopped after " + std::to_string(r.iterations) +
           " iterations with a residual drop of " + std::to_string(last_drop_) + " decades (asked " +
           std::to_string(e.steady_residual_drop) + ")");
  }
  // From here on the grid moves through the air: Galilean shift of the state by the body's
  // velocity, and the free stream becomes the wind (the same flow seen from G).
  const Eigen::Vector3d Vb = attitude(in.euler) * Eigen::Vector3d(in.V_c[0], in.V_c[1], in.V_c[2]);
  if (Vb.squaredNorm() > 0) {
    std::vector<double> U = solver_->state();
    for (std::size_t i = 0; i < U.size(); i += kNVar) {
      const double rho = U[i];
      const Eigen::Vector3d m(U[i + 1], U[i + 2], U[i + 3]);
      U[i + 4] += m.dot(Vb) + 0.5 * rho * Vb.squaredNorm();
      for (int k = 0; k < 3; ++k) U[i + 1 + k] += rho * Vb(k);
    }
    solver_->setState(U);
  }
  FreeStream wind = solver_->freeStream();
  const Eigen::Vector3d W = windVelocity();
  wind.V = {W(0), W(1), W(2)};
  solver_->setFreeStream(wind);
  solver_->startUnsteady(t0);
  writeOutput("0");
  return outputs();
}

AeroOutputs EulerModel::step(double t, double dt, const AeroInputs& in) {
  const EulerOptions& e = cfg_.euler;
  const std::string when = " (step from t = " + std::to_string(t) + " s, dt = " + std::to_string(dt) + " s)";
  double quality = quality_;
  Solver::StepResult r;
  try {
    if (initialShape(in)) {
      // The wall keeps its initial shape: the grid at t + dt is a rigid placement of the
      // reference grid (placed at T0), metrics rotated rather than recomputed.
      const RigidTransform T = placement(in);
      const Eigen::Matrix3d R = matrix(T) * matrix(T0_).transpose();
      const Eigen::Vector3d t0(T0_.t[0], T0_.t[1], T0_.t[2]);
      solver_->setNextRigidTransform(transform(R, Eigen::Vector3d(T.t[0], T.t[1], T.t[2]) - R * t0));
    } else {
      // Deform (and check) before the solver is touched, then place the deformed grid.
      const std::vector<Vec3> x = deformedGrid(in, quality);
      solver_->setNextPositions(placed(x, in));
    }
    r = solver_->step(dt, e.max_inner, e.residual_drop);
  } catch (const StepFailure& x) {
    // The solver kept the state and grid of before the step (or was not touched).
    throw StepFailure(std::string("euler: ") + x.what() + when);
  }
  current_ = in;
  quality_ = initialShape(in) ? quality0_ : quality;
  last_inner_ = r.inner;
  last_drop_ = r.residual > 0 ? std::log10(r.residual0 / r.residual) : e.residual_drop;
  ++steps_;
  if (cfg_.output_interval > 0 && steps_ % cfg_.output_interval == 0) writeOutput(std::to_string(steps_));
  return outputs();
}

std::vector<Vec3> EulerModel::nodalForces() const {
  const Loads L = solver_->loads(wall_markers_, Vec3{0, 0, 0}, air_.p);
  std::vector<Vec3> f(wall_->nNodes(), Vec3{0, 0, 0});
  const Eigen::Matrix3d Cbg = attitude(current_.euler).transpose();  // G -> body
  for (std::size_t k = 0; k < L.nodes.size(); ++k) {
    const Eigen::Vector3d fb = Cbg * Eigen::Vector3d(L.node_force[k][0], L.node_force[k][1], L.node_force[k][2]);
    Vec3& fi = f[wall_->wallNode(L.nodes[k])];
    for (int c = 0; c < 3; ++c) fi[c] += fb(c);
  }
  return f;
}

AeroOutputs EulerModel::outputs() const {
  AeroOutputs o = summarize(wallState(current_), nodalForces(), current_);
  o.inner_iterations = last_inner_;
  o.residual_drop = last_drop_;
  o.min_cell_quality = quality_;
  return o;
}

AeroOutputs EulerModel::evaluate(const AeroInputs&) const {
  return outputs();
}

std::vector<std::uint8_t> EulerModel::saveState() const {
  ByteWriter w;
  putInputs(w, initial_);
  putInputs(w, current_);
  solver_->saveState().write(w);
  w.put(last_inner_);
  w.put(last_drop_);
  w.put(steps_);
  w.put(quality_);
  return w.bytes();
}

void EulerModel::loadState(const std::vector<std::uint8_t>& bytes) {
  Reader r(bytes.data(), bytes.size(), "euler model state");
  const AeroInputs first = getInputs(r);
  const AeroInputs now = getInputs(r);
  // A fresh instance, or one initialized for other inputs: place the reference grid as then.
  if (!solver_ || first.R != initial_.R || first.euler != initial_.euler || first.V_c != initial_.V_c ||
      first.eta != initial_.eta || first.delta != initial_.delta)
    prepare(first);
  initial_ = first;
  current_ = now;
  try {
    solver_->loadState(Solver::TimeState::read(r));
  } catch (const std::invalid_argument& x) {
    throw ConfigurationError(std::string("euler model state: ") + x.what());
  }
  FreeStream wind = solver_->freeStream();
  const Eigen::Vector3d W = windVelocity();
  wind.V = {W(0), W(1), W(2)};
  solver_->setFreeStream(wind);
  r.get(last_inner_);
  r.get(last_drop_);
  r.get(steps_);
  r.get(quality_);
}

void EulerModel::writeRestart(const std::string& path) const {
  ByteWriter w;
  w.putBytes(kRestartMagic, sizeof(kRestartMagic) - 1);
  solver_->saveState().write(w);
  std::ofstream f(path, std::ios::binary);
  f.write(reinterpret_cast<const char*>(w.bytes().data()), static_cast<std::streamsize>(w.bytes().size()));
  if (!f) throw ConfigurationError("output.directory: cannot write '" + path + "'");
}

void EulerModel::writeOutput(const std::string& tag) const {
  const std::string& dir = cfg_.output_directory;
  if (dir.empty()) return;
  writeSurfaceVtu(*solver_, dir + "/surface_" + tag + ".vtu");
  writeVolumeVtu(*solver_, dir + "/flow_" + tag + ".vtu");
  writeRestart(dir + "/restart_" + tag + ".bin");
  std::vector<double> dp(wall_->nNodes());
  for (int i = 0; i < wall_->nNodes(); ++i) dp[i] = solver_->pressure(wall_->meshNode(i)) - air_.p;
  writeSurfaceCsv("surface_" + tag + ".csv", wallState(current_), dp);
}

}  // namespace flexflight::aero
