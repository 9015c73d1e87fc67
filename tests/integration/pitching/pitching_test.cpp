// Part 2's pitching section through the master (issue 10): the 3 % biconvex section of
// tests/unit/aero/test_pitching.cpp pitching by 0.5 deg about mid-chord at M 2 (k = 0.52), driven
// by flight.fmu in forced_pitch (theta = alpha_m sin(omega_f t), O_b flying level at U through
// still air) and aero.fmu (Euler, velocity_source = inputs: the grid is placed in G at the
// flight FMU's position and attitude each step), Gauss-Seidel flight -> aero. Against the core
// test's procedure run directly: grid fixed in the stream, rigid rotation about the pivot, the
// same numerics. The two differ only by the frame (the FMU's grid translates at U through air at
// rest; Galilean shift of the steady state). What the FMU does not expose is set alike in the
// core run: the steady ramp (cfl_max, cfl_growth: solver defaults) and the inflow and outflow
// markers as characteristic far field (the FMU's markers.farfield; at these supersonic normal
// Mach numbers it is the core test's supersonic inflow and outflow flux). Coarse mesh (same
// .geo), 2 periods of 20 steps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>

#include "flexflight/aero/solver.hpp"
#include "flexflight/master/results.hpp"
#include "flexflight/master/run.hpp"

namespace fs = std::filesystem;
namespace ae = flexflight::aero;
using cplx = std::complex<double>;

