#include "unified/unified_continuum.hpp"

#include "core/run_record.hpp"
#include "core/stopwatch.hpp"
#include "fluid/facet_integrals.hpp"
#include "fluid/nonlinear_measures.hpp"
#include "unified/elastic_solid_kernel.hpp"
#include "unified/fluid_cell_quality.hpp"
#include "unified/fluid_kernel.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>
#include <variant>

namespace fsilab::unified {

namespace {

/// The incompressible solid's stress: the isochoric neo-Hookean of the law's shear modulus
/// (mu J^{-2/3} (F - I1/3 F^{-T}), the volumetric part left to the pressure). For the two
/// neo-Hookean laws it is their isochoric part; St. Venant–Kirchhoff has no such split, and
/// the neo-Hookean of its mu has its shear response to first order.
double shear_modulus(const solid::Material& law) {
  return std::visit([](const auto& m) { return m.mu; }, law);
}

ElasticSolidParameters solid_parameters(SolidMaterial solid, const UnifiedSettings& settings, double kappa1) {
  ElasticSolidParameters p;
  p.shear_modulus = shear_modulus(solid.law);
  p.law = settings.solid_incompressible
              ? solid::Material(solid::NearlyIncompressibleNeoHookean{p.shear_modulus, settings.solid_volume_penalty})
              : std::move(solid.law);
  p.rho = solid.rho;
  p.kappa1 = kappa1;
  p.incompressible = settings.solid_incompressible;
  p.rate_form = settings.rate_form;
  p.gravity = std::move(solid.gravity);
  return p;
}

/// The step's first iterate inverts a cell: the start, not the step, is at fault.
class InvertedStart : public Diverged {
 public:
  using Diverged::Diverged;
};

bool any_rank(bool local, MPI_Comm comm) {
  int l = local ? 1 : 0, g = 0;
  MPI_Allreduce(&l, &g, 1, MPI_INT, MPI_MAX, comm);
  return g != 0;
}

/// What every attempt of a cut-back step adds to the step's account: the costs summed, the
/// measures of the last (the accepted state's).
void add_attempt(UnifiedStepResult& step, const UnifiedStepResult& attempt) {
  step.iterations += attempt.iterations;
  step.linear_iterations += attempt.linear_iterations;
  step.factorizations += attempt.factorizations;
  step.assembly_seconds += attempt.assembly_seconds;
  step.solve_seconds += attempt.solve_seconds;
  step.setup_seconds += attempt.setup_seconds;
  step.smoothing_seconds += attempt.smoothing_seconds;
  step.mesh_seconds += attempt.mesh_seconds;
  step.rest_starts += attempt.rest_starts;
  step.velocity_increment = attempt.velocity_increment;
  step.pressure_increment = attempt.pressure_increment;
  step.residual_norm = attempt.residual_norm;
}

}  // namespace

UnifiedContinuum::UnifiedContinuum(Mesh& mesh, std::vector<char> solid_cell, const fluid::FluidParameters& fluid,
                                   SolidMaterial solid, UnifiedSettings settings, const std::vector<int>& fixed,
                                   const Teuchos::ParameterList& solver)
    : mesh_(&mesh),
      phase_(phases_of(solid_cell)),
      solid_vertex_(vertices_of_cells(mesh, solid_cell)),
      fluid_(fluid),
      solid_(solid_parameters(std::move(solid), settings, fluid.stabilization.kappa1)),
      settings_(settings),
      space_(mesh, 1, mesh.dim + 1),
      assembler_(space_),
      solver_(solver, {mesh.dim, 1}),  // (u, p) interleaved per vertex
      reuse_(settings.refactor_contraction),
      fixed_(fixed),
      solver_list_(solver),
      motion_(std::make_unique<ContinuumMeshMotion>(mesh, solid_vertex_, fixed, solver)),
      solid_state_(mesh, solid_cell, settings.rate_form, solid_.shear_modulus),
      controller_(settings.max_cut_backs),
      solution_(Teuchos::rcp(new la::Vector(space_.owned_map()))),
      fluid_residual_(Teuchos::rcp(new la::Vector(space_.owned_map()))),
      rate_(Teuchos::rcp(new la::Vector(space_.owned_map()))),
      mesh_velocity_(mesh.x.size(), 0.0) {
  if (static_cast<int>(solid_cell.size()) != mesh.num_cells())
    throw std::invalid_argument("unified: the phase must have one entry per local cell");
  if (settings_.rate_form && !settings_.solid_incompressible)
    throw std::invalid_argument("unified: the rate form (7) of the solid stress needs the incompressible solid");
  solver_.plan(space_.num_global_dofs());
  const int d = mesh.dim;
  closed_ = solid_;
  closed_.rho = fluid.rho;
  set_pressure_dofs();
  initial_fluid_quality_ = fluid_min_quality();
  if (settings_.split) {
    split_ = std::make_unique<SplitIteration>(space_, solver);
    split_relaxation_ = std::make_unique<SplitRelaxation>(settings_.split_relaxation, d, fluid.rho, mesh.comm);
  }
  make_quality_smoother();
}

void UnifiedContinuum::set_pressure_dofs() {
  // The pressure is the fluid's, zero where no fluid cell reaches, unless the solid is
  // incompressible and its cells carry the pressure's equation too.
  solid_pressure_dofs_.clear();
  if (settings_.solid_incompressible) return;
  const int d = dim();
  const std::vector<char> fluid_vertex = vertices_of_cells(*mesh_, solid_cells(phase_, false));
  for (int n = 0; n < space_.num_owned_nodes(); ++n)
    if (!fluid_vertex[space_.node_vertex(n)]) solid_pressure_dofs_.push_back(n * (d + 1) + d);
}

void UnifiedContinuum::make_quality_smoother() {
  if (settings_.quality_threshold <= 0.0) return;
  std::vector<int> held;
  for (int v = 0; v < mesh_->num_vertices(); ++v)
    if (solid_vertex_[v]) held.push_back(v);
  quality_smoother_ = std::make_unique<fluid::QualitySmoother>(*mesh_, fixed_, held);
}

void UnifiedContinuum::set_closed_material(SolidMaterial closed) {
  closed_ = solid_parameters(std::move(closed), settings_, fluid_.stabilization.kappa1);
}

void UnifiedContinuum::set_prestress(std::vector<Eigen::Matrix3d> prestress) {
  prestress_ = std::move(prestress);
  solid_.prestress = prestress_.empty() ? nullptr : &prestress_;
}

void UnifiedContinuum::switch_phase(const std::vector<int>& cells, Phase to) {
  for (int c : cells) {
    const bool was_solid = is_solid(phase_[c]);
    phase_[c] = to;
    if (is_solid(to)) solid_state_.begin_state(c);
    else if (was_solid) solid_state_.end_state(c);
  }
  follow_phases();
}

void UnifiedContinuum::follow_phases() {
  solid_vertex_ = vertices_of_cells(*mesh_, solid_cells(phase_));
  motion_ = std::make_unique<ContinuumMeshMotion>(*mesh_, solid_vertex_, fixed_, solver_list_);
  make_quality_smoother();
  set_pressure_dofs();
  reuse_ = FactorizationReuse(settings_.refactor_contraction);  // the Jacobian is another
  probe_.reset();                                               // its reference is the motion's
}

UnifiedContinuum::~UnifiedContinuum() = default;

double UnifiedContinuum::fluid_min_quality() const { return unified::fluid_min_quality(*mesh_, phase_); }

std::string UnifiedContinuum::worst_fluid_cell() const {
  return unified::worst_fluid_cell(*mesh_, phase_, solid_vertex_);
}

void UnifiedContinuum::add_velocity_condition(fluid::VelocityCondition condition, const std::vector<int>& only) {
  conditions_.add(assembler_, dim(), std::move(condition), only);
}

void UnifiedContinuum::stabilize_backflow(const std::vector<int>& markers) {
  backflow_ = fluid::BackflowStabilization(*mesh_, markers, fluid_.backflow_beta * fluid_.rho);
}

void UnifiedContinuum::set_outflow(const std::vector<int>& markers) {
  outflow_pressure_dofs_ = assembler_.boundary_dofs(markers, dim());
}

void UnifiedContinuum::set_boundary_pressure(const std::vector<int>& markers, double pressure) {
  boundary_traction_.set_pressure(markers, pressure);
}

double UnifiedContinuum::flow_rate(const std::vector<int>& markers) const {
  la::Vector ghosted(space_.overlap_map());
  space_.to_ghosted(*solution_, ghosted);
  double local = fluid::local_flow_rate(*mesh_, assembler_, ghosted.getData(0).getRawPtr(), markers), global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_SUM, mesh_->comm);
  return global;
}

