// NetCDF datasets in Capytaine's layout: a database written and read back gives identical
// numbers; the file carries Capytaine's names, dimension order, units and complex encoding
// (checked through the netCDF C API, as xarray and BEMIO see it); a real WAMIT table survives the
// trip; a file written the way Capytaine writes it is read; bad input is an InputError.
#include "rao/netcdf_dataset.hpp"
#include "tests/rao/table_expectations.hpp"

#include <gtest/gtest.h>
#include <netcdf.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "rao/wamit_reader.hpp"

namespace hydrobem::rao {
namespace {

namespace fs = std::filesystem;
const fs::path kData = fs::path(HYDROBEM_TEST_DATA) / "wamit";

// Headings go through radians (deg -> rad -> deg): equal to a few units in the last place.
constexpr double kHeadingRoundTripDeg = 1e-12;

fs::path scratch_folder(const std::string& name) {
  const fs::path folder = fs::temp_directory_path() / ("hydrobem_netcdf_" + name);
  fs::remove_all(folder);
  fs::create_directories(folder);
  return folder;
}

// A 6-mode database with 2 frequencies, 2 headings and distinct known numbers in every table.
HydroDatabase small_database() {
  HydroDatabase db;
  db.name = "barge";
  db.rho = 1000.0;
  db.g = 9.81;
  db.depth = 12.5;
  db.length_scale = 2.0;
  db.omega = {0.5, 1.25};
  db.heading_deg = {0.0, 135.0};
  const auto real = [](double base) {
    Eigen::MatrixXd m(6, 6);
    for (int i = 0; i < 6; ++i) {
      for (int j = 0; j < 6; ++j) m(i, j) = base + 10.0 * i + j + 0.125;
    }
    return m;
  };
  const auto complex = [](double base) {
    Eigen::MatrixXcd x(6, 2);
    for (int i = 0; i < 6; ++i) {
      for (int h = 0; h < 2; ++h) x(i, h) = {base + i + 0.5 * h, -(base + 2.0 * i) + 0.25 * h};
    }
    return x;
  };
  for (int k = 0; k < 2; ++k) {
    db.added_mass.push_back(real(1000.0 * (k + 1)));
    db.damping.push_back(real(-500.0 * (k + 1)));
    db.excitation.push_back(complex(100.0 * (k + 1)));
    db.froude_krylov.push_back(complex(70.0 * (k + 1)));
    db.scattering.push_back(complex(30.0 * (k + 1)));
    db.haskind.push_back(complex(101.0 * (k + 1)));
    db.rao.push_back(complex(0.1 * (k + 1)));
  }
  db.added_mass_zero = real(7.0);
  db.added_mass_infinite = real(3.0);
  db.restoring = real(2e5);
  db.mass = real(4e4);
  db.displaced_volumes = Eigen::Vector3d(39.9, 40.0, 40.1);
  db.center_of_buoyancy = Eigen::Vector3d(0.1, 0.0, -0.8);
  db.center_of_gravity = Eigen::Vector3d(0.2, 0.0, 0.5);
  return db;
}

using table_checks::expect_same_tables;

// Every number bit for bit, headings to kHeadingRoundTripDeg.
void expect_identical(const HydroDatabase& a, const HydroDatabase& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.rho, b.rho);
  EXPECT_EQ(a.g, b.g);
  EXPECT_EQ(a.depth, b.depth);
  EXPECT_EQ(a.length_scale, b.length_scale);
  ASSERT_EQ(a.heading_deg.size(), b.heading_deg.size());
  for (std::size_t h = 0; h < a.heading_deg.size(); ++h) {
    EXPECT_NEAR(a.heading_deg[h], b.heading_deg[h], kHeadingRoundTripDeg);
  }
  expect_same_tables(a, b);
}

// Read-only access to a file through the netCDF C API, closed at the end of the scope.
class NcFile {
 public:
  explicit NcFile(const fs::path& path) {
    EXPECT_EQ(nc_open(path.c_str(), NC_NOWRITE, &id_), NC_NOERR) << path;
  }
  ~NcFile() { nc_close(id_); }
  NcFile(const NcFile&) = delete;
  NcFile& operator=(const NcFile&) = delete;

