#include "unified/solid_state.hpp"

#include "unified/rate_form_cell.hpp"
#include "unified/solid_stress.hpp"

#include <mpi.h>

#include <algorithm>
#include <cmath>

namespace fsilab::unified {

Eigen::Matrix3d cell_jacobian(const Mesh& mesh, int c) {
  const int* v = mesh.cell_vertices(c);
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  for (int j = 0; j < mesh.dim; ++j)
    for (int a = 0; a < mesh.dim; ++a) J(a, j) = mesh.vertex(v[j + 1])[a] - mesh.vertex(v[0])[a];
  return J;
}

namespace {

double max_over(double local, MPI_Comm comm) {
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, comm);
  return global;
}

/// grad_X Ū = sum_i Ū_i (G0_i)^T of a cell, from its reference inverse and the ghosted (u, p).
template <class Values>
Eigen::Matrix3d material_gradient(const Eigen::Matrix3d& G0_inv, const Values& w, const int* dofs, int d) {
  const int nc = d + 1;
  Eigen::Matrix3d gradX = Eigen::Matrix3d::Zero();
  const Eigen::Matrix3d J0_inv_T = G0_inv.transpose();
  for (int i = 0; i <= d; ++i) {
    Eigen::Vector3d g = Eigen::Vector3d::Zero();
    if (i == 0) {
      for (int j = 0; j < d; ++j) g -= J0_inv_T.col(j);
    } else {
      g = J0_inv_T.col(i - 1);
    }
    for (int a = 0; a < d; ++a)
      for (int b = 0; b < d; ++b) gradX(a, b) += w[dofs[i * nc + a]] * g[b];
  }
  return gradX;
}

}  // namespace

SolidState::SolidState(const Mesh& mesh, std::vector<char> solid, bool rate_form, double shear_modulus)
    : mesh_(&mesh),
      solid_(std::move(solid)),
      rate_form_(rate_form),
      mu_(shear_modulus),
      G0_inv_(mesh.num_cells(), Eigen::Matrix3d::Identity()),
      F_(mesh.num_cells(), Eigen::Matrix3d::Identity()),
      tau_(mesh.num_cells(), Eigen::Matrix3d::Zero()) {
  for (int c = 0; c < mesh.num_cells(); ++c) {
    G0_inv_[c] = cell_jacobian(mesh, c).inverse();
    h0_.push_back(mesh.cell_diameter(c));
  }
}

void SolidState::begin_state(int c) {
  solid_[c] = 1;
  G0_inv_[c] = cell_jacobian(*mesh_, c).inverse();
  h0_[c] = mesh_->cell_diameter(c);
  F_[c] = Eigen::Matrix3d::Identity();
  tau_[c] = Eigen::Matrix3d::Zero();
}

void SolidState::follow_geometry() {
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    if (!solid_[c]) continue;
    const Eigen::Matrix3d F = cell_jacobian(*mesh_, c) * G0_inv_[c];
    if (rate_form_) {
      const Eigen::Matrix3d Q = F * F_[c].inverse();
      tau_[c] = Q * tau_[c] * Q.transpose();
    }
    F_[c] = F;
  }
}

void SolidState::end_state(int c) {
  solid_[c] = 0;
  F_[c] = Eigen::Matrix3d::Identity();
  tau_[c] = Eigen::Matrix3d::Zero();
}

void SolidState::accept(const Assembler& assembler, const la::Vector& w_ghosted, double k) {
  const int d = mesh_->dim;
  auto w = w_ghosted.getData(0);
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    if (!solid_[c]) continue;
    const Eigen::Matrix3d gradX = material_gradient(G0_inv_[c], w, assembler.cell_dofs(c), d);
    const Eigen::Matrix3d F_old = F_[c];
    F_[c].topLeftCorner(d, d) += k * gradX.topLeftCorner(d, d);
    if (!rate_form_) continue;
    if (d == 2)
      tau_[c].topLeftCorner<2, 2>() = advance_rate_stress<2>(
          tau_[c].topLeftCorner<2, 2>(),
          step_velocity_gradient<2>(F_old.topLeftCorner<2, 2>(), F_[c].topLeftCorner<2, 2>(), k), mu_, k);
    else tau_[c] = advance_rate_stress<3>(tau_[c], step_velocity_gradient<3>(F_old, F_[c], k), mu_, k);
  }
}

