#include "unified/unified_continuum.hpp"

#include "core/lagrange.hpp"
#include "core/run_record.hpp"
#include "fluid/gls_cell.hpp"
#include "fluid/mesh_quality.hpp"
#include "fluid/nonlinear_measures.hpp"
#include "unified/rate_form_cell.hpp"
#include "unified/solid_cell.hpp"
#include "unified/solid_pressure.hpp"

#include <fmt/format.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <variant>

namespace fsilab::unified {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

/// Per local vertex: does any cell with `flag(c)` touch it, on any rank? A rank holds only
/// some of a vertex's cells, so the marks are summed into the owners and sent back.
template <class Flag>
std::vector<char> vertices_of_cells(const Mesh& mesh, Flag&& flag) {
  const FunctionSpace scalar(mesh, 1, 1);
  la::Vector shared(scalar.overlap_map()), owned(scalar.owned_map()), back(scalar.overlap_map());
  {
    auto mark = shared.getDataNonConst(0);
    for (int c = 0; c < mesh.num_cells(); ++c)
      if (flag(c))
        for (int i = 0; i <= mesh.dim; ++i) mark[scalar.vertex_node(mesh.cell_vertices(c)[i])] = 1.0;
  }
  owned.doExport(shared, la::Export(scalar.overlap_map(), scalar.owned_map()), Tpetra::ADD);
  scalar.to_ghosted(owned, back);
  auto b = back.getData(0);
  std::vector<char> result(mesh.num_vertices(), 0);
  for (int v = 0; v < mesh.num_vertices(); ++v) result[v] = b[scalar.vertex_node(v)] > 0.0;
  return result;
}

/// The pressures of a cell's vertices in a ghosted (u, p) vector.
template <int D, class Values>
Eigen::Matrix<double, D + 1, 1> vertex_pressures(const Values& values, const int* dofs) {
  Eigen::Matrix<double, D + 1, 1> p;
  for (int i = 0; i <= D; ++i) p[i] = values[dofs[i * (D + 1) + D]];
  return p;
}

/// The map of cell c from the reference simplex, J = [x_1 - x_0, ..., x_d - x_0], in a 3 x 3
/// matrix (identity outside the top-left d x d), at the mesh's current coordinates.
Eigen::Matrix3d cell_jacobian(const Mesh& mesh, int c) {
  const int* v = mesh.cell_vertices(c);
  Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
  for (int j = 0; j < mesh.dim; ++j)
    for (int a = 0; a < mesh.dim; ++a) J(a, j) = mesh.vertex(v[j + 1])[a] - mesh.vertex(v[0])[a];
  return J;
}

/// The incompressible solid's stress: the isochoric neo-Hookean of the law's shear modulus
/// (mu J^{-2/3} (F - I1/3 F^{-T}), the volumetric part left to the pressure). For the two
/// neo-Hookean laws it is their isochoric part; St. Venant–Kirchhoff has no such split, and
/// the neo-Hookean of its mu has its shear response to first order.
double shear_modulus(const solid::Material& law) {
  return std::visit([](const auto& m) { return m.mu; }, law);
}
solid::Material deviatoric_part(const solid::Material& law) {
  return solid::NearlyIncompressibleNeoHookean{shear_modulus(law), 0.0};
}

bool any_rank(bool local, MPI_Comm comm) {
  int l = local ? 1 : 0, g = 0;
  MPI_Allreduce(&l, &g, 1, MPI_INT, MPI_MAX, comm);
  return g != 0;
}

}  // namespace

