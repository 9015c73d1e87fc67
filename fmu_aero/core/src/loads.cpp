// Surface loads: pressure integrated over the dual-face shares of the wall nodes.
#include <algorithm>

#include "flexflight/aero/solver.hpp"

namespace flexflight::aero {

Loads Solver::loads(const std::vector<std::string>& markers, const Vec3& ref, double p_ref) const {
  const Mesh& mesh = geom_.mesh();
  std::vector<char> use(mesh.marker_names.size(), 0);
  for (const std::string& m : markers) use[mesh.marker(m)] = 1;
  Loads out;
  const DualMesh& d = geom_.dual();
  for (int b = 0; b < d.n_bvert; ++b) {
    if (!use[d.bv_marker[b]]) continue;
    const int i = d.bv_node[b];
    if (i >= part_.n_owned) continue;  // halo copy: its owner reports it
    const double dp = pressure(i) - p_ref;
    // The boundary area vector points out of the fluid, i.e. into the body: force = dp S.
    const Vec3 f{dp * d.bv_S[3 * b], dp * d.bv_S[3 * b + 1], dp * d.bv_S[3 * b + 2]};
    if (!out.nodes.empty() && out.nodes.back() == i) {
      for (int k = 0; k < 3; ++k) out.node_force.back()[k] += f[k];
    } else {
      out.nodes.push_back(i);
      out.node_force.push_back(f);
    }
  }
  for (std::size_t k = 0; k < out.nodes.size(); ++k) {
    const int i = out.nodes[k];
    const Vec3& f = out.node_force[k];
    const double r[3] = {d.xyz[3 * i] - ref[0], d.xyz[3 * i + 1] - ref[1], d.xyz[3 * i + 2] - ref[2]};
    for (int a = 0; a < 3; ++a) out.force[a] += f[a];
    out.moment[0] += r[1] * f[2] - r[2] * f[1];
    out.moment[1] += r[2] * f[0] - r[0] * f[2];
    out.moment[2] += r[0] * f[1] - r[1] * f[0];
  }
  comm_->sum(out.force.data(), 3);
  comm_->sum(out.moment.data(), 3);
  return out;
}

}  // namespace flexflight::aero
