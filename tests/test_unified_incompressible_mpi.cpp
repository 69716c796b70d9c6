// The incompressible solid of the unified continuum (unified.solid_incompressible,
// unified/solid_pressure.hpp), on small all-solid blocks, on 1 and 2 ranks:
// * the kernel's Newton tangent is the derivative of its residual (2D and 3D, finite
//   differences), so that Newton stays quadratic;
// * a block clamped at its base and loaded by gravity keeps its volume to the solver's
//   tolerance (the 2D midpoint constraint is exact in det F), each cell's det F stays near 1
//   (P1–P1 imposes the constraint weakly, per vertex), while the same block with the option
//   off — a compressible neo-Hookean law, nu = 0.3 — changes its volume by percents;
// * a volume penalty (unified.solid_volume_penalty) holds each cell's det F closer to 1, and
//   the stiffening it adds falls with h;
// * a pure-shear stretch (the top pulled at a constant speed, the right side free) gives
//   det F = 1, the deviatoric stress mu dev(B) of the incompressible neo-Hookean law, and the
//   pressure that leaves the free side without traction;
// * with the rate form (7) as the deviatoric stress (unified.solid_stress: rate): its kernel's
//   tangent is exact too; the pure-shear stretch has the same motion, the carried stress
//   stays mu (B - I) of the geometric F to O(k^2) (halving k quarters the drift) with the
//   pressure that this stress needs; the loaded block keeps its volume as well;
// * on 2 ranks the loaded block is the 1-rank block to solver tolerance (both stress paths).
#include "core/gmsh_io.hpp"
#include "core/lagrange.hpp"
#include "core/partition.hpp"
#include "solid/material.hpp"
#include "unified/rate_form_cell.hpp"
#include "unified/solid_pressure.hpp"
#include "unified/unified_continuum.hpp"

#include "support/distributed_square.hpp"
#include "support/world.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <random>

using namespace fsilab;
using test::max_over;
using test::sum_over;
using test::world_rank;
using test::world_size;

namespace {

Mesh square_on(MPI_Comm comm, double h) {
  GlobalMesh global;
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) global = unit_box_mesh(2, h, 0);
  return distribute(global, comm);
}

double total_area(const Mesh& mesh) {
  double a = 0.0;
  for (int c = 0; c < mesh.num_cells(); ++c) a += mesh.cell_volume(c);
  return sum_over(a, mesh.comm);
}

double max_det_error(const unified::UnifiedContinuum& uc) {
  double e = 0.0;
  for (const auto& F : uc.deformation_gradients())
    e = std::max(e, std::abs(F.topLeftCorner<2, 2>().determinant() - 1.0));
  return max_over(e, uc.mesh().comm);
}

