#include <string>

#include "fmi2/slave.hpp"
#include "names.hpp"

namespace flexflight::fmi2 {

void Model::bindAny(unsigned vr, Type type, void* ptr) {
  // The generated table is the truth: a binding must name a declared variable of the same type.
  const ModelInfo& info = modelInfo();
  const VariableInfo* var = nullptr;
  for (std::size_t i = 0; i < info.nVariables; ++i)
    if (info.variables[i].vr == vr && info.variables[i].type == type) var = &info.variables[i];
  if (!var)
    throw Error("model binds value reference " + std::to_string(vr) + " as " + toString(type) +
                ", but the model description declares no such variable");
  if (bindings_.size() <= vr) bindings_.resize(static_cast<std::size_t>(vr) + 1);
  if (bindings_[vr].ptr && bindings_[vr].type == type)
    throw Error(std::string("variable '") + var->name + "' is bound twice");
  bindings_[vr] = Binding{type, ptr};
  if (inputDerivative_.size() <= vr) inputDerivative_.resize(static_cast<std::size_t>(vr) + 1, 0.0);
}

void Model::bind(unsigned vr, double* storage) {
  bindAny(vr, Type::Real, storage);
}
void Model::bind(unsigned vr, int* storage) {
  bindAny(vr, Type::Integer, storage);
}
void Model::bind(unsigned vr, bool* storage) {
  bindAny(vr, Type::Boolean, storage);
}
void Model::bind(unsigned vr, std::string* storage) {
  bindAny(vr, Type::String, storage);
}

double Model::inputAt(unsigned vr, double tau) const {
  const double u = *static_cast<const double*>(bindings_.at(vr).ptr);
  return u + inputDerivative_.at(vr) * (tau - inputDerivativeTime_);
}

}  // namespace flexflight::fmi2
