// FMI glue of the aero FMU: binds the variables of modelDescriptions/aero.xml to the aero models
// of fmu_aero/core (piston theory, Euler CFD). No physics here. The cores' error kinds
// (flexflight/errors.hpp) are mapped to FMI statuses once, by the fmi2 framework.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "aero_variables.hpp"
#include "flexflight/aero/aero_model.hpp"
#include "flexflight/errors.hpp"
#include "fmi2/slave.hpp"

namespace flexflight::fmu::aero {

namespace ff = flexflight::fmi2;
namespace ae = flexflight::aero;

constexpr int kMaxModes = 16;
constexpr int kControls = 4;
static_assert(vr::eta_16 == vr::eta_1 + 15 && vr::eta_dot_16 == vr::eta_dot_1 + 15 && vr::Q_16 == vr::Q_1 + 15 &&
                  vr::delta_4 == vr::delta_1 + 3,
              "per-mode and per-control value references must be contiguous in aero.xml");

class AeroFmu final : public ff::Model {
 public:
  explicit AeroFmu(ff::Context ctx) : Model(std::move(ctx)) {
    bind(vr::model, &modelName_);
    bind(vr::mesh_file, &meshFile_);
    bind(vr::markers_wall, &wallMarkers_);
    bind(vr::markers_farfield, &farfieldMarkers_);
    bind(vr::markers_symmetry, &symmetryMarkers_);
    bind(vr::modal_file, &modalFile_);
    bind(vr::n_modes, &nModes_);
    bind(vr::transfer, &transfer_);
    bind3(vr::geometry_origin_x, vr::geometry_origin_y, vr::geometry_origin_z, origin_);
    bind(vr::geometry_axes, &axes_);
    bind(vr::velocity_source, &velocitySource_);
    bind(vr::freestream_Mach, &fs_.Mach);
    bind(vr::freestream_altitude, &fs_.altitude);
    bind(vr::freestream_p, &fs_.p);
    bind(vr::freestream_T, &fs_.T);
    bind(vr::freestream_V, &fs_.V);
    bind(vr::freestream_alpha, &fs_.alpha);
    bind(vr::freestream_beta, &fs_.beta);
    bind(vr::S_ref, &ref_.S);
    bind(vr::c_ref, &ref_.c);
    bind(vr::b_ref, &ref_.b);
    bind3(vr::ref_point_x, vr::ref_point_y, vr::ref_point_z, ref_.point.data());
    const unsigned marker[kControls] = {vr::control_1_marker, vr::control_2_marker, vr::control_3_marker,
                                        vr::control_4_marker};
    const unsigned hinge[kControls] = {vr::control_1_hinge_x, vr::control_2_hinge_x, vr::control_3_hinge_x,
                                       vr::control_4_hinge_x};
    const unsigned axis[kControls] = {vr::control_1_axis_x, vr::control_2_axis_x, vr::control_3_axis_x,
                                      vr::control_4_axis_x};
    for (int k = 0; k < kControls; ++k) {
      bind(marker[k], &controls_[k].marker);
      bind3(hinge[k], hinge[k] + 1, hinge[k] + 2, controls_[k].hinge.data());
      bind3(axis[k], axis[k] + 1, axis[k] + 2, controls_[k].axis.data());
    }
    bind(vr::piston_order, &piston_.order);
    bind(vr::piston_van_dyke, &piston_.van_dyke);
    bind(vr::numerics_flux, &euler_.flux);
    bind(vr::numerics_order, &euler_.order);
    bind(vr::numerics_cfl, &euler_.cfl);
    bind(vr::numerics_cfl_inner, &euler_.cfl_inner);
    bind(vr::numerics_max_inner_iterations, &euler_.max_inner);
    bind(vr::numerics_residual_drop, &euler_.residual_drop);
    bind(vr::numerics_steady_iterations, &euler_.steady_iterations);
    bind(vr::numerics_steady_residual_drop, &euler_.steady_residual_drop);
    bind(vr::numerics_linear_solver, &euler_.linear_solver);
    bind(vr::numerics_threads, &euler_.threads);
    bind(vr::numerics_sharp_edge_angle, &euler_.sharp_edge_angle);
    bind(vr::numerics_wall_pressure, &euler_.wall_pressure);
    bind(vr::output_directory, &outputDirectory_);
    bind(vr::output_interval, &outputInterval_);
    bind(vr::restart_file, &restartFile_);

    const unsigned motion[12] = {vr::x, vr::y, vr::z, vr::phi, vr::theta, vr::psi,
                                 vr::u, vr::v, vr::w, vr::p,   vr::q,     vr::r};
    for (int i = 0; i < 12; ++i) bind(motion[i], &motion_[i]);
    for (int k = 0; k < kMaxModes; ++k) {
      bind(vr::eta_1 + k, &eta_[k]);
      bind(vr::eta_dot_1 + k, &etaDot_[k]);
      bind(vr::Q_1 + k, &Q_[k]);
    }
    for (int k = 0; k < kControls; ++k) bind(vr::delta_1 + k, &delta_[k]);

    bind3(vr::F_aero_x, vr::F_aero_y, vr::F_aero_z, F_);
    bind3(vr::M_aero_x, vr::M_aero_y, vr::M_aero_z, M_);
    bind(vr::C_L, &C_[0]);
    bind(vr::C_D, &C_[1]);
    bind(vr::C_Y, &C_[2]);
    bind(vr::C_l, &C_[3]);
    bind(vr::C_m, &C_[4]);
    bind(vr::C_n, &C_[5]);
    bind(vr::Mach, &mach_);
    bind(vr::q_dyn, &qDyn_);
    bind(vr::inner_iterations, &innerIterations_);
    bind(vr::residual_drop, &residualDrop_);
    bind(vr::min_cell_quality, &minCellQuality_);
  }

