// ISA 1976 against the reference table (../shared/data/missile/isa_standard_atmosphere.csv) and
// the layer-base values of the U.S. Standard Atmosphere 1976.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "csv.hpp"
#include "flexflight/flight/atmosphere.hpp"

using namespace flexflight::flight;
using flexflight::test::dataPath;
using flexflight::test::readCsv;

namespace {
void expectRel(double got, double want, double tol, const std::string& what) {
  EXPECT_LE(std::abs(got - want), tol * std::abs(want)) << what << ": got " << got << ", want " << want;
}
}  // namespace

TEST(FlightIsa, MatchesReferenceCsvRows) {
  const auto csv = readCsv(dataPath("missile/isa_standard_atmosphere.csv"));
  const int ih = csv.column("altitude_m"), it = csv.column("altitude_type"), iT = csv.column("temperature_K"),
            ip = csv.column("pressure_Pa"), ir = csv.column("density_kg_m3"), ia = csv.column("speed_of_sound_m_s");
  int checked = 0;
  for (const auto& r : csv.rows) {
    const double h = std::stod(r[ih]);
    // The table gives 8 km both as a geometric altitude (the 1976 table convention, the one the
    // core integrates) and as a geopotential altitude.
    const bool geopotential = r[it] == "geopotential";
    const Atmosphere a = geopotential ? isaAtGeopotential(h) : isa1976(h);
    const std::string what = r[ih] + " m " + r[it];
    EXPECT_TRUE(a.in_range);
    // The CSV is printed to 6 significant digits; 1e-4 is ten times stricter than the 0.1 % asked.
    expectRel(a.temperature, std::stod(r[iT]), 1e-4, what + " T");
    expectRel(a.pressure, std::stod(r[ip]), 1e-4, what + " p");
    expectRel(a.density, std::stod(r[ir]), 1e-4, what + " rho");
    expectRel(a.speed_of_sound, std::stod(r[ia]), 1e-4, what + " a");
    ++checked;
  }
  EXPECT_EQ(checked, 3);
}

TEST(FlightIsa, LayerBasesOfThe1976Standard) {
  // Defining values at the layer bases (geopotential 11 km and 20 km), U.S. Std Atm 1976 Table 4.
  const Atmosphere a11 = isaAtGeopotential(11000.0);
  EXPECT_NEAR(a11.temperature, 216.65, 1e-9);
  expectRel(a11.pressure, 22632.06, 1e-6, "p(H=11 km)");
  const Atmosphere a20 = isaAtGeopotential(20000.0);
  EXPECT_NEAR(a20.temperature, 216.65, 1e-9);
  expectRel(a20.pressure, 5474.889, 5e-6, "p(H=20 km)");  // the standard rounds p(11 km) first
}

TEST(FlightIsa, GeometricTableAt11And20Km) {
  // U.S. Std Atm 1976 Table I (geometric altitude): 11 km 216.774 K 22699.9 Pa 0.364801 kg/m3
  // 295.154 m/s; 20 km 216.650 K 5529.31 Pa 0.0889097 kg/m3 295.070 m/s. (The reference CSV has
  // no rows for these altitudes.)
  const Atmosphere a = isa1976(11000.0);
  expectRel(a.temperature, 216.774, 1e-3, "T(11 km)");
  expectRel(a.pressure, 22699.9, 1e-3, "p(11 km)");
  expectRel(a.density, 0.364801, 1e-3, "rho(11 km)");
  expectRel(a.speed_of_sound, 295.154, 1e-3, "a(11 km)");
  const Atmosphere b = isa1976(20000.0);
  EXPECT_TRUE(b.in_range);
  expectRel(b.temperature, 216.650, 1e-3, "T(20 km)");
  expectRel(b.pressure, 5529.31, 1e-3, "p(20 km)");
  expectRel(b.density, 0.0889097, 1e-3, "rho(20 km)");
  expectRel(b.speed_of_sound, 295.070, 1e-3, "a(20 km)");
  // Sea level is the definition.
  const Atmosphere s = isa1976(0.0);
  EXPECT_DOUBLE_EQ(s.temperature, 288.15);
  EXPECT_DOUBLE_EQ(s.pressure, 101325.0);
  EXPECT_NEAR(s.density, 1.225, 1e-5);
}

TEST(FlightIsa, PressureIsContinuousAtTheTropopause) {
  const double H = 11000.0;
  const Atmosphere below = isaAtGeopotential(H * (1.0 - 1e-12));
  const Atmosphere above = isaAtGeopotential(H * (1.0 + 1e-12));
  expectRel(above.pressure, below.pressure, 1e-10, "p across 11 km");
  expectRel(above.density, below.density, 1e-10, "rho across 11 km");
}

TEST(FlightIsa, OutOfRangeIsClampedAndFlagged) {
  const Atmosphere top = isa1976(20000.0);
  const Atmosphere high = isa1976(25000.0);
  EXPECT_FALSE(high.in_range);
  EXPECT_EQ(high.pressure, top.pressure);
  const Atmosphere low = isa1976(-50.0);
  EXPECT_FALSE(low.in_range);
  EXPECT_EQ(low.pressure, 101325.0);
  const Atmosphere nan = isa1976(std::numeric_limits<double>::quiet_NaN());
  EXPECT_FALSE(nan.in_range);
  EXPECT_TRUE(std::isfinite(nan.density));
}
