// Our WAMIT .out as WEC-Sim's BEMIO and BEMRosetta read it: tests/rao/read_like_bemio_wamit.py
// re-implements readWAMIT.m's parsing, tests/rao/read_like_bemrosetta_wamit.py BEMRosetta's
// Wamit::Load_out. Read by them, our .out of WAMIT's hemisphere tables (the numeric files of
// tests/data/wamit/01_hemisphere_R1_deep_quarter) must give the arrays WAMIT's own sphere.out
// gives, and our .out of a database with every table must give that database's WAMIT values.
#include "rao/wamit_out_writer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <string>

#include "core/error.hpp"
#include "python_reader.hpp"
#include "rao/rigid_body_mass.hpp"
#include "rao/wamit_reader.hpp"
#include "rao/wamit_scaling.hpp"

namespace hydrobem::rao {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// Our .out prints 7 significant digits, as WAMIT's .out and numeric files do: values read from
// a 7-digit file and printed again agree to the last digit's rounding.
constexpr double kPrintedRelative = 1e-6;
// WAMIT's .out prints C(i,j) with 5 significant digits (3.1286, 0.13579E-02); .hst with 7.
constexpr double kHydrostaticsRelative = 5e-5;
// WAMIT's .out prints phases as whole degrees: re/im rebuilt by BEMIO are off by up to 0.5 deg.
constexpr double kWholeDegreeRadians = 0.5 * std::numbers::pi / 180.0;
// WAMIT's .out prints drift with 6 digits and whole-degree phases (179 for a force of sign -1);
// ours carries the .8/.9 Re column: cos(1 deg) - 1 = 1.5e-4 of the value.
constexpr double kDriftRelative = 2e-4;

const fs::path kData = fs::path(HYDROBEM_TEST_DATA);
const fs::path kScripts = kData.parent_path() / "rao";

json run_reader(const char* script, const fs::path& out_file) {
  const std::string text = test_python::run(kScripts / script, out_file.string());
  EXPECT_FALSE(text.empty()) << script << " printed nothing for " << out_file;
  return json::parse(text);
}

json read_like_bemio(const fs::path& out_file) {
  return run_reader("read_like_bemio_wamit.py", out_file);
}

json read_like_bemrosetta(const fs::path& out_file) {
  return run_reader("read_like_bemrosetta_wamit.py", out_file);
}

void expect_near_relative(double got, double want, double relative, double floor,
                          const std::string& what) {
  EXPECT_NEAR(got, want, relative * std::abs(want) + floor) << what;
}

// Largest |value| of a nested JSON array (the scale for an absolute floor).
double largest(const json& array) {
  if (array.is_null()) return 0.0;
  if (!array.is_array()) return std::abs(array.get<double>());
  double m = 0.0;
  for (const auto& item : array) m = std::max(m, largest(item));
  return m;
}

// Element-wise comparison of two nested JSON arrays of the same shape.
void expect_same_arrays(const json& got, const json& want, double relative, double floor,
                        const std::string& what) {
  ASSERT_EQ(got.is_array(), want.is_array()) << what;
  ASSERT_EQ(got.is_null(), want.is_null()) << what << " (an entry left out in one file only)";
  if (got.is_null()) return;
  if (!got.is_array()) {
    expect_near_relative(got.get<double>(), want.get<double>(), relative, floor, what);
    return;
  }
  ASSERT_EQ(got.size(), want.size()) << what;
  for (std::size_t i = 0; i < got.size(); ++i) {
    expect_same_arrays(got[i], want[i], relative, floor, what + "[" + std::to_string(i) + "]");
  }
}

WamitOutInfo sphere_info() {
  WamitOutInfo info;
  info.geometry_file = "sphere.gdf";
  info.geometry_title = "hemisphere R = 1, quarter mesh";
  info.run_title = "WAMIT's tables of 01_hemisphere_R1_deep_quarter, rewritten by hydrobem";
  info.body_panels = 400;
  info.run_date = "13-Dec-2026  --  12:00:00";
  // Warning lines below the title, as solve writes them: the readers must skip them.
  info.warnings = {"implausible damping, mode 3 (heave), at 1 of the 10 frequencies checked",
                   "omega = 2.000000 rad/s failed: singular matrix"};
  return info;
}

TEST(WamitOutWriter, HemisphereOutReadsInBemioAsWamitsOwnOutDoes) {
  if (!test_python::available("json")) GTEST_SKIP() << "no " << test_python::kPython;
  const fs::path folder = kData / "wamit/01_hemisphere_R1_deep_quarter";
  const HydroDatabase db = read_wamit_tables(folder / "sphere", {1025.0, 9.80665, 1.0});
  const fs::path ours = fs::temp_directory_path() / "hydrobem_wamit_out_sphere.out";
  write_wamit_out(db, ours, sphere_info());

  const json theirs_all = read_like_bemio(folder / "sphere.out");
  const json ours_all = read_like_bemio(ours);
  const json& theirs = theirs_all["diffraction"];
  const json& mine = ours_all["diffraction"];
  ASSERT_FALSE(theirs.contains("error")) << theirs["error"];
  ASSERT_FALSE(mine.contains("error")) << mine["error"];

  EXPECT_EQ(mine["body"], theirs["body"]);
  EXPECT_EQ(mine["g"], theirs["g"]);
  EXPECT_EQ(mine["h"], theirs["h"]);  // "inf"
  EXPECT_EQ(mine["Nb"], theirs["Nb"]);
  EXPECT_EQ(mine["cg"], theirs["cg"]);
  EXPECT_EQ(mine["Nf"], theirs["Nf"]);
  EXPECT_EQ(mine["Nh"], theirs["Nh"]);
  EXPECT_EQ(mine["theta"], theirs["theta"]);
  expect_same_arrays(mine["T"], theirs["T"], kPrintedRelative, 0.0, "T");
  expect_same_arrays(mine["Vo"], theirs["Vo"], kPrintedRelative, 0.0, "Vo");
  expect_same_arrays(mine["cb"], theirs["cb"], kPrintedRelative, 0.0, "cb");
  expect_same_arrays(mine["Khs"], theirs["Khs"], kHydrostaticsRelative,
                     kHydrostaticsRelative * largest(theirs["Khs"]), "Khs");
  // A and B: the same 7-digit numbers, and the same pairs left out as zero by symmetry.
  expect_same_arrays(mine["A"], theirs["A"], kPrintedRelative, 0.0, "A");
  expect_same_arrays(mine["B"], theirs["B"], kPrintedRelative, 0.0, "B");
  expect_same_arrays(mine["Ainf"], theirs["Ainf"], kPrintedRelative, 0.0, "Ainf");
  // Excitation: the same moduli; re/im differ by WAMIT's whole-degree phases only.
  expect_same_arrays(mine["ex_ma"], theirs["ex_ma"], kPrintedRelative, 0.0, "ex_ma");
  const double x_floor = kWholeDegreeRadians * largest(theirs["ex_ma"]);
  expect_same_arrays(mine["ex_re"], theirs["ex_re"], kWholeDegreeRadians, x_floor, "ex_re");
  expect_same_arrays(mine["ex_im"], theirs["ex_im"], kWholeDegreeRadians, x_floor, "ex_im");
  // Mean drift: momentum (.8) and pressure integration (.9); WAMIT's control surface (.7) has no
  // table in the database and is not written.
  for (const char* key : {"md_mc", "md_pi"}) {
    ASSERT_TRUE(mine.contains(key)) << key;
    expect_same_arrays(mine[key], theirs[key], kDriftRelative,
                       kDriftRelative * largest(theirs[key]), key);
  }
  EXPECT_FALSE(mine.contains("md_cs"));
  fs::remove(ours);
}

TEST(WamitOutWriter, HemisphereOutReadsInBemRosettaAsWamitsOwnOutDoes) {
  if (!test_python::available("json")) GTEST_SKIP() << "no " << test_python::kPython;
  const fs::path folder = kData / "wamit/01_hemisphere_R1_deep_quarter";
  const HydroDatabase db = read_wamit_tables(folder / "sphere", {1025.0, 9.80665, 1.0});
  const fs::path ours = fs::temp_directory_path() / "hydrobem_wamit_out_sphere_bemrosetta.out";
  write_wamit_out(db, ours, sphere_info());
  const json theirs = read_like_bemrosetta(folder / "sphere.out");
  const json mine = read_like_bemrosetta(ours);
  fs::remove(ours);

  for (const char* key : {"name", "g", "len", "h", "c0", "Nf", "Nh", "head"}) {
    EXPECT_EQ(mine[key], theirs[key]) << key;
  }
  for (const char* key : {"Vo", "cg", "cb", "A", "B", "Ainf"}) {
    expect_same_arrays(mine[key], theirs[key], kPrintedRelative, 0.0, key);
  }
  EXPECT_TRUE(mine["A0"].is_null() && theirs["A0"].is_null());  // sphere.1 has no PER = -1 row
  expect_same_arrays(mine["C"], theirs["C"], kHydrostaticsRelative,
                     kHydrostaticsRelative * largest(theirs["C"]), "C");
  const double x_floor = kWholeDegreeRadians * largest(theirs["ex"]);
  expect_same_arrays(mine["ex"], theirs["ex"], kWholeDegreeRadians, x_floor, "ex");
  for (const char* key : {"md8", "md9"}) {
    expect_same_arrays(mine[key], theirs[key], kDriftRelative,
                       kDriftRelative * largest(theirs[key]), key);
  }
}

// A database with every table the .out holds, in finite depth, two headings (one not a whole
// degree) and ULEN = 2, with values that differ per entry so a mix-up of indices shows.
HydroDatabase full_database() {
  HydroDatabase db;
  db.name = "barge";
  db.rho = 1025.0;
  db.g = 9.81;
  db.depth = 30.0;
  db.length_scale = 2.0;
  db.omega = {0.4, 0.8, 1.3};
  db.heading_deg = {0.0, 247.5};
  const auto value = [](double k, double i, double j) {
    return (1.0 + k) * (1.0 + 0.37 * i - 0.11 * j) * std::pow(10.0, 0.5 * (i + j) - 2.0);
  };
  const auto complex_value = [&](double k, double h, double i) {
    return std::polar(value(k, i, h), 0.3 + 1.1 * i - 0.7 * h + 0.2 * k);
  };
  const auto matrix = [&](double k) {
    Eigen::MatrixXd m(6, 6);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) m(i, j) = value(k, i, j);
    }
    return m;
  };
  const auto heading_table = [&](double k, double shift) {
    Eigen::MatrixXcd x(6, 2);
    for (int i = 0; i < 6; ++i) {
      for (int h = 0; h < 2; ++h) x(i, h) = complex_value(k + shift, h, i);
    }
    return x;
  };
  for (std::size_t k = 0; k < db.omega.size(); ++k) {
    const double kk = static_cast<double>(k);
    db.added_mass.push_back(matrix(kk));
    db.damping.push_back(0.5 * matrix(kk + 0.3));
    db.excitation.push_back(heading_table(kk, 0.0));
    db.haskind.push_back(heading_table(kk, 0.1));
    db.rao.push_back(heading_table(kk, 0.7));
    Eigen::MatrixXd far = heading_table(kk, 1.5).real();
    far.middleRows(2, 3).setZero();
    db.mean_drift_far_field.push_back(far);
    db.mean_drift_near_field.push_back(-heading_table(kk, 2.5).real());
  }
  db.added_mass_zero = matrix(7.0);
  db.added_mass_infinite = matrix(9.0);
  db.restoring = matrix(3.0);
  db.displaced_volumes = Eigen::Vector3d(1000.0, 1000.5, 999.5);
  db.center_of_buoyancy = Eigen::Vector3d(0.5, 0.0, -1.25);
  db.center_of_gravity = Eigen::Vector3d(0.5, 0.0, 2.0);
  // Floating at its displacement (BEMRosetta takes rho VOLX as the mass), radii 4, 12, 12.5 m.
  db.mass = rigid_body_mass_matrix(db.rho * 1000.0, *db.center_of_gravity,
                                   Eigen::Matrix3d(Eigen::Vector3d(4.0, 12.0, 12.5).asDiagonal()));
  return db;
}

