// Piston theory on the wall faces; loads through wallLoads() like the CFD model.
#include "flexflight/aero/piston.hpp"

#include <cmath>

#include "flexflight/byte_stream.hpp"
#include "flexflight/errors.hpp"

namespace flexflight::aero {

double pistonPressure(double M_w, double Mach, const Air& air, const PistonOptions& opt) {
  const double g = air.gamma;
  const double k = opt.van_dyke && Mach > 1.0 ? Mach / std::sqrt(Mach * Mach - 1.0) : 1.0;
  double s = k * M_w;
  if (opt.order >= 2) s += (g + 1) / 4 * M_w * M_w;
  if (opt.order >= 3) s += (g + 1) / 12 * M_w * M_w * M_w;
  return air.p * g * s;
}

PistonModel::PistonModel(const AeroConfig& cfg, std::shared_ptr<const Wall> wall) : AeroModel(cfg, std::move(wall)) {
  if (cfg.piston.order < 1 || cfg.piston.order > 3)
    throw ConfigurationError("parameter 'piston.order' = " + std::to_string(cfg.piston.order) + " must be 1, 2 or 3");
}

void PistonModel::nodalForces(const WallState& s, double Mach, std::vector<Vec3>& f, std::vector<double>& dp) const {
  const Wall& w = *wall_;
  f.assign(w.nNodes(), Vec3{0, 0, 0});
  dp.assign(w.nNodes(), 0.0);
  std::vector<double> area(w.nNodes(), 0.0);
  for (int face = 0; face < w.nFaces(); ++face) {
    const int b = w.faceBegin(face), e = w.faceEnd(face), nv = e - b;
    // Area vector outward of the fluid (into the body): half the cross product of the
    // triangle's edges, or of the quad's diagonals.
    const Vec3& x0 = s.x[w.faceNode(b)];
    const Vec3& x1 = s.x[w.faceNode(b + 1)];
    const Vec3& x2 = s.x[w.faceNode(b + 2)];
    const Vec3& x3 = nv == 4 ? s.x[w.faceNode(b + 3)] : x0;
    const double p[3] = {x2[0] - x0[0], x2[1] - x0[1], x2[2] - x0[2]};
    // For a triangle x3 = x0: (x2 - x0) x (x0 - x1) = (x1 - x0) x (x2 - x0).
    const double q[3] = {x3[0] - x1[0], x3[1] - x1[1], x3[2] - x1[2]};
    const double S[3] = {0.5 * (p[1] * q[2] - p[2] * q[1]), 0.5 * (p[2] * q[0] - p[0] * q[2]),
                         0.5 * (p[0] * q[1] - p[1] * q[0])};
    const double A = std::sqrt(S[0] * S[0] + S[1] * S[1] + S[2] * S[2]);
    if (!(A > 0)) continue;
    double v[3] = {0, 0, 0};
    for (int k = b; k < e; ++k)
      for (int c = 0; c < 3; ++c) v[c] += s.v[w.faceNode(k)][c] / nv;
    // Normal-wash: velocity of the face through the air along the normal into the fluid (-S/A).
    const double wn = -(v[0] * S[0] + v[1] * S[1] + v[2] * S[2]) / A;
    const double dpf = pistonPressure(wn / air_.a, Mach, air_, cfg_.piston);
    // The face force p S (pressure pushes into the body), shared equally by its nodes, so that
    // the nodal moments equal the face's at its vertex centroid.
    for (int k = b; k < e; ++k) {
      const int i = w.faceNode(k);
      for (int c = 0; c < 3; ++c) f[i][c] += dpf * S[c] / nv;
      dp[i] += dpf * A / nv;
      area[i] += A / nv;
    }
  }
  for (int i = 0; i < w.nNodes(); ++i)
    if (area[i] > 0) dp[i] /= area[i];
}

AeroOutputs PistonModel::evaluate(const AeroInputs& in) const {
  const WallState s = wallState(in);
  const Vec3 V = airVelocity(in);
  const double Mach = std::sqrt(V[0] * V[0] + V[1] * V[1] + V[2] * V[2]) / air_.a;
  std::vector<Vec3> f;
  std::vector<double> dp;
  nodalForces(s, Mach, f, dp);
  return summarize(s, f, in);
}

AeroOutputs PistonModel::outputs(const AeroInputs& in, bool write, const std::string& name) {
  AeroOutputs o = evaluate(in);
  if (!std::isfinite(o.loads.F[0] + o.loads.F[1] + o.loads.F[2] + o.loads.M[0] + o.loads.M[1] + o.loads.M[2]))
    throw StepFailure("piston: loads are not finite at t = " + std::to_string(time_) + " (inputs out of range?)");
  if (o.Mach < 1.3 && !warned_low_mach_) {
    warned_low_mach_ = true;
    warn("piston theory at Mach " + std::to_string(o.Mach) + " (t = " + std::to_string(time_) +
         " s): it is valid for M >~ 1.3 only" +
         (o.Mach <= 1.0 && cfg_.piston.van_dyke ? "; Van Dyke's factor is not defined at M <= 1 and is left out" : ""));
  }
  if (write) {
    const WallState s = wallState(in);
    std::vector<Vec3> f;
    std::vector<double> dp;
    nodalForces(s, o.Mach, f, dp);
    writeSurfaceCsv(name, s, dp);
  }
  return o;
}

AeroOutputs PistonModel::initialize(double t0, const AeroInputs& in) {
  time_ = t0;
  steps_ = 0;
  return outputs(in, !cfg_.output_directory.empty(), "surface_0.csv");
}

AeroOutputs PistonModel::step(double t, double dt, const AeroInputs& in) {
  time_ = t + dt;
  ++steps_;
  const bool write = !cfg_.output_directory.empty() && cfg_.output_interval > 0 && steps_ % cfg_.output_interval == 0;
  return outputs(in, write, "surface_" + std::to_string(steps_) + ".csv");
}

std::vector<std::uint8_t> PistonModel::saveState() const {
  ByteWriter w;
  w.put(time_);
  w.put(steps_);
  w.put(warned_low_mach_);
  return w.bytes();
}

void PistonModel::loadState(const std::vector<std::uint8_t>& bytes) {
  ByteReader<ConfigurationError> r(bytes.data(), bytes.size(), "piston model state");
  r.get(time_);
  r.get(steps_);
  r.get(warned_low_mach_);
}

}  // namespace flexflight::aero
