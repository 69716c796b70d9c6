#include "coupling/predictor.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace fsilab::coupling {

InterfacePredictor::InterfacePredictor(int order) : order_(order) {
  if (order < 0 || order > 2)
    throw std::invalid_argument(
        fmt::format("interface predictor: order must be 0, 1 or 2, got {}", order));
}

void InterfacePredictor::push(const InterfaceVector& x) {
  states_.push_front(x);
  if (static_cast<int>(states_.size()) > order_ + 1) states_.pop_back();
}

InterfaceVector InterfacePredictor::predict() const {
  if (states_.empty()) throw std::logic_error("interface predictor: no state pushed yet");
  const auto& x = states_;
  switch (states_.size()) {
    case 1:
      return x[0];
    case 2:
      return 2.0 * x[0] - x[1];
    default:
      return 3.0 * x[0] - 3.0 * x[1] + x[2];
  }
}

void InterfacePredictor::restore(std::deque<InterfaceVector> states) {
  if (static_cast<int>(states.size()) > order_ + 1)
    throw std::invalid_argument(
        fmt::format("interface predictor: {} states to restore, order {} keeps at most {}",
                    states.size(), order_, order_ + 1));
  states_ = std::move(states);
}

}  // namespace fsilab::coupling
