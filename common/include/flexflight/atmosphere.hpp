// ISA / U.S. Standard Atmosphere 1976, 0-20 km: troposphere (lapse rate -6.5 K/km up to a
// geopotential altitude of 11 km) and the isothermal tropopause layer (216.65 K up to 20 km).
// Shared by the flight core (air data along the trajectory) and the aero core (free stream).
#pragma once

namespace flexflight {

// Constants of the 1976 standard (R = R*/M0 = 8314.32/28.9644).
namespace isa {
inline constexpr double kT0 = 288.15;      // K, sea level
inline constexpr double kP0 = 101325.0;    // Pa, sea level
inline constexpr double kLapse = -0.0065;  // K/m, troposphere (geopotential)
inline constexpr double kR = 287.05287;    // J/(kg K)
inline constexpr double kG0 = 9.80665;     // m/s^2
inline constexpr double kGamma = 1.4;
inline constexpr double kEarthRadius = 6356766.0;  // m, r0 of the geopotential conversion
inline constexpr double kTropopause = 11000.0;     // m, geopotential
inline constexpr double kTop = 20000.0;            // m, upper limit of this model (geometric)
}  // namespace isa

struct Atmosphere {
  double temperature = 0.0;            // K
  double pressure = 0.0;               // Pa
  double density = 0.0;                // kg/m^3
  double speed_of_sound = 0.0;         // m/s
  double geopotential_altitude = 0.0;  // m, of the altitude actually evaluated (after clamping)
  // false when the requested altitude was outside [0, 20 km]: the values are then those at the
  // nearest limit (clamped), so a short excursion does not stop a simulation; callers warn.
  bool in_range = true;
};

// Geopotential altitude H = r0 h / (r0 + h) of the geometric altitude h.
double geopotentialAltitude(double h_geometric);

// Atmosphere at a geopotential altitude H (m). Outside [0, 20 km geopotential]: clamped, in_range false.
Atmosphere isaAtGeopotential(double H);

// Atmosphere at a geometric altitude h (m) above mean sea level, the altitude the flight core
// integrates (-z). Outside [0, 20 km]: clamped to the limit, in_range false.
Atmosphere isa1976(double h_geometric);

}  // namespace flexflight
