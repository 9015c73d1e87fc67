#include "flexflight/aero/flux.hpp"

#include <stdexcept>

namespace flexflight::aero {

FluxScheme fluxSchemeFromName(const std::string& name) {
  if (name == "roe") return FluxScheme::Roe;
  if (name == "ausm+up" || name == "ausm+-up") return FluxScheme::AusmPlusUp;
  throw std::invalid_argument("flux scheme '" + name + "' is unknown; use 'roe' or 'ausm+up'");
}

}  // namespace flexflight::aero
