#include "timedomain/retardation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "core/dispersion.hpp"
#include "core/error.hpp"
#include "timedomain/interaction_delay.hpp"
#include "timedomain/oscillatory_integral.hpp"

namespace hydrobem::timedomain {
namespace {

constexpr double kTailRatio = 1.02;         // geometric step of the tail grid
constexpr double kMaxProbeDuration = 600.0;  // s: longest memory searched automatically
constexpr int kMinMemorySamples = 64;
constexpr double kNegligibleCoupling = 1e-4;  // of sqrt(max|B_ii| max|B_jj|)
constexpr double kNegligibleDamping = 1e-6;   // of the table's largest |B_ij|
// The tail exponents' range (retardation.hpp); 1 keeps the cutoff's K(0) finite.
constexpr double kLowestTailExponent = 1.0;
constexpr double kHighestTailExponent = 8.0;
constexpr int kBisections = 60;  // halvings of [1, 8]: n to 6e-18
constexpr int kLowFrequencySamples = 32;  // of the continuation below the table, evenly in (0, w_1)

std::string mode_name(int i, int j) {
  std::ostringstream name;
  name << "B_" << i + 1 << j + 1;
  return name.str();
}

void require(bool ok, const std::string& field, double value, const std::string& rule) {
  require_option(ok, "radiation." + field, value, rule);
}

// Indices of contiguous runs of flagged samples, replaced by the line through their neighbours.
void interpolate_over(std::vector<Eigen::MatrixXd>& values, const std::vector<double>& omega,
                      const std::vector<bool>& flagged) {
  const std::size_t n = omega.size();
  std::size_t k = 0;
  while (k < n) {
    if (!flagged[k]) {
      ++k;
      continue;
    }
    std::size_t end = k;
    while (end < n && flagged[end]) ++end;
    if (k == 0 || end == n) {  // a run touching an end of the table: hold the good neighbour
      const std::size_t good = k == 0 ? end : k - 1;
      if (good < n)
        for (std::size_t m = k; m < end; ++m) values[m] = values[good];
    } else {
      const double w0 = omega[k - 1], w1 = omega[end];
      for (std::size_t m = k; m < end; ++m) {
        const double s = (omega[m] - w0) / (w1 - w0);
        values[m] = (1.0 - s) * values[k - 1] + s * values[end];
      }
    }
    k = end;
  }
}

// The value at omega[k] (0 < k < n - 1) predicted from its neighbours without it: the Lagrange
// polynomial through the samples up to two steps away on each side (a cubic inside the table, a
// quadratic next to its ends, the line when it has three samples). A smooth maximum sampled
// coarsely (B_33 of the 1:100 Esso Osaka at 0.94 rad/s steps: the line through the neighbours
// misses it by 8.6-8.9 % of max|B_33|, the cubic by 1.6 %, the quadratic by 0.25 %) is predicted;
// an isolated spike, which no smooth curve through its neighbours carries, is not.
double predicted_from_neighbours(const std::vector<double>& omega, const std::vector<double>& values, std::size_t k) {
  std::vector<std::size_t> nodes;
  if (k >= 2) nodes.push_back(k - 2);
  nodes.push_back(k - 1);
  nodes.push_back(k + 1);
  if (k + 2 < omega.size()) nodes.push_back(k + 2);
  double sum = 0.0;
  for (std::size_t a : nodes) {
    double weight = 1.0;
    for (std::size_t b : nodes)
      if (b != a) weight *= (omega[k] - omega[b]) / (omega[a] - omega[b]);
    sum += weight * values[a];
  }
  return sum;
}

// Diagonal spikes: the residual r_k = (B_ii(w_k) - its prediction by the neighbours, above) /
// max|B_ii|. A spike is a local maximum of |r_k| above the tolerance whose neighbours' residuals
// alternate: an isolated jump s enters its neighbours' predictions with a positive weight (2/3
// for the interior cubic, 1/2 to 1 next to the ends), so r_{k+-1} = -(1/2 to 2/3) s, while a smooth
// curve's residuals, where the steps are too coarse for it, keep their sign or vanish beside the
// largest one (the foot of a steep rise: -6.8 % with neighbours 0 and -1.3 %). Neighbours count
// when they have residuals (1 <= j <= n - 2) and alternate when r_j r_k < 0 with |r_j| at least
// kAlternatingFraction |r_k|.
constexpr double kAlternatingFraction = 0.25;

std::vector<bool> find_spikes(const std::vector<Eigen::MatrixXd>& damping, const std::vector<double>& omega,
                              double tolerance, std::vector<std::string>& warnings) {
  const std::size_t n = omega.size();
  std::vector<bool> flagged(n, false);
  for (Eigen::Index i = 0; i < damping.front().rows(); ++i) {
    std::vector<double> diagonal(n);
    for (std::size_t k = 0; k < n; ++k) diagonal[k] = damping[k](i, i);
    double peak = 0.0;
    for (double b : diagonal) peak = std::max(peak, std::abs(b));
    if (peak == 0.0) continue;
    std::vector<double> residuals(n, 0.0);  // r_k; 0 at the ends
    for (std::size_t k = 1; k + 1 < n; ++k)
      residuals[k] = (diagonal[k] - predicted_from_neighbours(omega, diagonal, k)) / peak;
    const auto alternates = [&](std::size_t k) {
      for (std::size_t j : {k - 1, k + 1})
        if (j >= 1 && j + 1 < n &&
            !(residuals[j] * residuals[k] < 0.0 && std::abs(residuals[j]) >= kAlternatingFraction * std::abs(residuals[k])))
          return false;
      return true;
    };
    for (std::size_t k = 1; k + 1 < n; ++k) {
      const double departure = std::abs(residuals[k]);
      if (departure > tolerance && departure >= std::abs(residuals[k - 1]) && departure >= std::abs(residuals[k + 1]) &&
          alternates(k)) {
        flagged[k] = true;
        std::ostringstream w;
        w << mode_name(i, i) << " has a spike at w = " << omega[k] << " rad/s (departs from its neighbours by "
          << 100.0 * departure << "% of max|" << mode_name(i, i) << "| = " << peak
          << "), likely an irregular frequency; it poisons K(t): set remove_spikes or use a table with "
             "irregular frequencies removed";
        warnings.push_back(w.str());
      }
    }
  }
  return flagged;
}

// A rotation whose damping is that of its body's translations at a lever arm below
// kNegligibleLever of the body's size radiates nothing but the mesh's error: our hemisphere's
// pitch about its centre, B_55 = (1.2 mm)^2 B_11 (panel centroids off the sphere; 1.6e-6 of the
// table's largest B, above kNegligibleDamping), whose couplings to the other body made the
// 12-mode B of two hemispheres indefinite (-1.0 of its scale at 229 of 392 frequencies) and took
// every radiation model of the automatic choice 2-4 % off the RAO. The lever arm is
// sqrt(max_w B_rr / max_w B_tt) over the body's translations t; the size L = (max_w A_tt / rho)^(1/3)
// from its largest translational added mass (A ~ rho L^3). A ship's roll and pitch (levers of a
// draught or a length) and a hemisphere's pitch about a point 0.2 m off its centre are kept.
constexpr double kNegligibleLever = 1e-2;

// The memory of several bodies reaches this times their waves' delay T_L (interaction_delay.hpp).
// Two hemispheres 38 m apart (T_L = 75.9 s) by the automatic choice's RAO criterion over their
// whole table: a memory of 1.03 T_L (step 0.04 rad/s) misses by 1.5 %, one of 1.65 T_L (step
// 0.025 rad/s) is within 0.76 % (docs/timedomain.md).
constexpr double kInteractionMargin = 1.1;

std::vector<bool> negligible_rotations(const Eigen::MatrixXd& peak_damping, const std::vector<Eigen::MatrixXd>& added_mass, double rho) {
  const auto modes = static_cast<int>(peak_damping.rows());
  std::vector<bool> negligible(static_cast<std::size_t>(modes), false);
  for (int body = 0; body < modes / 6; ++body) {
    double translation_damping = 0.0, translation_mass = 0.0;
    for (int t = 6 * body; t < 6 * body + 3; ++t) {
      translation_damping = std::max(translation_damping, peak_damping(t, t));
      for (const auto& a : added_mass) translation_mass = std::max(translation_mass, std::abs(a(t, t)));
    }
    if (!(translation_damping > 0.0) || !(translation_mass > 0.0) || !(rho > 0.0)) continue;
    const double size = std::cbrt(translation_mass / rho);
    for (int r = 6 * body + 3; r < 6 * body + 6; ++r)
      negligible[static_cast<std::size_t>(r)] = std::sqrt(peak_damping(r, r) / translation_damping) < kNegligibleLever * size;
  }
  return negligible;
}

double fit_tail_exponent(const std::vector<double>& omega, const std::vector<double>& values, int points) {
  const std::size_t n = omega.size();
  const std::size_t first = n > static_cast<std::size_t>(points) ? n - points : 0;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  int count = 0;
  const double sign = values.back() > 0 ? 1.0 : -1.0;
  for (std::size_t k = first; k < n; ++k) {
    if (!(sign * values[k] > 0.0)) return 3.0;  // changes sign: no power law to fit
    const double x = std::log(omega[k]), y = std::log(sign * values[k]);
    sx += x, sy += y, sxx += x * x, sxy += x * y, ++count;
  }
  const double denominator = count * sxx - sx * sx;
  if (count < 2 || denominator <= 0.0) return 3.0;
  const double slope = (count * sxy - sx * sy) / denominator;
  return std::clamp(-slope, kLowestTailExponent, kHighestTailExponent);
}

// The continuation's shape below the table's first frequency w_1 (header): B_ij(w) / B_ij(w_1) =
// q_i(w) q_j(w) with q_i^2 = (k / c_g) k^(2 p_i) / (the same at w_1), the Haskind relation's
// B_ij ~ (k / c_g) int Re(X_i X_j*) dbeta with X_i ~ k^p_i as k -> 0. k from the dispersion relation
// (core/dispersion.hpp) and c_g = dw/dk = (w / 2k) (1 + 2kh / sinh 2kh) (Newman 1977, "Marine
// Hydrodynamics", ch. 6): k / c_g = 2 w^3 / g^2 in deep water, -> w / (g h) in shallow.
double low_frequency_factor(double w, double w_first, int order, double depth, double g) {
  const auto measure = [&](double x) {
    const double k = core::wave_number(x, depth, g), kh2 = 2.0 * k * depth;
    const double group = kh2 < 40.0 ? 1.0 + kh2 / std::sinh(kh2) : 1.0;  // c_g = (w / 2k) group
    return std::sqrt(2.0 * k * k / (x * group)) * std::pow(k, order);
  };
  return measure(w) / measure(w_first);
}

// The order p_i in k of the exciting force X_i as k -> 0 (header): 0 in heave, 1 in the others.
int excitation_order(int mode) { return mode % 6 == 2 ? 0 : 1; }

// The tail's shape (w_N / w)^n above w_N, zero where it has fallen below the cutoff (header).
double tail_shape(double w_top, double w, double exponent, double cutoff) {
  const double shape = std::pow(w_top / w, exponent);
  return shape >= cutoff ? shape : 0.0;
}

}  // namespace

std::string to_string(TailModel tail) { return tail == TailModel::Consistent ? "consistent" : "power_law"; }

TailModel tail_model_from_string(const std::string& text) {
  if (text == "consistent") return TailModel::Consistent;
  if (text == "power_law") return TailModel::PowerLaw;
  throw InputError("", 0, "radiation.tail", "'" + text + "' is not one of: consistent, power_law");
}

std::string to_string(InfiniteAddedMass source) {
  return source == InfiniteAddedMass::Table ? "table" : "ogilvie";
}

InfiniteAddedMass infinite_added_mass_from_string(const std::string& text) {
  if (text == "table") return InfiniteAddedMass::Table;
  if (text == "ogilvie") return InfiniteAddedMass::Ogilvie;
  throw InputError("", 0, "radiation.infinite_added_mass", "'" + text + "' is not one of: table, ogilvie");
}

void RetardationOptions::validate() const {
  require(memory_duration >= 0.0, "memory_duration", memory_duration, "must be >= 0 s (0 = automatic)");
  require(memory_tolerance > 0.0 && memory_tolerance < 1.0, "memory_tolerance", memory_tolerance,
          "must lie in (0, 1)");
  require(interaction_path >= 0.0 && std::isfinite(interaction_path), "interaction_path", interaction_path,
          "must be finite and >= 0 m (0 = one body)");
  require(tail_fit_points >= 2, "tail_fit_points", tail_fit_points, "must be >= 2");
  require(tail_cutoff > 0.0 && tail_cutoff < 1.0, "tail_cutoff", tail_cutoff, "must lie in (0, 1)");
  require(spike_tolerance > 0.0, "spike_tolerance", spike_tolerance, "must be > 0");
  require(short_table_tolerance > 0.0, "short_table_tolerance", short_table_tolerance, "must be > 0");
  require(kramers_kronig_tolerance > 0.0, "kramers_kronig_tolerance", kramers_kronig_tolerance, "must be > 0");
}

Eigen::VectorXd RetardationFunctions::at(double t) const {
  Eigen::VectorXd k = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(pairs.size()));
  if (t < 0.0 || t > memory_duration || pairs.empty()) return k;
  std::vector<double> weights;
  linear_filon_weights(omega, t, Oscillation::Cosine, weights);
  const Eigen::Map<const Eigen::VectorXd> w(weights.data(), static_cast<Eigen::Index>(weights.size()));
  return (2.0 / std::numbers::pi) * (damping.transpose() * w);
}

