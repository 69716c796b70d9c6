#include "unified/split_iteration.hpp"

#include "core/assembler.hpp"

#include <algorithm>

namespace fsilab::unified {

SplitIteration::SplitIteration(const FunctionSpace& mixed, const Teuchos::ParameterList& solver, bool pressure_first)
    : mixed_(&mixed),
      d_(mixed.mesh().dim),
      nc_(mixed.components()),
      pressure_first_(pressure_first),
      momentum_solver_(solver),
      pressure_solver_(solver) {
  // The mixed space numbers node-major with contiguous owned blocks, so its velocity and
  // pressure parts are contiguous maps of the same node order.
  auto comm = mixed.owned_map()->getComm();
  const auto nodes = static_cast<Tpetra::global_size_t>(mixed.num_global_nodes());
  const auto owned = static_cast<std::size_t>(mixed.num_owned_nodes());
  velocity_map_ = Teuchos::rcp(new la::Map(nodes * d_, owned * d_, 0, comm));
  pressure_map_ = Teuchos::rcp(new la::Map(nodes, owned, 0, comm));
}

int SplitIteration::sub_dof(int i, bool pressure) const { return pressure ? i / nc_ : (i / nc_) * d_ + i % nc_; }

Teuchos::RCP<la::CrsMatrix> SplitIteration::block(const la::CrsMatrix& J, bool pressure,
                                                  const std::vector<char>& anchored) const {
  const auto& rows = *J.getRowMap();
  const auto& columns = *J.getColMap();
  auto map = pressure ? pressure_map_ : velocity_map_;
  auto B = Teuchos::rcp(new la::CrsMatrix(map, static_cast<std::size_t>(J.getNodeMaxNumRowEntries())));
  std::vector<la::GlobalOrdinal> cols;
  std::vector<la::Scalar> vals;
  for (std::size_t r = 0; r < J.getNodeNumRows(); ++r) {
    const la::GlobalOrdinal g = rows.getGlobalElement(static_cast<la::LocalOrdinal>(r));
    if ((g % nc_ == d_) != pressure) continue;
    la::CrsMatrix::local_inds_host_view_type c;
    la::CrsMatrix::values_host_view_type v;
    J.getLocalRowView(static_cast<la::LocalOrdinal>(r), c, v);
    cols.clear();
    vals.clear();
    for (std::size_t k = 0; k < c.extent(0); ++k) {
      const la::GlobalOrdinal gc = columns.getGlobalElement(c(k));
      if ((gc % nc_ == d_) != pressure) continue;
      cols.push_back(pressure ? gc / nc_ : (gc / nc_) * d_ + gc % nc_);
      vals.push_back(gc == g && anchored[r] ? 2.0 * v(k) : v(k));
    }
    const la::GlobalOrdinal row = pressure ? g / nc_ : (g / nc_) * d_ + g % nc_;
    B->insertGlobalValues(row, Teuchos::ArrayView<const la::GlobalOrdinal>(cols),
                          Teuchos::ArrayView<const la::Scalar>(vals));
  }
  B->fillComplete(map, map);
  return B;
}

SolveStats SplitIteration::solve(const la::CrsMatrix& J, const la::Vector& rhs, const std::vector<int>& dirichlet,
                                 const std::vector<int>& anchored, la::Vector& dw) {
  std::vector<char> anchor(mixed_->num_owned_dofs(), 0);
  for (int i : anchored) anchor[i] = 1;
  DirichletBC bc_u, bc_p;
  for (int i : dirichlet) {
    DirichletBC& bc = i % nc_ == d_ ? bc_p : bc_u;
    bc.dofs.push_back(sub_dof(i, i % nc_ == d_));
    bc.values.push_back(0.0);
  }
  const int owned = mixed_->num_owned_dofs();

  auto gather = [&](const la::Vector& from, la::Vector& to, bool pressure) {
    auto f = from.getData(0);
    auto t = to.getDataNonConst(0);
    for (int i = 0; i < owned; ++i)
      if ((i % nc_ == d_) == pressure) t[sub_dof(i, pressure)] = f[i];
  };
  auto scatter = [&](const la::Vector& from, la::Vector& to, bool pressure) {
    auto f = from.getData(0);
    auto t = to.getDataNonConst(0);
    for (int i = 0; i < owned; ++i)
      if ((i % nc_ == d_) == pressure) t[i] = f[sub_dof(i, pressure)];
  };
  // The first block with the other held, then the second with the first's new increment:
  // its coupling J_21 d_1 moves to the right-hand side.
  const bool first_pressure = pressure_first_;
  la::Vector b1(first_pressure ? pressure_map_ : velocity_map_), d1(b1.getMap());
  gather(rhs, b1, first_pressure);
  auto J11 = block(J, first_pressure, anchor);
  Assembler::apply_dirichlet(*J11, b1, first_pressure ? bc_p : bc_u);
  LinearSolver& s1 = first_pressure ? pressure_solver_ : momentum_solver_;
  s1.set_operator(J11);
  SolveStats stats = s1.solve(b1, d1);

  la::Vector z(J.getDomainMap()), y(J.getRangeMap()), r2(rhs, Teuchos::Copy);
  scatter(d1, z, first_pressure);
  J.apply(z, y);
  r2.update(-1.0, y, 1.0);
  la::Vector b2(first_pressure ? velocity_map_ : pressure_map_), d2(b2.getMap());
  gather(r2, b2, !first_pressure);
  auto J22 = block(J, !first_pressure, anchor);
  Assembler::apply_dirichlet(*J22, b2, first_pressure ? bc_u : bc_p);
  LinearSolver& s2 = first_pressure ? momentum_solver_ : pressure_solver_;
  s2.set_operator(J22);
  const SolveStats su = s2.solve(b2, d2);
  scatter(d1, dw, first_pressure);
  scatter(d2, dw, !first_pressure);
  stats.iterations += su.iterations;
  stats.converged = stats.converged && su.converged;
  stats.relative_residual = std::max(stats.relative_residual, su.relative_residual);
  if (stats.message.empty()) stats.message = su.message;
  return stats;
}

}  // namespace fsilab::unified
