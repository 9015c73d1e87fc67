// Conformance of the slave framework (fmi2/src) with the FMI 2.0 Co-Simulation API, on the probe
// FMU: state machine, set rules, NaN rejection, logging, FMU state, input derivatives, threads.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <string>
#include <thread>
#include <vector>

#include "fmi2/fmi2Functions.h"
#include "fmi_test_log.hpp"
#include "probe_variables.hpp"

namespace vr = flexflight::fmu::probe::vr;

namespace {

using flexflight::test::Log;
using flexflight::test::logger;

class Probe {
 public:
  explicit Probe(const char* name = "probe1", const char* guid = flexflight::fmu::probe::vr::kGuid) {
    cb_ = new fmi2CallbackFunctions{logger, nullptr, nullptr, nullptr, &log};
    c = fmi2Instantiate(name, fmi2CoSimulation, guid, "file:///tmp/res%20dir/", cb_, fmi2False, fmi2True);
  }
  ~Probe() {
    if (c) fmi2FreeInstance(c);
    delete cb_;
  }
  void init(double t0 = 0.0) {
    ASSERT_EQ(fmi2SetupExperiment(c, fmi2False, 0.0, t0, fmi2False, 0.0), fmi2OK);
    ASSERT_EQ(fmi2EnterInitializationMode(c), fmi2OK);
    ASSERT_EQ(fmi2ExitInitializationMode(c), fmi2OK);
  }
  double real(fmi2ValueReference r) {
    double v = NAN;
    EXPECT_EQ(fmi2GetReal(c, &r, 1, &v), fmi2OK);
    return v;
  }
  fmi2Status setReal(fmi2ValueReference r, double v) { return fmi2SetReal(c, &r, 1, &v); }
  Log log;
  fmi2Component c = nullptr;