double median(const std::vector<double>& local, MPI_Comm comm) {
  int size = 1, n = static_cast<int>(local.size());
  MPI_Comm_size(comm, &size);
  std::vector<int> counts(size), offsets(size, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (int r = 1; r < size; ++r) offsets[r] = offsets[r - 1] + counts[r - 1];
  std::vector<double> all(offsets.back() + counts.back());
  MPI_Allgatherv(local.data(), n, MPI_DOUBLE, all.data(), counts.data(), offsets.data(), MPI_DOUBLE, comm);
  std::nth_element(all.begin(), all.begin() + all.size() / 2, all.end());
  return all[all.size() / 2];
}

// --- the kernel's tangent -------------------------------------------------------------

template <int D>
void check_tangent_by_differences(bool rate_form) {
  constexpr int N = (D + 1) * (D + 1);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> r(-1.0, 1.0);
  unified::SolidCellData<D> cell;
  Eigen::Matrix<double, D, D> J0;  // a skewed reference simplex
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) J0(a, b) = (a == b ? 1.0 : 0.0) + 0.2 * r(gen);
  cell.G0 = p1_gradients<D>(J0.inverse().transpose());
  cell.volume0 = std::abs(J0.determinant()) / (D == 2 ? 2.0 : 6.0);
  cell.F_old = Eigen::Matrix<double, D, D>::Identity();
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) cell.F_old(a, b) += 0.15 * r(gen);
  Eigen::Matrix<double, N, 1> x;  // (Ū, P^n) per vertex
  Eigen::Matrix<double, D + 1, 1> p_old;
  for (int i = 0; i < N; ++i) x[i] = r(gen);
  for (int i = 0; i <= D; ++i) p_old[i] = r(gen), cell.u_old.row(i) = Eigen::Matrix<double, 1, D>::Random();
  const double k = 0.3, mu = 2.0, rho = 1.5, delta1 = 0.7;
  const solid::Material law = solid::NearlyIncompressibleNeoHookean{mu, 0.0};
  const Eigen::Matrix<double, D, 1> g = Eigen::Matrix<double, D, 1>::Zero();
  Eigen::Matrix<double, D, D> tau_old = Eigen::Matrix<double, D, D>::Random();
  tau_old = mu * (tau_old + tau_old.transpose()).eval();  // a carried stress, symmetric

  auto evaluate = [&](const Eigen::Matrix<double, N, 1>& at, ElementMatrix<N>& Ae, ElementVector<N>& be) {
    unified::SolidCellData<D> c = cell;
    Eigen::Matrix<double, D + 1, 1> p;
    for (int i = 0; i <= D; ++i) {
      for (int a = 0; a < D; ++a) c.w(i, a) = at[i * (D + 1) + a];
      p[i] = at[i * (D + 1) + D];
    }
    Ae.setZero();
    be.setZero();
    ASSERT_GT(unified::solid_cell_F<D>(c, k).determinant(), 0.0);
    if (rate_form) unified::add_solid_cell<D>(c, unified::rate_form_response<D>(c, tau_old, mu, k), rho, k, g, Ae, be);
    else unified::add_solid_cell<D>(c, unified::hyperelastic_response<D>(c, law, k), rho, k, g, Ae, be);
    unified::add_solid_pressure<D>(c, p, p_old, k, delta1, Ae, be);
  };
  ElementMatrix<N> A, A_dummy;
  ElementVector<N> b0, b_plus, b_minus;
  evaluate(x, A, b0);
  const double eps = 1e-6;
  double error = 0.0;
  for (int j = 0; j < N; ++j) {
    Eigen::Matrix<double, N, 1> xp = x, xm = x;
    xp[j] += eps;
    xm[j] -= eps;
    evaluate(xp, A_dummy, b_plus);
    evaluate(xm, A_dummy, b_minus);
    const ElementVector<N> column = -(b_plus - b_minus) / (2 * eps);  // be = -r
    error = std::max(error, (column - A.col(j)).cwiseAbs().maxCoeff());
  }
  const double scale = A.cwiseAbs().maxCoeff();
  std::printf("  %dD %s: |tangent - d residual| / |tangent| = %.2e\n", D, rate_form ? "rate form" : "F", error / scale);
  EXPECT_LT(error, 1e-7 * scale);
}

// --- the loaded block --------------------------------------------------------------------

struct BlockResult {
  double volume_change = 0.0;             ///< |V^n - V^0| / V^0, largest over the steps
  double det_error = 0.0;                 ///< max over cells and steps of |det F - 1|
  double det_median = 0.0;                ///< median over the cells of |det F - 1|, largest over the steps
  std::array<double, 3> corner{0, 0, 0};  ///< displacement of the top-right corner
  double pressure = 0.0;                  ///< max |P|
  double rate_drift = 0.0;                ///< rate form: max |tau - mu (B - I)| / mu at the end
  std::vector<int> iterations;
};