  std::size_t dimension_length(const char* name) const {
    int dim = -1;
    std::size_t length = 0;
    EXPECT_EQ(nc_inq_dimid(id_, name, &dim), NC_NOERR) << name;
    EXPECT_EQ(nc_inq_dimlen(id_, dim, &length), NC_NOERR) << name;
    return length;
  }
  int variable(const char* name) const {
    int var = -1;
    EXPECT_EQ(nc_inq_varid(id_, name, &var), NC_NOERR) << name;
    return var;
  }
  bool has_variable(const char* name) const {
    int var = -1;
    return nc_inq_varid(id_, name, &var) == NC_NOERR;
  }
  std::vector<std::string> dimensions(const char* name) const {
    const int var = variable(name);
    int ndims = 0;
    EXPECT_EQ(nc_inq_varndims(id_, var, &ndims), NC_NOERR);
    std::vector<int> ids(static_cast<std::size_t>(ndims));
    EXPECT_EQ(nc_inq_vardimid(id_, var, ids.data()), NC_NOERR);
    std::vector<std::string> names;
    for (const int d : ids) {
      char text[NC_MAX_NAME + 1];
      EXPECT_EQ(nc_inq_dimname(id_, d, text), NC_NOERR);
      names.emplace_back(text);
    }
    return names;
  }
  std::string text_attribute(const char* variable_name, const char* attribute) const {
    const int var = variable_name ? variable(variable_name) : NC_GLOBAL;
    std::size_t length = 0;
    if (nc_inq_attlen(id_, var, attribute, &length) != NC_NOERR) return "";
    std::string value(length, '\0');
    EXPECT_EQ(nc_get_att_text(id_, var, attribute, value.data()), NC_NOERR);
    return value;
  }
  std::vector<std::string> strings(const char* name) const {
    const int var = variable(name);
    nc_type type = NC_NAT;
    EXPECT_EQ(nc_inq_vartype(id_, var, &type), NC_NOERR);
    EXPECT_EQ(type, NC_STRING) << name;
    std::size_t count = 1;
    int ndims = 0;
    nc_inq_varndims(id_, var, &ndims);
    if (ndims == 1) count = dimension_length(dimensions(name).front().c_str());
    std::vector<char*> pointers(count, nullptr);
    EXPECT_EQ(nc_get_var_string(id_, var, pointers.data()), NC_NOERR);
    std::vector<std::string> result(pointers.begin(), pointers.end());
    nc_free_string(count, pointers.data());
    return result;
  }
  std::vector<double> doubles(const char* name, std::size_t count) const {
    std::vector<double> values(count);
    EXPECT_EQ(nc_get_var_double(id_, variable(name), values.data()), NC_NOERR) << name;
    return values;
  }

