#pragma once
/// The hyperelastic laws a solid can be made of, as one value type chosen at run time.
///
/// Each law is a small struct with energy(F), stress(F) (first Piola–Kirchhoff) and
/// tangent(F) = dP/dF, templated on the dimension; the solver is templated on the law and
/// dispatched once per assembly by std::visit, so adding a law means one header and one
/// entry in the variant below, never a change to the solver.

#include "solid/nearly_incompressible_neo_hookean.hpp"
#include "solid/neo_hookean.hpp"
#include "solid/st_venant_kirchhoff.hpp"

#include <string>
#include <variant>

namespace fsilab::solid {

using Material = std::variant<StVenantKirchhoff, NeoHookean, NearlyIncompressibleNeoHookean>;

/// First Lamé parameter from the shear modulus and Poisson's ratio (3D / plane strain).
inline double lame_lambda(double mu, double nu) { return 2.0 * mu * nu / (1.0 - 2.0 * nu); }

/// A law by its case-file name: "stvk", "neo-hookean", "incompressible-neo-hookean" (for the
/// last, kappa = lambda + 2 mu / 3, the bulk modulus of the same mu and lambda).
/// Throws std::invalid_argument naming the known laws.
Material make_material(const std::string& law, double mu, double lambda);

/// The case-file name of a law.
std::string material_name(const Material& material);

}  // namespace fsilab::solid
