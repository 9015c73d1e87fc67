// FMI glue of the flight FMU: binds the variables of modelDescriptions/flight.xml to the
// flight core (fmu_flight/core). No physics here.
#include <array>
#include <memory>
#include <stdexcept>
#include <string>

#include "flexflight/flight/flight_core.hpp"
#include "flight_variables.hpp"
#include "fmi2/slave.hpp"

namespace flexflight::fmu::flight {

namespace ff = flexflight::fmi2;
namespace fl = flexflight::flight;

class FlightModel final : public ff::Model {
 public:
  explicit FlightModel(ff::Context ctx) : Model(std::move(ctx)) {
    bind(vr::mass, &mass_);
    const unsigned inertia[6] = {vr::I_xx, vr::I_yy, vr::I_zz, vr::I_xy, vr::I_xz, vr::I_yz};
    for (int i = 0; i < 6; ++i) bind(inertia[i], &I_[i]);
    bind3(vr::r_cg_x, vr::r_cg_y, vr::r_cg_z, r_cg_);
    bind(vr::dof_mode, &dof_mode_);
    bind3(vr::hinge_axis_x, vr::hinge_axis_y, vr::hinge_axis_z, hinge_axis_);
    bind3(vr::init_x, vr::init_y, vr::init_z, R0_);
    bind(vr::init_phi, &phi0_);
    bind(vr::init_theta, &theta0_);
    bind(vr::init_psi, &psi0_);
    bind3(vr::init_u, vr::init_v, vr::init_w, V0_);
    bind3(vr::init_p, vr::init_q, vr::init_r, omega0_);
    bind(vr::alpha0, &alpha0_);
    bind(vr::alpha_m, &alpha_m_);
    bind(vr::omega_f, &omega_f_);
    bind(vr::gravity, &gravity_);
    bind(vr::g, &g_);
    bind(vr::integrator, &integrator_);
    bind(vr::n_substeps, &n_substeps_);
    bind(vr::rtol, &rtol_);
    bind(vr::atol, &atol_);

    for (int i = 0; i < 12; ++i) bind(kLoadVr[i], &loads_[i]);
    for (int i = 0; i < 3; ++i) bind(kControlVr[i], &control_in_[i]);

    bind3(vr::x, vr::y, vr::z, out_R_);
    bind(vr::phi, &out_euler_[0]);
    bind(vr::theta, &out_euler_[1]);
    bind(vr::psi, &out_euler_[2]);
    bind(vr::quat_w, &out_quat_[0]);
    bind(vr::quat_x, &out_quat_[1]);
    bind(vr::quat_y, &out_quat_[2]);
    bind(vr::quat_z, &out_quat_[3]);
    bind3(vr::u, vr::v, vr::w, out_V_);
    bind3(vr::p, vr::q, vr::r, out_omega_);
    bind3(vr::u_dot, vr::v_dot, vr::w_dot, out_V_dot_);
    bind3(vr::p_dot, vr::q_dot, vr::r_dot, out_omega_dot_);
    bind(vr::alpha, &out_alpha_);
    bind(vr::beta, &out_beta_);
    bind(vr::V, &out_airspeed_);
    bind(vr::Mach, &out_mach_);
    bind(vr::q_dyn, &out_q_dyn_);
    bind(vr::altitude, &out_altitude_);
    bind(vr::rho, &out_rho_);
    bind(vr::T, &out_T_);
    bind(vr::p_atm, &out_p_atm_);
    bind(vr::a_sound, &out_a_);
    bind(vr::atmosphere_in_range, &out_in_range_);
    bind3(vr::g_body_x, vr::g_body_y, vr::g_body_z, out_g_body_);
    bind3(vr::F_constraint_x, vr::F_constraint_y, vr::F_constraint_z, out_F_c_);
    bind3(vr::M_constraint_x, vr::M_constraint_y, vr::M_constraint_z, out_M_c_);
    bind(vr::M_drive, &out_M_drive_);
    bind(vr::kinetic_energy, &out_T_kin_);
    bind(vr::potential_energy, &out_U_g_);
    bind3(vr::R_cg_x, vr::R_cg_y, vr::R_cg_z, out_R_cg_);
    bind(vr::control_delta_e, &control_out_[0]);
    bind(vr::control_delta_a, &control_out_[1]);
    bind(vr::control_delta_r, &control_out_[2]);
  }

