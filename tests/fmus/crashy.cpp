// Test FMU "crashy": steps normally until a step would pass t_fail, then kills the process from
// inside fmi2DoStep with SIGSEGV (SIGFPE if discard = true), as a buggy FMU would.
#include <csignal>
#include <memory>

#include "crashy_variables.hpp"
#include "fail_at.hpp"

namespace {

class Crashy final : public flexflight::fmu::test::FailAt<flexflight::fmu::crashy::vr::Vr> {
 public:
  using FailAt::FailAt;

 private:
  void fail(double, double) override { std::raise(discard() ? SIGFPE : SIGSEGV); }
};

}  // namespace

std::unique_ptr<flexflight::fmi2::Model> flexflight::fmi2::createModel(Context ctx) {
  return std::make_unique<Crashy>(std::move(ctx));
}
