#pragma once
// A generalized force sampled at a uniform step: one row per mode (6 per body: surge, sway, heave
// force in N; roll, pitch, yaw moment about the body origin in N m; several bodies in WAMIT's
// numbering, timedomain/mode_names.hpp), one column per sample at start + k * step (s).
// Between samples it is linear; the stepper asks for it at t, t + dt/2 and t + dt.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <Eigen/Core>

namespace hydrobem::timedomain {

using Vector6d = Eigen::Matrix<double, 6, 1>;

struct ForceSeries {
  double start = 0.0;  // s
  double step = 0.0;   // s, > 0
  Eigen::MatrixXd values;  // modes x samples

  double end() const { return start + step * static_cast<double>(values.cols() > 0 ? values.cols() - 1 : 0); }
  // Linear interpolation; zero outside [start, end] (the stepper checks coverage beforehand).
  Eigen::VectorXd at(double t) const;
  // out += at(t), without a temporary (the stepper's inner loop).
  template <class Vector>
  void add_at(double t, Vector& out) const {
    if (values.cols() == 0 || t < start || t > end()) return;
    const double position = (t - start) / step;
    const auto k = std::min<Eigen::Index>(static_cast<Eigen::Index>(position), values.cols() - 1);
    if (k + 1 >= values.cols()) {
      out += values.col(k);
      return;
    }
    const double s = position - static_cast<double>(k);
    out += (1.0 - s) * values.col(k) + s * values.col(k + 1);
  }
};

// Uniformly sampled columns read from CSV: one row per time, the first column t (s), then one
// column per name ('#' starts a comment; a first row of names is allowed). Times must start at
// 0 or later and be uniformly spaced to 1e-6 of the step. Throws InputError naming file, line
// and column.
struct UniformSamples {
  double start = 0.0;
  double step = 0.0;
  Eigen::MatrixXd values;  // columns.size() x samples
};
UniformSamples read_uniform_csv(const std::filesystem::path& path, const std::vector<std::string>& columns);

// Reads a force time series from CSV: one row per time, columns t, F1..Fm (m = `modes`: 6 per
// body, WAMIT's numbering; SI; '#' starts a comment; a first row of names is allowed). Times must
// start at 0 or later and be uniformly spaced to 1e-6 of the step. Throws InputError naming
// file, line and column.
ForceSeries read_force_series_csv(const std::filesystem::path& path, int modes = 6);

}  // namespace hydrobem::timedomain