/// A unit block clamped at its base, under gravity (down and sideways), all cells solid.
/// `volume_penalty`: unified.solid_volume_penalty, as a multiple of mu.
BlockResult loaded_block(MPI_Comm comm, bool incompressible, bool rate_form = false, double volume_penalty = 0.0,
                         double h = 0.125) {
  Mesh mesh = square_on(comm, h);
  const double mu = 10.0, lambda = 15.0, rho = 1.0, k = 0.05;  // nu = 0.3
  unified::UnifiedSettings settings;
  settings.tolerance = 1e-10;
  settings.max_cut_backs = 0;
  settings.solid_incompressible = incompressible;
  settings.rate_form = rate_form;
  settings.solid_volume_penalty = volume_penalty * mu;
  unified::UnifiedContinuum uc(mesh, std::vector<char>(mesh.num_cells(), 1), fluid::FluidParameters{},
                               {solid::make_material("neo-hookean", mu, lambda), rho, {1.0, -4.0}}, settings, {},
                               test::direct_solver());
  uc.add_velocity_condition({{mesh.names.facet_tag("bottom")}, [](const std::array<double, 3>&, double) {
                               return std::array<double, 3>{0, 0, 0};
                             }});
  const double V0 = total_area(mesh);
  BlockResult r;
  for (int n = 1; n <= 12; ++n) {
    r.iterations.push_back(uc.step(n * k, k).iterations);
    r.volume_change = std::max(r.volume_change, std::abs(total_area(mesh) - V0) / V0);
    r.det_error = std::max(r.det_error, max_det_error(uc));
    std::vector<double> local;
    for (const auto& F : uc.deformation_gradients())
      local.push_back(std::abs(F.topLeftCorner<2, 2>().determinant() - 1.0));
    r.det_median = std::max(r.det_median, median(local, comm));
  }
  r.corner = uc.displacement_at({1.0, 1.0, 0.0});
  double p = 0.0;
  auto u = uc.solution().getData(0);
  for (int n = 0; n < uc.space().num_owned_nodes(); ++n) p = std::max(p, std::abs(u[n * 3 + 2]));
  r.pressure = max_over(p, comm);
  r.rate_drift = uc.rate_stress_drift();
  return r;
}

std::string joined(const std::vector<int>& v) {
  std::string s;
  for (int x : v) s += (s.empty() ? "" : " ") + std::to_string(x);
  return s;
}

}  // namespace

TEST(UnifiedIncompressible, KernelTangentIsTheResidualsDerivative) {
  for (bool rate_form : {false, true}) {
    check_tangent_by_differences<2>(rate_form);
    check_tangent_by_differences<3>(rate_form);
  }
}

TEST(UnifiedIncompressible, LoadedBlockKeepsItsVolume) {
  const BlockResult on = loaded_block(MPI_COMM_WORLD, true), off = loaded_block(MPI_COMM_WORLD, false),
                    rate = loaded_block(MPI_COMM_WORLD, true, true);
  if (world_rank() == 0)
    for (const auto& [name, r] :
         {std::pair{"incompressible", on}, std::pair{"compressible  ", off}, std::pair{"rate form (7) ", rate}})
      std::printf("  %s: |dV|/V %.2e, |det F - 1| median %.2e max %.2e, corner (%.4e, %.4e), Newton %s\n", name,
                  r.volume_change, r.det_median, r.det_error, r.corner[0], r.corner[1], joined(r.iterations).c_str());
  EXPECT_GT(std::abs(on.corner[1]), 0.03);  // the block does move
  // The volume to the solver's tolerance; per cell P1–P1 keeps det F only weakly (one
  // constraint per vertex, two cells per vertex), worst at the clamped corners.
  EXPECT_LT(on.volume_change, 1e-12);
  EXPECT_LT(on.det_median, 0.02);
  EXPECT_GT(off.volume_change, 0.03);
  EXPECT_GT(off.det_median, 3.0 * on.det_median);
  for (int its : on.iterations) EXPECT_LE(its, 6);
  // The rate form moves the block alike (its deviatoric stress mu (B - I) differs from the
  // isochoric law's by an isotropic part, which the pressure takes only up to P1's weak
  // constraint), keeps the volume as well and converges as fast.
  EXPECT_LT(rate.volume_change, 1e-12);
  EXPECT_LT(rate.det_median, 0.02);
  EXPECT_NEAR(rate.corner[1], on.corner[1], 0.03 * std::abs(on.corner[1]));  // measured 0.7 %
  for (int its : rate.iterations) EXPECT_LE(its, 6);
}