void UnifiedContinuum::hold_velocity(const std::string& by, std::vector<int> dofs) {
  held_velocity_dofs_[by] = std::move(dofs);  // another Dirichlet set: attempt() renews the Jacobian
}

std::vector<int> UnifiedContinuum::velocity_dofs_of_cells(const std::vector<int>& cells) const {
  std::vector<char> on(mesh_->num_cells(), 0);
  for (int c : cells) on[c] = 1;
  const std::vector<char> vertex = vertices_of_cells(*mesh_, on);
  std::vector<int> dofs;
  for (int n = 0; n < space_.num_owned_nodes(); ++n)
    if (vertex[space_.node_vertex(n)])
      for (int a = 0; a < dim(); ++a) dofs.push_back(n * (dim() + 1) + a);
  return dofs;
}

void UnifiedContinuum::place_solid(const std::vector<int>& vertices, const std::vector<double>& x) {
  const int d = dim();
  const std::vector<double> before = mesh_->x;
  for (std::size_t i = 0; i < vertices.size(); ++i) {
    if (!solid_vertex_[vertices[i]]) throw std::invalid_argument("unified: place_solid moves solid vertices only");
    for (int a = 0; a < d; ++a) mesh_->x[static_cast<std::size_t>(vertices[i]) * d + a] = x[i * d + a];
  }
  if (quality_smoother_) motion_->smooth_from(before);  // as move_mesh: the smoother's corrections stay
  else motion_->smooth();
  solid_state_.follow_geometry();
}

