// Test FMU "picky": y' = u exactly; steps longer than h_max are discarded (fmi2Discard).
#include <memory>
#include <sstream>

#include "fmi2/slave.hpp"
#include "picky_variables.hpp"

namespace {

namespace vr = flexflight::fmu::picky::vr;
using flexflight::fmi2::Context;

class Picky final : public flexflight::fmi2::Model {
 public:
  explicit Picky(Context ctx) : Model(std::move(ctx)) {
    bind(vr::h_max, &hMax_);
    bind(vr::u, &u_);
    bind(vr::y, &y_);
    bind(vr::steps, &steps_);
    bind(vr::discards, &discards_);
  }
  void initialize(double) override {
    y_ = 0;
    steps_ = 0;
    discards_ = 0;
  }
  void step(double t, double h) override {
    if (h > hMax_ * (1 + 1e-12)) {
      ++discards_;
      std::ostringstream m;
      m << "step from t = " << t << " s by h = " << h << " s is longer than h_max = " << hMax_ << " s";
      throw flexflight::fmi2::Discard(m.str());
    }
    y_ += u_ * h;
    ++steps_;
  }

 private:
  double hMax_ = 1, u_ = 1, y_ = 0;
  int steps_ = 0, discards_ = 0;
};

}  // namespace

std::unique_ptr<flexflight::fmi2::Model> flexflight::fmi2::createModel(Context ctx) {
  return std::make_unique<Picky>(std::move(ctx));
}