double SolidState::geometry_drift() const {
  const int d = mesh_->dim;
  double drift = 0.0;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    if (!solid_[c]) continue;
    const Eigen::Matrix3d F_geometry = cell_jacobian(*mesh_, c) * G0_inv_[c];
    drift = std::max(drift, (F_geometry - F_[c]).topLeftCorner(d, d).cwiseAbs().maxCoeff());
  }
  return max_over(drift, mesh_->comm);
}

double SolidState::rate_drift() const {
  const int d = mesh_->dim;
  double drift = 0.0;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    if (!solid_[c]) continue;
    const Eigen::MatrixXd F = F_[c].topLeftCorner(d, d);
    const Eigen::MatrixXd neo_hookean = mu_ * (F * F.transpose() - Eigen::MatrixXd::Identity(d, d));
    drift = std::max(drift, (tau_[c].topLeftCorner(d, d) - neo_hookean).cwiseAbs().maxCoeff() / mu_);
  }
  return max_over(drift, mesh_->comm);
}

SolidVolumeChange SolidState::volume_change() const {
  const int d = mesh_->dim;
  // Sums of d! |K_0| det F and of d! |K_0| (the factor cancels in the ratio).
  double local[2] = {0.0, 0.0}, global[2], max_cell = 0.0;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    if (!solid_[c]) continue;
    const double J = F_[c].topLeftCorner(d, d).determinant(), V0 = 1.0 / std::abs(G0_inv_[c].determinant());
    local[0] += V0 * J, local[1] += V0;
    max_cell = std::max(max_cell, std::abs(J - 1.0));
  }
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, mesh_->comm);
  return {global[1] > 0.0 ? global[0] / global[1] - 1.0 : 0.0, max_over(max_cell, mesh_->comm)};
}

void SolidState::restore(const Saved& s) {
  F_ = s.F;
  tau_ = s.tau;
}

void SolidState::to_arrays(std::vector<double>& F, std::vector<double>& tau) const {
  F.clear();
  tau.clear();
  for (int c = 0; c < mesh_->num_cells(); ++c)
    for (int i = 0; i < 9; ++i) F.push_back(F_[c](i / 3, i % 3)), tau.push_back(tau_[c](i / 3, i % 3));
}

void SolidState::from_arrays(const std::vector<double>& F, const std::vector<double>& tau) {
  for (int c = 0; c < mesh_->num_cells(); ++c)
    for (int i = 0; i < 9; ++i) {
      F_[c](i / 3, i % 3) = F[static_cast<std::size_t>(c) * 9 + i];
      tau_[c](i / 3, i % 3) = tau[static_cast<std::size_t>(c) * 9 + i];
    }
}

void SolidState::references_to_arrays(std::vector<double>& G0_inv, std::vector<double>& h0,
                                      std::vector<double>& carries) const {
  G0_inv.clear();
  h0 = h0_;
  carries.clear();
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    for (int i = 0; i < 9; ++i) G0_inv.push_back(G0_inv_[c](i / 3, i % 3));
    carries.push_back(solid_[c]);
  }
}

void SolidState::references_from_arrays(const std::vector<double>& G0_inv, const std::vector<double>& h0,
                                        const std::vector<double>& carries) {
  h0_ = h0;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    for (int i = 0; i < 9; ++i) G0_inv_[c](i / 3, i % 3) = G0_inv[static_cast<std::size_t>(c) * 9 + i];
    solid_[c] = carries[c] != 0.0;
  }
}

}  // namespace fsilab::unified