  void initialize(double t0) override {
    // Idempotent: the framework may call it again during initialization mode; the CFD model's
    // steady solve is redone only if a parameter or an input changed.
    const std::vector<std::uint8_t> key = configurationKey();
    if (model_ && key == initializedKey_) return;
    model_.reset();
    model_ = ae::makeAeroModel(config());
    publish(model_->initialize(t0, inputsAt(t0)));
    initializedKey_ = key;
    tNow_ = t0;
    logMessages();
    const ae::Air& a = model_->air();
    logInfo("aero: model " + modelName_ + ", " + std::to_string(model_->wall().nNodes()) + " wall nodes, " +
            std::to_string(model_->wall().nFaces()) + " faces, " + std::to_string(model_->wall().nModes()) +
            " modes; free stream p = " + std::to_string(a.p) + " Pa, T = " + std::to_string(a.T) +
            " K, V = " + std::to_string(a.V) + " m/s");
  }

  void step(double t, double h) override {
    publish(model_->step(t, h, inputsAt(t + h)));
    tNow_ = t + h;
    logMessages();
  }

  void updateOutputs() override {
    if (model_) publish(model_->evaluate(inputsAt(tNow_)));
  }

  void saveState(ff::StateWriter& w) const override {
    w.put<std::uint8_t>(model_ ? 1 : 0);
    if (!model_) return;
    w.put(tNow_);
    w.put(initializedKey_);
    w.put(model_->saveState());
  }

  void loadState(ff::StateReader& r) override {
    if (!r.get<std::uint8_t>()) {
      model_.reset();
      return;
    }
    r.get(tNow_);
    std::vector<std::uint8_t> key, bytes;
    r.get(key);
    r.get(bytes);
    // The parameters were restored with the variables just before: rebuild for a fresh instance.
    if (!model_ || key != initializedKey_) model_ = ae::makeAeroModel(config());
    initializedKey_ = key;
    model_->loadState(bytes);
  }

 private:
  void bind3(unsigned a, unsigned b, unsigned c, double* v) {
    bind(a, &v[0]);
    bind(b, &v[1]);
    bind(c, &v[2]);
  }

  ae::AeroConfig config() const {
    ae::AeroConfig c;
    c.model = modelName_;
    c.wall.mesh_file = resolveFile("mesh_file", meshFile_);
    c.wall.markers = ae::splitList(wallMarkers_);
    if (nModes_ < 0 || nModes_ > kMaxModes)
      throw ff::Error("parameter 'n_modes' = " + std::to_string(nModes_) + " must be in 0.." +
                      std::to_string(kMaxModes));
    if (nModes_ > 0 && modalFile_.empty())
      throw ff::Error("parameter 'n_modes' = " + std::to_string(nModes_) +
                      " but 'modal_file' is empty (set n_modes = 0 for a rigid wall)");
    c.wall.modal_file = nModes_ > 0 ? resolveFile("modal_file", modalFile_) : "";
    c.wall.n_modes = nModes_;
    c.wall.transfer = transfer_;
    c.wall.origin = {origin_[0], origin_[1], origin_[2]};
    c.wall.axes = axes_;
    c.wall.controls.assign(controls_, controls_ + kControls);
    c.wall.c_ref = ref_.c;
    c.farfield_markers = ae::splitList(farfieldMarkers_);
    c.symmetry_markers = ae::splitList(symmetryMarkers_);
    if (velocitySource_ != "freestream" && velocitySource_ != "inputs")
      throw ff::Error("parameter 'velocity_source' = '" + velocitySource_ + "' is unknown; use freestream or inputs");
    c.velocity_source = velocitySource_ == "inputs" ? ae::VelocitySource::Inputs : ae::VelocitySource::FreeStream;
    c.freestream = fs_;
    c.reference = ref_;
    c.piston = piston_;
    c.euler = euler_;
    c.euler.restart_file = restartFile_.empty() ? "" : resolveFile("restart_file", restartFile_);
    if (outputInterval_ < 0)
      throw ff::Error("parameter 'output.interval' = " + std::to_string(outputInterval_) + " must be >= 0");
    if (!outputDirectory_.empty()) {
      std::error_code ec;
      std::filesystem::create_directories(outputDirectory_, ec);
      if (ec) throw ff::Error("parameter 'output.directory' = '" + outputDirectory_ + "': " + ec.message());
    }
    c.output_directory = outputDirectory_;
    c.output_interval = outputInterval_;
    return c;
  }

