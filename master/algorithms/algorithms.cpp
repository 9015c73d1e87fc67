#include "flexflight/master/algorithm.hpp"
#include "flexflight/master/error.hpp"

namespace flexflight::master {

void GaussSeidel::step(System& system, Ticks t, Ticks h) {
  for (std::size_t i = 0; i < system.size(); ++i) {
    system.transferInputsOf(i);
    system.doStep(i, t, h);
  }
}

void Jacobi::step(System& system, Ticks t, Ticks h) {
  // Inputs already hold the t_n values (from initialization or the previous step's settle).
  for (std::size_t i = 0; i < system.size(); ++i) system.doStep(i, t, h);
  system.settle(static_cast<int>(system.size()) + 1);
}

std::unique_ptr<CouplingAlgorithm> makeAlgorithm(const std::string& name) {
  if (name == "gauss-seidel") return std::make_unique<GaussSeidel>();
  if (name == "jacobi") return std::make_unique<Jacobi>();
  throw Error("unknown algorithm '" + name + "' (use gauss-seidel or jacobi)");
}

}  // namespace flexflight::master
