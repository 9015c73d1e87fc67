// Shared helpers of the flight unit tests.
#pragma once

#include <cstring>
#include <vector>

#include "flexflight/flight/flight_core.hpp"

namespace flexflight::test {

using namespace flexflight::flight;

inline LoadsAt noLoads() {
  return [](double) { return Loads{}; };
}

// Advances n steps of size h with the given loads.
inline void run(FlightCore& core, double h, int n, const LoadsAt& loads) {
  for (int i = 0; i < n; ++i) core.step(h, loads);
}

// Bitwise equality of two trivially copyable values (NaN-safe, -0 != +0).
template <class T>
bool sameBits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// Flat vector of all the numbers in an output record, to compare records bit for bit.
inline std::vector<double> flatten(const FlightOutputs& o) {
  std::vector<double> v;
  auto add = [&](const auto& x) {
    for (int i = 0; i < x.size(); ++i) v.push_back(x[i]);
  };
  add(o.R_c);
  add(o.euler);
  add(o.quat);
  add(o.V_c);
  add(o.omega);
  add(o.V_c_dot);
  add(o.omega_dot);
  add(o.g_body);
  add(o.F_constraint);
  add(o.M_constraint);
  add(o.R_cg);
  for (double x :
       {o.alpha, o.beta, o.airspeed, o.mach, o.q_dyn, o.altitude, o.atmosphere.density, o.atmosphere.pressure,
        o.atmosphere.temperature, o.atmosphere.speed_of_sound, o.M_drive, o.kinetic_energy, o.potential_energy})
    v.push_back(x);
  return v;
}

}  // namespace flexflight::test
