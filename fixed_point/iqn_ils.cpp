#include "fixed_point/iqn_ils.hpp"

#include <fmt/format.h>

#include <stdexcept>

#include "fixed_point/filtered_qr.hpp"

namespace fsilab::fixed_point {

IqnIls::IqnIls(const IqnIlsSettings& settings) : settings_(settings) {
  if (!(settings.initial_relaxation > 0.0))
    throw std::invalid_argument(
        fmt::format("iqn-ils: initial_relaxation must be > 0, got {}", settings.initial_relaxation));
  if (settings.max_columns < 1)
    throw std::invalid_argument(fmt::format("iqn-ils: max_columns must be >= 1, got {}", settings.max_columns));
  if (settings.reused_steps < 0)
    throw std::invalid_argument(fmt::format("iqn-ils: reused_steps must be >= 0, got {}", settings.reused_steps));
  if (!(settings.filter_tolerance >= 0.0 && settings.filter_tolerance < 1.0))
    throw std::invalid_argument(
        fmt::format("iqn-ils: filter_tolerance must be in [0, 1), got {}", settings.filter_tolerance));
}

nlohmann::json IqnIls::settings() const {
  return {{"initial_relaxation", settings_.initial_relaxation},
          {"max_columns", settings_.max_columns},
          {"reused_steps", settings_.reused_steps},
          {"filter_tolerance", settings_.filter_tolerance}};
}

void IqnIls::drop_expired_columns() {
  // After step s, the columns of steps s − q + 1 .. s serve the next step.
  while (!columns_.empty() && step_ - columns_.back().step >= settings_.reused_steps) columns_.pop_back();
}

void IqnIls::begin_step(const Vector& x0) {
  comm_ = x0.comm();
  drop_expired_columns();  // a step that ended without end_step (it did not converge)
  ++step_;
  iteration_ = 0;
}

void IqnIls::add_column(const Vector& r, const Vector& x_tilde) {
  if (iteration_ > 0) {
    columns_.push_front(
        {r.local() - previous_residual_.local(), x_tilde.local() - previous_x_tilde_.local(), step_, iteration_});
    if (static_cast<int>(columns_.size()) > settings_.max_columns) columns_.pop_back();
  }
  previous_residual_ = r;
  previous_x_tilde_ = x_tilde;
  ++iteration_;
}

AccelerationInfo IqnIls::accelerate(Vector& x, const Vector& x_tilde) {
  AccelerationInfo info;
  const Vector r = x_tilde - x;
  add_column(r, x_tilde);

  Eigen::MatrixXd V(x.local_size(), columns_.size());
  for (std::size_t j = 0; j < columns_.size(); ++j) V.col(j) = columns_[j].v;
  const FilteredQR qr = filtered_qr(x.comm(), V, settings_.filter_tolerance);
  for (auto it = qr.dropped.rbegin(); it != qr.dropped.rend(); ++it) {  // back to front
    const Column& c = columns_[it->column];
    info.notes.push_back(it->zero ? fmt::format("QR2 filter dropped the column of step {} iteration {}: zero "
                                                "residual difference",
                                                c.step, c.iteration)
                                  : fmt::format("QR2 filter dropped the column of step {} iteration {}: (nearly) "
                                                "dependent, |v_perp|/|v| = {:.3e} < {:.1e}",
                                                c.step, c.iteration, it->ratio, settings_.filter_tolerance));
    columns_.erase(columns_.begin() + it->column);
  }

  if (columns_.empty()) {
    info.omega = settings_.initial_relaxation;
    info.notes.push_back(fmt::format("no columns: relaxation with initial_relaxation = {:.6g}", info.omega));
    x += info.omega * r;
    return info;
  }
  if (iteration_ == 1)
    info.notes.push_back(fmt::format("first iteration: quasi-Newton on {} columns of past steps", columns_.size()));
  // c = argmin |V c + r|: R c = −Qᵀ r.
  Eigen::VectorXd rhs = -(qr.Q.transpose() * r.local());
  sum_over_ranks(x.comm(), rhs);
  const Eigen::VectorXd c = qr.R.triangularView<Eigen::Upper>().solve(rhs);
  x = x_tilde;
  for (std::size_t j = 0; j < columns_.size(); ++j) x.local() += c[j] * columns_[j].w;
  info.columns = static_cast<int>(columns_.size());
  return info;
}

void IqnIls::end_step(const Vector& x, const Vector& x_tilde) {
  add_column(x_tilde - x, x_tilde);
  drop_expired_columns();
}

CarriedState IqnIls::carried_state() const {
  CarriedState state;
  std::vector<long> steps;
  std::vector<int> iterations;
  for (const Column& c : columns_) {
    steps.push_back(c.step);
    iterations.push_back(c.iteration);
    state.vectors.emplace_back(comm_, c.v);
    state.vectors.emplace_back(comm_, c.w);
  }
  state.values = {{"step", step_}, {"column_steps", steps}, {"column_iterations", iterations}};
  return state;
}

void IqnIls::restore(const CarriedState& state) {
  const auto& v = state.values;
  if (!v.contains("step") || !v.contains("column_steps") || !v.contains("column_iterations") ||
      state.vectors.size() != 2 * v["column_steps"].size() || v["column_iterations"].size() != v["column_steps"].size())
    throw std::invalid_argument(
        "iqn-ils: the state to restore must hold step, column_steps, column_iterations and two "
        "vectors (v, w) per column");
  reset();
  step_ = v["step"].get<long>();
  if (!state.vectors.empty()) comm_ = state.vectors.front().comm();
  for (std::size_t j = 0; j < v["column_steps"].size(); ++j)
    columns_.push_back({state.vectors[2 * j].local(), state.vectors[2 * j + 1].local(),
                        v["column_steps"][j].get<long>(), v["column_iterations"][j].get<int>()});
}

void IqnIls::reset() {
  columns_.clear();
  step_ = -1;
  iteration_ = 0;
}

}  // namespace fsilab::fixed_point
