// Validation against Hulme (1982), the floating hemisphere in deep water: heave and surge added
// mass and damping over Ka in [0.1, 5], and the exact limits. Reference data:
// tests/data/analytic/hulme1982_hemisphere.csv (normalised by rho (2/3) pi a^3 and
// rho omega (2/3) pi a^3).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "meshes/generators.hpp"
#include "panel/far_field.hpp"
#include "panel/frequency_sweep.hpp"

#include <Eigen/Eigenvalues>

namespace hydrobem::panel {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kRadius = 1.0;
constexpr double kRho = 1000.0;
constexpr double kG = 9.81;
// The target: RMS deviation of the normalised A and B from Hulme's table over
// Ka in [0.1, 5], at most 2000 panels on the full body (best published constant-panel result:
// about 5e-4 at 1720 panels).
constexpr double kRmsTolerance = 1e-3;
constexpr std::size_t kFullBodyPanels = 1800;

// Two entries of the transcribed table break its own smoothness (a jump of ~0.01 where the
// neighbours differ from a smooth curve by < 0.001) and disagree with two WAMIT runs
// (CHECK_wamit_vs_hulme.txt): surge A at Ka = 0.7 (0.6682; the curve gives ~0.658) and surge B
// at Ka = 3.4 (0.1826; the curve gives ~0.190). They are probable transcription errors: the RMS
// leaves them out, and TranscriptionSuspectsAreOutliersOfTheTableItself checks that they are.
struct Suspect {
  const char* mode;
  double ka;
  bool added_mass;  // else damping
};
constexpr Suspect kSuspects[] = {{"surge", 0.7, true}, {"surge", 3.4, false}};

bool is_suspect(const std::string& mode, double ka, bool added_mass) {
  for (const auto& s : kSuspects) {
    if (mode == s.mode && std::abs(ka - s.ka) < 1e-9 && added_mass == s.added_mass) return true;
  }
  return false;
}

struct HulmeRow {
  std::string mode;
  double ka, a_bar, b_bar;
};

std::vector<HulmeRow> read_hulme() {
  std::ifstream in(std::string(HYDROBEM_TEST_DATA) + "/analytic/hulme1982_hemisphere.csv");
  std::vector<HulmeRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#' || line.rfind("mode", 0) == 0) continue;
    std::stringstream fields(line);
    HulmeRow row;
    std::string ka, a, b;
    std::getline(fields, row.mode, ',');
    std::getline(fields, ka, ',');
    std::getline(fields, a, ',');
    std::getline(fields, b, ',');
    if (ka == "inf") continue;
    row.ka = std::stod(ka);
    row.a_bar = std::stod(a);
    row.b_bar = std::stod(b);
    if (row.ka >= 0.1 - 1e-12 && row.ka <= 5.0 + 1e-12) rows.push_back(row);
  }
  return rows;
}

class HulmeHemisphere : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    meshes::HemisphereOptions hemisphere;
    hemisphere.radius = kRadius;
    hemisphere.panels = kFullBodyPanels;
    hemisphere.half = true;  // y >= 0, solved with the y = 0 symmetry plane
    const meshes::Mesh half = meshes::generate_hemisphere(hemisphere);
    full_panels_ = 2 * half.count(meshes::PanelKind::Body);
    SolverOptions options;
    options.rho = kRho;
    options.g = kG;
    options_ = options;
    surface_ = new BoundarySurface(build_boundary_surface(half, options));
    rows_ = read_hulme();
    SweepRequest request;
    for (const auto& row : rows_) {
      const double omega = std::sqrt(row.ka * kG / kRadius);
      if (std::find(ka_.begin(), ka_.end(), row.ka) == ka_.end()) {
        ka_.push_back(row.ka);
        request.omega.push_back(omega);
      }
    }
    request.headings_deg = {0.0};
    sweep_ = new SweepResult(solve_sweep(*surface_, request, options));
  }
  static void TearDownTestSuite() {
    delete surface_;
    delete sweep_;
  }
  static const FrequencyResult& at(double ka) {
    const auto it = std::find(ka_.begin(), ka_.end(), ka);
    return sweep_->solved.at(static_cast<std::size_t>(it - ka_.begin()));
  }

  // The checks share one sweep (CTest runs every TEST in its own process, so one TEST_F holds them).
  void check_against_hulme();
  void check_limits();
  void check_haskind_and_energy();
  void check_symmetry_and_definiteness();

  static inline std::size_t full_panels_ = 0;
  static inline BoundarySurface* surface_ = nullptr;
  static inline SolverOptions options_;
  static inline SweepResult* sweep_ = nullptr;
  static inline std::vector<HulmeRow> rows_;
  static inline std::vector<double> ka_;
};

