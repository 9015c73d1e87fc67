// One FMU instance through the FMI 2.0 C API, for the FMUs' API tests (linked against the FMU's
// code): instantiated with the recording logger (fmi_test_log.hpp), the state-machine calls and
// typed get/set of single variables. Each FMU's tests derive and add what is theirs (outputs()).
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "fmi2/fmi2Functions.h"
#include "fmi_test_log.hpp"

namespace flexflight::test {

class Instance {
 public:
  Instance(const char* modelIdentifier, const char* guid, const std::string& resources)
      : cb_{logger, nullptr, nullptr, nullptr, &log} {
    const std::string uri = "file://" + resources;
    c = fmi2Instantiate(modelIdentifier, fmi2CoSimulation, guid, uri.c_str(), &cb_, fmi2False, fmi2True);
  }
  ~Instance() {
    if (c) fmi2FreeInstance(c);
  }
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  fmi2Status enter() {
    EXPECT_EQ(fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    return fmi2EnterInitializationMode(c);
  }
  fmi2Status exit() { return fmi2ExitInitializationMode(c); }
  void init() {
    ASSERT_EQ(enter(), fmi2OK);
    ASSERT_EQ(exit(), fmi2OK) << log.all();
  }
  double real(fmi2ValueReference r) {
    double v = NAN;
    EXPECT_EQ(fmi2GetReal(c, &r, 1, &v), fmi2OK);
    return v;
  }
  int integer(fmi2ValueReference r) {
    fmi2Integer v = -1;
    EXPECT_EQ(fmi2GetInteger(c, &r, 1, &v), fmi2OK);
    return v;
  }
  fmi2Status setReal(fmi2ValueReference r, double v) { return fmi2SetReal(c, &r, 1, &v); }
  fmi2Status setInt(fmi2ValueReference r, int v) { return fmi2SetInteger(c, &r, 1, &v); }
  fmi2Status setBool(fmi2ValueReference r, bool v) {
    const fmi2Boolean b = v ? fmi2True : fmi2False;
    return fmi2SetBoolean(c, &r, 1, &b);
  }
  fmi2Status setString(fmi2ValueReference r, const std::string& v) {
    const char* s = v.c_str();
    return fmi2SetString(c, &r, 1, &s);
  }
  fmi2Status step(double t, double h) { return fmi2DoStep(c, t, h, fmi2True); }

  Log log;
  fmi2Component c = nullptr;

 private:
  fmi2CallbackFunctions cb_;
};

/// The bytes of a saved FMU state (fmi2SerializedFMUstateSize, then fmi2SerializeFMUstate);
/// empty, with a test failure, if either call fails.
inline std::vector<char> serializeState(fmi2Component c, fmi2FMUstate state) {
  size_t size = 0;
  EXPECT_EQ(fmi2SerializedFMUstateSize(c, state, &size), fmi2OK);
  std::vector<char> bytes(size);
  if (size == 0 || fmi2SerializeFMUstate(c, state, bytes.data(), size) != fmi2OK) {
    ADD_FAILURE() << "fmi2SerializeFMUstate failed (" << size << " bytes)";
    return {};
  }
  return bytes;
}

}  // namespace flexflight::test
