#include "solid/dynamics.hpp"

#include "core/run_record.hpp"

#include <fmt/format.h>

namespace fsilab::solid {

namespace {

Teuchos::RCP<la::Vector> copy(const la::Vector& x) { return Teuchos::rcp(new la::Vector(x, Teuchos::Copy)); }

}  // namespace

Dynamics::Dynamics(const SolidOperator& op, TimeScheme scheme, std::vector<int> clamped, LinearSolver& solver,
                   NewtonSettings newton)
    : op_(&op), scheme_(std::move(scheme)), solver_(&solver), newton_(newton), mass_(op.mass()) {
  clamped_.dofs = std::move(clamped);
  clamped_.values.assign(clamped_.dofs.size(), 0.0);
  num_clamped_ = clamped_.dofs.size();
}

void Dynamics::hold(const std::vector<int>& dofs) {
  clamped_.dofs.resize(num_clamped_);
  clamped_.values.resize(num_clamped_);
  auto u = u_->getData(0);
  auto v = v_->getDataNonConst(0);
  auto a = a_->getDataNonConst(0);
  for (int dof : dofs) {
    clamped_.dofs.push_back(dof);
    clamped_.values.push_back(u[dof]);
    v[dof] = 0.0;
    a[dof] = 0.0;
  }
}

void Dynamics::initialize(const la::Vector& u0, const la::Vector& v0, double t0) {
  u_ = copy(u0);
  v_ = copy(v0);
  a_ = Teuchos::rcp(new la::Vector(u0.getMap()));
  time_ = t0;
  // M a0 = f_ext - f_int(u0), a0 = 0 on the clamped dofs.
  auto rhs = op_->external_force();
  rhs->update(-1.0, *op_->internal_force(*u_), 1.0);
  auto M = op_->mass();  // a copy: apply_dirichlet edits the matrix
  Assembler::apply_dirichlet(*M, *rhs, clamped_);
  solver_->set_operator(M);
  const SolveStats stats = solver_->solve(*rhs, *a_);
  if (!stats.converged)
    throw std::runtime_error(
        fmt::format("solid: the initial acceleration solve failed (residual {:.2e})", stats.relative_residual));
  u_old_ = copy(*u_);
  v_old_ = copy(*v_);
  a_old_ = copy(*a_);
  time_old_ = time_;
}

void Dynamics::restore() {
  // update(), not operator=, which is a shallow copy for Tpetra vectors.
  u_->update(1.0, *u_old_, 0.0);
  v_->update(1.0, *v_old_, 0.0);
  a_->update(1.0, *a_old_, 0.0);
  time_ = time_old_;
}

void Dynamics::resume(const la::Vector& u, const la::Vector& v, const la::Vector& a, double t) {
  if (u_.is_null()) throw std::logic_error("solid: resume() before initialize()");
  u_->update(1.0, u, 0.0);
  v_->update(1.0, v, 0.0);
  a_->update(1.0, a, 0.0);
  time_ = t;
  u_old_->update(1.0, u, 0.0);
  v_old_->update(1.0, v, 0.0);
  a_old_->update(1.0, a, 0.0);
  time_old_ = t;
}

NewtonReport Dynamics::step(double dt) {
  const double am = scheme_.alpha_m, af = scheme_.alpha_f, beta = scheme_.beta, gamma = scheme_.gamma;
  u_old_->update(1.0, *u_, 0.0);
  v_old_->update(1.0, *v_, 0.0);
  a_old_->update(1.0, *a_, 0.0);
  time_old_ = time_;
  const la::Vector& un = *u_old_;
  const la::Vector& vn = *v_old_;
  const la::Vector& an = *a_old_;
  const auto f_ext = op_->external_force();

  // a_{n+1}(u) = (u - u_n - dt v_n) / (beta dt^2) - (1 - 2 beta) / (2 beta) a_n
  const double c_u = 1.0 / (beta * dt * dt), c_v = -1.0 / (beta * dt), c_a = -(1.0 - 2.0 * beta) / (2.0 * beta);
  la::Vector a_next(un.getMap()), u_mid(un.getMap()), a_mid(un.getMap()), Ma(un.getMap());
  auto accel = [&](const la::Vector& u, la::Vector& a) {
    a.update(c_u, u, -c_u, un, 0.0);
    a.update(c_v, vn, c_a, an, 1.0);
  };
  NonlinearProblem problem;
  problem.residual = [&](const la::Vector& u) {
    accel(u, a_next);
    a_mid.update(1.0 - am, a_next, am, an, 0.0);
    u_mid.update(1.0 - af, u, af, un, 0.0);
    auto r = op_->internal_force(u_mid);
    mass_->apply(a_mid, Ma);
    r->update(1.0, Ma, -1.0, *f_ext, 1.0);
    return r;
  };
  problem.jacobian = [&](const la::Vector& u) -> Teuchos::RCP<la::CrsMatrix> {
    u_mid.update(1.0 - af, u, af, un, 0.0);
    return op_->tangent(u_mid, 1.0 - af, (1.0 - am) * c_u);
  };

  // Predictor: the same acceleration as in the last step.
  u_->update(1.0, un, dt, vn, 0.0);
  u_->update(0.5 * dt * dt, an, 1.0);
  NewtonReport report = newton_solve(problem, *u_, clamped_, *solver_, newton_);
  if (!report.converged)
    throw Diverged(fmt::format("solid: Newton failed in the time step to t = {:.6g}: {}; residuals {}", time_ + dt,
                               report.message, residual_history(report)));
  accel(*u_, *a_);
  v_->update(1.0, vn, dt * (1.0 - gamma), an, 0.0);
  v_->update(dt * gamma, *a_, 1.0);
  time_ += dt;
  return report;
}

NewtonReport Dynamics::equilibrium() {
  u_old_->update(1.0, *u_, 0.0);
  v_old_->update(1.0, *v_, 0.0);
  a_old_->update(1.0, *a_, 0.0);
  time_old_ = time_;
  const auto f_ext = op_->external_force();
  NonlinearProblem problem;
  problem.residual = [&](const la::Vector& u) {
    auto r = op_->internal_force(u);
    r->update(-1.0, *f_ext, 1.0);
    return r;
  };
  problem.jacobian = [&](const la::Vector& u) -> Teuchos::RCP<la::CrsMatrix> { return op_->tangent(u, 1.0, 0.0); };
  NewtonReport report = newton_solve(problem, *u_, clamped_, *solver_, newton_);
  if (!report.converged)
    throw Diverged(fmt::format("solid: Newton failed in the static equilibrium: {}; residuals {}", report.message,
                               residual_history(report)));
  v_->putScalar(0.0);
  a_->putScalar(0.0);
  return report;
}

double Dynamics::kinetic_energy() const {
  la::Vector Mv(v_->getMap());
  mass_->apply(*v_, Mv);
  return 0.5 * v_->dot(Mv);
}

double Dynamics::total_energy() const {
  return kinetic_energy() + op_->strain_energy(*u_) - op_->external_force()->dot(*u_);
}

}  // namespace fsilab::solid