 private:
  int id_ = -1;
};

TEST(NetcdfDataset, SmallDatabaseWrittenAndReadBackGivesIdenticalNumbers) {
  const HydroDatabase db = small_database();
  const fs::path path = scratch_folder("small") / "barge.nc";
  write_netcdf(db, path);
  expect_identical(db, read_netcdf(path));
  EXPECT_EQ(std::distance(fs::directory_iterator(path.parent_path()), fs::directory_iterator{}), 1)
      << "the temporary file was renamed, nothing else is left";
  fs::remove_all(path.parent_path());
}

TEST(NetcdfDataset, FileHasCapytainesDimensionsVariablesUnitsAndComplexEncoding) {
  const HydroDatabase db = small_database();
  const fs::path path = scratch_folder("layout") / "barge.nc";
  write_netcdf(db, path);
  const NcFile f(path);

  EXPECT_EQ(f.dimension_length("omega"), 2u);
  EXPECT_EQ(f.dimension_length("wave_direction"), 2u);
  EXPECT_EQ(f.dimension_length("radiating_dof"), 6u);
  EXPECT_EQ(f.dimension_length("influenced_dof"), 6u);
  EXPECT_EQ(f.dimension_length("complex"), 2u);

  const std::vector<std::string> dofs = {"Surge", "Sway", "Heave", "Roll", "Pitch", "Yaw"};
  EXPECT_EQ(f.strings("radiating_dof"), dofs);
  EXPECT_EQ(f.strings("influenced_dof"), dofs);
  EXPECT_EQ(f.strings("complex"), (std::vector<std::string>{"re", "im"}));
  EXPECT_EQ(f.strings("body_name"), (std::vector<std::string>{"barge"}));

  using Dims = std::vector<std::string>;
  const Dims radiation = {"omega", "radiating_dof", "influenced_dof"};
  const Dims force = {"complex", "omega", "wave_direction", "influenced_dof"};
  EXPECT_EQ(f.dimensions("added_mass"), radiation);
  EXPECT_EQ(f.dimensions("radiation_damping"), radiation);
  EXPECT_EQ(f.dimensions("diffraction_force"), force);
  EXPECT_EQ(f.dimensions("Froude_Krylov_force"), force);
  EXPECT_EQ(f.dimensions("excitation_force"), force);
  EXPECT_EQ(f.dimensions("hydrostatic_stiffness"), (Dims{"influenced_dof", "radiating_dof"}));
  EXPECT_EQ(f.dimensions("inertia_matrix"), (Dims{"influenced_dof", "radiating_dof"}));
  EXPECT_EQ(f.dimensions("period"), (Dims{"omega"}));
  for (const char* scalar : {"rho", "g", "water_depth", "body_name"}) {
    EXPECT_TRUE(f.dimensions(scalar).empty()) << scalar;
  }

  EXPECT_EQ(f.text_attribute("omega", "units"), "rad/s");
  EXPECT_EQ(f.text_attribute("wave_direction", "units"), "rad");
  EXPECT_EQ(f.text_attribute("added_mass", "long_name"), "Added mass");
  EXPECT_EQ(f.text_attribute("diffraction_force", "long_name"), "Diffraction force");
  EXPECT_EQ(f.text_attribute("Froude_Krylov_force", "long_name"), "Froude Krylov force");
  EXPECT_EQ(f.text_attribute("added_mass", "coordinates"), "body_name g rho water_depth period");

  const auto direction = f.doubles("wave_direction", 2);
  EXPECT_EQ(direction[0], 0.0);
  EXPECT_DOUBLE_EQ(direction[1], 0.75 * std::numbers::pi);
  EXPECT_EQ(f.doubles("rho", 1)[0], 1000.0);
  EXPECT_EQ(f.doubles("water_depth", 1)[0], 12.5);
  EXPECT_DOUBLE_EQ(f.doubles("period", 2)[1], 2.0 * std::numbers::pi / 1.25);

  // added_mass[k][j][i] = A_k(i, j): influenced (force) dof i last, radiating dof j before it.
  const auto added_mass = f.doubles("added_mass", 2 * 36);
  EXPECT_EQ(added_mass[(1 * 6 + 4) * 6 + 2], db.added_mass[1](2, 4));  // heave force, pitch motion
  // Capytaine's e^{-iwt}: the conjugate of our e^{+iwt} value, re block then im block.
  const auto excitation = f.doubles("excitation_force", 2 * 2 * 2 * 6);
  const std::size_t k = 1, h = 1, i = 3;
  EXPECT_EQ(excitation[((0 * 2 + k) * 2 + h) * 6 + i], db.excitation[k](i, h).real());
  EXPECT_EQ(excitation[((1 * 2 + k) * 2 + h) * 6 + i], -db.excitation[k](i, h).imag());
  const auto scattering = f.doubles("diffraction_force", 2 * 2 * 2 * 6);
  EXPECT_EQ(scattering[((1 * 2 + k) * 2 + h) * 6 + i], -db.scattering[k](i, h).imag());
  fs::remove_all(path.parent_path());
}

TEST(NetcdfDataset, DeepWaterIsStoredAsInfiniteDepthLikeCapytaine) {
  HydroDatabase db = small_database();
  db.depth = std::numeric_limits<double>::infinity();
  const fs::path path = scratch_folder("deep") / "deep.nc";
  write_netcdf(db, path);
  EXPECT_TRUE(std::isinf(NcFile(path).doubles("water_depth", 1)[0]));
  EXPECT_TRUE(std::isinf(read_netcdf(path).depth));
  fs::remove_all(path.parent_path());
}

TEST(NetcdfDataset, MissingScatteringIsWrittenAsDerivedDiffractionForceAndNotReadBack) {
  HydroDatabase db = small_database();
  db.scattering.clear();
  const fs::path path = scratch_folder("derived") / "barge.nc";
  write_netcdf(db, path);
  {
    const NcFile f(path);
    EXPECT_EQ(f.text_attribute("diffraction_force", "derived_from"),
              "excitation_force - Froude_Krylov_force");
    // BEMIO adds Froude_Krylov_force and diffraction_force: the sum must be our excitation.
    const auto sc = f.doubles("diffraction_force", 2 * 2 * 2 * 6);
    const auto fk = f.doubles("Froude_Krylov_force", 2 * 2 * 2 * 6);
    const std::size_t re = (0 * 2 + 0) * 2 * 6 + 1 * 6 + 2, im = (1 * 2 + 0) * 2 * 6 + 1 * 6 + 2;
    EXPECT_EQ(sc[re] + fk[re], db.excitation[0](2, 1).real());
    EXPECT_EQ(sc[im] + fk[im], -db.excitation[0](2, 1).imag());
  }
  const HydroDatabase back = read_netcdf(path);
  EXPECT_TRUE(back.scattering.empty());
  expect_same_tables(back.froude_krylov, db.froude_krylov, "froude_krylov");
  expect_same_tables(back.excitation, db.excitation, "excitation");
  fs::remove_all(path.parent_path());
}

TEST(NetcdfDataset, TotalExcitationAloneGetsBemioPlaceholdersThatSumToIt) {
  HydroDatabase db = small_database();
  db.froude_krylov.clear();
  db.scattering.clear();
  const fs::path path = scratch_folder("placeholders") / "barge.nc";
  write_netcdf(db, path);
  {
    const NcFile f(path);
    ASSERT_TRUE(f.has_variable("diffraction_force") && f.has_variable("Froude_Krylov_force"));
    EXPECT_FALSE(f.text_attribute("Froude_Krylov_force", "derived_from").empty());
    EXPECT_EQ(f.doubles("diffraction_force", 48), f.doubles("excitation_force", 48));
    EXPECT_EQ(f.doubles("Froude_Krylov_force", 48), std::vector<double>(48, 0.0));
  }
  const HydroDatabase back = read_netcdf(path);
  EXPECT_TRUE(back.froude_krylov.empty() && back.scattering.empty());
  expect_same_tables(back.excitation, db.excitation, "excitation");

  NetcdfOptions without;
  without.bemio_placeholders = false;
  write_netcdf(db, path, without);
  EXPECT_FALSE(NcFile(path).has_variable("diffraction_force"));
  fs::remove_all(path.parent_path());
}

TEST(NetcdfDataset, HemisphereWamitTablesAndMeanDriftSurviveTheRoundTripThroughNetcdf) {
  const HydroDatabase wamit =
      read_wamit_tables(kData / "01_hemisphere_R1_deep_quarter/sphere", {1025.0, 9.80665, 1.0});
  ASSERT_FALSE(wamit.excitation.empty());
  ASSERT_FALSE(wamit.mean_drift_far_field.empty());  // sphere.8
  ASSERT_FALSE(wamit.mean_drift_near_field.empty());  // sphere.9
  const fs::path path = scratch_folder("hemisphere") / "sphere.nc";
  write_netcdf(wamit, path);
  const HydroDatabase back = read_netcdf(path);
  expect_identical(wamit, back);
  table_checks::expect_same_drift_tables(wamit, back);
  fs::remove_all(path.parent_path());
}

// Writes, with the netCDF API, a file laid out as Capytaine >= 2.1 writes one: omega = 0 and
// omega = inf rows, only the heave DOF, dimensions in another order, a body_name dimension of
// length 1, and fixed-width (NC_CHAR) labels.
void write_capytaine_style_file(const fs::path& path) {
  int nc = 0, d_body = 0, d_omega = 0, d_rad = 0, d_inf = 0, d_dir = 0, d_cplx = 0, d_str = 0;
  ASSERT_EQ(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &nc), NC_NOERR);
  nc_def_dim(nc, "body_name", 1, &d_body);
  nc_def_dim(nc, "omega", 3, &d_omega);
  nc_def_dim(nc, "radiating_dof", 1, &d_rad);
  nc_def_dim(nc, "influenced_dof", 1, &d_inf);
  nc_def_dim(nc, "wave_direction", 1, &d_dir);
  nc_def_dim(nc, "complex", 2, &d_cplx);
  nc_def_dim(nc, "string5", 5, &d_str);
  int v_omega = 0, v_rad = 0, v_inf = 0, v_dir = 0, v_cplx = 0, v_rho = 0, v_g = 0, v_h = 0;
  int v_am = 0, v_b = 0, v_fk = 0, v_sc = 0;
  nc_def_var(nc, "omega", NC_DOUBLE, 1, &d_omega, &v_omega);
  const int rad_dims[] = {d_rad, d_str}, inf_dims[] = {d_inf, d_str}, cplx_dims[] = {d_cplx, d_str};
  nc_def_var(nc, "radiating_dof", NC_CHAR, 2, rad_dims, &v_rad);
  nc_def_var(nc, "influenced_dof", NC_CHAR, 2, inf_dims, &v_inf);
  nc_def_var(nc, "complex", NC_CHAR, 2, cplx_dims, &v_cplx);
  nc_def_var(nc, "wave_direction", NC_DOUBLE, 1, &d_dir, &v_dir);
  nc_def_var(nc, "rho", NC_DOUBLE, 0, nullptr, &v_rho);
  nc_def_var(nc, "g", NC_DOUBLE, 0, nullptr, &v_g);
  nc_def_var(nc, "water_depth", NC_DOUBLE, 0, nullptr, &v_h);
  const int radiation_dims[] = {d_body, d_inf, d_omega, d_rad};  // not Capytaine's usual order
  nc_def_var(nc, "added_mass", NC_DOUBLE, 4, radiation_dims, &v_am);
  nc_def_var(nc, "radiation_damping", NC_DOUBLE, 4, radiation_dims, &v_b);
  const int force_dims[] = {d_omega, d_dir, d_inf, d_cplx};  // complex last
  nc_def_var(nc, "Froude_Krylov_force", NC_DOUBLE, 4, force_dims, &v_fk);
  nc_def_var(nc, "diffraction_force", NC_DOUBLE, 4, force_dims, &v_sc);
  nc_enddef(nc);
  const double inf = std::numeric_limits<double>::infinity();
  const double omega[] = {inf, 2.0, 0.0}, rho = 1023.0, g = 9.8, depth = inf, dir = 0.5;
  const double added_mass[] = {10.0, 12.0, 14.0}, damping[] = {0.0, 5.0, 0.0};
  const double fk[] = {0.0, 0.0, 3.0, 4.0, 0.0, 0.0}, sc[] = {0.0, 0.0, 1.0, -1.0, 0.0, 0.0};
  nc_put_var_double(nc, v_omega, omega);
  nc_put_var_text(nc, v_rad, "heave");
  nc_put_var_text(nc, v_inf, "Heave");
  nc_put_var_text(nc, v_cplx, "re\0\0\0im\0\0\0");
  nc_put_var_double(nc, v_dir, &dir);
  nc_put_var_double(nc, v_rho, &rho);
  nc_put_var_double(nc, v_g, &g);
  nc_put_var_double(nc, v_h, &depth);
  nc_put_var_double(nc, v_am, added_mass);
  nc_put_var_double(nc, v_b, damping);
  nc_put_var_double(nc, v_fk, fk);
  nc_put_var_double(nc, v_sc, sc);
  ASSERT_EQ(nc_close(nc), NC_NOERR);
}