DirichletBC UnifiedContinuum::dirichlet(double t, double k) const {
  std::map<int, double> values = conditions_.values(space_, t, k, steady_);
  // The unknown is the step's mean velocity (cG(1)): a held vertex ends the step at rest when
  // its mean is half its velocity at the step's start, and stays there.
  const auto u_old = solution_->getData(0);
  for (const auto& [by, dofs] : held_velocity_dofs_)
    for (int dof : dofs) values[dof] = steady_ ? 0.0 : 0.5 * u_old[dof];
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
  // smoother's corrections of earlier steps stay: from the reference mesh every step would
  // begin again from the linear map's mesh, and where that mesh degrades (a large swing of the
  // solid) the smoother's few pseudo-steps would have to repair it anew each time. Without the
  // smoother the map starts from the reference mesh, so that a step's mesh depends on the
  // interface alone and not on the round-off of the steps before (the two starts agree to it).
  if (quality_smoother_) motion_->smooth_from(x_old);
  else motion_->smooth();
  if (quality_smoother_ && fluid_min_quality() < settings_.quality_threshold * initial_fluid_quality_) {
    const auto start = SteadyClock::now();
    quality_smoother_->smooth(settings_.quality_steps);
    ++quality_smoothings_;
    smoothing_seconds_ += seconds_since(start);
  }
  for (std::size_t i = 0; i < mesh_->x.size(); ++i) mesh_velocity_[i] = steady_ ? 0.0 : (mesh_->x[i] - x_old[i]) / k;
}