UnifiedContinuum::UnifiedContinuum(Mesh& mesh, std::vector<char> solid_cell, const fluid::FluidParameters& fluid,
                                   SolidMaterial solid, UnifiedSettings settings, const std::vector<int>& fixed,
                                   const Teuchos::ParameterList& solver)
    : mesh_(&mesh),
      solid_cell_(std::move(solid_cell)),
      solid_vertex_(vertices_of_cells(mesh, [this](int c) { return solid_cell_[c] != 0; })),
      fluid_(fluid),
      solid_(std::move(solid)),
      deviatoric_law_(deviatoric_part(solid_.law)),
      shear_modulus_(shear_modulus(solid_.law)),
      settings_(settings),
      space_(mesh, 1, mesh.dim + 1),
      assembler_(space_),
      solver_(solver, {mesh.dim, 1}),  // (u, p) interleaved per vertex
      reuse_(settings.refactor_contraction),
      motion_(mesh, solid_vertex_, fixed, solver),
      solution_(Teuchos::rcp(new la::Vector(space_.owned_map()))),
      fluid_residual_(Teuchos::rcp(new la::Vector(space_.owned_map()))),
      mesh_velocity_(mesh.x.size(), 0.0),
      F_(mesh.num_cells(), Eigen::Matrix3d::Identity()),
      tau_(mesh.num_cells(), Eigen::Matrix3d::Zero()),
      G0_inv_(mesh.num_cells(), Eigen::Matrix3d::Identity()) {
  if (static_cast<int>(solid_cell_.size()) != mesh.num_cells())
    throw std::invalid_argument("unified: the phase must have one entry per local cell");
  if (settings_.rate_form && !settings_.solid_incompressible)
    throw std::invalid_argument("unified: the rate form (7) of the solid stress needs the incompressible solid");
  const int d = mesh.dim;
  for (int c = 0; c < mesh.num_cells(); ++c) {
    G0_inv_[c] = cell_jacobian(mesh, c).inverse();
    h0_.push_back(mesh.cell_diameter(c));
  }
  // The pressure is the fluid's, zero where no fluid cell reaches, unless the solid is
  // incompressible and its cells carry the pressure's equation too.
  const std::vector<char> fluid_vertex = vertices_of_cells(mesh, [this](int c) { return solid_cell_[c] == 0; });
  for (int n = 0; n < space_.num_owned_nodes() && !settings_.solid_incompressible; ++n)
    if (!fluid_vertex[space_.node_vertex(n)]) solid_pressure_dofs_.push_back(n * (d + 1) + d);
  initial_fluid_quality_ = fluid_min_quality();
  if (settings_.split) {
    split_ = std::make_unique<SplitIteration>(space_, solver);
    split_relaxation_ = std::make_unique<SplitRelaxation>(settings_.split_relaxation, d, fluid.rho, mesh.comm);
  }
  if (settings_.quality_threshold > 0.0) {
    std::vector<int> held;
    for (int v = 0; v < mesh.num_vertices(); ++v)
      if (solid_vertex_[v]) held.push_back(v);
    quality_smoother_ = std::make_unique<fluid::QualitySmoother>(mesh, fixed, held);
  }
}

std::pair<double, int> UnifiedContinuum::local_worst_fluid_cell() const {
  std::pair<double, int> worst{1.0, -1};
  for (int c = 0; c < mesh_->num_cells(); ++c)
    if (!solid_cell_[c]) {
      const double q = fluid::cell_quality(*mesh_, c);
      if (worst.second < 0 || q < worst.first) worst = {q, c};
    }
  return worst;
}

double UnifiedContinuum::fluid_min_quality() const {
  double local = local_worst_fluid_cell().first, global = 1.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MIN, mesh_->comm);
  return global;
}

std::string UnifiedContinuum::worst_fluid_cell() const {
  const auto [quality, worst] = local_worst_fluid_cell();
  struct { double q; int rank; } local{worst >= 0 ? quality : 2.0, mesh_->rank()}, global{};
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE_INT, MPI_MINLOC, mesh_->comm);
  if (global.q > 1.0) return "no fluid cells";
  const int d = dim();
  double info[4] = {0, 0, 0, 0};  // centroid, vertices moving with the solid
  if (global.rank == mesh_->rank()) {
    const int* v = mesh_->cell_vertices(worst);
    for (int i = 0; i <= d; ++i) {
      for (int a = 0; a < d; ++a) info[a] += mesh_->x[static_cast<std::size_t>(v[i]) * d + a] / (d + 1);
      info[3] += solid_vertex_[v[i]] ? 1 : 0;
    }
  }
  MPI_Bcast(info, 4, MPI_DOUBLE, global.rank, mesh_->comm);
  std::string at = fmt::format("({:.4g}", info[0]);
  for (int a = 1; a < d; ++a) at += fmt::format(", {:.4g}", info[a]);
  return fmt::format("worst fluid cell: quality {:.3g} at {}), {} of its {} vertices moving with the solid",
                     global.q, at, static_cast<int>(info[3]), d + 1);
}