TEST(NetcdfDataset, ReadsCapytaineFileWithLimitRowsOtherDimensionOrderAndCharLabels) {
  const fs::path path = scratch_folder("capytaine") / "capytaine.nc";
  write_capytaine_style_file(path);
  const HydroDatabase db = read_netcdf(path);
  EXPECT_EQ(db.modes, 6);  // the rigid-body modes, the ones not in the file left zero
  EXPECT_EQ(db.rho, 1023.0);
  EXPECT_TRUE(std::isinf(db.depth));
  ASSERT_EQ(db.omega, (std::vector<double>{2.0}));
  ASSERT_EQ(db.heading_deg.size(), 1u);
  EXPECT_NEAR(db.heading_deg[0], 0.5 * 180.0 / std::numbers::pi, kHeadingRoundTripDeg);
  EXPECT_EQ(db.added_mass[0](2, 2), 12.0);
  EXPECT_EQ(db.damping[0](2, 2), 5.0);
  EXPECT_EQ(db.added_mass[0](0, 0), 0.0);  // surge not in the file
  ASSERT_TRUE(db.added_mass_zero && db.added_mass_infinite);
  EXPECT_EQ((*db.added_mass_zero)(2, 2), 14.0);
  EXPECT_EQ((*db.added_mass_infinite)(2, 2), 10.0);
  // Capytaine's 3 + 4i (e^{-iwt}) is our 3 - 4i; excitation = Froude-Krylov + diffraction.
  EXPECT_EQ(db.froude_krylov[0](2, 0), std::complex<double>(3.0, -4.0));
  EXPECT_EQ(db.scattering[0](2, 0), std::complex<double>(1.0, 1.0));
  EXPECT_EQ(db.excitation[0](2, 0), std::complex<double>(4.0, -3.0));
  fs::remove_all(path.parent_path());
}