TEST(WamitOutWriter, EveryTableReadsInBemioAsItsWamitNonDimensionalValues) {
  if (!test_python::available("json")) GTEST_SKIP() << "no " << test_python::kPython;
  const HydroDatabase db = full_database();
  const WamitScaling s{db.rho, db.g, db.length_scale};
  WamitOutInfo info;
  info.geometry_file = "barge.GDF";
  info.body_origin = Eigen::Vector3d(0.0, 0.0, -1.5);
  const fs::path file = fs::temp_directory_path() / "hydrobem_wamit_out_full.out";
  write_wamit_out(db, file, info);
  const json all = read_like_bemio(file);
  fs::remove(file);

  const json& diffraction = all["diffraction"];
  ASSERT_FALSE(diffraction.contains("error")) << diffraction["error"];
  EXPECT_EQ(diffraction["body"], json::array({"barge"}));
  EXPECT_EQ(diffraction["h"], "30.0");  // the water depth, m
  EXPECT_EQ(diffraction["cg"], json::array({json::array({0.0, 0.0, -1.5})}));
  EXPECT_NEAR(diffraction["Vo"][0].get<double>(), 1000.0, kPrintedRelative * 1000.0);
  for (int i = 0; i < 3; ++i) {
    // BEMIO's centre of buoyancy is the printed one plus XBODY.
    expect_near_relative(diffraction["cb"][0][i].get<double>(),
                         (*db.center_of_buoyancy)(i) + info.body_origin(i), kPrintedRelative, 1e-12,
                         "cb");
  }
  // The upper triangle WAMIT prints: C(3,3..5), C(4,4..6), C(5,5..6).
  const std::pair<int, int> printed[] = {{2, 2}, {2, 3}, {2, 4}, {3, 3},
                                         {3, 4}, {3, 5}, {4, 4}, {4, 5}};
  for (const auto& [i, j] : printed) {
    expect_near_relative(diffraction["Khs"][i][j].get<double>(),
                         (*db.restoring)(i, j) / restoring_factor(s, i, j), kPrintedRelative, 0.0,
                         "Khs");
  }
  ASSERT_EQ(diffraction["Nf"], db.omega.size());
  ASSERT_EQ(diffraction["theta"], json::array({0.0, 247.5}));
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t j = 0; j < 6; ++j) {
      const auto ei = static_cast<Eigen::Index>(i), ej = static_cast<Eigen::Index>(j);
      expect_near_relative(diffraction["Ainf"][i][j].get<double>(),
                           (*db.added_mass_infinite)(ei, ej) / added_mass_factor(s, i, j),
                           kPrintedRelative, 0.0, "Ainf");
      for (std::size_t k = 0; k < db.omega.size(); ++k) {
        expect_near_relative(diffraction["A"][k][i][j].get<double>(),
                             db.added_mass[k](ei, ej) / added_mass_factor(s, i, j),
                             kPrintedRelative, 0.0, "A");
        expect_near_relative(diffraction["B"][k][i][j].get<double>(),
                             db.damping[k](ei, ej) / damping_factor(s, db.omega[k], i, j),
                             kPrintedRelative, 0.0, "B");
      }
    }
  }
  // Excitation (diffraction and Haskind sections) and RAOs, each per frequency, heading, mode;
  // re/im rebuilt by BEMIO from |X| and our 4-decimal phase.
  const std::pair<const char*, const std::vector<Eigen::MatrixXcd>*> sections[] = {
      {"diffraction", &db.excitation}, {"haskind", &db.haskind}, {"rao", &db.rao}};
  for (const auto& [mode, table] : sections) {
    const json& read = all[mode];
    ASSERT_FALSE(read.contains("error")) << mode << ": " << read["error"];
    for (std::size_t k = 0; k < db.omega.size(); ++k) {
      for (std::size_t h = 0; h < 2; ++h) {
        for (std::size_t i = 0; i < 6; ++i) {
          const double factor =
              std::string(mode) == "rao" ? motion_factor(s, i) : excitation_factor(s, i);
          const std::complex<double> want =
              (*table)[k](static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(h)) / factor;
          const double floor = kPrintedRelative * std::abs(want);
          expect_near_relative(read["ex_re"][k][h][i].get<double>(), want.real(), 0.0, floor,
                               std::string(mode) + " re");
          expect_near_relative(read["ex_im"][k][h][i].get<double>(), want.imag(), 0.0, floor,
                               std::string(mode) + " im");
        }
      }
    }
  }
  // Mean drift with its sign: far field (modes 1, 2, 6) and near field (all modes).
  for (std::size_t k = 0; k < db.omega.size(); ++k) {
    for (std::size_t h = 0; h < 2; ++h) {
      for (std::size_t i = 0; i < 6; ++i) {
        const auto ei = static_cast<Eigen::Index>(i), eh = static_cast<Eigen::Index>(h);
        expect_near_relative(diffraction["md_mc"][k][h][i].get<double>(),
                             db.mean_drift_far_field[k](ei, eh) / mean_drift_factor(s, i),
                             kPrintedRelative, 0.0, "md_mc");
        expect_near_relative(diffraction["md_pi"][k][h][i].get<double>(),
                             db.mean_drift_near_field[k](ei, eh) / mean_drift_factor(s, i),
                             kPrintedRelative, 0.0, "md_pi");
      }
    }
  }
}

