// Test FMU "faulty": steps normally until a step would pass t_fail, then throws Error
// (-> fmi2Error) or, with discard = true, Discard (-> fmi2Discard).
#include <memory>
#include <sstream>

#include "fail_at.hpp"
#include "faulty_variables.hpp"

namespace {

class Faulty final : public flexflight::fmu::test::FailAt<flexflight::fmu::faulty::vr::Vr> {
 public:
  using FailAt::FailAt;

 private:
  void fail(double t, double h) override {
    std::ostringstream m;
    m << "deliberate failure: step from t = " << t << " s by h = " << h << " s passes t_fail = " << tFail() << " s";
    if (discard()) throw flexflight::fmi2::Discard(m.str());
    throw flexflight::fmi2::Error(m.str());
  }
};

}  // namespace

std::unique_ptr<flexflight::fmi2::Model> flexflight::fmi2::createModel(Context ctx) {
  return std::make_unique<Faulty>(std::move(ctx));
}
