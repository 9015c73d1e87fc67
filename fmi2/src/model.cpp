#include <fstream>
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

std::string Model::resolveFile(const char* parameter, const std::string& f) const {
  if (f.empty()) throw Error(std::string("parameter '") + parameter + "' is empty: give a file name");
  if (f[0] == '/') {
    if (!std::ifstream(f).good()) throw Error(std::string("parameter '") + parameter + "': file '" + f + "' not found");
    return f;
  }
  const std::string& res = ctx_.resourceDirectory;
  if (!res.empty()) {
    const std::string p = res + (res.back() == '/' ? "" : "/") + f;
    if (std::ifstream(p).good()) return p;
  }
  if (std::ifstream(f).good()) return f;
  throw Error(std::string("parameter '") + parameter + "': file '" + f +
              "' not found (looked in the resources folder '" + res + "' and the working directory)");
}

double Model::inputAt(unsigned vr, double tau) const {
  const double u = *static_cast<const double*>(bindings_.at(vr).ptr);
  return u + inputDerivative_.at(vr) * (tau - inputDerivativeTime_);
}

}  // namespace flexflight::fmi2
