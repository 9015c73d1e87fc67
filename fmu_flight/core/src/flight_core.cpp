#include "flexflight/flight/flight_core.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace flexflight::flight {

const char* dofModeName(DofMode m) {
  switch (m) {
    case DofMode::free: return "free";
    case DofMode::longitudinal: return "longitudinal";
    case DofMode::pitch_only: return "pitch_only";
    case DofMode::forced_pitch: return "forced_pitch";
    case DofMode::hinge: return "hinge";
    case DofMode::clamped: return "clamped";
    case DofMode::ball: return "ball";
  }
  return "?";
}

namespace {
// State vector layout.
constexpr int kR = 0, kQ = 3, kV = 7, kW = 10;

Vec3 vec(const double* y, int i) {
  return Vec3(y[i], y[i + 1], y[i + 2]);
}
void put(double* y, int i, const Vec3& v) {
  y[i] = v.x();
  y[i + 1] = v.y();
  y[i + 2] = v.z();
}
Quat quatOf(const double* y) {
  return Quat(y[kQ], y[kQ + 1], y[kQ + 2], y[kQ + 3]);
}

std::string num(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}
[[noreturn]] void bad(const std::string& name, double value, const std::string& rule) {
  throw std::invalid_argument("parameter '" + name + "' = " + num(value) + " " + rule);
}
void requireFinite(const std::string& name, double v) {
  if (!std::isfinite(v)) bad(name, v, "must be finite");
}
bool positiveDefinite(const Mat3& j) {
  Eigen::LLT<Mat3> llt(j);
  return llt.info() == Eigen::Success && (j - j.transpose()).norm() == 0.0;
}
std::string matrixText(const Mat3& j) {
  std::ostringstream s;
  s.precision(10);
  s << "[" << j(0, 0) << " " << j(0, 1) << " " << j(0, 2) << "; " << j(1, 0) << " " << j(1, 1) << " " << j(1, 2) << "; "
    << j(2, 0) << " " << j(2, 1) << " " << j(2, 2) << "]";
  return s.str();
}
}  // namespace