 private:
  fmi2CallbackFunctions* cb_;
};

TEST(Framework, StartValuesComeFromTheModelDescription) {
  Probe p;
  ASSERT_NE(p.c, nullptr);
  p.init();
  EXPECT_EQ(p.real(vr::k), 2.0);
  EXPECT_EQ(p.real(vr::x), 0.5);  // x = x0 after initialization
  EXPECT_EQ(p.real(vr::pi), 3.14159);
  fmi2ValueReference r = vr::label;
  fmi2String s = nullptr;
  ASSERT_EQ(fmi2GetString(p.c, &r, 1, &s), fmi2OK);
  EXPECT_STREQ(s, "probe");
  r = vr::active;
  fmi2Boolean b = fmi2False;
  ASSERT_EQ(fmi2GetBoolean(p.c, &r, 1, &b), fmi2OK);
  EXPECT_EQ(b, fmi2True);
}

TEST(Framework, InstantiateRejectsWrongGuidAndType) {
  Probe p("bad", "{00000000-0000-0000-0000-000000000000}");
  EXPECT_EQ(p.c, nullptr);
  EXPECT_TRUE(p.log.contains("does not match"));
  Log log;
  fmi2CallbackFunctions cb{logger, nullptr, nullptr, nullptr, &log};
  EXPECT_EQ(fmi2Instantiate("me", fmi2ModelExchange, vr::kGuid, "", &cb, fmi2False, fmi2False), nullptr);
  EXPECT_TRUE(log.contains("Co-Simulation only"));
}

TEST(Framework, CallsInTheWrongStateAreErrorsNamingCallAndState) {
  Probe p;
  EXPECT_EQ(fmi2DoStep(p.c, 0.0, 0.1, fmi2True), fmi2Error);
  EXPECT_TRUE(p.log.contains("fmi2DoStep: not allowed in state 'instantiated'"));
  double v;
  fmi2ValueReference r = vr::x;
  EXPECT_EQ(fmi2GetReal(p.c, &r, 1, &v), fmi2Error);
  EXPECT_EQ(fmi2ExitInitializationMode(p.c), fmi2Error);
  EXPECT_TRUE(p.log.contains("fmi2ExitInitializationMode: not allowed in state 'instantiated'"));
  p.init();
  EXPECT_EQ(fmi2SetupExperiment(p.c, fmi2False, 0, 0, fmi2False, 0), fmi2Error);
  EXPECT_TRUE(p.log.contains("fmi2SetupExperiment: not allowed in state 'stepComplete'"));
  EXPECT_EQ(fmi2Terminate(p.c), fmi2OK);
  EXPECT_EQ(fmi2DoStep(p.c, 0.0, 0.1, fmi2True), fmi2Error);
  EXPECT_TRUE(p.log.contains("not allowed in state 'terminated'"));
  EXPECT_EQ(p.real(vr::x), 0.5);  // values stay readable after termination
}

TEST(Framework, SetRulesFollowCausalityAndVariability) {
  Probe p;
  EXPECT_EQ(p.setReal(vr::pi, 3.0), fmi2Error);
  EXPECT_TRUE(p.log.contains("variable 'pi' is a constant"));
  EXPECT_EQ(p.setReal(vr::x, 1.0), fmi2Error);
  EXPECT_TRUE(p.log.contains("variable 'x' is a calculated output"));
  EXPECT_EQ(p.setReal(vr::k, 4.0), fmi2OK);  // fixed parameters before initialization
  p.init();
  EXPECT_EQ(p.setReal(vr::k, 5.0), fmi2Error);
  EXPECT_TRUE(p.log.contains("variable 'k' is a fixed parameter and cannot be set after initialization"));
  EXPECT_EQ(p.real(vr::k), 4.0);
  EXPECT_EQ(p.setReal(vr::gain, 3.0), fmi2OK);  // tunable
  EXPECT_EQ(p.setReal(vr::u, 1.0), fmi2OK);     // input
  EXPECT_EQ(p.setReal(999, 1.0), fmi2Error);
  EXPECT_TRUE(p.log.contains("no Real variable has valueReference 999"));
  fmi2ValueReference r = vr::n_steps;
  int i = 3;
  EXPECT_EQ(fmi2SetInteger(p.c, &r, 1, &i), fmi2Error);
}

TEST(Framework, NonFiniteInputsAreRejectedAndChangeNothing) {
  Probe p;
  p.init();
  ASSERT_EQ(p.setReal(vr::u, 0.25), fmi2OK);
  fmi2ValueReference rs[2] = {vr::gain, vr::u};
  double vs[2] = {7.0, NAN};
  EXPECT_EQ(fmi2SetReal(p.c, rs, 2, vs), fmi2Error);
  EXPECT_TRUE(p.log.contains("variable 'u' = nan is not finite"));
  EXPECT_EQ(p.real(vr::gain), 1.0);  // the whole call was rejected
  EXPECT_EQ(p.real(vr::u), 0.25);
  EXPECT_EQ(p.setReal(vr::u, INFINITY), fmi2Error);
  EXPECT_EQ(fmi2DoStep(p.c, 0.0, 0.1, fmi2True), fmi2OK);  // still usable
}

TEST(Framework, StepIntegratesAndDirectFeedthroughIsRecomputed) {
  Probe p;
  p.init();
  ASSERT_EQ(p.setReal(vr::u, 2.0), fmi2OK);
  EXPECT_DOUBLE_EQ(p.real(vr::y), 2.0 * 0.5 + 2.0);  // y depends directly on u
  ASSERT_EQ(fmi2DoStep(p.c, 0.0, 0.25, fmi2True), fmi2OK);
  EXPECT_DOUBLE_EQ(p.real(vr::x), 0.5 + 0.25 * 2.0);
  double t = -1;
  ASSERT_EQ(fmi2GetRealStatus(p.c, fmi2LastSuccessfulTime, &t), fmi2OK);
  EXPECT_DOUBLE_EQ(t, 0.25);
  EXPECT_EQ(fmi2DoStep(p.c, 0.5, 0.25, fmi2True), fmi2Error);  // time gap
  EXPECT_TRUE(p.log.contains("differs from the FMU time"));
}

TEST(Framework, InputDerivativesInterpolateLinearlyForOneStep) {
  Probe p;
  p.init();
  fmi2ValueReference r = vr::u;
  int order = 1;
  double du = 4.0;
  ASSERT_EQ(p.setReal(vr::u, 1.0), fmi2OK);
  ASSERT_EQ(fmi2SetRealInputDerivatives(p.c, &r, 1, &order, &du), fmi2OK);
  ASSERT_EQ(fmi2DoStep(p.c, 0.0, 0.5, fmi2True), fmi2OK);
  // x = x0 + int_0^0.5 (1 + 4 t) dt = 0.5 + 0.5 + 0.5
  EXPECT_DOUBLE_EQ(p.real(vr::x), 1.5);
  ASSERT_EQ(fmi2DoStep(p.c, 0.5, 0.5, fmi2True), fmi2OK);  // derivative expired: u = 1
  EXPECT_DOUBLE_EQ(p.real(vr::x), 2.0);
  order = 2;
  EXPECT_EQ(fmi2SetRealInputDerivatives(p.c, &r, 1, &order, &du), fmi2Error);
  r = vr::gain;
  order = 1;
  EXPECT_EQ(fmi2SetRealInputDerivatives(p.c, &r, 1, &order, &du), fmi2Error);
}

TEST(Framework, FmuStateRoundTripIsBitwise) {
  Probe p;
  p.init();
  ASSERT_EQ(p.setReal(vr::u, 0.3), fmi2OK);
  ASSERT_EQ(fmi2DoStep(p.c, 0.0, 0.1, fmi2True), fmi2OK);
  fmi2FMUstate s = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(p.c, &s), fmi2OK);
  const fmi2ValueReference outs[3] = {vr::x, vr::y, vr::elapsed};
  double ref[3], again[3], fromBytes[3];
  ASSERT_EQ(p.setReal(vr::u, -1.7), fmi2OK);
  ASSERT_EQ(fmi2DoStep(p.c, 0.1, 0.2, fmi2True), fmi2OK);
  ASSERT_EQ(fmi2GetReal(p.c, outs, 3, ref), fmi2OK);