Eigen::MatrixXd RetardationFunctions::matrix_at(double t) const {
  Eigen::MatrixXd k = Eigen::MatrixXd::Zero(modes, modes);
  const Eigen::VectorXd values = at(t);
  for (std::size_t p = 0; p < pairs.size(); ++p) k(pairs[p].row, pairs[p].col) = values[static_cast<Eigen::Index>(p)];
  return k;
}

RetardationFunctions compute_retardation(const rao::HydroDatabase& table, const RetardationOptions& options,
                                         const std::string& source) {
  options.validate();
  const std::size_t n = table.omega.size();
  // Rigid bodies only: six modes per body (several bodies in WAMIT's numbering, coupled).
  const int modes = table.modes;
  if (modes < 6 || modes % 6 != 0)
    throw InputError(source, 0, "modes", "the stepper needs 6 rigid-body modes per body; the table has " +
                                             std::to_string(table.modes));
  if (n < 3) throw InputError(source, 0, "omega", "the table needs at least 3 frequencies to transform B(w); it has " + std::to_string(n));
  if (table.damping.size() != n || table.added_mass.size() != n)
    throw InputError(source, 0, "damping", "the table has no damping B(w) for its " + std::to_string(n) +
                                               " frequencies (radiation memory needs A(w) and B(w))");
  for (std::size_t k = 1; k < n; ++k)
    if (!(table.omega[k] > table.omega[k - 1]))
      throw InputError(source, 0, "omega", "frequencies must ascend; w[" + std::to_string(k) + "] = " +
                                               std::to_string(table.omega[k]) + " rad/s");

  RetardationFunctions result;
  result.modes = modes;
  std::vector<Eigen::MatrixXd> damping(n), added_mass(n);
  for (std::size_t k = 0; k < n; ++k) {
    damping[k] = table.damping[k].topLeftCorner(modes, modes);
    added_mass[k] = table.added_mass[k].topLeftCorner(modes, modes);
  }
  double largest = 0.0;
  for (const auto& b : damping) largest = std::max(largest, b.cwiseAbs().maxCoeff());
  if (!(largest > 0.0))
    throw InputError(source, 0, "damping", "the table's damping B(w) is zero at every frequency: no radiation memory can be built");

  const std::vector<bool> spikes = find_spikes(damping, table.omega, options.spike_tolerance, result.warnings);
  if (options.remove_spikes) {
    interpolate_over(damping, table.omega, spikes);
    interpolate_over(added_mass, table.omega, spikes);
  }

  // Pairs with damping; the grid 0, table, tail.
  // A coupling below kNegligibleCoupling of its diagonal, or any entry below kNegligibleDamping
  // of the largest, is numerical noise of the table (e.g. yaw of an axisymmetric body).
  Eigen::MatrixXd peak = Eigen::MatrixXd::Zero(modes, modes);
  for (const auto& b : damping) peak = peak.cwiseMax(b.cwiseAbs());
  for (int i = 0; i < modes; ++i)
    for (int j = 0; j < modes; ++j)
      if (peak(i, j) > kNegligibleCoupling * std::sqrt(peak(i, i) * peak(j, j)) && peak(i, j) > kNegligibleDamping * largest)
        result.pairs.push_back({i, j});
  // A coupling of a mode whose own damping is negligible is noise too: a semi-definite B with
  // B_jj = 0 has B_ij = 0 (the hemisphere's pitch about its centre radiates nothing, B_55 ~ 1e-9
  // of B_11, while its B_15 is 1e-3 of B_11: kept, it made the convolution's B indefinite, -0.34),
  // and so is a rotation whose damping is its translations' at a negligible lever arm (above).
  const std::vector<bool> negligible = negligible_rotations(peak, added_mass, table.rho);
  const auto active = [&](int i) {
    return !negligible[static_cast<std::size_t>(i)] &&
           std::any_of(result.pairs.begin(), result.pairs.end(), [i](ModePair p) { return p.row == i && p.col == i; });
  };
  std::erase_if(result.pairs, [&](ModePair p) { return !active(p.row) || !active(p.col); });
  const std::size_t pair_count = result.pairs.size();
  const double w_top = table.omega.back();
  // The power-law fit: the tail of TailModel::PowerLaw, and the first guess of the consistent one
  // (which fixes the memory duration below).
  const bool consistent = options.tail == TailModel::Consistent && table.added_mass_infinite.has_value();
  result.tail = consistent ? TailModel::Consistent : TailModel::PowerLaw;
  std::vector<double> tail_exponents(pair_count);
  double longest_tail = consistent ? std::pow(options.tail_cutoff, -1.0 / kLowestTailExponent) : 1.0;
  for (std::size_t p = 0; p < pair_count; ++p) {
    std::vector<double> values(n);
    for (std::size_t k = 0; k < n; ++k) values[k] = damping[k](result.pairs[p].row, result.pairs[p].col);
    tail_exponents[p] = fit_tail_exponent(table.omega, values, options.tail_fit_points);
    longest_tail = std::max(longest_tail, std::pow(options.tail_cutoff, -1.0 / tail_exponents[p]));
  }
  longest_tail = std::min(longest_tail, 50.0);
  result.table_added_mass = added_mass;
  result.table_damping = damping;
  result.table_omega_min = table.omega.front();
  result.table_omega_max = w_top;
  std::vector<double>& grid = result.omega;
  const double w_first = table.omega.front();
  if (w_first > 0.0) {
    grid.push_back(0.0);
    for (int q = 1; q < kLowFrequencySamples; ++q) grid.push_back(w_first * q / kLowFrequencySamples);
  }
  const std::size_t table_offset = grid.size();
  grid.insert(grid.end(), table.omega.begin(), table.omega.end());
  for (double w = w_top * kTailRatio; w < w_top * longest_tail * kTailRatio; w *= kTailRatio) grid.push_back(w);

  result.damping = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(grid.size()), static_cast<Eigen::Index>(pair_count));
  // Column p of B on the grid: 0 at w = 0, the Haskind continuation below w_1, the table,
  // B_ij(w_N) (w_N / w)^n above.
  for (std::size_t p = 0; p < pair_count; ++p) {
    const auto [i, j] = result.pairs[p];
    for (std::size_t k = 1; k < table_offset; ++k)
      result.damping(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(p)) =
          damping.front()(i, j) * low_frequency_factor(grid[k], w_first, excitation_order(i), table.depth, table.g) *
          low_frequency_factor(grid[k], w_first, excitation_order(j), table.depth, table.g);
  }
  const auto fill_column = [&](std::size_t p, double exponent) {
    const auto [i, j] = result.pairs[p];
    const double b_top = damping.back()(i, j);
    for (std::size_t k = table_offset; k < grid.size(); ++k)
      result.damping(static_cast<Eigen::Index>(k), static_cast<Eigen::Index>(p)) =
          k < table_offset + n ? damping[k - table_offset](i, j) : b_top * tail_shape(w_top, grid[k], exponent, options.tail_cutoff);
  };
  for (std::size_t p = 0; p < pair_count; ++p) fill_column(p, tail_exponents[p]);

  for (int i = 0; i < modes; ++i) {
    double peak = 0.0;
    for (const auto& b : damping) peak = std::max(peak, std::abs(b(i, i)));
    const bool active = std::any_of(result.pairs.begin(), result.pairs.end(), [i](ModePair p) { return p.row == i && p.col == i; });
    if (!active) continue;
    const double last = std::abs(damping.back()(i, i));
    if (peak > 0.0 && last > options.short_table_tolerance * peak) {
      std::ostringstream w;
      w << "the table ends at w = " << w_top << " rad/s where " << mode_name(i, i) << " is still "
        << 100.0 * last / peak << "% of its maximum (tolerance " << 100.0 * options.short_table_tolerance
        << "%): K(t) near t = 0 rests on the fitted tail";
      result.warnings.push_back(w.str());
    }
  }

  // Probe K out to the longest memory that the frequency step can resolve.
  double spacing = w_top;
  for (std::size_t k = 1; k < n; ++k) spacing = std::min(spacing, table.omega[k] - table.omega[k - 1]);
  const double probe = options.memory_duration > 0.0 ? options.memory_duration
                                                     : std::min(std::numbers::pi / spacing, kMaxProbeDuration);
  // 16 samples per period of the top tabulated frequency: K linear between samples is then
  // within ~1% of the K content at w_N (error (w dt)^2 / 8).
  result.sample_step = std::min(2.0 * std::numbers::pi / (16.0 * w_top), probe / kMinMemorySamples);
  const auto probe_count = static_cast<Eigen::Index>(std::ceil(probe / result.sample_step)) + 1;
  result.memory_duration = result.sample_step * static_cast<double>(probe_count - 1);
  Eigen::MatrixXd probe_samples(probe_count, static_cast<Eigen::Index>(pair_count));
  for (Eigen::Index k = 0; k < probe_count; ++k) probe_samples.row(k) = result.at(static_cast<double>(k) * result.sample_step).transpose();

  Eigen::Index kept = probe_count;
  if (options.memory_duration == 0.0) {
    std::vector<double> scale(modes, 0.0);
    for (std::size_t p = 0; p < pair_count; ++p)
      if (result.pairs[p].row == result.pairs[p].col)
        scale[result.pairs[p].row] = probe_samples.col(static_cast<Eigen::Index>(p)).cwiseAbs().maxCoeff();
    Eigen::Index last_active = 0;
    for (std::size_t p = 0; p < pair_count; ++p) {
      const double limit = options.memory_tolerance *
                           std::sqrt(scale[result.pairs[p].row] * scale[result.pairs[p].col]);
      for (Eigen::Index k = probe_count - 1; k > last_active; --k)
        if (std::abs(probe_samples(k, static_cast<Eigen::Index>(p))) > limit) {
          last_active = k;
          break;
        }
    }
    kept = std::min(probe_count, std::max<Eigen::Index>(kMinMemorySamples, last_active + last_active / 10 + 2));
    if (last_active >= probe_count - 2) {
      std::ostringstream w;
      w << "K(t) has not decayed to " << options.memory_tolerance << " of its peak within " << result.memory_duration
        << " s, the longest memory the table's frequency step " << spacing << " rad/s resolves: the memory is cut there";
      result.warnings.push_back(w.str());
    }
  }
  // Several bodies: the memory holds the waves between them, kInteractionMargin T_L, and the
  // table's step must resolve it (interaction_delay.hpp).
  result.interaction_delay = interaction_delay(options.interaction_path, table.omega, table.depth, table.g);
  if (result.interaction_delay > 0.0) {
    const double wanted = kInteractionMargin * result.interaction_delay;
    const auto wanted_count = static_cast<Eigen::Index>(std::ceil(wanted / result.sample_step)) + 1;
    if (options.memory_duration == 0.0) kept = std::min(probe_count, std::max(kept, wanted_count));
    const double resolved = std::numbers::pi / spacing, memory = result.sample_step * static_cast<double>(kept - 1);
    if (memory < wanted * (1.0 - 1e-9)) {
      std::ostringstream w;
      w << "the waves between the bodies (path " << options.interaction_path << " m) arrive up to " << result.interaction_delay
        << " s after a motion (at the group velocity of the table's w = " << w_top << " rad/s): the memory should reach "
        << kInteractionMargin << " times that, " << wanted << " s, ";
      if (options.memory_duration == 0.0)
        w << "beyond the " << resolved << " s that the table's frequency step " << spacing
          << " rad/s resolves (pi / dw): the coupled K(t) is aliased or cut there; a table with a step of at most "
          << std::numbers::pi / wanted << " rad/s holds it";
      else
        w << "not the " << memory << " s of radiation.memory_duration";
      result.warnings.push_back(w.str());
    }
  }
  result.samples = probe_samples.topRows(kept);
  result.memory_duration = result.sample_step * static_cast<double>(kept - 1);

  std::vector<double> times(static_cast<std::size_t>(kept));
  for (Eigen::Index k = 0; k < kept; ++k) times[static_cast<std::size_t>(k)] = static_cast<double>(k) * result.sample_step;
  std::vector<double> weights;
  const std::size_t upper = n / 2;  // Ogilvie's estimate: the mean over the upper half of the table
  if (consistent) {
    // The estimate below is linear in B on the grid: mean_k [A_ij(w_k)] + sum_g G_g B_ij(v_g), with
    // G_g = sum_m c_m (2/pi) F_mg, F the Filon cosine weights of K(t_m) and c_m the mean over k of
    // the sine weights of (1/w_k) int K sin(w_k t) dt.
    Eigen::VectorXd c = Eigen::VectorXd::Zero(kept);
    for (std::size_t k = upper; k < n; ++k) {
      linear_filon_weights(times, table.omega[k], Oscillation::Sine, weights);
      c += Eigen::Map<const Eigen::VectorXd>(weights.data(), kept) / (table.omega[k] * static_cast<double>(n - upper));
    }
    Eigen::VectorXd g = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(grid.size()));
    for (Eigen::Index m = 0; m < kept; ++m) {
      linear_filon_weights(grid, times[static_cast<std::size_t>(m)], Oscillation::Cosine, weights);
      g += (2.0 / std::numbers::pi) * c[m] * Eigen::Map<const Eigen::VectorXd>(weights.data(), static_cast<Eigen::Index>(grid.size()));
    }
    Eigen::VectorXd alpha = Eigen::VectorXd::Zero(modes);
    for (const auto& a : added_mass) alpha = alpha.cwiseMax(a.diagonal().cwiseAbs());
    const Eigen::MatrixXd& row = *table.added_mass_infinite;
    for (std::size_t p = 0; p < pair_count; ++p) {
      const auto [i, j] = result.pairs[p];
      double mean_added_mass = 0.0;
      for (std::size_t k = upper; k < n; ++k) mean_added_mass += added_mass[k](i, j) / static_cast<double>(n - upper);
      // The miss of Ogilvie's estimate against the row with exponent x: increasing in x. (The
      // row's entry is read outside: a lambda may not name a structured binding before C++20's
      // P1091, which clang implements from version 16 only.)
      const double row_ij = row(i, j);
      const auto miss = [&](double x) {
        fill_column(p, x);
        return mean_added_mass + g.dot(result.damping.col(static_cast<Eigen::Index>(p))) - row_ij;
      };
      double low = kLowestTailExponent, high = kHighestTailExponent;
      const double miss_low = miss(low), miss_high = miss(high);
      const double fitted = tail_exponents[p];
      double exponent = fitted;  // no exponent in the range meets the row: the fitted power law stays
      if ((miss_low < 0.0) != (miss_high < 0.0)) {
        for (int b = 0; b < kBisections; ++b) {
          const double middle = 0.5 * (low + high);
          ((miss(middle) < 0.0) == (miss_low < 0.0) ? low : high) = middle;
        }
        exponent = 0.5 * (low + high);
      }
      tail_exponents[p] = exponent;
      const double left = std::abs(miss(exponent)), scale = std::sqrt(alpha[i] * alpha[j]);
      if (left > kTailConsistencyTolerance * scale) {
        std::ostringstream w;
        w << "no tail B_" << i + 1 << j + 1 << "(w_N) (w_N/w)^n with n in [" << kLowestTailExponent << ", " << kHighestTailExponent
          << "] makes Ogilvie's A_inf reproduce the table's w = inf row: the fitted n = " << exponent << " kept, missing it by "
          << 100.0 * left / scale << "% of sqrt(max|A_" << i + 1 << i + 1 << "| max|A_" << j + 1 << j + 1 << "|) (tolerance "
          << 100.0 * kTailConsistencyTolerance << "%)";
        result.warnings.push_back(w.str());
      }
    }
    for (Eigen::Index m = 0; m < kept; ++m) result.samples.row(m) = result.at(times[static_cast<std::size_t>(m)]).transpose();
  }
  result.tail_exponent = tail_exponents;

  // Ogilvie (1964): A_inf = A(w) + (1/w) int_0^T K(t) sin(wt) dt, at every table frequency.
  std::vector<Eigen::MatrixXd> sine_part(n, Eigen::MatrixXd::Zero(modes, modes));
  for (std::size_t k = 0; k < n; ++k) {
    linear_filon_weights(times, table.omega[k], Oscillation::Sine, weights);
    const Eigen::Map<const Eigen::VectorXd> w(weights.data(), kept);
    const Eigen::VectorXd integral = result.samples.transpose() * w;
    for (std::size_t p = 0; p < pair_count; ++p)
      sine_part[k](result.pairs[p].row, result.pairs[p].col) = integral[static_cast<Eigen::Index>(p)] / table.omega[k];
  }
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(modes, modes), sum2 = sum;
  for (std::size_t k = upper; k < n; ++k) {
    const Eigen::MatrixXd estimate = added_mass[k] + sine_part[k];
    sum += estimate;
    sum2 += estimate.cwiseProduct(estimate);
  }
  const double count = static_cast<double>(n - upper);
  result.added_mass_infinite_ogilvie = sum / count;
  result.added_mass_infinite_spread =
      (sum2 / count - result.added_mass_infinite_ogilvie.cwiseProduct(result.added_mass_infinite_ogilvie)).cwiseMax(0.0).cwiseSqrt();

  if (options.infinite_added_mass == InfiniteAddedMass::Table && table.added_mass_infinite) {
    result.added_mass_infinite = table.added_mass_infinite->topLeftCorner(modes, modes);
  } else {
    if (options.infinite_added_mass == InfiniteAddedMass::Table)
      result.warnings.push_back("the table has no infinite-frequency added mass: Ogilvie's estimate is used");
    result.added_mass_infinite = result.added_mass_infinite_ogilvie;
    result.added_mass_infinite_source = InfiniteAddedMass::Ogilvie;
  }

  // Kramers-Kronig: A rebuilt from B through K against the table's A.
  // Only frequencies whose period fits in the memory can be rebuilt; below them the error is
  // reported separately (a long, slow K tail, typical of finite depth, was cut).
  const double resolved = 2.0 * std::numbers::pi / result.memory_duration;
  result.kramers_kronig_error = Eigen::VectorXd::Zero(modes);
  for (int i = 0; i < modes; ++i) {
    double scale = 0.0, worst = 0.0, worst_omega = 0.0, worst_below = 0.0, worst_below_omega = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      scale = std::max(scale, std::abs(added_mass[k](i, i)));
      const double error = std::abs(added_mass[k](i, i) - (result.added_mass_infinite(i, i) - sine_part[k](i, i)));
      if (table.omega[k] < resolved) {
        if (error > worst_below) worst_below = error, worst_below_omega = table.omega[k];
      } else if (error > worst) {
        worst = error, worst_omega = table.omega[k];
      }
    }
    if (scale == 0.0) continue;
    if (worst_below > options.kramers_kronig_tolerance * scale) {
      std::ostringstream w;
      w << "below w = " << resolved << " rad/s (period longer than the " << result.memory_duration
        << " s memory) A_" << i + 1 << i + 1 << " is not rebuilt from B: error " << 100.0 * worst_below / scale
        << "% of max|A_" << i + 1 << i + 1 << "| at w = " << worst_below_omega
        << " rad/s; lengthen radiation.memory_duration if the motion has energy there";
      result.warnings.push_back(w.str());
    }
    result.kramers_kronig_error[i] = worst / scale;
    if (worst / scale > options.kramers_kronig_tolerance) {
      std::ostringstream w;
      w << "Kramers-Kronig check: A_" << i + 1 << i + 1 << " rebuilt from B differs from the table by "
        << 100.0 * worst / scale << "% of max|A_" << i + 1 << i + 1 << "| at w = " << worst_omega
        << " rad/s (tolerance " << 100.0 * options.kramers_kronig_tolerance
        << "%): A and B are inconsistent, the table is too short or coarse, or the memory is cut too soon";
      result.warnings.push_back(w.str());
    }
  }
  return result;
}

}  // namespace hydrobem::timedomain
