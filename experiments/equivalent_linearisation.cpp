#include "experiments/equivalent_linearisation.hpp"

#include <cmath>

namespace hydrobem::experiments {

EquivalentDampingIteration::Vector6d EquivalentDampingIteration::next(const Vector6d& current, const Vector6d& implied) {
  Vector6d out;
  for (int j = 0; j < 6; ++j) {
    if (!(current[j] > 0.0 && implied[j] > 0.0)) {
      out[j] = implied[j];
      has_previous_[j] = false;
      continue;
    }
    const double x = std::log(current[j]), f = std::log(implied[j]) - x;
    double dx = relaxation_ * f;
    if (has_previous_[j] && x != previous_x_[j] && std::abs(f) <= std::abs(previous_f_[j])) {
      const double slope = (f - previous_f_[j]) / (x - previous_x_[j]);
      if (slope <= -0.25 && slope >= -4.0) dx = -f / slope;
    }
    previous_x_[j] = x, previous_f_[j] = f, has_previous_[j] = true;
    out[j] = std::exp(x + dx);
  }
  return out;
}

}  // namespace hydrobem::experiments
