// Names of the framework's enums, as the model description spells them (for messages).
#pragma once

#include "fmi2/slave.hpp"

namespace flexflight::fmi2 {

inline const char* toString(Type t) {
  switch (t) {
    case Type::Real: return "Real";
    case Type::Integer: return "Integer";
    case Type::Boolean: return "Boolean";
    case Type::String: return "String";
  }
  return "?";
}

inline const char* toString(Causality c) {
  switch (c) {
    case Causality::parameter: return "parameter";
    case Causality::calculatedParameter: return "calculatedParameter";
    case Causality::input: return "input";
    case Causality::output: return "output";
    case Causality::local: return "local";
    case Causality::independent: return "independent";
  }
  return "?";
}

}  // namespace flexflight::fmi2