namespace {

struct StretchResult {
  double s = 1.0, det_error = 0.0, f_error = 0.0, dev_error = 0.0, sigma_error = 0.0, p_error = 0.0;
  double p_step = 0.0, p_end = 0.0;
  std::vector<int> iterations;
};

/// The top pulled up at speed c, the base held in y, the left side in x, the right side free:
/// with an incompressible solid the stretch F = diag(1/s, s), s = 1 + c t. Its Cauchy stress
/// mu (B - I1/3 I) - p I (plane strain, I1 = tr B + 1) is free of traction on the right side
/// when p = mu (1/s^2 - I1/3); the top carries sigma_yy = mu (s^2 - 1/s^2). The sideways
/// contraction accelerates (x'' = 2 c^2 X / s^3), which a small density keeps small.
/// With the rate form the deviatoric stress is mu (B - I) instead, and p = mu (1/s^2 - 1).
StretchResult pure_shear(bool incompressible, bool rate_form = false, double k = 0.05) {
  Mesh mesh = test::distributed_square(0.125);
  const double mu = 1.0, rho = 1e-3, c = 0.2;
  unified::UnifiedSettings settings;
  settings.tolerance = 1e-11;
  settings.max_cut_backs = 0;
  settings.solid_incompressible = incompressible;
  settings.rate_form = rate_form;
  // Incompressible: only mu is used. Off: a compressible neo-Hookean, nu = 0.3.
  const solid::Material law = solid::make_material("neo-hookean", mu, 1.5);
  unified::UnifiedContinuum uc(mesh, std::vector<char>(mesh.num_cells(), 1), fluid::FluidParameters{}, {law, rho, {}},
                               settings, {}, test::direct_solver());
  auto constant = [](double ux, double uy) {
    return [ux, uy](const std::array<double, 3>&, double) { return std::array<double, 3>{ux, uy, 0}; };
  };
  uc.add_velocity_condition({{mesh.names.facet_tag("left")}, constant(0, 0)}, {0});
  uc.add_velocity_condition({{mesh.names.facet_tag("bottom")}, constant(0, 0)}, {1});
  uc.add_velocity_condition({{mesh.names.facet_tag("top")}, constant(0, c)}, {1});
  {
    auto u = uc.solution().getDataNonConst(0);  // the incompressible stretch's velocity at t = 0
    for (int n = 0; n < uc.space().num_owned_nodes(); ++n) {
      const auto x = uc.space().node_coordinates(n);
      u[n * 3] = -c * x[0], u[n * 3 + 1] = c * x[1];
    }
  }
  StretchResult r;
  const int steps = static_cast<int>(std::lround(0.5 / k));
  for (int n = 1; n <= steps; ++n) r.iterations.push_back(uc.step(n * k, k).iterations);

  // The pressure is constant over a step (cG(1)cG(0)) and balances the step's trapezoidal
  // mean stress: it is the stress state's at the step's midpoint.
  const double s = 1.0 + c * steps * k, s_mid = s - 0.5 * c * k;
  auto pressure = [mu, rate_form](double st) {
    return rate_form ? mu * (1.0 / (st * st) - 1.0) : mu * (1.0 / (st * st) - (1.0 / (st * st) + st * st + 1.0) / 3.0);
  };
  r.s = s, r.p_end = pressure(s), r.p_step = pressure(s_mid);
  const double syy_exact = mu * (s * s - 1.0 / (s * s));
  Eigen::Matrix2d F_exact = Eigen::Matrix2d::Zero();
  F_exact(0, 0) = 1.0 / s, F_exact(1, 1) = s;
  const solid::NearlyIncompressibleNeoHookean deviatoric{mu, 0.0};
  auto w = uc.solution().getData(0);
  for (int n = 0; n < uc.space().num_owned_nodes(); ++n)
    r.p_error = std::max(r.p_error, std::abs(w[n * 3 + 2] - r.p_step));
  for (int cell = 0; cell < mesh.num_cells(); ++cell) {
    const Eigen::Matrix2d F = uc.deformation_gradients()[cell].topLeftCorner<2, 2>();
    r.f_error = std::max(r.f_error, (F - F_exact).cwiseAbs().maxCoeff());
    // The solver's deviatoric Cauchy stress against mu J^{-5/3} (B - I1/3 I) of the same F, or
    // the carried rate-form stress against mu (B - I).
    const double J = F.determinant();
    const Eigen::Matrix2d B = F * F.transpose();
    const Eigen::Matrix2d tau = rate_form ? Eigen::Matrix2d(uc.solid_stresses()[cell].topLeftCorner<2, 2>())
                                          : Eigen::Matrix2d(deviatoric.stress<2>(F) * F.transpose() / J);
    const Eigen::Matrix2d dev_B = rate_form
                                      ? Eigen::Matrix2d(mu * (B - Eigen::Matrix2d::Identity()))
                                      : Eigen::Matrix2d(mu * std::pow(J, -5.0 / 3.0) *
                                                        (B - (B.trace() + 1.0) / 3.0 * Eigen::Matrix2d::Identity()));
    r.dev_error = std::max(r.dev_error, (tau - dev_B).cwiseAbs().maxCoeff());
    // The total stress with the exact pressure: no traction on the right, sigma_yy as exact.
    const Eigen::Matrix2d sigma = tau - r.p_end * Eigen::Matrix2d::Identity();
    r.sigma_error =
        std::max({r.sigma_error, std::abs(sigma(0, 0)), std::abs(sigma(0, 1)), std::abs(sigma(1, 1) - syy_exact)});
  }
  for (double* e : {&r.f_error, &r.dev_error, &r.sigma_error, &r.p_error}) *e = max_over(*e, MPI_COMM_WORLD);
  r.det_error = max_det_error(uc);
  return r;
}

}  // namespace