FlightCore::FlightCore(const FlightParameters& params, double t0) : p_(params), t0_(t0) {
  // --- validation (names as in modelDescriptions/flight.xml) ---
  requireFinite("mass", p_.mass);
  if (!(p_.mass > 0.0)) bad("mass", p_.mass, "must be > 0");
  const char* jnames[3][3] = {{"I_xx", "I_xy", "I_xz"}, {"I_xy", "I_yy", "I_yz"}, {"I_xz", "I_yz", "I_zz"}};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) requireFinite(jnames[i][k], p_.inertia(i, k));
  const int mode = static_cast<int>(p_.dof_mode);
  if (mode < 0 || mode >= kNumDofModes)
    bad("dof_mode", mode, "must be 0 free, 1 longitudinal, 2 pitch_only, 3 forced_pitch, 4 hinge, 5 clamped or 6 ball");
  const char* rn[3] = {"r_cg.x", "r_cg.y", "r_cg.z"};
  for (int i = 0; i < 3; ++i) requireFinite(rn[i], p_.r_cg[i]);
  const char* r0n[3] = {"init.x", "init.y", "init.z"};
  const char* v0n[3] = {"init.u", "init.v", "init.w"};
  const char* w0n[3] = {"init.p", "init.q", "init.r"};
  for (int i = 0; i < 3; ++i) {
    requireFinite(r0n[i], p_.R0[i]);
    requireFinite(v0n[i], p_.V0[i]);
    requireFinite(w0n[i], p_.omega0[i]);
  }
  requireFinite("init.phi", p_.phi0);
  requireFinite("init.theta", p_.theta0);
  requireFinite("init.psi", p_.psi0);
  requireFinite("alpha0", p_.alpha0);
  requireFinite("alpha_m", p_.alpha_m);
  requireFinite("omega_f", p_.omega_f);
  requireFinite("g", p_.g);
  const char* an[3] = {"hinge_axis.x", "hinge_axis.y", "hinge_axis.z"};
  for (int i = 0; i < 3; ++i) requireFinite(an[i], p_.hinge_axis[i]);
  if (p_.integrator.kind != IntegratorKind::rk4 && p_.integrator.kind != IntegratorKind::adaptive)
    bad("integrator", static_cast<int>(p_.integrator.kind), "must be 0 (rk4) or 1 (adaptive)");
  if (p_.integrator.n_substeps < 1) bad("n_substeps", p_.integrator.n_substeps, "must be >= 1");
  if (p_.integrator.kind == IntegratorKind::adaptive) {
    if (!(p_.integrator.rtol > 0.0)) bad("rtol", p_.integrator.rtol, "must be > 0");
    if (!(p_.integrator.atol > 0.0)) bad("atol", p_.integrator.atol, "must be > 0");
  }

  const double m = p_.mass;
  const Mat3& J = p_.inertia;
  if (!positiveDefinite(J))
    throw std::invalid_argument("parameters 'I_xx'..'I_yz': the inertia tensor about O_b " + matrixText(J) +
                                " must be symmetric positive definite");
  s_ = m * p_.r_cg;
  // Inertia about the centre of mass (parallel axes): J_cg = J - m (|r|^2 I - r r^T).
  const Mat3 J_cg = J - m * (p_.r_cg.squaredNorm() * Mat3::Identity() - p_.r_cg * p_.r_cg.transpose());
  const bool translates = p_.dof_mode == DofMode::free || p_.dof_mode == DofMode::longitudinal;
  if ((translates || p_.dof_mode == DofMode::pitch_only) && !positiveDefinite(J_cg))
    throw std::invalid_argument("parameters 'I_xx'..'I_yz', 'mass', 'r_cg': the inertia about the centre of mass " +
                                matrixText(J_cg) +
                                " (inertia about O_b minus m(|r_cg|^2 I - r_cg r_cg^T)) must be "
                                "positive definite; give the inertia about O_b, not about the centre of mass");
  auto requireZero = [&](const char* name, double v) {
    if (v != 0.0)
      bad(name, v,
          std::string("must be 0 in dof_mode ") + std::to_string(mode) + " (" + dofModeName(p_.dof_mode) + ")");
  };
  if (p_.dof_mode == DofMode::longitudinal) {
    requireZero("init.v", p_.V0.y());
    requireZero("init.p", p_.omega0.x());
    requireZero("init.r", p_.omega0.z());
  } else if (p_.dof_mode == DofMode::pitch_only) {
    requireZero("init.p", p_.omega0.x());
    requireZero("init.r", p_.omega0.z());
  } else if (p_.dof_mode == DofMode::clamped) {
    requireZero("init.p", p_.omega0.x());
    requireZero("init.q", p_.omega0.y());
    requireZero("init.r", p_.omega0.z());
  } else if (p_.dof_mode == DofMode::hinge) {
    const double n = p_.hinge_axis.norm();
    if (!(n > 0.0))
      throw std::invalid_argument("parameters 'hinge_axis.x/y/z' = (0, 0, 0): dof_mode 4 (hinge) needs a nonzero axis");
    axis_ = p_.hinge_axis / n;
    // A revolute joint admits only omega along its axis; a rate given as axis * rate may carry
    // rounding, so accept 1e-12 relative and project.
    const Vec3 off = p_.omega0 - axis_ * axis_.dot(p_.omega0);
    if (off.norm() > 1e-12 * p_.omega0.norm()) {
      std::ostringstream s;
      s.precision(17);
      s << "parameters 'init.p', 'init.q', 'init.r' = (" << p_.omega0.x() << ", " << p_.omega0.y() << ", "
        << p_.omega0.z() << ") must be along hinge_axis (" << axis_.x() << ", " << axis_.y() << ", " << axis_.z()
        << ") in dof_mode 4 (hinge): the joint allows rotation about its axis only";
      throw std::invalid_argument(s.str());
    }
    p_.omega0 = axis_ * axis_.dot(p_.omega0);
  }

  // --- constant mass data ---
  M6_.setZero();
  M6_.topLeftCorner<3, 3>() = m * Mat3::Identity();
  M6_.topRightCorner<3, 3>() = -skew(s_);
  M6_.bottomLeftCorner<3, 3>() = skew(s_);
  M6_.bottomRightCorner<3, 3>() = J;
  M6_llt_.compute(M6_);
  const int lon[3] = {0, 2, 4};  // u, w, q
  Mat3 Mlon;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) Mlon(i, k) = M6_(lon[i], lon[k]);
  longitudinal_llt_.compute(Mlon);

  quat0_ = quatFromEuler321(p_.psi0, p_.theta0, p_.phi0);
  const Mat3 C0 = dcmBodyToInertial(quat0_);
  if (p_.dof_mode == DofMode::pitch_only) r_pivot_ = p_.r_cg;
  if (pivoted()) {
    J_pivot_ = p_.dof_mode == DofMode::pitch_only ? J_cg : J;  // pivot at the centre of mass or at O_b
    J_pivot_llt_.compute(J_pivot_);
    R_pivot0_ = p_.R0 + C0 * r_pivot_;
    V_pivot_ = C0 * (p_.V0 + p_.omega0.cross(r_pivot_));
  }

  state_.t = t0;
  double* y = state_.y.data();
  put(y, kR, p_.R0);
  for (int i = 0; i < 4; ++i) y[kQ + i] = quat0_[i];
  put(y, kV, p_.V0);
  put(y, kW, p_.omega0);
  if (p_.dof_mode == DofMode::forced_pitch || p_.dof_mode == DofMode::clamped) {
    kinematicState(t0, y);
  } else {
    project(t0, y);
    integrator_ = std::make_unique<ErkIntegrator>(
        FlightState::kSize, [this](double t, const double* yy, double* yd) { rhs(t, yy, yd); }, p_.integrator);
  }
}