TEST(WamitOutWriter, EveryTableReadsInBemRosettaAsItsWamitNonDimensionalValues) {
  if (!test_python::available("json")) GTEST_SKIP() << "no " << test_python::kPython;
  const HydroDatabase db = full_database();
  const WamitScaling s{db.rho, db.g, db.length_scale};
  const fs::path file = fs::temp_directory_path() / "hydrobem_wamit_out_full_bemrosetta.out";
  write_wamit_out(db, file, WamitOutInfo{});
  const json read = read_like_bemrosetta(file);
  fs::remove(file);

  EXPECT_EQ(read["name"], "body");
  EXPECT_EQ(read["h"], db.depth);
  EXPECT_EQ(read["rho"], db.rho);
  EXPECT_EQ(read["len"], db.length_scale);
  EXPECT_EQ(read["head"], json::array({0.0, 247.5}));
  // The mass matrix BEMRosetta rebuilds from the radii of gyration, rho VOLX and the COG.
  for (Eigen::Index i = 0; i < 6; ++i) {
    for (Eigen::Index j = 0; j < 6; ++j) {
      expect_near_relative(read["M"][i][j].get<double>(), (*db.mass)(i, j), 2 * kPrintedRelative,
                           2 * kPrintedRelative * (*db.mass)(5, 5), "M");
    }
  }
  for (std::size_t i = 0; i < 6; ++i) {
    for (std::size_t j = 0; j < 6; ++j) {
      const auto ei = static_cast<Eigen::Index>(i), ej = static_cast<Eigen::Index>(j);
      expect_near_relative(read["A0"][i][j].get<double>(),
                           (*db.added_mass_zero)(ei, ej) / added_mass_factor(s, i, j),
                           kPrintedRelative, 0.0, "A0");
      for (std::size_t k = 0; k < db.omega.size(); ++k) {
        expect_near_relative(read["B"][k][i][j].get<double>(),
                             db.damping[k](ei, ej) / damping_factor(s, db.omega[k], i, j),
                             kPrintedRelative, 0.0, "B");
      }
    }
  }
  for (std::size_t k = 0; k < db.omega.size(); ++k) {
    EXPECT_NEAR(read["w"][k].get<double>(), db.omega[k], kPrintedRelative * db.omega[k]);
    for (std::size_t h = 0; h < 2; ++h) {
      for (std::size_t i = 0; i < 6; ++i) {
        const auto ei = static_cast<Eigen::Index>(i), eh = static_cast<Eigen::Index>(h);
        const std::complex<double> x = db.excitation[k](ei, eh) / excitation_factor(s, i);
        const std::complex<double> r = db.rao[k](ei, eh) / motion_factor(s, i);
        EXPECT_NEAR(read["ex"][k][h][i][0].get<double>(), x.real(), kPrintedRelative * std::abs(x));
        EXPECT_NEAR(read["ex"][k][h][i][1].get<double>(), x.imag(), kPrintedRelative * std::abs(x));
        EXPECT_NEAR(read["rao"][k][h][i][0].get<double>(), r.real(),
                    kPrintedRelative * std::abs(r));
        EXPECT_NEAR(read["rao"][k][h][i][1].get<double>(), r.imag(),
                    kPrintedRelative * std::abs(r));
        expect_near_relative(read["md8"][k][h][i].get<double>(),
                             db.mean_drift_far_field[k](ei, eh) / mean_drift_factor(s, i),
                             kPrintedRelative, 0.0, "md8");
        expect_near_relative(read["md9"][k][h][i].get<double>(),
                             db.mean_drift_near_field[k](ei, eh) / mean_drift_factor(s, i),
                             kPrintedRelative, 0.0, "md9");
      }
    }
  }
}