void UnifiedContinuum::add_velocity_condition(fluid::VelocityCondition condition, const std::vector<int>& only) {
  conditions_.add(assembler_, dim(), std::move(condition), only);
}

void UnifiedContinuum::set_outflow(const std::vector<int>& markers) {
  outflow_pressure_dofs_ = assembler_.boundary_dofs(markers, dim());
}

DirichletBC UnifiedContinuum::dirichlet(double t, double k) const {
  std::map<int, double> values = conditions_.values(space_, t, k, false);
  for (int dof : solid_pressure_dofs_) values[dof] = 0.0;
  DirichletBC bc;
  for (const auto& [dof, g] : values) bc.dofs.push_back(dof), bc.values.push_back(g);
  return bc;
}

void UnifiedContinuum::move_mesh(const la::Vector& w_ghosted, const std::vector<double>& x_old, double k) {
  const int d = dim(), nc = d + 1;
  auto w = w_ghosted.getData(0);
  for (int v = 0; v < mesh_->num_vertices(); ++v)
    if (solid_vertex_[v])
      for (int a = 0; a < d; ++a) {
        const std::size_t i = static_cast<std::size_t>(v) * d + a;
        mesh_->x[i] = x_old[i] + k * w[space_.vertex_node(v) * nc + a];
      }
  // With the quality smoother the linear map starts from the step's initial mesh, so that the
  // smoother's corrections of earlier steps stay (from the reference mesh every step would
  // begin again from the linear map's mesh, which on FSI2 level 2 inverts a cell below the
  // flag's tip at the top of the swing however often the smoother runs). Without it, from the
  // reference mesh: the same mesh to round-off, and the recorded runs stay bitwise.
  if (quality_smoother_) motion_.smooth_from(x_old);
  else motion_.smooth();
  if (quality_smoother_ && fluid_min_quality() < settings_.quality_threshold * initial_fluid_quality_) {
    quality_smoother_->smooth(settings_.quality_steps);
    ++quality_smoothings_;
  }
  for (std::size_t i = 0; i < mesh_->x.size(); ++i) mesh_velocity_[i] = (mesh_->x[i] - x_old[i]) / k;
}

template <int D>
bool UnifiedContinuum::assemble(la::FECrsMatrix* J, la::FEMultiVector& rhs, la::FEMultiVector& fluid_residual,
                                const la::Vector& w_ghosted, const la::Vector& old_ghosted, double k) const {
  constexpr int Nodes = D + 1, C = D + 1, N = Nodes * C;
  fluid::GlsCoefficients co = fluid::gls_coefficients(fluid_, k, false);
  // Without J only the residual is wanted, and there the fluid's Newton terms cancel exactly.
  if (!J) co.newton = false;
  const ReferenceTabulation tab(D, 1, 2);
  const auto w_values = w_ghosted.getData(0);
  const auto old_values = old_ghosted.getData(0);
  auto rhs_values = rhs.getDataNonConst(0);
  auto r_values = fluid_residual.getDataNonConst(0);
  Eigen::Matrix<double, D, 1> gravity = Eigen::Matrix<double, D, 1>::Zero();
  for (int a = 0; a < D && a < static_cast<int>(solid_.gravity.size()); ++a) gravity[a] = solid_.gravity[a];
  const Mesh& mesh = *mesh_;
  bool inverted = false;

  assembler_.add_cells<N>(J, [&](int c, ElementMatrix<N>& Ae) {
    const int* v = mesh.cell_vertices(c);
    const int* dofs = assembler_.cell_dofs(c);
    ElementVector<N> be = ElementVector<N>::Zero();
    if (solid_cell_[c]) {
      SolidCellData<D> cell;
      const Eigen::Matrix<double, D, D> J0_inv = G0_inv_[c].template topLeftCorner<D, D>();
      cell.G0 = p1_gradients<D>(J0_inv.transpose());
      double volume0 = 1.0 / std::abs(J0_inv.determinant());
      for (int d = 2; d <= D; ++d) volume0 /= d;
      cell.volume0 = volume0;
      cell.F_old = F_[c].template topLeftCorner<D, D>();
      for (int i = 0; i < Nodes; ++i)
        for (int a = 0; a < D; ++a) {
          cell.w(i, a) = w_values[dofs[i * C + a]];
          cell.u_old(i, a) = old_values[dofs[i * C + a]];
        }
      const bool incompressible = settings_.solid_incompressible;
      if (solid_cell_F<D>(cell, k).determinant() <= 0.0) {
        inverted = true;
      } else {
        const SolidStressResponse<D> response =
            settings_.rate_form
                ? rate_form_response<D>(cell, tau_[c].template topLeftCorner<D, D>(), shear_modulus_, k)
                : hyperelastic_response<D>(cell, incompressible ? deviatoric_law_ : solid_.law, k);
        add_solid_cell<D>(cell, response, solid_.rho, k, gravity, Ae, be);
        if (incompressible)
          add_solid_pressure<D>(cell, vertex_pressures<D>(w_values, dofs), vertex_pressures<D>(old_values, dofs), k,
                                solid_delta1(fluid_.stabilization.kappa1, solid_.rho, shear_modulus_, h0_[c], k), Ae,
                                be);
      }
      for (int i = 0; i < N; ++i) rhs_values[dofs[i]] += be[i];
      return;
    }
    const AffineMap<D> map([&](int i) { return mesh.vertex(v[i]); });
    if (map.det <= 0.0) inverted = true;
    const fluid::FluidCellData<D> cell = fluid::fluid_cell_data<D>(
        map, mesh.cell_diameter(c), v, dofs, w_values.getRawPtr(), old_values.getRawPtr(), mesh_velocity_);
    fluid::add_gls_cell<D>(cell, co, tab, Ae, be);
    // The fluid kernel gives A(w) and b(w) with A(w) w - b(w) its residual; the continuum
    // solves for the increment, J dw = -r.
    const ElementVector<N> re = Ae * fluid::cell_iterate<D>(w_values.getRawPtr(), dofs) - be;
    for (int i = 0; i < N; ++i) {
      rhs_values[dofs[i]] -= re[i];
      r_values[dofs[i]] += re[i];
    }
  });
  return !inverted;
}

