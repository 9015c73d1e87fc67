// In-process slaves for the master's tests (no FMI): MockSlave answers the calls a mock has no
// use for (experiment setup, initialization, termination, Integer/Boolean/String values), so that
// a mock only writes its dynamics, its Real values and its state handling. variable(): a
// variable as the importer describes it, for mocks and for validating scenarios.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "flexflight/master/slave.hpp"

namespace fftest {

inline flexflight::master::VariableDescription variable(
    std::string name, unsigned vr, flexflight::master::Causality causality,
    flexflight::master::VarType type = flexflight::master::VarType::Real,
    flexflight::master::Variability variability = flexflight::master::Variability::continuous) {
  flexflight::master::VariableDescription v;
  v.name = std::move(name);
  v.vr = vr;
  v.type = type;
  v.causality = causality;
  v.variability = variability;
  return v;
}

class MockSlave : public flexflight::master::Slave {
 public:
  MockSlave(std::string name, std::vector<flexflight::master::VariableDescription> variables)
      : name_(std::move(name)), variables_(std::move(variables)) {}
  const std::string& name() const override { return name_; }
  const std::vector<flexflight::master::VariableDescription>& variables() const override { return variables_; }
  void setupExperiment(double, std::optional<double>) override {}
  void enterInitialization() override {}
  void exitInitialization() override {}
  void terminate() override {}
  void getInteger(const std::vector<unsigned>&, std::vector<int>&) override {}
  void setInteger(const std::vector<unsigned>&, const std::vector<int>&) override {}
  void getBoolean(const std::vector<unsigned>&, std::vector<bool>&) override {}
  void setBoolean(const std::vector<unsigned>&, const std::vector<bool>&) override {}
  void getString(const std::vector<unsigned>&, std::vector<std::string>&) override {}
  void setString(const std::vector<unsigned>&, const std::vector<std::string>&) override {}

 private:
  std::string name_;
  std::vector<flexflight::master::VariableDescription> variables_;
};

}  // namespace fftest
