#pragma once
/// Constant under-relaxation x_{k+1} = x_k + ω r_k, r_k = x̃_k − x_k. With ω = 1 this is the
/// undamped Dirichlet–Neumann iteration; on a linear map with iteration matrix J it
/// converges iff ρ(I + ω(J − I)) < 1, so on the added-mass problem (J = −m_a/m_s) it needs
/// ω < 2/(1 + m_a/m_s). Nothing carries across steps.

#include "fixed_point/acceleration.hpp"

namespace fsilab::fixed_point {

struct ConstantRelaxationSettings {
  double omega = 0.5;  ///< relaxation factor, > 0
};

class ConstantRelaxation final : public Acceleration {
 public:
  explicit ConstantRelaxation(const ConstantRelaxationSettings& settings = {});
  std::string name() const override { return "constant"; }
  nlohmann::json settings() const override;
  AccelerationInfo accelerate(Vector& x, const Vector& x_tilde) override;

 private:
  ConstantRelaxationSettings settings_;
};

}  // namespace fsilab::fixed_point