constexpr double kVolume = 2.0 / 3.0 * kPi * kRadius * kRadius * kRadius;

void HulmeHemisphere::check_against_hulme() {
  ASSERT_TRUE(sweep_->failed.empty());
  ASSERT_LE(full_panels_, 2000u);
  double sum_sq = 0.0;
  int count = 0;
  for (const auto& row : rows_) {
    const FrequencyResult& r = at(row.ka);
    const int i = row.mode == "heave" ? 2 : 0;
    const double a_bar = r.added_mass(i, i) / (kRho * kVolume);
    const double b_bar = r.damping(i, i) / (kRho * r.omega * kVolume);
    if (!is_suspect(row.mode, row.ka, true)) {
      sum_sq += (a_bar - row.a_bar) * (a_bar - row.a_bar);
      ++count;
      EXPECT_NEAR(a_bar, row.a_bar, 5 * kRmsTolerance) << row.mode << " Ka " << row.ka;
    }
    if (!is_suspect(row.mode, row.ka, false)) {
      sum_sq += (b_bar - row.b_bar) * (b_bar - row.b_bar);
      ++count;
      EXPECT_NEAR(b_bar, row.b_bar, 5 * kRmsTolerance) << row.mode << " Ka " << row.ka;
    }
  }
  const double rms = std::sqrt(sum_sq / count);
  RecordProperty("rms_deviation", std::to_string(rms));
  EXPECT_LT(rms, kRmsTolerance) << full_panels_ << " panels, " << count << " values";
}

TEST(HulmeTable, TranscriptionSuspectsAreOutliersOfTheTableItself) {
  const std::vector<HulmeRow> rows_ = read_hulme();
  // Each suspect lies > 6e-3 off the cubic through its two neighbours on each side (in Hulme's own
  // table), while every other surge entry lies within 3e-3 of theirs.
  std::vector<HulmeRow> surge;
  for (const auto& row : rows_) {
    if (row.mode == "surge") surge.push_back(row);
  }
  for (std::size_t k = 2; k + 2 < surge.size(); ++k) {
    for (bool added_mass : {true, false}) {
      auto value = [&](std::size_t i) { return added_mass ? surge[i].a_bar : surge[i].b_bar; };
      // Lagrange cubic through k-2, k-1, k+1, k+2, evaluated at Ka_k.
      const std::size_t idx[4] = {k - 2, k - 1, k + 1, k + 2};
      double interpolated = 0.0;
      for (int a = 0; a < 4; ++a) {
        double weight = 1.0;
        for (int b = 0; b < 4; ++b) {
          if (a != b) weight *= (surge[k].ka - surge[idx[b]].ka) / (surge[idx[a]].ka - surge[idx[b]].ka);
        }
        interpolated += weight * value(idx[a]);
      }
      const double jump = std::abs(value(k) - interpolated);
      if (is_suspect("surge", surge[k].ka, added_mass)) {
        EXPECT_GT(jump, 6e-3) << "Ka " << surge[k].ka;
      } else if (!is_suspect("surge", surge[k - 1].ka, added_mass) &&
                 !is_suspect("surge", surge[k + 1].ka, added_mass) &&
                 !is_suspect("surge", surge[k - 2].ka, added_mass) &&
                 !is_suspect("surge", surge[k + 2].ka, added_mass)) {
        EXPECT_LT(jump, 3e-3) << "Ka " << surge[k].ka << (added_mass ? " A" : " B");
      }
    }
  }
}

