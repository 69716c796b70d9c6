#include "solid/material.hpp"

#include <stdexcept>

namespace fsilab::solid {

Material make_material(const std::string& law, double mu, double lambda) {
  if (law == "stvk") return StVenantKirchhoff{mu, lambda};
  if (law == "neo-hookean") return NeoHookean{mu, lambda};
  if (law == "incompressible-neo-hookean") return NearlyIncompressibleNeoHookean{mu, lambda + 2.0 * mu / 3.0};
  throw std::invalid_argument("unknown solid law '" + law +
                              "': expected stvk, neo-hookean or incompressible-neo-hookean");
}

std::string material_name(const Material& material) {
  switch (material.index()) {
    case 0:
      return "stvk";
    case 1:
      return "neo-hookean";
    default:
      return "incompressible-neo-hookean";
  }
}

}  // namespace fsilab::solid