  size_t n = 0;
  ASSERT_EQ(fmi2SerializedFMUstateSize(p.c, s, &n), fmi2OK);
  std::vector<fmi2Byte> bytes(n);
  ASSERT_EQ(fmi2SerializeFMUstate(p.c, s, bytes.data(), n), fmi2OK);
  EXPECT_EQ(fmi2SerializeFMUstate(p.c, s, bytes.data(), n - 1), fmi2Error);

  ASSERT_EQ(fmi2SetFMUstate(p.c, s), fmi2OK);
  ASSERT_EQ(p.setReal(vr::u, -1.7), fmi2OK);
  ASSERT_EQ(fmi2DoStep(p.c, 0.1, 0.2, fmi2True), fmi2OK);
  ASSERT_EQ(fmi2GetReal(p.c, outs, 3, again), fmi2OK);

  // A second instance picks up the serialized state.
  Probe q("probe2");
  q.init();
  fmi2FMUstate s2 = nullptr;
  ASSERT_EQ(fmi2DeSerializeFMUstate(q.c, bytes.data(), n, &s2), fmi2OK);
  ASSERT_EQ(fmi2SetFMUstate(q.c, s2), fmi2OK);
  ASSERT_EQ(q.setReal(vr::u, -1.7), fmi2OK);
  ASSERT_EQ(fmi2DoStep(q.c, 0.1, 0.2, fmi2True), fmi2OK);
  ASSERT_EQ(fmi2GetReal(q.c, outs, 3, fromBytes), fmi2OK);
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(std::memcmp(&ref[i], &again[i], sizeof(double)), 0) << i;
    EXPECT_EQ(std::memcmp(&ref[i], &fromBytes[i], sizeof(double)), 0) << i;
  }
  EXPECT_DOUBLE_EQ(ref[2], 0.3);  // elapsed comes from the model's internal state
  bytes[0] ^= 0x55;
  fmi2FMUstate bad = nullptr;
  EXPECT_EQ(fmi2DeSerializeFMUstate(q.c, bytes.data(), n, &bad), fmi2Error);
  EXPECT_TRUE(q.log.contains("not a serialized FlexFlight FMU state"));
  fmi2FreeFMUstate(p.c, &s);
  fmi2FreeFMUstate(q.c, &s2);
  EXPECT_EQ(s, nullptr);
}

