#include "panel/frequency_solver.hpp"

#include <unistd.h>

#include <array>
#include <cmath>
#include <complex>
#include <optional>
#include <sstream>

#include "core/error.hpp"
#include "panel/incident_wave.hpp"
#include "panel/symmetry_group.hpp"

namespace hydrobem::panel {
namespace {

using Complex = std::complex<double>;
using Vec3 = Eigen::Vector3d;
constexpr double kPi = 3.14159265358979323846;
constexpr Complex kI(0.0, 1.0);

// The modes of each symmetry class.
std::vector<std::vector<int>> modes_by_class(const SymmetryGroup& group, int modes) {
  std::vector<std::vector<int>> out(static_cast<std::size_t>(group.size()));
  for (int mode = 0; mode < modes; ++mode) {
    out[static_cast<std::size_t>(group.mode_class(mode))].push_back(mode);
  }
  return out;
}

// The generalised normals of each class's modes (columns): the right-hand sides of the
// radiation problems are -S times these.
std::vector<Eigen::MatrixXd> class_normals(const BoundarySurface& s,
                                           const std::vector<std::vector<int>>& class_modes) {
  std::vector<Eigen::MatrixXd> out;
  for (const std::vector<int>& modes : class_modes) {
    Eigen::MatrixXd normals(s.mode_normal.rows(), static_cast<Eigen::Index>(modes.size()));
    for (std::size_t k = 0; k < modes.size(); ++k) {
      normals.col(static_cast<Eigen::Index>(k)) = s.mode_normal.col(modes[k]);
    }
    out.push_back(std::move(normals));
  }
  return out;
}

// sum_p f(p) n_i(p) a(p) over the stored body panels.
Complex integrate_with_normal(const BoundarySurface& s, const Eigen::VectorXcd& f, int mode) {
  Complex sum{0.0, 0.0};
  for (std::size_t p = 0; p < s.body.count(); ++p) {
    sum += f[static_cast<Eigen::Index>(p)] * s.mode_normal(static_cast<Eigen::Index>(p), mode) *
           s.body.area[p];
  }
  return sum;
}

// The class-c part of the incident wave on the boundary: its potential at every collocation point
// (body, then lid: the right-hand side of the diffraction problem), and on each body panel the
// integrals int phi_I n_j dS and int dphi_I/dn dS by the panel's 2 x 2 Gauss rule, so that the
// Froude-Krylov force and the Haskind integral see the incident wave's variation over a panel
// (the diffraction solution itself is constant per panel).
struct IncidentParts {
  Eigen::VectorXcd potential;        // n: phi_I at the collocation points
  Eigen::VectorXcd potential_area;   // nb: int_panel phi_I dS
  Eigen::VectorXcd normal_velocity;  // nb: int_panel dphi_I/dn dS
};

constexpr int kIncidentRule = 2;

IncidentParts incident_parts(const BoundarySurface& s, const SymmetryGroup& group,
                             const IncidentWave& wave, int cls, Eigen::Index n_unknowns) {
  IncidentParts out;
  const Eigen::Index nb = static_cast<Eigen::Index>(s.body.count());
  out.potential.resize(n_unknowns);
  out.potential_area.resize(nb);
  out.normal_velocity.resize(nb);
  for (Eigen::Index row = 0; row < n_unknowns; ++row) {
    const bool lid = row >= nb;
    const Vec3& x = lid ? s.lid.centroid[static_cast<std::size_t>(row - nb)]
                        : s.body.centroid[static_cast<std::size_t>(row)];
    std::array<Complex, 4> phi{}, phi_area{}, dphi_dn{};
    for (int m = 0; m < group.size(); ++m) {
      phi[static_cast<std::size_t>(m)] = wave.potential(group.reflect(x, m));
      if (lid) continue;
      const auto p = static_cast<std::size_t>(row);
      const Eigen::Vector3cd nm = group.reflect(s.body.normal[p], m).cast<Complex>();
      const QuadraturePoint* points = s.body.points(p, kIncidentRule);
      for (int q = 0; q < kIncidentRule * kIncidentRule; ++q) {
        const Vec3 xq = group.reflect(points[q].point, m);
        phi_area[static_cast<std::size_t>(m)] += points[q].weight * wave.potential(xq);
        // (Eigen's dot conjugates its left operand: keep the real normal on the left.)
        dphi_dn[static_cast<std::size_t>(m)] += points[q].weight * nm.dot(wave.gradient(xq));
      }
    }
    out.potential[row] = group.project(phi, cls);
    if (!lid) {
      out.potential_area[row] = group.project(phi_area, cls);
      out.normal_velocity[row] = group.project(dphi_dn, cls);
    }
  }
  return out;
}

// The start of class c's GMRES from a solved frequency: its radiation potentials of the class's
// modes and its class-c diffraction potentials on the body, zero on the lid; null when
// `previous` does not fit (other headings).
std::optional<Eigen::MatrixXcd> initial_guess(const FrequencyResult* previous,
                                              const std::vector<int>& modes, int cls,
                                              Eigen::Index n, Eigen::Index nb, Eigen::Index nh) {
  if (previous == nullptr || previous->radiation_potential.rows() != nb ||
      previous->diffraction_potential.size() <= static_cast<std::size_t>(cls) ||
      previous->diffraction_potential[static_cast<std::size_t>(cls)].cols() != nh) {
    return std::nullopt;
  }
  const auto nm = static_cast<Eigen::Index>(modes.size());
  Eigen::MatrixXcd guess = Eigen::MatrixXcd::Zero(n, nm + nh);
  for (Eigen::Index k = 0; k < nm; ++k) {
    guess.col(k).head(nb) = previous->radiation_potential.col(modes[static_cast<std::size_t>(k)]);
  }
  guess.block(0, nm, nb, nh) = previous->diffraction_potential[static_cast<std::size_t>(cls)];
  return guess;
}

}  // namespace

double memory_limit_bytes(const SolverOptions& options) {
  if (options.memory_limit_bytes > 0.0) return options.memory_limit_bytes;
  return 0.8 * static_cast<double>(::sysconf(_SC_PHYS_PAGES)) *
         static_cast<double>(::sysconf(_SC_PAGE_SIZE));
}

void check_memory(const BoundarySurface& surface, const SolverOptions& options) {
  // Compressed operators store O(N log N) entries (0.8 GB for both classes of 13 416 unknowns,
  // bench/RESULTS.md): the dense matrices' estimate below does not apply to them.
  if (uses_compressed_operators(options, static_cast<long>(surface.unknowns()))) return;
  const SymmetryGroup group(surface.symmetry);  // empty when the surface was built unfolded
  const double needed = influence_memory_bytes(surface, group);
  const double limit = memory_limit_bytes(options);
  if (needed > limit) {
    std::ostringstream message;
    message.precision(3);
    message << surface.body.count() << " body and " << surface.lid.count()
            << " lid panels need " << needed / 1073741824.0 << " GiB per frequency, more than the "
            << limit / 1073741824.0
            << " GiB available: use the mesh's symmetry planes or a coarser mesh";
    throw InputError("", 0, "mesh", message.str());
  }
}

FrequencyResult solve_frequency(const BoundarySurface& surface, double omega,
                                const std::vector<double>& headings_deg,
                                const SolverOptions& options, const FrequencyResult* previous,
                                const RankineInfluences* rankine) {
  HYDROBEM_VERIFY(omega > 0.0, "omega = " << omega);
  const SymmetryGroup group(surface.symmetry);
  GreenFunctionChoice green;
  green.kind = GreenFunctionChoice::Kind::Wave;
  green.K = omega * omega / options.g;
  green.depth = options.depth;
  green.quadrature_tolerance = options.quadrature_tolerance;
  const auto class_modes = modes_by_class(group, surface.modes());
  // The radiation right-hand sides -S n_j come out of the assembly; S itself is never stored.
  ClassSystemSolver systems(surface, group, green, class_normals(surface, class_modes), options,
                            rankine);

  const Eigen::Index nb = static_cast<Eigen::Index>(surface.body.count());
  const Eigen::Index n = static_cast<Eigen::Index>(surface.unknowns());
  const Eigen::Index nh = static_cast<Eigen::Index>(headings_deg.size());
  const double images = group.size();
  std::vector<IncidentWave> waves;
  for (double beta : headings_deg) waves.push_back(IncidentWave::make(omega, beta, options.depth, options.g));

  const int modes = surface.modes();
  FrequencyResult result;
  result.omega = omega;
  result.added_mass.setZero(modes, modes);
  result.damping.setZero(modes, modes);
  result.excitation.setZero(modes, nh);
  result.froude_krylov.setZero(modes, nh);
  result.haskind.setZero(modes, nh);
  result.radiation_potential.setZero(nb, modes);
  result.diffraction_potential.resize(static_cast<std::size_t>(group.size()));
  for (int c = 0; c < group.size(); ++c) {
    const std::vector<int>& modes = class_modes[static_cast<std::size_t>(c)];
    const Eigen::Index nm = static_cast<Eigen::Index>(modes.size());
    Eigen::MatrixXcd rhs(n, nm + nh);
    rhs.leftCols(nm) = -systems.source_product(c);
    std::vector<IncidentParts> incident(static_cast<std::size_t>(nh));
#pragma omp parallel for schedule(dynamic, 1)
    for (Eigen::Index h = 0; h < nh; ++h) {
      incident[static_cast<std::size_t>(h)] =
          incident_parts(surface, group, waves[static_cast<std::size_t>(h)], c, n);
    }
    for (Eigen::Index h = 0; h < nh; ++h) {
      rhs.col(nm + h) = 4.0 * kPi * incident[static_cast<std::size_t>(h)].potential;
    }
    const std::optional<Eigen::MatrixXcd> guess = initial_guess(previous, modes, c, n, nb, nh);
    const Eigen::MatrixXcd solution = systems.solve(c, rhs, guess ? &*guess : nullptr);

    for (Eigen::Index k = 0; k < nm; ++k) {
      const Eigen::VectorXcd phi_j = solution.col(k).head(nb);
      const int j = modes[static_cast<std::size_t>(k)];
      result.radiation_potential.col(j) = phi_j;
      for (int i : modes) {
        const Complex value = -options.rho * images * integrate_with_normal(surface, phi_j, i);
        result.added_mass(i, modes[static_cast<std::size_t>(k)]) = value.real();
        result.damping(i, modes[static_cast<std::size_t>(k)]) = -omega * value.imag();
      }
    }
    result.diffraction_potential[static_cast<std::size_t>(c)] = solution.block(0, nm, nb, nh);
    const Eigen::ArrayXd area = Eigen::Map<const Eigen::ArrayXd>(surface.body.area.data(), nb);
    for (Eigen::Index h = 0; h < nh; ++h) {
      const IncidentParts& inc = incident[static_cast<std::size_t>(h)];
      // Scattered potential phi_S = phi_D - phi_I at the collocation points (constant per panel).
      const Eigen::VectorXcd phi_s = solution.col(nm + h).head(nb) - inc.potential.head(nb);
      const Complex factor = kI * omega * options.rho * images;
      for (Eigen::Index k = 0; k < nm; ++k) {
        const int i = modes[static_cast<std::size_t>(k)];
        const Eigen::ArrayXd n_i = surface.mode_normal.col(i).array();
        result.froude_krylov(i, h) = factor * (inc.potential_area.array() * n_i).sum();
        result.excitation(i, h) =
            result.froude_krylov(i, h) + factor * (phi_s.array() * n_i * area).sum();
        const Eigen::VectorXcd phi_rad = solution.col(k).head(nb);
        result.haskind(i, h) = result.froude_krylov(i, h) -
                               factor * (phi_rad.array() * inc.normal_velocity.array()).sum();
      }
    }
  }
  result.scattering = result.excitation - result.froude_krylov;
  result.solver = systems.report();
  return result;
}

Eigen::MatrixXd limit_added_mass(const BoundarySurface& surface, GreenFunctionChoice::Kind limit,
                          const SolverOptions& options) {
  HYDROBEM_VERIFY(limit != GreenFunctionChoice::Kind::Wave, "not a limit");
  const SymmetryGroup group(surface.symmetry);
  GreenFunctionChoice green;
  green.kind = limit;
  green.depth = options.depth;  // finite depth: the sea-bed images (green/finite_depth_limits.hpp)
  const auto class_modes = modes_by_class(group, surface.modes());
  ClassSystemSolver systems(surface, group, green, class_normals(surface, class_modes), options);
  Eigen::MatrixXd added_mass = Eigen::MatrixXd::Zero(surface.modes(), surface.modes());
  for (int c = 0; c < group.size(); ++c) {
    const std::vector<int>& modes = class_modes[static_cast<std::size_t>(c)];
    const Eigen::MatrixXcd rhs = -systems.source_product(c);
    const Eigen::MatrixXcd solution = systems.solve(c, rhs);
    for (std::size_t k = 0; k < modes.size(); ++k) {
      for (int i : modes) {
        added_mass(i, modes[k]) =
            (-options.rho * group.size() *
             integrate_with_normal(surface, solution.col(static_cast<Eigen::Index>(k)), i))
                .real();
      }
    }
  }
  return added_mass;
}

}  // namespace hydrobem::panel