template <int D>
bool UnifiedContinuum::assemble(la::FECrsMatrix* J, la::FEMultiVector& rhs, la::FEMultiVector& fluid_residual,
                                const la::Vector& w_ghosted, const la::Vector& old_ghosted, double k) const {
  constexpr int N = PhaseKernel<D>::N;
  const FluidKernel<D> fluid(*mesh_, fluid_, mesh_velocity_, k, J != nullptr, steady_ ? &solid_vertex_ : nullptr);
  const ElasticSolidKernel<D> solid(solid_, solid_state_, k, steady_);
  const ElasticSolidKernel<D> closed(closed_, solid_state_, k, steady_);                   // contact.hpp
  const std::array<const PhaseKernel<D>*, num_phases> kernel_of{&fluid, &solid, &closed};  // indexed by Phase
  const auto w_values = w_ghosted.getData(0);
  const auto old_values = old_ghosted.getData(0);
  auto rhs_values = rhs.getDataNonConst(0);
  auto r_values = fluid_residual.getDataNonConst(0);
  bool inverted = false;

  assembler_.add_cells<N>(J, [&](int c, ElementMatrix<N>& Ae) {
    const PhaseKernel<D>& kernel = *kernel_of[static_cast<int>(phase_[c])];
    const CellIterate cell{c, mesh_->cell_vertices(c), assembler_.cell_dofs(c), w_values.getRawPtr(),
                           old_values.getRawPtr()};
    ElementVector<N> minus_r = ElementVector<N>::Zero();
    if (!kernel.add_cell(cell, Ae, minus_r)) inverted = true;
    std::array<double, 4> cj;
    if (backflow_.coefficients(*mesh_, c, cell.dofs, cell.w, cj))
      for (int j = 0; j <= D; ++j)
        for (int e = 0; e < D; ++e) {
          const int i = j * (D + 1) + e;
          Ae(i, i) += cj[j];
          minus_r[i] -= cj[j] * cell.w[cell.dofs[i]];
        }
    for (int i = 0; i < N; ++i) rhs_values[cell.dofs[i]] += minus_r[i];
    if (kernel.carries_fluid_load())
      for (int i = 0; i < N; ++i) r_values[cell.dofs[i]] -= minus_r[i];
  });
  return !inverted;
}

nonlinear::Linearization UnifiedContinuum::linearize(const la::Vector& w_ghosted, const la::Vector& old_ghosted,
                                                     double t, double k, int iteration, bool jacobian) {
  Teuchos::RCP<la::FECrsMatrix> J = jacobian ? assembler_.new_matrix() : Teuchos::null;
  auto rhs_fe = assembler_.new_rhs();
  auto r_fe = assembler_.new_rhs();
  const bool valid = dim() == 2 ? assemble<2>(J.get(), *rhs_fe, *r_fe, w_ghosted, old_ghosted, k)
                                : assemble<3>(J.get(), *rhs_fe, *r_fe, w_ghosted, old_ghosted, k);
  boundary_traction_.add_to(*mesh_, assembler_, rhs_fe->getDataNonConst(0).getRawPtr());
  if (jacobian) Assembler::finish(*J);
  auto r = Assembler::finish(*rhs_fe);
  r->scale(-1.0);  // the assembly gives -r
  fluid_residual_ = Assembler::finish(*r_fe);
  if (any_rank(!valid, mesh_->comm)) {
    const std::string what = fmt::format("unified: a cell inverted at t = {} (iteration {}, step {:.3e}; {})", t,
                                         iteration, k, worst_fluid_cell());
    if (iteration == 0) throw InvertedStart(what);
    throw Diverged(what);
  }
  nonlinear::Linearization lin;
  lin.residual = r;
  lin.jacobian = J;
  return lin;
}