FlightCore::~FlightCore() = default;

void FlightCore::kinematicState(double t, double* y) const {
  if (p_.dof_mode == DofMode::clamped) {
    const Mat3 C0 = dcmBodyToInertial(quat0_);
    put(y, kR, p_.R0 + C0 * p_.V0 * (t - t0_));
    for (int i = 0; i < 4; ++i) y[kQ + i] = quat0_[i];
    put(y, kV, p_.V0);
    put(y, kW, Vec3::Zero());
    return;
  }
  // forced_pitch: theta(t) imposed, phi and psi held, O_b flies level at |V0| along the heading.
  const double theta = p_.alpha0 + p_.alpha_m * std::sin(p_.omega_f * t);
  const double theta_dot = p_.alpha_m * p_.omega_f * std::cos(p_.omega_f * t);
  const Quat q = quatFromEuler321(p_.psi0, theta, p_.phi0);
  const Vec3 V_G = p_.V0.norm() * Vec3(std::cos(p_.psi0), std::sin(p_.psi0), 0.0);
  put(y, kR, p_.R0 + V_G * (t - t0_));
  for (int i = 0; i < 4; ++i) y[kQ + i] = q[i];
  put(y, kV, dcmBodyToInertial(q).transpose() * V_G);
  // Euler-rate kinematics with only theta_dot: omega = (0, theta_dot cos phi, -theta_dot sin phi).
  put(y, kW, Vec3(0.0, theta_dot * std::cos(p_.phi0), -theta_dot * std::sin(p_.phi0)));
}

void FlightCore::project(double t, double* y) const {
  Quat q = quatOf(y);
  q /= q.norm();
  for (int i = 0; i < 4; ++i) y[kQ + i] = q[i];
  if (pivoted()) {
    // O_b follows the pivot rigidly: R_c = R_P(t) - C_gb r_P, V_c = C_bg V_P - omega x r_P.
    const Mat3 C = dcmBodyToInertial(q);
    const Vec3 omega = vec(y, kW);
    put(y, kR, R_pivot0_ + V_pivot_ * (t - t0_) - C * r_pivot_);
    put(y, kV, C.transpose() * V_pivot_ - omega.cross(r_pivot_));
  }
}