TEST(WamitOutWriter, FiniteDepthWavenumberSolvesTheDispersionRelation) {
  const HydroDatabase db = full_database();
  const fs::path file = fs::temp_directory_path() / "hydrobem_wamit_out_wavenumber.out";
  write_wamit_out(db, file, WamitOutInfo{});
  std::ifstream in(file);
  std::string line;
  std::size_t k = 0;
  while (std::getline(in, line)) {
    const auto at = line.find("Wavenumber (kL) =");
    if (line.find("Wave period (sec)") == std::string::npos || at == std::string::npos) continue;
    const double kl = std::stod(line.substr(at + 17));
    const double wavenumber = kl / db.length_scale;
    // omega^2 = g k tanh(k h), to the 7 printed digits.
    EXPECT_NEAR(db.g * wavenumber * std::tanh(wavenumber * db.depth) / std::pow(db.omega[k], 2),
                1.0, 2e-6);
    ++k;
  }
  EXPECT_EQ(k, db.omega.size());
  fs::remove(file);
}

TEST(WamitOutWriter, GeometryFileThatIsNotAGdfNameIsRejectedNamingTheField) {
  WamitOutInfo info;
  info.geometry_file = "meshes/body.gdf";
  try {
    info.validate();
    FAIL() << "a path with '/' was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("geometry_file"), std::string::npos) << e.what();
  }
  info.geometry_file = "body.stl";
  EXPECT_THROW(info.validate(), InputError);
}

TEST(WamitOutWriter, TitleHoldingAReaderKeywordIsLeftOutSoNoReaderMisreadsIt) {
  WamitOutInfo info;
  info.geometry_title = "Wigley hull, N=1000";     // BEMRosetta reads any "N=" line as a body
  info.run_title = "Wave period (sec) = 3 study";  // BEMIO starts a period at "Wave period"
  const fs::path file = fs::temp_directory_path() / "hydrobem_wamit_out_titles.out";
  write_wamit_out(full_database(), file, info);
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().find("N=1000"), std::string::npos);
  EXPECT_EQ(text.str().find("3 study"), std::string::npos);
  EXPECT_NE(text.str().find("(title left out"), std::string::npos);
  fs::remove(file);
}

}  // namespace
}  // namespace hydrobem::rao