UnifiedStepResult UnifiedContinuum::attempt(double t, double k) {
  UnifiedStepResult result;
  const int nc = dim() + 1;
  const DirichletBC bc = dirichlet(t, k);
  const std::vector<double> x_old = mesh_->x;

  la::Vector old_ghosted(space_.overlap_map()), w_ghosted(space_.overlap_map());
  space_.to_ghosted(*solution_, old_ghosted);
  la::Vector w(*solution_, Teuchos::Copy), dw(space_.owned_map());
  {
    auto wv = w.getDataNonConst(0);
    for (std::size_t i = 0; i < bc.dofs.size(); ++i) wv[bc.dofs[i]] = bc.values[i];
  }
  DirichletBC homogeneous = bc;  // the increments vanish on the Dirichlet dofs
  std::fill(homogeneous.values.begin(), homogeneous.values.end(), 0.0);
  std::vector<char> is_dirichlet(space_.num_owned_dofs(), 0);
  for (int dof : bc.dofs) is_dirichlet[dof] = 1;
  if (split_relaxation_) split_relaxation_->begin_step(w);
  reuse_.begin_step(k);

  for (int it = 0;; ++it) {
    const bool converged =
        it > 0 && result.velocity_increment < settings_.tolerance && result.pressure_increment < settings_.tolerance;
    // The Jacobian is needed to be factored or by the split iteration; a chord iteration and
    // the check of the accepted iterate need the residual alone.
    const bool jacobian = !converged && (split_ || reuse_.refactor());
    auto t0 = Clock::now();
    space_.to_ghosted(w, w_ghosted);
    move_mesh(w_ghosted, x_old, k);
    result.mesh_seconds += seconds_since(t0);

    t0 = Clock::now();
    Teuchos::RCP<la::FECrsMatrix> J = jacobian ? assembler_.new_matrix() : Teuchos::null;
    auto rhs_fe = assembler_.new_rhs();
    auto r_fe = assembler_.new_rhs();
    const bool valid = dim() == 2 ? assemble<2>(J.get(), *rhs_fe, *r_fe, w_ghosted, old_ghosted, k)
                                  : assemble<3>(J.get(), *rhs_fe, *r_fe, w_ghosted, old_ghosted, k);
    if (jacobian) Assembler::finish(*J);
    auto rhs = Assembler::finish(*rhs_fe);
    fluid_residual_ = Assembler::finish(*r_fe);
    result.residual_norm = fluid::free_norm(*rhs, is_dirichlet, mesh_->comm);
    result.assembly_seconds += seconds_since(t0);
    if (any_rank(!valid, mesh_->comm))
      throw Diverged(fmt::format("unified: a cell inverted at t = {} (iteration {}, step {:.3e}; {})", t, it, k,
                                 worst_fluid_cell()));

    if (converged) break;
    if (!std::isfinite(result.residual_norm) || it >= settings_.max_iterations)
      throw Diverged(fmt::format(
          "unified: the nonlinear iteration at t = {} (step {:.3e}) did not converge in {} iterations (relative "
          "increments velocity {:.3e}, pressure {:.3e}; tolerance {:.1e}; residual {:.3e})",
          t, k, it, result.velocity_increment, result.pressure_increment, settings_.tolerance, result.residual_norm));

    t0 = Clock::now();
    dw.putScalar(0.0);
    SolveStats stats;
    if (split_) {
      stats = split_->solve(*J, *rhs, bc.dofs, outflow_pressure_dofs_, dw);
    } else {
      if (jacobian) {
        Assembler::apply_dirichlet(*J, *rhs, homogeneous);
        solver_.set_operator(J);
        reuse_.factored();
        ++result.factorizations;
      } else {  // the kept factorization's Dirichlet rows are identities: dw = 0 there
        auto rv = rhs->getDataNonConst(0);
        for (int dof : bc.dofs) rv[dof] = 0.0;
      }
      stats = solver_.solve(*rhs, dw);
    }
    result.solve_seconds += seconds_since(t0);
    result.linear_iterations += stats.iterations;
    ++result.iterations;
    if (!stats.converged)
      throw Diverged(fmt::format("unified: linear solve at t = {} did not converge (relative residual {:.3e}) {}", t,
                                 stats.relative_residual, stats.message));
    if (split_relaxation_)
      split_relaxation_->update(w, dw);
    else
      w.update(1.0, dw, 1.0);

    const fluid::RelativeIncrements inc = fluid::relative_increments(
        dw, w, dim(), fluid_.rho, static_cast<double>(space_.num_global_nodes()), mesh_->comm);
    result.velocity_increment = inc.velocity;
    result.pressure_increment = inc.pressure;
    reuse_.observe(it, std::max(inc.velocity, inc.pressure));
  }

  // Accept: U^n = 2 Ū - U^{n-1}, P^n as solved, F^n of the solid cells from Ū.
  space_.to_ghosted(w, w_ghosted);
  {
    const int d = dim();
    auto wv = w_ghosted.getData(0);
    for (int c = 0; c < mesh_->num_cells(); ++c) {
      if (!solid_cell_[c]) continue;
      const int* dofs = assembler_.cell_dofs(c);
      Eigen::Matrix3d gradX = Eigen::Matrix3d::Zero();  // grad_X Ū = sum_i Ū_i (G0_i)^T
      Eigen::Matrix3d J0_inv_T = G0_inv_[c].transpose();
      for (int i = 0; i <= d; ++i) {
        Eigen::Vector3d g = Eigen::Vector3d::Zero();
        if (i == 0) {
          for (int j = 0; j < d; ++j) g -= J0_inv_T.col(j);
        } else {
          g = J0_inv_T.col(i - 1);
        }
        for (int a = 0; a < d; ++a)
          for (int b = 0; b < d; ++b) gradX(a, b) += wv[dofs[i * nc + a]] * g[b];
      }
      const Eigen::Matrix3d F_old = F_[c];
      F_[c].topLeftCorner(d, d) += k * gradX.topLeftCorner(d, d);
      if (settings_.rate_form) {
        if (d == 2)
          tau_[c].topLeftCorner<2, 2>() = advance_rate_stress<2>(
              tau_[c].topLeftCorner<2, 2>(),
              step_velocity_gradient<2>(F_old.topLeftCorner<2, 2>(), F_[c].topLeftCorner<2, 2>(), k), shear_modulus_, k);
        else
          tau_[c] = advance_rate_stress<3>(tau_[c], step_velocity_gradient<3>(F_old, F_[c], k), shear_modulus_, k);
      }
    }
  }
  auto u = solution_->getDataNonConst(0);
  auto wv = w.getData(0);
  for (int i = 0; i < space_.num_owned_dofs(); ++i) u[i] = i % nc == dim() ? wv[i] : 2.0 * wv[i] - u[i];
  return result;
}