namespace {

constexpr double kU = 2.0, kPivot = 0.5, kSpan = 0.02;  // c_inf = rho_inf = 1, chord 1: M 2
constexpr double kAmplitude = 0.5 * M_PI / 180;
// The master's time base is 1 ns: a step of 0.15 s, 20 per period (k = omega c / 2U = 0.52).
constexpr int kPerPeriod = 20, kPeriods = 2;
constexpr double kDt = 0.15;
const double kOmega = 2 * M_PI / (kPerPeriod * kDt);
constexpr int kSteps = kPerPeriod * kPeriods;
// Numerics of both runs (test_pitching.cpp's, as far as the FMU exposes them).
constexpr double kCfl = 5, kCflInner = 1e3, kInnerDrop = 4, kSteadyDrop = 5;
constexpr int kMaxInner = 40, kSteadyIterations = 500;

struct Series {
  std::vector<double> t, alpha, CL, CM;
};

// The core test's procedure: the stream at +x (geometry frame: x downstream, y up, span z), grid
// rotated about the pivot by -alpha about +z (nose up).
Series coreRun() {
  ae::SolverOptions opt;
  opt.cfl = kCfl;
  opt.cfl_inner = kCflInner;
  ae::FreeStream inf;
  inf.rho = 1;
  inf.p = 1 / 1.4;
  inf.V = {kU, 0, 0};
  ae::Solver s(ae::readGmsh(PITCH_MESH), opt, inf);
  s.setBoundary("inflow", ae::BoundaryKind::FarField);
  s.setBoundary("outflow", ae::BoundaryKind::FarField);
  s.setBoundary("farfield", ae::BoundaryKind::FarField);
  s.setBoundary("wall", ae::BoundaryKind::SlipWall);
  s.setBoundary("symmetry", ae::BoundaryKind::Symmetry);
  s.initializeFreeStream();
  EXPECT_TRUE(s.solveSteady(kSteadyIterations, kSteadyDrop).converged);
  s.startUnsteady();
  Series r;
  const double q = 0.5 * kU * kU;
  const auto record = [&](double t, double alpha) {
    const ae::Loads L = s.loads({"wall"}, {kPivot, 0, 0}, s.freeStream().p);
    // Lift normal to the stream (+y), nose-up moment (-z).
    r.t.push_back(t);
    r.alpha.push_back(alpha);
    r.CL.push_back(L.force[1] / (kSpan * q));
    r.CM.push_back(-L.moment[2] / (kSpan * q));
  };
  record(0, 0);
  for (int n = 1; n <= kSteps; ++n) {
    const double t = n * kDt, alpha = kAmplitude * std::sin(kOmega * t);
    s.setNextRigidTransform(ae::RigidTransform::about({kPivot, 0, 0}, {0, 0, 1}, -alpha));
    s.step(kDt, kMaxInner, kInnerDrop);
    record(t, alpha);
  }
  return r;
}

std::string real(const std::string& name, double v) {
  std::ostringstream s;
  s.precision(17);
  s << "    <ssv:Parameter name=\"" << name << "\"><ssv:Real value=\"" << v << "\"/></ssv:Parameter>\n";
  return s.str();
}
std::string integer(const std::string& name, int v) {
  return "    <ssv:Parameter name=\"" + name + "\"><ssv:Integer value=\"" + std::to_string(v) +
         "\"/></ssv:Parameter>\n";
}
std::string string(const std::string& name, const std::string& v) {
  return "    <ssv:Parameter name=\"" + name + "\"><ssv:String value=\"" + v + "\"/></ssv:Parameter>\n";
}

// The same section through the master: flight.fmu (forced_pitch) -> aero.fmu (Euler).
Series fmuRun(bool translating) {
  const fs::path dir = fs::temp_directory_path() / ("ff_pitching_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  std::ostringstream ssd;
  ssd.precision(17);
  ssd << R"(<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription version="1.0" name="pitching"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ff="http://flexflight.org/master">
  <ssd:System name="pitching">
    <ssd:Elements>
      <ssd:Component name="flight" type="application/x-fmu-sharedlibrary" source="flight.fmu"/>
      <ssd:Component name="aero" type="application/x-fmu-sharedlibrary" source="aero.fmu"/>
    </ssd:Elements>
    <ssd:Connections>
)";
  for (const char* v : {"x", "y", "z", "phi", "theta", "psi", "u", "v", "w", "p", "q", "r"})
    ssd << "      <ssd:Connection startElement=\"flight\" startConnector=\"" << v
        << "\" endElement=\"aero\" endConnector=\"" << v << "\"/>\n";
  ssd << R"(    </ssd:Connections>
    <ssd:ParameterBindings><ssd:ParameterBinding source="pitching.ssv"/></ssd:ParameterBindings>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime=")"
      << kSteps * kDt << R"(">
    <ssd:Annotations>
      <ssc:Annotation type="org.flexflight.master">
        <ff:Master algorithm="gauss-seidel" stepSize=")"
      << kDt << R"(" outputInterval=")" << kDt << R"(" order="flight,aero" outputs="flight.theta,aero.C_L,aero.C_m"/>
      </ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>
</ssd:SystemStructureDescription>
)";
  std::ofstream(dir / "pitching.ssd") << ssd.str();
  // Air with c = rho = 1: p = 1/1.4, T = p / R (the aero core's R = 287.05287).
  const double p = 1 / 1.4, T = p / 287.05287;
  std::string ssv = R"(<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet version="1.0" name="pitching" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues">
  <ssv:Parameters>
)";
  ssv += integer("flight.dof_mode", 3) + real("flight.alpha_m", kAmplitude) + real("flight.omega_f", kOmega) +
         real("flight.init.u", translating ? kU : 0.0);
  // Geometry frame x downstream, y up, z span -> body x forward, y right (= -z), z down; O_b at
  // the pivot.
  ssv += string("aero.model", "euler") + string("aero.mesh_file", PITCH_MESH) + integer("aero.n_modes", 0) +
         string("aero.markers.wall", "wall") + string("aero.markers.farfield", "inflow, outflow, farfield") +
         string("aero.markers.symmetry", "symmetry") + real("aero.geometry.origin.x", kPivot) +
         string("aero.geometry.axes", "-x -z -y") +
         string("aero.velocity_source", translating ? "inputs" : "freestream") + real("aero.freestream.V", kU) +
         real("aero.freestream.p", p) + real("aero.freestream.T", T) + real("aero.S_ref", kSpan) +
         real("aero.c_ref", 1.0) + real("aero.b_ref", kSpan) + real("aero.numerics.cfl", kCfl) +
         real("aero.numerics.cfl_inner", kCflInner) + integer("aero.numerics.max_inner_iterations", kMaxInner) +
         real("aero.numerics.residual_drop", kInnerDrop) +
         integer("aero.numerics.steady_iterations", kSteadyIterations) +
         real("aero.numerics.steady_residual_drop", kSteadyDrop);
  ssv += "  </ssv:Parameters>\n</ssv:ParameterSet>\n";
  std::ofstream(dir / "pitching.ssv") << ssv;
  flexflight::master::RunOptions opt;
  opt.scenario = dir / "pitching.ssd";
  opt.outDir = dir / "out";
  opt.fmuDir = fs::path(FLEXFLIGHT_FMU_DIR);
  opt.plot = false;
  std::ostringstream log, err;
  EXPECT_EQ(flexflight::master::runScenario(opt, log, err), 0) << err.str() << log.str();
  const flexflight::master::ResultTable tab = flexflight::master::readResultTable(dir / "out" / "results.csv");
  Series r;
  for (const auto& row : tab.rows) {
    r.t.push_back(row[tab.column("time")]);
    r.alpha.push_back(row[tab.column("flight.theta")]);
    r.CL.push_back(row[tab.column("aero.C_L")]);
    r.CM.push_back(row[tab.column("aero.C_m")]);
  }
  fs::remove_all(dir);
  return r;
}