  void initialize(double tStart) override {
    // Idempotent: the framework may call it more than once during initialization mode.
    try {
      core_ = std::make_unique<fl::FlightCore>(parameters(), tStart);
    } catch (const std::invalid_argument& e) {
      throw ff::Error(e.what());
    }
    out_in_range_ = true;
    writeOutputs(core_->outputs(loadsAt(tStart)), controlsAt(tStart));
    const auto& p = core_->parameters();
    logInfo("flight: dof_mode " + std::to_string(dof_mode_) + " (" + fl::dofModeName(p.dof_mode) + "), mass " +
            std::to_string(p.mass) + " kg, integrator " +
            (p.integrator.kind == fl::IntegratorKind::rk4 ? "rk4 x " + std::to_string(p.integrator.n_substeps)
                                                          : std::string("adaptive")));
  }

  void step(double t, double h) override {
    core_->step(h, [this](double tau) { return loadsAt(tau); });
    writeOutputs(core_->outputs(loadsAt(t + h)), controlsAt(t + h));
  }

  void updateOutputs() override {
    if (core_) writeOutputs(core_->outputs(loadsAt(core_->time())), controlsAt(core_->time()));
  }

  void saveState(ff::StateWriter& w) const override {
    w.put<bool>(core_ != nullptr);
    if (core_) w.put(core_->state());
  }

  void loadState(ff::StateReader& r) override {
    bool has = false;
    r.get(has);
    if (!has) {
      core_.reset();
      return;
    }
    fl::FlightState s;
    r.get(s);
    // The parameters were restored with the variables just before: rebuild if needed.
    if (!core_) {
      try {
        core_ = std::make_unique<fl::FlightCore>(parameters(), s.t);
      } catch (const std::invalid_argument& e) {
        throw ff::Error(std::string("restoring the FMU state: ") + e.what());
      }
    }
    core_->setState(s);
  }

 private:
  static constexpr unsigned kLoadVr[12] = {vr::F_aero_x, vr::F_aero_y, vr::F_aero_z, vr::M_aero_x,
                                           vr::M_aero_y, vr::M_aero_z, vr::F_el_x,   vr::F_el_y,
                                           vr::F_el_z,   vr::M_el_x,   vr::M_el_y,   vr::M_el_z};
  static constexpr unsigned kControlVr[3] = {vr::delta_e, vr::delta_a, vr::delta_r};

  void bind3(unsigned a, unsigned b, unsigned c, double* v) {
    bind(a, &v[0]);
    bind(b, &v[1]);
    bind(c, &v[2]);
  }
  static fl::Vec3 vec(const double* v) { return fl::Vec3(v[0], v[1], v[2]); }
  static void put(double* dst, const fl::Vec3& v) {
    dst[0] = v.x();
    dst[1] = v.y();
    dst[2] = v.z();
  }

  fl::FlightParameters parameters() const {
    fl::FlightParameters p;
    p.mass = mass_;
    p.inertia = fl::inertiaTensor(I_[0], I_[1], I_[2], I_[3], I_[4], I_[5]);
    p.r_cg = vec(r_cg_);
    p.dof_mode = static_cast<fl::DofMode>(dof_mode_);
    p.hinge_axis = vec(hinge_axis_);
    p.R0 = vec(R0_);
    p.phi0 = phi0_;
    p.theta0 = theta0_;
    p.psi0 = psi0_;
    p.V0 = vec(V0_);
    p.omega0 = vec(omega0_);
    p.alpha0 = alpha0_;
    p.alpha_m = alpha_m_;
    p.omega_f = omega_f_;
    p.gravity = gravity_;
    p.g = g_;
    p.integrator.kind = static_cast<fl::IntegratorKind>(integrator_);
    p.integrator.n_substeps = n_substeps_;
    p.integrator.rtol = rtol_;
    p.integrator.atol = atol_;
    return p;
  }