TEST(NetcdfDataset, MissingFileIsAnInputErrorNamingTheFile) {
  const fs::path path = scratch_folder("missing") / "nothing_here.nc";
  try {
    read_netcdf(path);
    FAIL() << "no error for a missing file";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
  }
  fs::remove_all(path.parent_path());
}

TEST(NetcdfDataset, FileWithoutAddedMassIsAnInputErrorNamingFileAndVariable) {
  const fs::path path = scratch_folder("no_added_mass") / "partial.nc";
  int nc = 0, d_omega = 0, d_dof = 0, v = 0;
  ASSERT_EQ(nc_create(path.c_str(), NC_NETCDF4 | NC_CLOBBER, &nc), NC_NOERR);
  nc_def_dim(nc, "omega", 1, &d_omega);
  nc_def_dim(nc, "radiating_dof", 1, &d_dof);
  int v_omega = 0, v_rad = 0, v_inf = 0;
  nc_def_var(nc, "omega", NC_DOUBLE, 1, &d_omega, &v_omega);
  nc_def_var(nc, "radiating_dof", NC_STRING, 1, &d_dof, &v_rad);
  nc_def_var(nc, "influenced_dof", NC_STRING, 1, &d_dof, &v_inf);
  for (const char* scalar : {"rho", "g", "water_depth"})
    nc_def_var(nc, scalar, NC_DOUBLE, 0, nullptr, &v);
  nc_enddef(nc);
  const double one = 1.0;
  const char* heave[] = {"Heave"};
  nc_put_var_double(nc, v_omega, &one);
  nc_put_var_string(nc, v_rad, heave);
  nc_put_var_string(nc, v_inf, heave);
  for (const char* scalar : {"rho", "g", "water_depth"}) {
    nc_inq_varid(nc, scalar, &v);
    nc_put_var_double(nc, v, &one);
  }
  ASSERT_EQ(nc_close(nc), NC_NOERR);
  try {
    read_netcdf(path);
    FAIL() << "no error for a file without added_mass";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path.string());
    EXPECT_EQ(e.field(), "added_mass");
  }
  fs::remove_all(path.parent_path());
}