void HulmeHemisphere::check_limits() {
  // Surge A -> 1/2 as K -> 0 and heave A -> 1/2 as K -> inf (tests/data/analytic/README.md);
  // at this panel count the discretisation error is a few 1e-3.
  constexpr double kLimitTolerance = 3e-3;
  EXPECT_NEAR((*sweep_->added_mass_zero)(0, 0) / (kRho * kVolume), 0.5, kLimitTolerance);
  EXPECT_NEAR((*sweep_->added_mass_infinite)(2, 2) / (kRho * kVolume), 0.5, kLimitTolerance);
  // Symmetry of the body: sway equals surge.
  EXPECT_NEAR((*sweep_->added_mass_zero)(1, 1), (*sweep_->added_mass_zero)(0, 0),
              1e-9 * (*sweep_->added_mass_zero)(0, 0));
}

void HulmeHemisphere::check_haskind_and_energy() {
  // Haskind excitation equals the diffraction excitation, and the damping equals the radiated
  // energy flux, within 1% (issue 4) wherever the quantity is not negligible and the mesh
  // resolves the wave well (K a <= 2.5: at least 35 panels per wavelength here; at K a = 3-5 the
  // pressure-integrated values drift 1.5-5% from the far-field ones, which stay closer to Hulme).
  for (double ka : ka_) {
    if (ka > 2.5) continue;
    const FrequencyResult& r = at(ka);
    const Eigen::VectorXd far_field = far_field_damping(*surface_, r, options_);
    for (int i : {0, 2}) {
      const double x = std::abs(r.excitation(i, 0));
      EXPECT_NEAR(std::abs(r.haskind(i, 0)), x, 0.01 * x) << "mode " << i + 1 << " Ka " << ka;
      const double b = r.damping(i, i);
      if (b > 0.02 * kRho * r.omega * kVolume) {
        EXPECT_NEAR(far_field[i], b, 0.01 * b) << "mode " << i + 1 << " Ka " << ka;
      }
    }
  }
}

void HulmeHemisphere::check_symmetry_and_definiteness() {
  // Collocation with constant panels makes A and B symmetric only to the discretisation error
  // (A_ij = A_ji is Green's theorem, which the discrete scheme satisfies approximately; WAMIT's
  // own files show 1e-6 here and 3% for A15/A51 of the FPSO). The largest asymmetry is in
  // couplings that vanish for the exact body (surge-heave: this mesh is not exactly symmetric
  // about x = 0); measured: <= 1.3e-5 (A) and <= 2.2e-5 (B, at K a = 5) of the largest entry.
  constexpr double kSymmetryTolerance = 3e-5;
  for (double ka : ka_) {
    const FrequencyResult& r = at(ka);
    const double scale = r.added_mass.cwiseAbs().maxCoeff();
    EXPECT_LT((r.added_mass - r.added_mass.transpose()).cwiseAbs().maxCoeff(), kSymmetryTolerance * scale);
    const double bscale = r.damping.cwiseAbs().maxCoeff();
    EXPECT_LT((r.damping - r.damping.transpose()).cwiseAbs().maxCoeff(), kSymmetryTolerance * bscale);
    const Eigen::Matrix<double, 6, 6> sym = 0.5 * (r.damping + r.damping.transpose());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eig(sym);
    EXPECT_GT(eig.eigenvalues().minCoeff(), -1e-6 * bscale) << "Ka " << ka;
  }
}

TEST_F(HulmeHemisphere, MatchesHulmeTheLimitsAndTheHaskindEnergyAndSymmetryIdentities) {
  {
    SCOPED_TRACE("heave and surge A, B against Hulme: RMS within 1e-3");
    check_against_hulme();
  }
  {
    SCOPED_TRACE("surge A(0) and heave A(inf) equal 1/2");
    check_limits();
  }
  {
    SCOPED_TRACE("Haskind excitation and far-field energy flux within 1%");
    check_haskind_and_energy();
  }
  {
    SCOPED_TRACE("A, B symmetric; B positive semi-definite");
    check_symmetry_and_definiteness();
  }
}

}  // namespace
}  // namespace hydrobem::panel
