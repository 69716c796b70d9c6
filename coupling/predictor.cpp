#include "coupling/predictor.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace fsilab::coupling {

std::array<double, 3> extrapolation_weights(int order) {
  switch (order) {
    case 0:
      return {1.0, 0.0, 0.0};
    case 1:
      return {2.0, -1.0, 0.0};
    case 2:
      return {3.0, -3.0, 1.0};
    default:
      throw std::invalid_argument(fmt::format("interface predictor: order must be 0, 1 or 2, got {}", order));
  }
}

InterfacePredictor::InterfacePredictor(int order) : order_(order) {
  extrapolation_weights(order);  // rejects an order it has no weights for
}

void InterfacePredictor::push(const InterfaceVector& x) {
  states_.push_front(x);
  if (static_cast<int>(states_.size()) > order_ + 1) states_.pop_back();
}

InterfaceVector InterfacePredictor::predict() const {
  if (states_.empty()) throw std::logic_error("interface predictor: no state pushed yet");
  // While fewer than order + 1 states are known, the order drops to what they allow.
  const auto w = extrapolation_weights(static_cast<int>(states_.size()) - 1);
  InterfaceVector x = w[0] * states_[0];
  for (std::size_t i = 1; i < states_.size(); ++i) x += w[i] * states_[i];
  return x;
}

void InterfacePredictor::restore(std::deque<InterfaceVector> states) {
  if (static_cast<int>(states.size()) > order_ + 1)
    throw std::invalid_argument(fmt::format("interface predictor: {} states to restore, order {} keeps at most {}",
                                            states.size(), order_, order_ + 1));
  states_ = std::move(states);
}

}  // namespace fsilab::coupling