UnifiedContinuum::Snapshot UnifiedContinuum::snapshot() const {
  return {la::Vector(*solution_, Teuchos::Copy), mesh_->x, F_, tau_};
}

void UnifiedContinuum::restore(const Snapshot& s) {
  // The mesh velocity is not part of it: every attempt recomputes it before it is used.
  solution_->assign(s.u);
  mesh_->x = s.x;
  F_ = s.F;
  tau_ = s.tau;
}

UnifiedStepResult UnifiedContinuum::advance(double t_end, double dt, int depth, const Snapshot& start) {
  try {
    return attempt(t_end, dt);
  } catch (const Diverged& e) {
    restore(start);
    if (depth >= settings_.max_cut_backs)
      throw Diverged(fmt::format("{} — after {} cut-backs of the step to {:.3e}", e.what(), depth, dt));
    const UnifiedStepResult first = advance(t_end - 0.5 * dt, 0.5 * dt, depth + 1, start);
    UnifiedStepResult second = advance(t_end, 0.5 * dt, depth + 1, snapshot());
    second.iterations += first.iterations;
    second.linear_iterations += first.linear_iterations;
    second.sub_steps += first.sub_steps;
    second.cut_backs = std::max({first.cut_backs, second.cut_backs, depth + 1});
    second.factorizations += first.factorizations;
    second.cut_back_causes.insert(second.cut_back_causes.begin(), first.cut_back_causes.begin(),
                                  first.cut_back_causes.end());
    second.cut_back_causes.insert(second.cut_back_causes.begin(), e.what());
    second.assembly_seconds += first.assembly_seconds;
    second.solve_seconds += first.solve_seconds;
    second.mesh_seconds += first.mesh_seconds;
    return second;
  }
}