TEST(Framework, ErrorInDoStepMovesToErrorStateWithMessage) {
  Probe p;
  ASSERT_EQ(p.setReal(vr::t_fail, 0.3), fmi2OK);
  p.init();
  ASSERT_EQ(fmi2DoStep(p.c, 0.0, 0.2, fmi2True), fmi2OK);
  EXPECT_EQ(fmi2DoStep(p.c, 0.2, 0.2, fmi2True), fmi2Error);
  EXPECT_TRUE(p.log.contains("fmi2DoStep: failing on purpose at t = 0.2"));
  EXPECT_EQ(fmi2DoStep(p.c, 0.2, 0.2, fmi2True), fmi2Error);
  EXPECT_TRUE(p.log.contains("not allowed in state 'error'"));
  EXPECT_EQ(fmi2Reset(p.c), fmi2OK);  // back to instantiated, start values restored
  EXPECT_EQ(fmi2DoStep(p.c, 0.0, 0.2, fmi2True), fmi2Error);
  p.init();
  EXPECT_EQ(p.real(vr::t_fail), 1e9);
}

TEST(Framework, DiscardAllowsRetryFromSavedState) {
  Probe p;
  ASSERT_EQ(p.setReal(vr::h_max, 0.15), fmi2OK);
  p.init();
  fmi2FMUstate s = nullptr;
  ASSERT_EQ(fmi2GetFMUstate(p.c, &s), fmi2OK);
  EXPECT_EQ(fmi2DoStep(p.c, 0.0, 0.2, fmi2True), fmi2Discard);
  fmi2Status st;
  ASSERT_EQ(fmi2GetStatus(p.c, fmi2DoStepStatus, &st), fmi2OK);
  EXPECT_EQ(st, fmi2Discard);
  ASSERT_EQ(fmi2SetFMUstate(p.c, s), fmi2OK);
  EXPECT_EQ(fmi2DoStep(p.c, 0.0, 0.1, fmi2True), fmi2OK);
  fmi2FreeFMUstate(p.c, &s);
}

// The cores' error kinds are mapped once, here: a retryable StepFailure from doStep is
// fmi2Discard (the state before the step is kept), a ConfigurationError or any other exception
// is fmi2Error.
TEST(Framework, CoreErrorKindsMapToDiscardOrError) {
  for (const char* kind : {"step_failure", "configuration", "runtime"}) {
    Probe p;
    fmi2ValueReference r = vr::label;
    fmi2String s = kind;
    ASSERT_EQ(fmi2SetString(p.c, &r, 1, &s), fmi2OK);
    ASSERT_EQ(p.setReal(vr::t_fail, 0.15), fmi2OK);
    p.init();
    ASSERT_EQ(fmi2DoStep(p.c, 0.0, 0.1, fmi2True), fmi2OK);
    const fmi2Status expected = std::string(kind) == "step_failure" ? fmi2Discard : fmi2Error;
    EXPECT_EQ(fmi2DoStep(p.c, 0.1, 0.1, fmi2True), expected) << kind;
    EXPECT_TRUE(p.log.contains("fmi2DoStep: failing on purpose at t = 0.1")) << kind << "\n" << p.log.all();
  }
}