// The volume penalty (unified.solid_volume_penalty) holds each cell's det F where the weak
// constraint lets it go (the clamped corners). A penalty on P1 cells stiffens them (a mild
// locking), and because it vanishes at J = 1 that stiffening is a discretization error that
// falls with h: the block's sag moves by O(h) (measured 11 %, 5.9 %, 2.7 % at h 1/8, 1/16,
// 1/32 with 10 mu; the plain constraint's own error is 4 %, 1.3 %, 0.3 %).
TEST(UnifiedIncompressible, VolumePenaltyHoldsEachCellAndItsStiffeningFallsWithH) {
  std::vector<double> sag_change;
  for (double h : {0.125, 0.0625}) {
    const BlockResult plain = loaded_block(MPI_COMM_WORLD, true, false, 0.0, h),
                      held = loaded_block(MPI_COMM_WORLD, true, false, 10.0, h);
    if (world_rank() == 0)
      for (const auto& [name, r] : {std::pair{"no penalty   ", plain}, std::pair{"penalty 10 mu", held}})
        std::printf("  h %.4f %s: |dV|/V %.2e, |det F - 1| median %.2e max %.2e, corner (%.4e, %.4e), Newton %s\n", h,
                    name, r.volume_change, r.det_median, r.det_error, r.corner[0], r.corner[1],
                    joined(r.iterations).c_str());
    EXPECT_LT(held.volume_change, 1e-12);
    EXPECT_LT(held.det_error, 0.5 * plain.det_error);
    EXPECT_LT(held.det_median, plain.det_median);
    for (int its : held.iterations) EXPECT_LE(its, 6);
    sag_change.push_back(std::abs(held.corner[1] - plain.corner[1]) / std::abs(plain.corner[1]));
  }
  EXPECT_LT(sag_change[1], 0.6 * sag_change[0]);
}