TEST(NetcdfDataset, InconsistentDatabaseIsAnInputErrorAndLeavesNoFile) {
  HydroDatabase db = small_database();
  db.damping.pop_back();
  const fs::path folder = scratch_folder("inconsistent");
  try {
    write_netcdf(db, folder / "bad.nc");
    FAIL() << "no error for 1 damping table and 2 frequencies";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "damping");
  }
  EXPECT_TRUE(fs::is_empty(folder));
  fs::remove_all(folder);
}

TEST(NetcdfDataset, PeriodCoordinateAndBodyNameFollowTheOptions) {
  NetcdfOptions options;
  options.include_period = false;
  options.body_name = "hull";
  const fs::path path = scratch_folder("options") / "barge.nc";
  write_netcdf(small_database(), path, options);
  {
    const NcFile f(path);
    EXPECT_FALSE(f.has_variable("period"));
    EXPECT_EQ(f.strings("body_name"), (std::vector<std::string>{"hull"}));
    EXPECT_EQ(f.text_attribute("added_mass", "coordinates"), "body_name g rho water_depth");
  }
  EXPECT_EQ(read_netcdf(path).name, "barge") << "the database's own name is kept";
  fs::remove_all(path.parent_path());
}

TEST(NetcdfDataset, BodyNameWithPlusIsRejectedBecauseCapytaineReadsItAsJoinedBodies) {
  NetcdfOptions options;
  options.body_name = "hull+barge";
  try {
    options.validate();
    FAIL() << "no error for a '+' in body_name";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "body_name");
  }
}

}  // namespace
}  // namespace hydrobem::rao