// First harmonic per unit pitch over the last period.
std::pair<cplx, cplx> harmonic(const Series& s) {
  cplx a = 0, l = 0, m = 0;
  for (std::size_t n = s.t.size() - kPerPeriod; n < s.t.size(); ++n) {
    const cplx e = std::exp(cplx(0, -kOmega * s.t[n]));
    a += s.alpha[n] * e;
    l += s.CL[n] * e;
    m += s.CM[n] * e;
  }
  return {l / a, m / a};
}

struct Comparison {
  double dCL = 0, dCM = 0, CLmax = 0;  // largest differences over the run, largest |C_L|
  cplx CLc, CMc, CLf, CMf;             // first harmonics per unit pitch, core and FMUs
};

Comparison compare(const Series& core, const Series& fmu, const char* what) {
  Comparison c;
  EXPECT_EQ(fmu.t.size(), core.t.size());
  for (std::size_t n = 0; n < std::min(core.t.size(), fmu.t.size()); ++n) {
    EXPECT_NEAR(fmu.t[n], core.t[n], 1e-9);
    EXPECT_NEAR(fmu.alpha[n], core.alpha[n], 1e-15);
    c.dCL = std::max(c.dCL, std::abs(fmu.CL[n] - core.CL[n]));
    c.dCM = std::max(c.dCM, std::abs(fmu.CM[n] - core.CM[n]));
    c.CLmax = std::max(c.CLmax, std::abs(core.CL[n]));
  }
  std::tie(c.CLc, c.CMc) = harmonic(core);
  std::tie(c.CLf, c.CMf) = harmonic(fmu);
  const auto deg = [](cplx z) { return std::arg(z) * 180 / M_PI; };
  std::printf(
      "%s: core CL/alpha %.6f at %.3f deg, CM/alpha %.6f at %.3f deg; FMUs CL/alpha %.6f at %.3f deg, CM/alpha "
      "%.6f at %.3f deg; largest difference over the run C_L %.3e, C_m %.3e (max |C_L| %.3e)\n",
      what, std::abs(c.CLc), deg(c.CLc), std::abs(c.CMc), deg(c.CMc), std::abs(c.CLf), deg(c.CLf), std::abs(c.CMf),
      deg(c.CMf), c.dCL, c.dCM, c.CLmax);
  EXPECT_GT(std::abs(c.CLc), 1.0);  // a real response (Ackeret's 4/beta = 2.31 when steady)
  return c;
}

}  // namespace

// Stream fixed in G (velocity_source = freestream, the flight FMU's O_b at rest): the grid only
// pitches, as in the core test, and the FMUs give its loads to round-off of the inner iterations.
TEST(Pitching, FlightAndAeroFmusGiveTheCoreTestsLoads) {
  const Comparison c = compare(coreRun(), fmuRun(false), "stream fixed in G");
  EXPECT_LT(c.dCL, 1e-9 * c.CLmax);  // measured 3.5e-11
  EXPECT_LT(c.dCM, 1e-9 * c.CLmax);
  EXPECT_LT(std::abs(c.CLf / c.CLc - 1.0), 1e-9);
  EXPECT_LT(std::abs(c.CMf - c.CMc), 1e-9 * std::abs(c.CLc));
}

// The same section flying through still air (velocity_source = inputs: O_b at U, the grid
// translating 0.3 chord per step): the same flow seen from another frame, which the discrete
// scheme reproduces only to its discretization error at this coarse step (measured: first
// harmonic of C_L 2.4 % larger, 0.4 deg more lag; C_m 0.7 %, first step's C_L half the core's).
TEST(Pitching, TranslatingThroughStillAirAgreesToTheDiscretization) {
  const Comparison c = compare(coreRun(), fmuRun(true), "grid translating through still air");
  EXPECT_LT(std::abs(std::abs(c.CLf) / std::abs(c.CLc) - 1.0), 0.04);
  EXPECT_LT(std::abs(std::arg(c.CLf / c.CLc)) * 180 / M_PI, 1.0);
  EXPECT_LT(std::abs(std::abs(c.CMf) / std::abs(c.CMc) - 1.0), 0.02);
}