nonlinear::Problem UnifiedContinuum::step_problem(la::Vector& w_ghosted, const la::Vector& old_ghosted,
                                                  const std::vector<double>& x_old, const DirichletBC& bc, double t,
                                                  double k) {
  nonlinear::Problem problem;
  problem.prepare = [this, &w_ghosted, &x_old, k](const la::Vector& w) {
    space_.to_ghosted(w, w_ghosted);
    move_mesh(w_ghosted, x_old, k);
  };
  problem.assemble = [this, &w_ghosted, &old_ghosted, t, k, iteration = 0](const la::Vector&,
                                                                           nonlinear::Parts parts) mutable {
    return linearize(w_ghosted, old_ghosted, t, k, iteration++, parts != nonlinear::Parts::residual);
  };
  problem.increments = [this](const la::Vector&, const la::Vector& w_new, const la::Vector* dw) {
    const fluid::RelativeIncrements inc = fluid::relative_increments(
        *dw, w_new, dim(), fluid_.rho, static_cast<double>(space_.num_global_nodes()), mesh_->comm);
    if (steady_) return std::vector<double>{inc.velocity, inc.pressure, solid_displacement_increment(*dw, w_new)};
    return std::vector<double>{inc.velocity, inc.pressure};
  };
  if (split_)
    problem.linear_step = [this, &bc](const la::CrsMatrix& J, const la::Vector& rhs, la::Vector& dw) {
      return split_->solve(J, rhs, bc.dofs, outflow_pressure_dofs_, dw);
    };
  if (SplitRelaxation* relaxation = steady_ ? steady_acceleration_.get() : split_relaxation_.get())
    problem.update = [relaxation](const la::Vector& dw, la::Vector& w) { relaxation->update(w, dw); };
  return problem;
}

UnifiedStepResult UnifiedContinuum::attempt(double t, double k) {
  const DirichletBC bc = dirichlet(t, k);
  // A condition switched on or off, or a hold: another Jacobian. The dofs are each rank's own,
  // and the inflow's stop may touch one rank's only, so the ranks decide together: a rank that
  // alone assembled a Jacobian would meet the others' residual export with its matrix's.
  if (any_rank(bc.dofs != dirichlet_dofs_, mesh_->comm)) {
    reuse_ = FactorizationReuse(settings_.refactor_contraction);
    dirichlet_dofs_ = bc.dofs;
  }
  const std::vector<double> x_old = mesh_->x;

  la::Vector old_ghosted(space_.overlap_map()), w_ghosted(space_.overlap_map());
  space_.to_ghosted(*solution_, old_ghosted);
  reuse_.begin_step(steady_ ? 0.0 : k);
  nonlinear::IncrementTest test(settings_.tolerance);
  // The split iteration assembles its Jacobian every iteration and factors its own blocks.
  nonlinear::NonlinearSolver newton(solver_, test, {settings_.max_iterations, nonlinear::DirichletPolicy::held},
                                    split_ ? nullptr : &reuse_);
  const double smoothing_before = smoothing_seconds_;
  const auto solve_from = [&](bool at_rest) {
    la::Vector w = first_iterate(bc, k, at_rest);
    if (SplitRelaxation* relaxation = steady_ ? steady_acceleration_.get() : split_relaxation_.get())
      relaxation->begin_step(w);  // the split relaxation begins from the iterate with its Dirichlet values
    nonlinear::Report report = newton.solve(step_problem(w_ghosted, old_ghosted, x_old, bc, t, k), bc, w);
    return std::make_pair(std::move(w), std::move(report));
  };
  // The last velocity as the start carries the solid on at its speed. After a jump (the
  // release of a held leaflet springs it back within a fraction of a step, and cG(1) ends that
  // step at twice the mean velocity) it carries a leaflet through the fluid cells beside it,
  // at any step length the cut-backs reach. From rest the mesh is the last step's, which is
  // valid: the step itself decides whether the solution inverts a cell.
  int rest_starts = 0;
  std::pair<la::Vector, nonlinear::Report> solved = [&] {
    try {
      return solve_from(false);
    } catch (const InvertedStart&) {
      ++rest_starts;
      return solve_from(true);
    }
  }();
  const la::Vector& w = solved.first;
  const nonlinear::Report& report = solved.second;

  UnifiedStepResult result = fluid::step_result_of<UnifiedStepResult>(report);
  result.rest_starts = rest_starts;
  result.mesh_seconds = report.prepare_seconds;
  result.smoothing_seconds = smoothing_seconds_ - smoothing_before;
  fluid::throw_unless_converged(
      report, "unified", t,
      steady_ ? fmt::format("the steady solve at t = {}", t) : fmt::format("t = {} (step {:.3e})", t, k),
      settings_.tolerance);
  accept(w, k);
  return result;
}

