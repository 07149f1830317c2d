// Bodies placed by XBODY on the WAMIT route (run/run_from_wamit.hpp): a .gdf in body
// coordinates whose waterline lies at z = c, with its interior free-surface (lid) panels for
// IRR = 1, put in place by XBODY(3) = -c, gives the run of the same body meshed at z = 0, with
// moments and rotations about the body origin; a heading XBODY(4) and a horizontal offset give
// the unmoved body's tables in body axes, the excitation phase-shifted to the global origin; a
// placement that makes no sense is refused before anything is solved.
#include <array>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run/run_from_wamit.hpp"
#include "run/run_pipeline.hpp"
#include "meshes/gdf_io.hpp"
#include "meshes/generators.hpp"
#include "meshes/lid.hpp"
#include "meshes/mesh_operations.hpp"
#include "tests/apps/cli_runner.hpp"

namespace hydrobem::test {
namespace {

namespace fs = std::filesystem;

// The two runs solve the same panels, moved by c and back: they agree to rounding, far inside
// this (relative to the largest entry of each table).
constexpr double kSameRun = 1e-7;

struct Case {
  double hbot = -1.0;                 // HBOT: <= 0 deep water
  std::vector<double> per{1.0, 2.0};  // omega (rad/s, IPERIN = 2); -1 and 0: the limits
  std::vector<double> headings{0.0};
  std::array<double, 4> xbody{};
  int irr = 0;
  double vcg = 0.0;  // VCG (m, body coordinates) of the default .frc
  std::string frc;   // the .frc text; empty: IALTFRC = 1, VCG, radii 0.4
};

// Writes gdf, pot, cfg and frc of `c` as `folder/name.*` and returns the .pot.
fs::path write_case(const fs::path& folder, const std::string& name, const meshes::Mesh& mesh,
                    const Case& c) {
  fs::create_directories(folder);
  meshes::write_gdf(mesh, (folder / (name + ".gdf")).string());
  std::ofstream pot(folder / (name + ".pot"));
  pot << name << " (placed body test)\n"
      << c.hbot << "  HBOT\n1 1  IRAD IDIFF\n"
      << c.per.size() << "  NPER\n";
  for (double v : c.per) pot << v << " ";
  pot << "\n" << c.headings.size() << "  NBETA\n";
  for (double b : c.headings) pot << b << " ";
  pot.precision(17);
  pot << "\n1  NBODY\n"
      << name << ".gdf\n"
      << c.xbody[0] << " " << c.xbody[1] << " " << c.xbody[2] << " " << c.xbody[3]
      << "  XBODY\n1 1 1 1 1 1  IMODE\n";
  std::ofstream cfg(folder / (name + ".cfg"));
  cfg << "IRR=" << c.irr << "\nIPERIN=2\nILOG=1\nNUMHDR=0\n";
  std::ofstream frc(folder / (name + ".frc"));
  if (c.frc.empty()) {
    frc << name << ".frc\n1 0 1 1 0 0 0 0 0  IOPTN\n"
        << c.vcg << "  VCG\n0.4 0 0\n0 0.4 0\n0 0 0.4\n0\n0\n";
  } else {
    frc << c.frc;
  }
  return folder / (name + ".pot");
}

run::RunResult solve(const fs::path& pot) {
  return run::run_case(run::run_spec_from_wamit(pot, pot.parent_path() / "out"));
}

// WAMIT's 400-panel hemisphere (quarter mesh) with a quarter lid of 0.2 m squares in z = 0.
meshes::Mesh lidded_hemisphere() {
  meshes::LidOptions lid;
  lid.panel_size = 0.2;
  return meshes::add_lid(
      meshes::read_gdf(test_data("wamit/01_hemisphere_R1_deep_quarter/sphere.GDF").string()), lid);
}

meshes::Mesh raised(const meshes::Mesh& mesh, double c) {
  meshes::TransformOptions up;
  up.translation = Eigen::Vector3d(0.0, 0.0, c);
  return meshes::transform(mesh, up);  // kinds kept; the file has no kinds anyway
}

double scale(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }
double scale(const Eigen::MatrixXcd& m) { return m.cwiseAbs().maxCoeff(); }

TEST(PlacedBody, LidPanelsOfAGdfWithItsWaterlineAtZcAreRecognisedAfterXbodyPlacesIt) {
  // Floating hemisphere R = 1 in 3 m of water; its .gdf holds the lid (IRR = 1) and, in the
  // second run, lies with its waterline at z = c = 0.7, placed by XBODY(3) = -c.
  const double c = 0.7;
  const auto folder = scratch_folder();
  Case k;
  k.hbot = 3.0;
  k.per = {-1.0, 0.0, 1.0, 2.5};
  k.irr = 1;
  const meshes::Mesh mesh = lidded_hemisphere();
  const run::RunResult level = solve(write_case(folder / "level", "sphere", mesh, k));
  k.xbody = {0.0, 0.0, -c, 0.0};
  k.vcg = c;  // the same centre of gravity, in body coordinates
  const run::RunResult placed = solve(write_case(folder / "placed", "sphere", raised(mesh, c), k));

  EXPECT_EQ(placed.body_panels, 400u);
  EXPECT_EQ(placed.lid_panels, level.lid_panels);
  EXPECT_EQ(placed.lid_panels, 4 * mesh.count(meshes::PanelKind::Lid));
  EXPECT_TRUE(placed.warnings.empty() || placed.warnings.front().find("cut") == std::string::npos);
  const rao::HydroDatabase& a = level.database;
  const rao::HydroDatabase& b = placed.database;
  ASSERT_EQ(a.frequency_count(), 2u);
  ASSERT_EQ(b.frequency_count(), 2u);
  ASSERT_TRUE(a.added_mass_zero && a.added_mass_infinite && b.added_mass_zero &&
              b.added_mass_infinite);

  // Moments and rotations about the body origin O' = (0, 0, -c): a pitch about O' moves the
  // global origin forward by c theta, and a moment about O' is M + c F_x, so
  //   A'15 = A15 + c A11,  A'55 = A55 + c (A15 + A51) + c^2 A11,  X'5 = X5 + c X1;
  // translations are the same.
  const auto check_matrix = [&](const Eigen::MatrixXd& g, const Eigen::MatrixXd& p,
                                const std::string& what) {
    const double tol = kSameRun * scale(g);
    for (int i : {0, 1, 2}) {
      for (int j : {0, 1, 2}) EXPECT_NEAR(p(i, j), g(i, j), tol) << what << " " << i + 1 << j + 1;
    }
    EXPECT_NEAR(p(0, 4), g(0, 4) + c * g(0, 0), tol) << what << " 15";
    EXPECT_NEAR(p(4, 0), g(4, 0) + c * g(0, 0), tol) << what << " 51";
    EXPECT_NEAR(p(4, 4), g(4, 4) + c * (g(0, 4) + g(4, 0)) + c * c * g(0, 0), tol) << what << " 55";
    EXPECT_NEAR(p(1, 3), g(1, 3) - c * g(1, 1), tol) << what << " 24";  // roll: -c sway
  };
  check_matrix(*a.added_mass_zero, *b.added_mass_zero, "A(0)");
  check_matrix(*a.added_mass_infinite, *b.added_mass_infinite, "A(inf)");
  for (std::size_t f = 0; f < 2; ++f) {
    check_matrix(a.added_mass[f], b.added_mass[f], "A");
    check_matrix(a.damping[f], b.damping[f], "B");
    const Eigen::MatrixXcd& xa = a.excitation[f];
    const Eigen::MatrixXcd& xb = b.excitation[f];
    const double tol = kSameRun * scale(xa);
    for (int i : {0, 1, 2}) EXPECT_LE(std::abs(xb(i, 0) - xa(i, 0)), tol) << "X" << i + 1;
    EXPECT_LE(std::abs(xb(4, 0) - (xa(4, 0) + c * xa(0, 0))), tol) << "X5";
  }
  // Hydrostatics about O': the same waterplane; the COB and COG c higher in body coordinates;
  // with m = rho V their terms of C55, rho g V zB - m g zG, move together.
  EXPECT_NEAR(placed.hydrostatics.front().volume, level.hydrostatics.front().volume,
              1e-12 * level.hydrostatics.front().volume);
  EXPECT_NEAR(placed.hydrostatics.front().center_of_buoyancy.z(),
              level.hydrostatics.front().center_of_buoyancy.z() + c, 1e-12);
  const double c33 = (*a.restoring)(2, 2);
  EXPECT_NEAR((*b.restoring)(2, 2), c33, 1e-12 * c33);
  EXPECT_NEAR((*b.restoring)(4, 4), (*a.restoring)(4, 4), 1e-12 * c33);
}

// A box barge 4 x 1.5 x 0.5 m (full mesh), deep water.
meshes::Mesh barge() {
  meshes::BargeOptions box;
  box.length = 4.0;
  box.beam = 1.5;
  box.draft = 0.5;
  box.panels = 240;
  return meshes::generate_barge(box);
}

TEST(PlacedBody, HeadingAndOffsetGiveTheUnmovedBodysTablesInBodyAxesWithTheGlobalPhase) {
  const auto folder = scratch_folder();
  Case k;
  k.headings = {20.0};
  const run::RunResult base = solve(write_case(folder / "base", "barge", barge(), k));
  // Turned by 90 deg with the waves turned too: the body meets the same wave.
  k.xbody = {0.0, 0.0, 0.0, 90.0};
  k.headings = {110.0};
  const run::RunResult turned = solve(write_case(folder / "turned", "barge", barge(), k));
  // Moved to (3, -2) as well: the excitation phase is the incident wave's at the body origin
  // relative to the global origin, exp(-i K (x0 cos beta + y0 sin beta)) (DESIGN.md), K = w^2/g.
  k.xbody = {3.0, -2.0, 0.0, 90.0};
  const run::RunResult moved = solve(write_case(folder / "moved", "barge", barge(), k));

  const rao::HydroDatabase& a = base.database;
  for (const rao::HydroDatabase* b : {&turned.database, &moved.database}) {
    ASSERT_EQ(b->frequency_count(), a.frequency_count());
    const bool offset = b == &moved.database;
    for (std::size_t f = 0; f < a.frequency_count(); ++f) {
      EXPECT_LE(scale(Eigen::MatrixXd(b->added_mass[f] - a.added_mass[f])),
                kSameRun * scale(a.added_mass[f]));
      EXPECT_LE(scale(Eigen::MatrixXd(b->damping[f] - a.damping[f])),
                kSameRun * scale(a.damping[f]));
      const double k_wave = a.omega[f] * a.omega[f] / a.g;
      const double beta = 110.0 * std::numbers::pi / 180.0;
      const std::complex<double> shift =
          offset ? std::exp(std::complex<double>(
                       0.0, -k_wave * (3.0 * std::cos(beta) - 2.0 * std::sin(beta))))
                 : 1.0;
      const Eigen::MatrixXcd expected = a.excitation[f] * shift;
      EXPECT_LE(scale(Eigen::MatrixXcd(b->excitation[f] - expected)),
                kSameRun * scale(a.excitation[f]))
          << (offset ? "moved" : "turned") << " at omega " << a.omega[f];
    }
    EXPECT_LE(scale(Eigen::MatrixXd(*b->restoring - *a.restoring)), 1e-9 * scale(*a.restoring));
  }
}

// `hydrobem solve` on a placement that makes no sense: exit 1, the reason, no table written.
void expect_refused(const fs::path& pot, const std::string& reason) {
  const auto out = pot.parent_path() / "out";
  const CommandResult r = run_hydrobem(
      "solve --quiet \"" + pot.string() + "\" -o \"" + out.string() + "\"", pot.parent_path());
  EXPECT_EQ(r.exit_code, 1) << r.err;
  EXPECT_NE(r.err.find("XBODY(1-4)"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find(reason), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out / "sphere.1"));
}

TEST(PlacedBody, APlacementThatMakesNoSenseIsRefusedWithItsReason) {
  const double c = 0.7;
  const auto folder = scratch_folder();
  const meshes::Mesh shifted = raised(lidded_hemisphere(), c);
  Case k;
  k.irr = 1;
  // XBODY(3) forgotten: the hull stands 0.7 m out of the water.
  expect_refused(write_case(folder / "high", "sphere", shifted, k), "reach above the free surface");
  // Sunk 0.3 m too deep: the lid of IRR = 1 is no longer in the free surface.
  k.xbody = {0.0, 0.0, -c - 0.3, 0.0};
  expect_refused(write_case(folder / "deep", "sphere", shifted, k), "lid");
  // Right place, but a stated mass twice rho V (the .frc's IALTFRC = 2 mass matrix).
  k.xbody = {0.0, 0.0, -c, 0.0};
  const double m = 2.0 * 1025.0 * 2.07293;
  std::ostringstream frc;
  frc << "sphere.frc\n1 0 1 1 0 0 0 0 0  IOPTN\n1025  RHO\n0 0 0  XCG\n1  IMASS\n";
  for (int i = 0; i < 6; ++i) {
    for (int j = 0; j < 6; ++j) frc << (i == j ? (i < 3 ? m : 0.4 * 0.4 * m) : 0.0) << " ";
    frc << "\n";
  }
  frc << "0  IDAMP\n0  ISTIF\n0\n0\n";
  k.frc = frc.str();
  const fs::path heavy = write_case(folder / "heavy", "sphere", shifted, k);
  std::ofstream(heavy.parent_path() / "sphere.cfg") << "IRR=1\nIPERIN=2\nILOG=1\nIALTFRC=2\n";
  expect_refused(heavy, "not in equilibrium");
}

}  // namespace
}  // namespace hydrobem::test
