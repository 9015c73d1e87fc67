#pragma once
// Third-order piston theory (Lighthill 1953; Ashley & Zartarian 1956) on the wall: each face
// acts as a piston pushing into the air with its normal-wash w = v . n (v: velocity of the face
// through the air, rigid motion + elastic velocity; n: unit normal into the fluid of the
// deformed face, so the slope of the surface enters through n), and feels
//   p - p_inf = p_inf gamma [ k M_w + (gamma+1)/4 M_w^2 + (gamma+1)/12 M_w^3 ],  M_w = w / a_inf,
// the expansion of the simple-wave relation p/p_inf = (1 + (gamma-1)/2 M_w)^(2 gamma/(gamma-1)) to
// third order. k = 1 is classical piston theory (steady lift slope 4/M); Van Dyke's k = M/sqrt(M^2-1)
// makes the linear term Ackeret's (lift slope 4/sqrt(M^2-1)) and is the default, since the FMU's
// cases fly at M 1.2-3 where 4/M is 10-80 % low. Valid for M >~ 1.3 (warned once below).
#include "flexflight/aero/aero_model.hpp"

namespace flexflight::aero {

/// p - p_inf for normal-wash Mach number M_w (positive: the surface moves into the air) at flight
/// Mach number `Mach`. k = Mach/sqrt(Mach^2-1) if opt.van_dyke and Mach > 1, else 1.
double pistonPressure(double M_w, double Mach, const Air& air, const PistonOptions& opt);

class PistonModel final : public AeroModel {
 public:
  PistonModel(const AeroConfig& cfg, std::shared_ptr<const Wall> wall);
  AeroOutputs initialize(double t0, const AeroInputs& in) override;
  AeroOutputs step(double t, double dt, const AeroInputs& in) override;
  AeroOutputs evaluate(const AeroInputs& in) const override;
  std::vector<std::uint8_t> saveState() const override;
  void loadState(const std::vector<std::uint8_t>& bytes) override;

  /// Nodal forces (body axes) and nodal pressures p - p_inf of a wall state at flight Mach `Mach`.
  void nodalForces(const WallState& s, double Mach, std::vector<Vec3>& f, std::vector<double>& dp) const;

 private:
  AeroOutputs outputs(const AeroInputs& in, bool write, const std::string& name);
  double time_ = 0;
  long steps_ = 0;
  bool warned_low_mach_ = false;
};

}  // namespace flexflight::aero