la::Vector UnifiedContinuum::first_iterate(const DirichletBC& bc, double k, bool at_rest) const {
  la::Vector w(*solution_, Teuchos::Copy);
  auto wv = w.getDataNonConst(0);
  const int nc = dim() + 1;
  if (at_rest) {
    for (int i = 0; i < space_.num_owned_dofs(); ++i)
      if (i % nc != dim()) wv[i] = 0.0;
  } else if (settings_.extrapolate && !steady_) {
    const auto rate = rate_->getData(0);
    for (int i = 0; i < space_.num_owned_dofs(); ++i) wv[i] += (i % nc == dim() ? k : 0.5 * k) * rate[i];
  }
  for (std::size_t i = 0; i < bc.dofs.size(); ++i) wv[bc.dofs[i]] = bc.values[i];
  return w;
}

void UnifiedContinuum::accept(const la::Vector& w, double k) {
  la::Vector w_ghosted(space_.overlap_map());
  space_.to_ghosted(w, w_ghosted);
  solid_state_.accept(assembler_, w_ghosted, k);
  const int nc = dim() + 1;
  auto u = solution_->getDataNonConst(0);
  auto wv = w.getData(0);
  if (steady_) return accept_steady(wv.getRawPtr());
  auto rate = rate_->getDataNonConst(0);
  for (int i = 0; i < space_.num_owned_dofs(); ++i) {
    const double next = i % nc == dim() ? wv[i] : 2.0 * wv[i] - u[i];
    rate[i] = (next - u[i]) / k;
    u[i] = next;
  }
}

StepController::Rewind UnifiedContinuum::save() {
  // The mesh velocity is not part of it: every attempt recomputes it before it is used.
  struct Saved {
    la::Vector u;
    std::vector<double> x;
    SolidState::Saved solid;
  };
  auto s = std::make_shared<const Saved>(Saved{la::Vector(*solution_, Teuchos::Copy), mesh_->x, solid_state_.save()});
  return [this, s] {
    solution_->assign(s->u);
    mesh_->x = s->x;
    solid_state_.restore(s->solid);
  };
}

UnifiedStepResult UnifiedContinuum::step(double t, double k) {
  UnifiedStepResult result;
  const StepController::Stepped stepped{[&](double t_end, double dt) { add_attempt(result, attempt(t_end, dt)); },
                                        [this] { return save(); }};
  const StepController::Outcome outcome = controller_.step(stepped, t, k);
  result.sub_steps = outcome.sub_steps;
  result.cut_backs = outcome.cut_backs;
  result.cut_back_causes = outcome.causes;
  return result;
}

la::Vector UnifiedContinuum::ghosted_solution() const {
  la::Vector ghosted(space_.overlap_map());
  space_.to_ghosted(*solution_, ghosted);
  return ghosted;
}

std::array<double, 3> UnifiedContinuum::force_on(const std::vector<int>& markers) const {
  return fluid::residual_force(assembler_, *fluid_residual_, markers, dim(), mesh_->comm);
}

std::array<double, 3> UnifiedContinuum::displacement_at(const std::array<double, 3>& X) const {
  if (!probe_ || probe_->point() != X) probe_ = std::make_unique<MaterialProbe>(*mesh_, motion_->reference(), X);
  return probe_->displacement();
}

}  // namespace fsilab::unified