void FlightCore::accelerations(double t, const double* y, const Loads& L, Vec3& V_dot, Vec3& omega_dot) const {
  if (p_.dof_mode == DofMode::clamped) {
    V_dot.setZero();
    omega_dot.setZero();
    return;
  }
  if (p_.dof_mode == DofMode::forced_pitch) {
    const double theta_ddot = -p_.alpha_m * p_.omega_f * p_.omega_f * std::sin(p_.omega_f * t);
    omega_dot = Vec3(0.0, theta_ddot * std::cos(p_.phi0), -theta_ddot * std::sin(p_.phi0));
    V_dot = -vec(y, kW).cross(vec(y, kV));  // constant inertial velocity seen from rotating axes
    return;
  }
  Quat q = quatOf(y);
  q /= q.norm();
  const Mat3 C = dcmBodyToInertial(q);
  const Vec3 g_b = p_.gravity ? Vec3(C.transpose() * Vec3(0.0, 0.0, p_.g)) : Vec3::Zero();
  const Vec3 omega = vec(y, kW);
  const Vec3 F = L.F_aero + L.F_el + p_.mass * g_b;  // at O_b, body axes
  const Vec3 M = L.M_aero + L.M_el + s_.cross(g_b);  // about O_b
  if (pivoted()) {
    // Euler's equation about the pivot P (zero acceleration): J_P omega_dot + omega x J_P omega = M_P.
    const Vec3 M_P = M - r_pivot_.cross(F);
    const Vec3 rhs_P = M_P - omega.cross(J_pivot_ * omega);
    if (p_.dof_mode == DofMode::ball) {
      omega_dot = J_pivot_llt_.solve(rhs_P);
    } else {
      // Revolute joint about the unit axis a (hinge: hinge_axis, pitch_only: body y), omega = a
      // theta_dot: (a^T J_P a) theta_ddot = a . rhs_P; the joint carries the rest of rhs_P.
      omega_dot = axis_ * (axis_.dot(rhs_P) / axis_.dot(J_pivot_ * axis_));
    }
    const Vec3 W = C.transpose() * V_pivot_;  // pivot velocity, body axes
    V_dot = -omega.cross(W) - omega_dot.cross(r_pivot_);
    return;
  }
  // free / longitudinal: d p/dt + omega x p = F, d h/dt + V x p + omega x h = M with
  // p = m V - s x omega, h = s x V + J omega, i.e. M6 [V_dot; omega_dot] = rhs.
  const Vec3 V = vec(y, kV);
  const Vec3 p = p_.mass * V - s_.cross(omega);
  const Vec3 h = s_.cross(V) + p_.inertia * omega;
  Eigen::Matrix<double, 6, 1> rhs6;
  rhs6.head<3>() = F - omega.cross(p);
  // V x p = -V x (s x omega): V x m V is dropped analytically (it is pure rounding noise,
  // m |V|^2 eps, which swamps small moments at high speed).
  rhs6.tail<3>() = M + V.cross(s_.cross(omega)) - omega.cross(h);
  if (p_.dof_mode == DofMode::free) {
    const Eigen::Matrix<double, 6, 1> a = M6_llt_.solve(rhs6);
    V_dot = a.head<3>();
    omega_dot = a.tail<3>();
  } else {  // longitudinal: the u, w, q rows; constraint loads take the rest
    const Vec3 a = longitudinal_llt_.solve(Vec3(rhs6[0], rhs6[2], rhs6[4]));
    V_dot = Vec3(a[0], 0.0, a[1]);
    omega_dot = Vec3(0.0, a[2], 0.0);
  }
}

void FlightCore::rhs(double t, const double* y, double* ydot) const {
  const Loads L = (*loads_)(t);
  Vec3 V_dot, omega_dot;
  accelerations(t, y, L, V_dot, omega_dot);
  const Quat q = quatOf(y);
  const Vec3 omega = vec(y, kW);
  // Pivoted modes: R_c and V_c are algebraic (set by project()), held during a sub-step.
  if (pivoted()) {
    put(ydot, kR, Vec3::Zero());
    put(ydot, kV, Vec3::Zero());
  } else {
    Quat qn = q / q.norm();
    put(ydot, kR, dcmBodyToInertial(qn) * vec(y, kV));
    put(ydot, kV, V_dot);
  }
  const Quat qd = quatRate(q, omega);
  for (int i = 0; i < 4; ++i) ydot[kQ + i] = qd[i];
  put(ydot, kW, omega_dot);
}

