// Non-virtual helpers of the Slave interface (slave.hpp).
#include "flexflight/master/slave.hpp"

namespace flexflight::master {

const VariableDescription* Slave::find(const std::string& variableName) const {
  for (const auto& v : variables())
    if (v.name == variableName) return &v;
  return nullptr;
}

}  // namespace flexflight::master