  // Inputs at tau, linearly extrapolated when the importer set input derivatives.
  fl::Loads loadsAt(double tau) const {
    double v[12];
    for (int i = 0; i < 12; ++i) v[i] = inputAt(kLoadVr[i], tau);
    fl::Loads L;
    L.F_aero = vec(v);
    L.M_aero = vec(v + 3);
    L.F_el = vec(v + 6);
    L.M_el = vec(v + 9);
    return L;
  }
  std::array<double, 3> controlsAt(double tau) const {
    return {inputAt(kControlVr[0], tau), inputAt(kControlVr[1], tau), inputAt(kControlVr[2], tau)};
  }

  void writeOutputs(const fl::FlightOutputs& o, const std::array<double, 3>& controls) {
    put(out_R_, o.R_c);
    put(out_euler_, o.euler);
    for (int i = 0; i < 4; ++i) out_quat_[i] = o.quat[i];
    put(out_V_, o.V_c);
    put(out_omega_, o.omega);
    put(out_V_dot_, o.V_c_dot);
    put(out_omega_dot_, o.omega_dot);
    out_alpha_ = o.alpha;
    out_beta_ = o.beta;
    out_airspeed_ = o.airspeed;
    out_mach_ = o.mach;
    out_q_dyn_ = o.q_dyn;
    out_altitude_ = o.altitude;
    out_rho_ = o.atmosphere.density;
    out_T_ = o.atmosphere.temperature;
    out_p_atm_ = o.atmosphere.pressure;
    out_a_ = o.atmosphere.speed_of_sound;
    if (out_in_range_ && !o.atmosphere.in_range)
      logWarning("flight: altitude " + std::to_string(o.altitude) + " m at t = " + std::to_string(core_->time()) +
                 " s is outside the ISA range 0-20000 m; the atmosphere is held at the nearest limit");
    out_in_range_ = o.atmosphere.in_range;
    put(out_g_body_, o.g_body);
    put(out_F_c_, o.F_constraint);
    put(out_M_c_, o.M_constraint);
    out_M_drive_ = o.M_drive;
    out_T_kin_ = o.kinetic_energy;
    out_U_g_ = o.potential_energy;
    put(out_R_cg_, o.R_cg);
    for (int i = 0; i < 3; ++i) control_out_[i] = controls[i];
  }

  // Parameters (start values are set by the framework from the XML).
  double mass_ = 0, I_[6] = {}, r_cg_[3] = {};
  int dof_mode_ = 0;
  double hinge_axis_[3] = {};
  double R0_[3] = {}, phi0_ = 0, theta0_ = 0, psi0_ = 0, V0_[3] = {}, omega0_[3] = {};
  double alpha0_ = 0, alpha_m_ = 0, omega_f_ = 0;
  bool gravity_ = true;
  double g_ = 0;
  int integrator_ = 0, n_substeps_ = 0;
  double rtol_ = 0, atol_ = 0;
  // Inputs.
  double loads_[12] = {}, control_in_[3] = {};
  // Outputs.
  double out_R_[3] = {}, out_euler_[3] = {}, out_quat_[4] = {}, out_V_[3] = {}, out_omega_[3] = {};
  double out_V_dot_[3] = {}, out_omega_dot_[3] = {};
  double out_alpha_ = 0, out_beta_ = 0, out_airspeed_ = 0, out_mach_ = 0, out_q_dyn_ = 0, out_altitude_ = 0;
  double out_rho_ = 0, out_T_ = 0, out_p_atm_ = 0, out_a_ = 0;
  bool out_in_range_ = true;
  double out_g_body_[3] = {}, out_F_c_[3] = {}, out_M_c_[3] = {}, out_M_drive_ = 0;
  double out_T_kin_ = 0, out_U_g_ = 0, out_R_cg_[3] = {}, control_out_[3] = {};

  std::unique_ptr<fl::FlightCore> core_;
};

}  // namespace flexflight::fmu::flight

std::unique_ptr<flexflight::fmi2::Model> flexflight::fmi2::createModel(Context ctx) {
  return std::make_unique<flexflight::fmu::flight::FlightModel>(std::move(ctx));
}
