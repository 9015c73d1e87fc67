// Rigid hinge rotation of a control-surface marker (Rodrigues' formula).
#include "flexflight/aero/control_surface.hpp"

#include <cmath>

#include "flexflight/aero/deformation.hpp"
#include "flexflight/errors.hpp"

namespace flexflight::aero {

ControlSurface::ControlSurface(const Mesh& mesh, const std::string& marker, const Vec3& hinge_point,
                               const Vec3& hinge_axis)
    : marker_(marker), nodes_(markerNodes(mesh, {marker})), p_(hinge_point) {
  const double len =
      std::sqrt(hinge_axis[0] * hinge_axis[0] + hinge_axis[1] * hinge_axis[1] + hinge_axis[2] * hinge_axis[2]);
  if (!(len > 0) || !std::isfinite(len))
    throw ConfigurationError("control surface '" + marker + "': hinge axis has zero or non-finite length");
  for (int c = 0; c < 3; ++c) a_[c] = hinge_axis[c] / len;
  x0_.reserve(nodes_.size());
  for (int i : nodes_) x0_.push_back(mesh.x[i]);
}

Vec3 ControlSurface::displacement(double delta, std::size_t k) const {
  const double c = std::cos(delta), s = std::sin(delta);
  const Vec3 r{x0_[k][0] - p_[0], x0_[k][1] - p_[1], x0_[k][2] - p_[2]};
  const Vec3 axr{a_[1] * r[2] - a_[2] * r[1], a_[2] * r[0] - a_[0] * r[2], a_[0] * r[1] - a_[1] * r[0]};
  const double ar = a_[0] * r[0] + a_[1] * r[1] + a_[2] * r[2];
  // R r - r = (cos - 1) r + sin a x r + (1 - cos)(a.r) a
  Vec3 d;
  for (int q = 0; q < 3; ++q) d[q] = (c - 1) * r[q] + s * axr[q] + (1 - c) * ar * a_[q];
  return d;
}

void ControlSurface::addDisplacement(double delta, std::vector<Vec3>& d) const {
  for (std::size_t k = 0; k < nodes_.size(); ++k) {
    const Vec3 dk = displacement(delta, k);
    Vec3& di = d[nodes_[k]];
    for (int q = 0; q < 3; ++q) di[q] += dk[q];
  }
}

}  // namespace flexflight::aero
