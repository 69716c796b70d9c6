#pragma once
/// The elastic solid phase's material and options (elastic_solid_kernel.hpp), apart from the
/// kernel so that the continuum's header needs no kernel code.

#include "solid/material.hpp"

#include <Eigen/Dense>

#include <vector>

namespace fsilab::unified {

/// What the elastic solid's cells need beyond their state.
struct ElasticSolidParameters {
  solid::Material law;  ///< the stress at F (with `incompressible`, the law's deviatoric part)
  double rho = 1000.0;
  double shear_modulus = 0.0;  ///< of the law: the rate form's mu, the pressure stabilization's
  double kappa1 = 0.0;         ///< the fluid's pressure stabilization constant, which the solid's shares
  bool incompressible = false;
  bool rate_form = false;
  std::vector<double> gravity;  ///< per unit mass; empty: none
  /// A first Piola–Kirchhoff stress per cell added to the law's (a valve's starting stress,
  /// starting_configuration.hpp); null: none.
  const std::vector<Eigen::Matrix3d>* prestress = nullptr;
};

}  // namespace fsilab::unified