  // Parameters and initial inputs as bytes: initialize() rebuilds only when they change.
  std::vector<std::uint8_t> configurationKey() const {
    ff::StateWriter w;
    for (const std::string* s : {&modelName_, &meshFile_, &wallMarkers_, &farfieldMarkers_, &symmetryMarkers_,
                                 &modalFile_, &transfer_, &axes_, &velocitySource_, &euler_.flux, &euler_.linear_solver,
                                 &euler_.wall_pressure, &outputDirectory_, &restartFile_})
      w.put(*s);
    for (const ae::ControlSpec& c : controls_) {
      w.put(c.marker);
      w.put(c.hinge);
      w.put(c.axis);
    }
    w.put(nModes_);
    w.put(origin_);
    w.put(fs_);
    w.put(ref_.S), w.put(ref_.c), w.put(ref_.b), w.put(ref_.point);
    w.put(piston_);
    w.put(euler_.order), w.put(euler_.cfl), w.put(euler_.cfl_inner), w.put(euler_.max_inner),
        w.put(euler_.residual_drop);
    w.put(euler_.steady_iterations), w.put(euler_.steady_residual_drop), w.put(euler_.threads), w.put(outputInterval_);
    w.put(euler_.sharp_edge_angle);
    w.put(motion_), w.put(eta_), w.put(etaDot_), w.put(delta_);
    return w.bytes();
  }

  // Inputs at tau, linearly extrapolated when the importer set input derivatives.
  ae::AeroInputs inputsAt(double tau) const {
    const unsigned motion[12] = {vr::x, vr::y, vr::z, vr::phi, vr::theta, vr::psi,
                                 vr::u, vr::v, vr::w, vr::p,   vr::q,     vr::r};
    double m[12];
    for (int i = 0; i < 12; ++i) m[i] = inputAt(motion[i], tau);
    ae::AeroInputs in;
    in.R = {m[0], m[1], m[2]};
    in.euler = {m[3], m[4], m[5]};
    in.V_c = {m[6], m[7], m[8]};
    in.omega = {m[9], m[10], m[11]};
    for (int k = 0; k < nModes_; ++k) {
      in.eta.push_back(inputAt(vr::eta_1 + k, tau));
      in.eta_dot.push_back(inputAt(vr::eta_dot_1 + k, tau));
    }
    for (int k = 0; k < kControls; ++k) in.delta.push_back(inputAt(vr::delta_1 + k, tau));
    return in;
  }

  void publish(const ae::AeroOutputs& o) {
    for (int c = 0; c < 3; ++c) {
      F_[c] = o.loads.F[c];
      M_[c] = o.loads.M[c];
    }
    const double C[6] = {o.loads.C_L, o.loads.C_D, o.loads.C_Y, o.loads.C_l, o.loads.C_m, o.loads.C_n};
    for (int i = 0; i < 6; ++i) C_[i] = C[i];
    for (int k = 0; k < kMaxModes; ++k) Q_[k] = k < static_cast<int>(o.loads.Q.size()) ? o.loads.Q[k] : 0.0;
    mach_ = o.Mach;
    qDyn_ = o.q_dyn;
    innerIterations_ = o.inner_iterations;
    residualDrop_ = o.residual_drop;
    minCellQuality_ = o.min_cell_quality;
  }

  void logMessages() {
    for (const std::string& n : model_->takeNotes()) logInfo("aero: " + n);
    for (const std::string& w : model_->takeWarnings()) logWarning("aero: " + w);
  }

  // Parameters (start values are set by the framework from the XML).
  std::string modelName_, meshFile_, wallMarkers_, farfieldMarkers_, symmetryMarkers_, modalFile_, transfer_, axes_;
  std::string velocitySource_, outputDirectory_, restartFile_;
  int nModes_ = 0, outputInterval_ = 0;
  double origin_[3] = {};
  ae::FreeStreamSpec fs_;
  ae::Reference ref_;
  ae::ControlSpec controls_[kControls];
  ae::PistonOptions piston_;
  ae::EulerOptions euler_;
  // Inputs.
  double motion_[12] = {}, eta_[kMaxModes] = {}, etaDot_[kMaxModes] = {}, delta_[kControls] = {};
  // Outputs.
  double F_[3] = {}, M_[3] = {}, C_[6] = {}, Q_[kMaxModes] = {}, mach_ = 0, qDyn_ = 0, residualDrop_ = 0,
         minCellQuality_ = 1;
  int innerIterations_ = 0;

  std::unique_ptr<ae::AeroModel> model_;
  std::vector<std::uint8_t> initializedKey_;
  double tNow_ = 0;
};

}  // namespace flexflight::fmu::aero

std::unique_ptr<flexflight::fmi2::Model> flexflight::fmi2::createModel(Context ctx) {
  return std::make_unique<flexflight::fmu::aero::AeroFmu>(std::move(ctx));
}