TEST(UnifiedIncompressible, PureShearGivesTheDeviatoricStressAndItsPressure) {
  const StretchResult on = pure_shear(true), off = pure_shear(false);
  if (world_rank() == 0) {
    std::printf(
        "  s = %.3f: |det F - 1| %.2e (option off, nu = 0.3: %.2e), |F - diag(1/s, s)| %.2e, |tau - mu dev B| "
        "%.2e, |sigma - exact| / mu %.2e, |P - p(t - k/2)| / mu %.2e (p(t - k/2) %.4f, p(t) %.4f), Newton %s\n",
        on.s, on.det_error, off.det_error, on.f_error, on.dev_error, on.sigma_error, on.p_error, on.p_step, on.p_end,
        joined(on.iterations).c_str());
  }
  EXPECT_LT(on.det_error, 1e-5);
  EXPECT_GT(off.det_error, 1e-2);
  EXPECT_LT(on.f_error, 1e-5);
  EXPECT_LT(on.dev_error, 1e-12);
  EXPECT_LT(on.sigma_error, 1e-5);
  EXPECT_LT(on.p_error, 1e-4);
  for (int its : on.iterations) EXPECT_LE(its, 5);
}

TEST(UnifiedIncompressible, RateFormCarriesTheNeoHookeanStressToSecondOrder) {
  const StretchResult coarse = pure_shear(true, true, 0.05), fine = pure_shear(true, true, 0.025);
  if (world_rank() == 0)
    std::printf(
        "  rate form, s = %.3f: |tau - mu (B - I)| / mu %.3e (k = 0.05), %.3e (k = 0.025), ratio %.2f; |F - "
        "diag(1/s, s)| %.2e, |sigma - exact| / mu %.2e, |P - p(t - k/2)| / mu %.2e, Newton %s\n",
        fine.s, coarse.dev_error, fine.dev_error, coarse.dev_error / fine.dev_error, fine.f_error, fine.sigma_error,
        fine.p_error, joined(fine.iterations).c_str());
  // The same motion as the law at F; the carried stress drifts from mu (B - I) at second order.
  EXPECT_LT(fine.det_error, 1e-5);
  EXPECT_LT(fine.f_error, 1e-5);
  EXPECT_GT(coarse.dev_error, 1e-8);  // the midpoint rule on B is not exact here: a drift to measure
  EXPECT_LT(coarse.dev_error, 1e-4);
  EXPECT_GT(coarse.dev_error / fine.dev_error, 3.5);
  // The pressure is the one the rate form's stress needs for a free right side, to the drift.
  EXPECT_LT(fine.sigma_error, 1e-5);
  EXPECT_LT(fine.p_error, 1e-4);
  for (int its : fine.iterations) EXPECT_LE(its, 5);
}

TEST(UnifiedIncompressible, TwoRanksGiveTheOneRankBlock) {
  if (world_size() == 1) GTEST_SKIP() << "needs two ranks";
  for (bool rate_form : {false, true}) {
    const BlockResult both = loaded_block(MPI_COMM_WORLD, true, rate_form);
    if (world_rank() == 0) {
      const BlockResult one = loaded_block(MPI_COMM_SELF, true, rate_form);
      std::printf("  corner: 2 ranks (%.12e, %.12e), 1 rank (%.12e, %.12e); max |P| %.12e vs %.12e\n", both.corner[0],
                  both.corner[1], one.corner[0], one.corner[1], both.pressure, one.pressure);
      for (int a = 0; a < 2; ++a) EXPECT_NEAR(both.corner[a], one.corner[a], 1e-9 * std::abs(one.corner[1]));
      EXPECT_NEAR(both.pressure, one.pressure, 1e-8 * one.pressure);
      EXPECT_NEAR(both.det_error, one.det_error, 1e-8);
      EXPECT_NEAR(both.det_median, one.det_median, 1e-8);
      EXPECT_EQ(both.iterations, one.iterations);
    }
  }
}
