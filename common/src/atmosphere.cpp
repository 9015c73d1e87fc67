#include "flexflight/atmosphere.hpp"

#include <algorithm>
#include <cmath>

namespace flexflight {

double geopotentialAltitude(double h) {
  return isa::kEarthRadius * h / (isa::kEarthRadius + h);
}

namespace {
Atmosphere evaluate(double H) {
  using namespace isa;
  Atmosphere a;
  a.geopotential_altitude = H;
  // p = p0 (T/T0)^(-g0/(R L)) in the troposphere, exponential decay in the isothermal layer.
  const double exponent = -kG0 / (kR * kLapse);
  if (H <= kTropopause) {
    a.temperature = kT0 + kLapse * H;
    a.pressure = kP0 * std::pow(a.temperature / kT0, exponent);
  } else {
    const double T11 = kT0 + kLapse * kTropopause;
    const double p11 = kP0 * std::pow(T11 / kT0, exponent);
    a.temperature = T11;
    a.pressure = p11 * std::exp(-kG0 * (H - kTropopause) / (kR * T11));
  }
  a.density = a.pressure / (kR * a.temperature);
  a.speed_of_sound = std::sqrt(kGamma * kR * a.temperature);
  return a;
}
}  // namespace

Atmosphere isaAtGeopotential(double H) {
  const bool ok = H >= 0.0 && H <= isa::kTop;  // NaN is out of range too
  Atmosphere a = evaluate(ok ? H : (H > isa::kTop ? isa::kTop : 0.0));
  a.in_range = ok;
  return a;
}

Atmosphere isa1976(double h) {
  const bool ok = h >= 0.0 && h <= isa::kTop;
  const double hc = ok ? h : (h > isa::kTop ? isa::kTop : 0.0);
  Atmosphere a = evaluate(geopotentialAltitude(hc));
  a.in_range = ok;
  return a;
}

}  // namespace flexflight