void FlightCore::step(double h, const LoadsAt& loads) {
  if (!(h > 0.0) || !std::isfinite(h))
    throw std::invalid_argument("flight: communication step size " + num(h) + " must be > 0 and finite");
  const double t = state_.t;
  FlightState next = state_;
  if (!integrator_) {
    kinematicState(t + h, next.y.data());
  } else {
    loads_ = &loads;
    try {
      integrator_->advance(t, h, next.y.data(), [this](double tt, double* y) { project(tt, y); });
    } catch (...) {
      loads_ = nullptr;
      throw;
    }
    loads_ = nullptr;
  }
  for (double v : next.y)
    if (!std::isfinite(v))
      throw std::runtime_error("flight: the state became non-finite in the step from t = " + num(t) +
                               " (h = " + num(h) + "); check the loads and the mass properties");
  next.t = t + h;
  state_ = next;
}

FlightOutputs FlightCore::outputs(const Loads& L) const {
  FlightOutputs o;
  const double* y = state_.y.data();
  const double t = state_.t;
  o.R_c = vec(y, kR);
  o.quat = quatOf(y);
  o.euler = euler321FromQuat(o.quat);
  o.V_c = vec(y, kV);
  o.omega = vec(y, kW);
  accelerations(t, y, L, o.V_c_dot, o.omega_dot);
  const Mat3 C = dcmBodyToInertial(o.quat);
  o.g_body = p_.gravity ? Vec3(C.transpose() * Vec3(0.0, 0.0, p_.g)) : Vec3::Zero();

  o.airspeed = o.V_c.norm();
  o.alpha = std::atan2(o.V_c.z(), o.V_c.x());
  o.beta = o.airspeed > 0.0 ? std::asin(std::clamp(o.V_c.y() / o.airspeed, -1.0, 1.0)) : 0.0;
  o.altitude = -o.R_c.z();
  o.atmosphere = isa1976(o.altitude);
  o.mach = o.airspeed / o.atmosphere.speed_of_sound;
  o.q_dyn = 0.5 * o.atmosphere.density * o.airspeed * o.airspeed;

  // Constraint load = what the mode's constraints add to the free equations:
  // [F_c; M_c] = M6 [V_dot; omega_dot] + [omega x p; V x p + omega x h] - [F; M].
  const Vec3 p = p_.mass * o.V_c - s_.cross(o.omega);
  const Vec3 h = s_.cross(o.V_c) + p_.inertia * o.omega;
  Eigen::Matrix<double, 6, 1> a;
  a << o.V_c_dot, o.omega_dot;
  const Eigen::Matrix<double, 6, 1> Ma = M6_ * a;
  const Vec3 F = L.F_aero + L.F_el + p_.mass * o.g_body;
  const Vec3 M = L.M_aero + L.M_el + s_.cross(o.g_body);
  if (p_.dof_mode == DofMode::free) {
    o.F_constraint.setZero();
    o.M_constraint.setZero();
  } else {
    o.F_constraint = Ma.head<3>() + o.omega.cross(p) - F;
    o.M_constraint = Ma.tail<3>() - o.V_c.cross(s_.cross(o.omega)) + o.omega.cross(h) - M;
  }
  o.M_drive = o.M_constraint.y();

  Eigen::Matrix<double, 6, 1> v;
  v << o.V_c, o.omega;
  o.kinetic_energy = 0.5 * v.dot(M6_ * v);
  o.R_cg = o.R_c + C * p_.r_cg;
  o.potential_energy = p_.gravity ? -p_.mass * p_.g * o.R_cg.z() : 0.0;
  return o;
}

}  // namespace flexflight::flight
