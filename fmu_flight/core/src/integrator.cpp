#include "flexflight/flight/integrator.hpp"

#include <arkode/arkode_butcher.h>
#include <arkode/arkode_erkstep.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>

#include <stdexcept>
#include <string>

namespace flexflight::flight {

struct ErkIntegrator::Impl {
  std::size_t n = 0;
  Rhs rhs;
  IntegratorSettings settings;
  SUNContext ctx = nullptr;
  N_Vector y = nullptr;
  void* mem = nullptr;
  std::string error;  // last message of ARKODE or of the right-hand side

  static int f(realtype t, N_Vector y, N_Vector ydot, void* user) {
    auto* self = static_cast<Impl*>(user);
    try {
      self->rhs(t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
      return 0;
    } catch (const std::exception& e) {
      self->error = e.what();
      return -1;  // unrecoverable: ARKODE stops and returns ARK_RHSFUNC_FAIL
    }
  }
  static void onError(int, const char* module, const char* function, char* msg, void* user) {
    auto* self = static_cast<Impl*>(user);
    self->error = std::string(module) + "." + function + ": " + msg;
  }
  void check(int flag, const char* what) const {
    if (flag < 0) {
      throw std::runtime_error(std::string("flight integrator: ") + what + " failed (flag " + std::to_string(flag) +
                               ")" + (error.empty() ? "" : ": " + error));
    }
  }
};

ErkIntegrator::ErkIntegrator(std::size_t n, Rhs rhs, const IntegratorSettings& settings)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.n = n;
  m.rhs = std::move(rhs);
  m.settings = settings;
  if (SUNContext_Create(nullptr, &m.ctx) != 0) throw std::runtime_error("flight integrator: SUNContext_Create failed");
  m.y = N_VNew_Serial(static_cast<sunindextype>(n), m.ctx);
  if (!m.y) throw std::runtime_error("flight integrator: N_VNew_Serial failed");
  N_VConst(0.0, m.y);
  m.mem = ERKStepCreate(&Impl::f, 0.0, m.y, m.ctx);
  if (!m.mem) throw std::runtime_error("flight integrator: ERKStepCreate failed");
  m.check(ERKStepSetErrHandlerFn(m.mem, &Impl::onError, &m), "ERKStepSetErrHandlerFn");
  m.check(ERKStepSetUserData(m.mem, &m), "ERKStepSetUserData");
  if (settings.kind == IntegratorKind::rk4) {
    // Classical RK4 (6.4.1 has no built-in ID for it): c = (0, 1/2, 1/2, 1), b = (1, 2, 2, 1)/6.
    realtype c[4] = {0.0, 0.5, 0.5, 1.0};
    realtype A[16] = {0.0, 0.0, 0.0, 0.0,  //
                      0.5, 0.0, 0.0, 0.0,  //
                      0.0, 0.5, 0.0, 0.0,  //
                      0.0, 0.0, 1.0, 0.0};
    realtype b[4] = {1.0 / 6.0, 1.0 / 3.0, 1.0 / 3.0, 1.0 / 6.0};
    ARKodeButcherTable table = ARKodeButcherTable_Create(4, 4, 0, c, A, b, nullptr);
    if (!table) throw std::runtime_error("flight integrator: ARKodeButcherTable_Create failed");
    const int flag = ERKStepSetTable(m.mem, table);  // copies the table
    ARKodeButcherTable_Free(table);
    m.check(flag, "ERKStepSetTable");
  } else {
    m.check(ERKStepSStolerances(m.mem, settings.rtol, settings.atol), "ERKStepSStolerances");
    m.check(ERKStepSetMaxNumSteps(m.mem, settings.max_steps), "ERKStepSetMaxNumSteps");
  }
}

ErkIntegrator::~ErkIntegrator() {
  if (impl_->mem) ERKStepFree(&impl_->mem);
  if (impl_->y) N_VDestroy(impl_->y);
  if (impl_->ctx) SUNContext_Free(&impl_->ctx);
}

void ErkIntegrator::advance(double t, double h, double* y, const Projection& project) {
  Impl& m = *impl_;
  m.error.clear();
  realtype* yd = N_VGetArrayPointer(m.y);
  std::copy(y, y + m.n, yd);
  realtype tret = t;
  steps_ = 0;
  if (m.settings.kind == IntegratorKind::rk4) {
    const int n = m.settings.n_substeps;
    for (int i = 0; i < n; ++i) {
      // Sub-step ends computed from t and h (not accumulated) so the last one lands on t + h.
      const double ta = t + h * static_cast<double>(i) / n;
      const double tb = (i + 1 == n) ? t + h : t + h * static_cast<double>(i + 1) / n;
      m.check(ERKStepReset(m.mem, ta, m.y), "ERKStepReset");
      m.check(ERKStepSetFixedStep(m.mem, tb - ta), "ERKStepSetFixedStep");
      m.check(ERKStepEvolve(m.mem, tb, m.y, &tret, ARK_ONE_STEP), "ERKStepEvolve");
      if (tret != tb)
        throw std::runtime_error("flight integrator: RK4 sub-step ended at t = " + std::to_string(tret) +
                                 " instead of " + std::to_string(tb));
      project(tb, yd);  // after the reset above, projecting between sub-steps is legal
      ++steps_;
    }
  } else {
    // ERKStepReset keeps the step-size and error histories, so the result would depend on the
    // steps before; ReInit (same table, hence no stage-count change) starts afresh from (t, y).
    m.check(ERKStepReInit(m.mem, &Impl::f, t, m.y), "ERKStepReInit");
    m.check(ERKStepSetStopTime(m.mem, t + h), "ERKStepSetStopTime");
    m.check(ERKStepEvolve(m.mem, t + h, m.y, &tret, ARK_NORMAL), "ERKStepEvolve");
    long nst = 0;
    ERKStepGetNumSteps(m.mem, &nst);
    steps_ = nst;
    project(t + h, yd);
  }
  std::copy(yd, yd + m.n, y);
}

}  // namespace flexflight::flight