UnifiedStepResult UnifiedContinuum::step(double t, double k) {
  // A failure below the first half of a cut-back leaves a half-advanced state: rewind it all.
  const Snapshot start = snapshot();
  try {
    return advance(t, k, 0, start);
  } catch (...) {
    restore(start);
    throw;
  }
}

std::array<double, 3> UnifiedContinuum::force_on(const std::vector<int>& markers) const {
  return fluid::residual_force(assembler_, *fluid_residual_, markers, dim(), mesh_->comm);
}

std::array<double, 3> UnifiedContinuum::displacement_at(const std::array<double, 3>& X) const {
  // The material point X is found in the reference cells (the mesh moves, X does not) and its
  // displacement interpolated there: the P1 interpolant of x - X, as a solid solver's probe.
  const int d = dim();
  const std::vector<double>& ref = motion_.reference();
  int cell = -1;
  Eigen::Vector3d lambda = Eigen::Vector3d::Zero();
  for (int c = 0; c < mesh_->num_cells() && cell < 0; ++c) {
    const int* v = mesh_->cell_vertices(c);
    Eigen::Vector3d r = Eigen::Vector3d::Zero();
    for (int a = 0; a < d; ++a) r[a] = X[a] - ref[static_cast<std::size_t>(v[0]) * d + a];
    const Eigen::Vector3d xi = G0_inv_[c] * r;  // reference-simplex coordinates
    double sum = 0.0, low = 0.0;
    for (int a = 0; a < d; ++a) sum += xi[a], low = std::min(low, xi[a]);
    if (low >= -1e-12 && sum <= 1.0 + 1e-12) cell = c, lambda = xi;
  }
  // Of several ranks holding the point (on a partition boundary) the lowest evaluates.
  const int mine = cell >= 0 ? mesh_->rank() : std::numeric_limits<int>::max();
  int owner = 0;
  MPI_Allreduce(&mine, &owner, 1, MPI_INT, MPI_MIN, mesh_->comm);
  if (owner == std::numeric_limits<int>::max()) throw std::runtime_error("unified: the probe point lies outside the mesh");
  std::array<double, 3> u{0, 0, 0};
  if (owner == mesh_->rank()) {
    const int* v = mesh_->cell_vertices(cell);
    double w0 = 1.0;
    for (int a = 0; a < d; ++a) w0 -= lambda[a];
    for (int i = 0; i <= d; ++i) {
      const double w = i == 0 ? w0 : lambda[i - 1];
      for (int a = 0; a < d; ++a) {
        const std::size_t k = static_cast<std::size_t>(v[i]) * d + a;
        u[a] += w * (mesh_->x[k] - ref[k]);
      }
    }
  }
  MPI_Bcast(u.data(), 3, MPI_DOUBLE, owner, mesh_->comm);
  return u;
}