TEST(Framework, TerminateRequestIsReportedAsDiscardAndStatus) {
  Probe p;
  ASSERT_EQ(p.setReal(vr::t_terminate, 0.2), fmi2OK);
  p.init();
  ASSERT_EQ(fmi2DoStep(p.c, 0.0, 0.1, fmi2True), fmi2OK);
  EXPECT_EQ(fmi2DoStep(p.c, 0.1, 0.1, fmi2True), fmi2Discard);
  fmi2Boolean terminated = fmi2False;
  ASSERT_EQ(fmi2GetBooleanStatus(p.c, fmi2Terminated, &terminated), fmi2OK);
  EXPECT_EQ(terminated, fmi2True);
  EXPECT_EQ(fmi2Terminate(p.c), fmi2OK);
}

TEST(Framework, BadParameterFailsInitializationWithItsName) {
  Probe p;
  ASSERT_EQ(p.setReal(vr::k, -1.0), fmi2OK);
  ASSERT_EQ(fmi2SetupExperiment(p.c, fmi2False, 0, 0, fmi2False, 0), fmi2OK);
  ASSERT_EQ(fmi2EnterInitializationMode(p.c), fmi2OK);
  EXPECT_EQ(fmi2ExitInitializationMode(p.c), fmi2Error);
  EXPECT_TRUE(p.log.contains("parameter 'k' = -1"));
}

TEST(Framework, LoggingCategories) {
  Probe p;
  const char* unknown[] = {"logNonsense"};
  EXPECT_EQ(fmi2SetDebugLogging(p.c, fmi2True, 1, unknown), fmi2Error);
  EXPECT_TRUE(p.log.contains("unknown log category 'logNonsense'"));
  const char* events[] = {"logEvents"};
  EXPECT_EQ(fmi2SetDebugLogging(p.c, fmi2True, 1, events), fmi2OK);
  ASSERT_EQ(p.setReal(vr::t_terminate, 0.1), fmi2OK);
  p.init();
  EXPECT_EQ(fmi2DoStep(p.c, 0.0, 0.1, fmi2True), fmi2Discard);
  EXPECT_TRUE(p.log.contains("simulation end requested: t_terminate reached"));
}

TEST(Framework, StopTimeIsEnforced) {
  Probe p;
  ASSERT_EQ(fmi2SetupExperiment(p.c, fmi2False, 0, 0, fmi2True, 0.15), fmi2OK);
  ASSERT_EQ(fmi2EnterInitializationMode(p.c), fmi2OK);
  ASSERT_EQ(fmi2ExitInitializationMode(p.c), fmi2OK);
  EXPECT_EQ(fmi2DoStep(p.c, 0.0, 0.1, fmi2True), fmi2OK);
  EXPECT_EQ(fmi2DoStep(p.c, 0.1, 0.1, fmi2True), fmi2Error);
  EXPECT_TRUE(p.log.contains("beyond the stopTime"));
}

TEST(Framework, InstancesOnThreadsAreIndependent) {
  auto run = [](double u, double* out) {
    Probe p(u > 0 ? "a" : "b");
    p.init();
    p.setReal(vr::u, u);
    double t = 0.0;
    for (int i = 0; i < 20000; ++i, t += 1e-3) fmi2DoStep(p.c, t, 1e-3, fmi2True);
    *out = p.real(vr::x);
  };
  double a = 0, b = 0, aSolo = 0;
  std::thread ta(run, 1.0, &a), tb(run, -2.0, &b);
  ta.join();
  tb.join();
  run(1.0, &aSolo);
  EXPECT_EQ(a, aSolo);
  EXPECT_NEAR(a, 0.5 + 20.0, 1e-9);
  EXPECT_NEAR(b, 0.5 - 40.0, 1e-9);
}

}  // namespace