void UnifiedContinuum::write_checkpoint(const std::string& path, const CheckpointState& state) const {
  std::vector<double> F, tau, phase;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    for (int i = 0; i < 9; ++i) F.push_back(F_[c](i / 3, i % 3)), tau.push_back(tau_[c](i / 3, i % 3));
    phase.push_back(theta(c));
  }
  fsilab::write_checkpoint(path, *mesh_, state, {{"solution", &space_, solution_.get()}},
                           {{"deformation_gradient", &F, 9}, {"solid_stress", &tau, 9}, {"phase", &phase, 1}});
}

CheckpointState UnifiedContinuum::read_checkpoint(const std::string& path) {
  std::vector<double> F, tau, phase;
  const CheckpointState state =
      fsilab::read_checkpoint(path, *mesh_, {{"solution", &space_, solution_.get()}},
                              {{"deformation_gradient", &F, 9}, {"solid_stress", &tau, 9}, {"phase", &phase, 1}});
  bool same_phase = true;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    same_phase = same_phase && phase[c] == theta(c);
    for (int i = 0; i < 9; ++i) {
      F_[c](i / 3, i % 3) = F[static_cast<std::size_t>(c) * 9 + i];
      tau_[c](i / 3, i % 3) = tau[static_cast<std::size_t>(c) * 9 + i];
    }
  }
  if (any_rank(!same_phase, mesh_->comm))
    throw std::runtime_error(path + ": the checkpoint's phase (fluid/solid cells) is not this case's");
  std::fill(mesh_velocity_.begin(), mesh_velocity_.end(), 0.0);  // recomputed by the next step's first move
  return state;
}

UnifiedContinuum::VolumeChange UnifiedContinuum::solid_volume_change() const {
  const int d = dim();
  // Sums of d! |K_0| det F and of d! |K_0| (the factor cancels in the ratio).
  double local[2] = {0.0, 0.0}, global[2], max_cell = 0.0, max_global = 0.0;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    if (!solid_cell_[c]) continue;
    const double J = F_[c].topLeftCorner(d, d).determinant(), V0 = 1.0 / std::abs(G0_inv_[c].determinant());
    local[0] += V0 * J, local[1] += V0;
    max_cell = std::max(max_cell, std::abs(J - 1.0));
  }
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, mesh_->comm);
  MPI_Allreduce(&max_cell, &max_global, 1, MPI_DOUBLE, MPI_MAX, mesh_->comm);
  return {global[1] > 0.0 ? global[0] / global[1] - 1.0 : 0.0, max_global};
}

double UnifiedContinuum::stress_state_drift() const {
  const int d = dim();
  double drift = 0.0;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    if (!solid_cell_[c]) continue;
    const Eigen::Matrix3d F_geometry = cell_jacobian(*mesh_, c) * G0_inv_[c];
    drift = std::max(drift, (F_geometry - F_[c]).topLeftCorner(d, d).cwiseAbs().maxCoeff());
  }
  double global = 0.0;
  MPI_Allreduce(&drift, &global, 1, MPI_DOUBLE, MPI_MAX, mesh_->comm);
  return global;
}

double UnifiedContinuum::rate_stress_drift() const {
  const int d = dim();
  double drift = 0.0;
  for (int c = 0; c < mesh_->num_cells(); ++c) {
    if (!solid_cell_[c]) continue;
    const Eigen::MatrixXd F = F_[c].topLeftCorner(d, d);
    const Eigen::MatrixXd neo_hookean = shear_modulus_ * (F * F.transpose() - Eigen::MatrixXd::Identity(d, d));
    drift = std::max(drift, (tau_[c].topLeftCorner(d, d) - neo_hookean).cwiseAbs().maxCoeff() / shear_modulus_);
  }
  double global = 0.0;
  MPI_Allreduce(&drift, &global, 1, MPI_DOUBLE, MPI_MAX, mesh_->comm);
  return global;
}

}  // namespace fsilab::unified
