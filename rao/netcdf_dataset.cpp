// NetCDF dataset in Capytaine's layout: writer and reader. Layout, units and sign conventions are
// stated in netcdf_dataset.hpp; this file only moves numbers between HydroDatabase and the file.
#include "rao/netcdf_dataset.hpp"

#include <netcdf.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <chrono>
#include <cmath>
#include <complex>
#include <cstddef>
#include <ctime>
#include <functional>
#include <mutex>
#include <numbers>
#include <numeric>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"

namespace hydrobem::rao {
namespace {

namespace fs = std::filesystem;

constexpr std::array<const char*, 6> kRigidDofNames = {"Surge", "Sway",  "Heave",
                                                       "Roll",  "Pitch", "Yaw"};
constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

// The netCDF C library is not thread-safe: one reader or writer at a time in this process.
std::mutex& netcdf_mutex() {
  static std::mutex mutex;
  return mutex;
}

// Capytaine's label of a 0-based mode: the rigid-body names, then "mode_7", "mode_8", ...; for
// several bodies (db.bodies) "NAME__Surge" ..., Capytaine's names of a Multibody's dofs (the
// body's name, two underscores, the dof's name).
std::string dof_label(std::size_t mode, const HydroDatabase& db) {
  if (!db.bodies.empty()) return db.bodies[mode / 6].name + "__" + kRigidDofNames[mode % 6];
  return mode < kRigidDofNames.size() ? kRigidDofNames[mode] : "mode_" + std::to_string(mode + 1);
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// Inverse of dof_label, case-insensitive (BEMIO lowers the labels too); nullopt when unknown.
// "NAME__Dof" labels name the body in `bodies` (the names in order of first appearance), which
// is extended with a name not met before.
std::optional<std::size_t> mode_of_label(const std::string& label, std::vector<std::string>& bodies) {
  if (const std::size_t split = label.rfind("__"); split != std::string::npos && split > 0) {
    const std::string name = label.substr(0, split);
    std::vector<std::string> none;
    const auto dof = mode_of_label(label.substr(split + 2), none);
    if (!dof || *dof >= kRigidDofNames.size()) return std::nullopt;
    auto found = std::find(bodies.begin(), bodies.end(), name);
    if (found == bodies.end()) found = bodies.insert(bodies.end(), name);
    return 6 * static_cast<std::size_t>(found - bodies.begin()) + *dof;
  }
  const std::string l = lower(label);
  for (std::size_t m = 0; m < kRigidDofNames.size(); ++m) {
    if (l == lower(kRigidDofNames[m])) return m;
  }
  if (l.rfind("mode_", 0) == 0 && l.size() > 5 &&
      std::all_of(l.begin() + 5, l.end(), [](unsigned char c) { return std::isdigit(c); })) {
    const unsigned long n = std::stoul(l.substr(5));
    if (n > kRigidDofNames.size()) return n - 1;
  }
  return std::nullopt;
}

void check(int status, const std::string& file, const std::string& field, const std::string& what) {
  if (status != NC_NOERR) throw InputError(file, 0, field, what + ": " + nc_strerror(status));
}

// ------------------------------------------------------------------------------------------------
// Writing

using ComplexTables = std::vector<Eigen::MatrixXcd>;

void require_shape(const std::string& file, const std::string& field, const Eigen::Index rows,
                   const Eigen::Index cols, const Eigen::Index want_rows,
                   const Eigen::Index want_cols, std::size_t k) {
  if (rows != want_rows || cols != want_cols) {
    std::ostringstream msg;
    msg << "table " << k << " is " << rows << " x " << cols << ", expected " << want_rows << " x "
        << want_cols;
    throw InputError(file, 0, field, msg.str());
  }
}

// Every table of the database must match its frequencies, headings and modes.
void validate_database(const HydroDatabase& db, const std::string& file) {
  const auto n = static_cast<Eigen::Index>(db.modes);
  const std::size_t nf = db.omega.size();
  const auto nh = static_cast<Eigen::Index>(db.heading_deg.size());
  if (db.modes < 1) throw InputError(file, 0, "modes", std::to_string(db.modes) + " is not >= 1");
  if (nf == 0) throw InputError(file, 0, "omega", "no frequency: a dataset needs at least one");
  const auto real_tables = [&](const std::vector<Eigen::MatrixXd>& t, const std::string& field) {
    if (t.size() != nf) {
      throw InputError(
          file, 0, field,
          std::to_string(t.size()) + " tables for " + std::to_string(nf) + " frequencies");
    }
    for (std::size_t k = 0; k < nf; ++k)
      require_shape(file, field, t[k].rows(), t[k].cols(), n, n, k);
  };
  real_tables(db.added_mass, "added_mass");
  real_tables(db.damping, "damping");
  // Per-heading tables (complex forces and RAOs, real mean drift): absent, or modes x headings.
  const auto heading_tables = [&](const auto& t, const std::string& field) {
    if (t.empty()) return;
    if (t.size() != nf) {
      throw InputError(
          file, 0, field,
          std::to_string(t.size()) + " tables for " + std::to_string(nf) + " frequencies");
    }
    if (nh == 0) throw InputError(file, 0, field, "present but the database has no heading");
    for (std::size_t k = 0; k < nf; ++k)
      require_shape(file, field, t[k].rows(), t[k].cols(), n, nh, k);
  };
  heading_tables(db.excitation, "excitation");
  heading_tables(db.froude_krylov, "froude_krylov");
  heading_tables(db.scattering, "scattering");
  heading_tables(db.haskind, "haskind");
  heading_tables(db.rao, "rao");
  heading_tables(db.mean_drift_far_field, "mean_drift_far_field");
  heading_tables(db.mean_drift_near_field, "mean_drift_near_field");
  const auto square = [&](const std::optional<Eigen::MatrixXd>& m, const std::string& field) {
    if (m) require_shape(file, field, m->rows(), m->cols(), n, n, 0);
  };
  square(db.added_mass_zero, "added_mass_zero");
  square(db.added_mass_infinite, "added_mass_infinite");
  square(db.restoring, "restoring");
  square(db.mass, "mass");
}

std::string iso_time_now() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &utc);
  return text;
}

// Defines dimensions and variables, queues their data, and writes it all after nc_enddef.
class DatasetWriter {
 public:
  DatasetWriter(int ncid, std::string file) : ncid_(ncid), file_(std::move(file)) {}

  int dimension(const std::string& name, std::size_t length) {
    int id = 0;
    check(nc_def_dim(ncid_, name.c_str(), length, &id), file_, name, "cannot define dimension");
    return id;
  }

  int variable(const std::string& name, nc_type type, const std::vector<int>& dims) {
    int id = 0;
    check(nc_def_var(ncid_, name.c_str(), type, static_cast<int>(dims.size()), dims.data(), &id),
          file_, name, "cannot define variable");
    return id;
  }

  void text(int var, const std::string& name, const std::string& value) {
    check(nc_put_att_text(ncid_, var, name.c_str(), value.size(), value.c_str()), file_, name,
          "cannot write attribute");
  }

  void number(int var, const std::string& name, double value) {
    check(nc_put_att_double(ncid_, var, name.c_str(), NC_DOUBLE, 1, &value), file_, name,
          "cannot write attribute");
  }

  // A double variable with its values, long_name and units (empty = none).
  int doubles(const std::string& name, const std::vector<int>& dims, std::vector<double> values,
              const std::string& long_name, const std::string& units) {
    const int var = variable(name, NC_DOUBLE, dims);
    if (!long_name.empty()) text(var, "long_name", long_name);
    if (!units.empty()) text(var, "units", units);
    pending_.push_back([this, var, name, v = std::move(values)] {
      check(nc_put_var_double(ncid_, var, v.data()), file_, name, "cannot write values");
    });
    return var;
  }

  // A variable-length string variable (NC_STRING, as xarray writes Python strings).
  int strings(const std::string& name, const std::vector<int>& dims,
              std::vector<std::string> values, const std::string& long_name) {
    const int var = variable(name, NC_STRING, dims);
    if (!long_name.empty()) text(var, "long_name", long_name);
    pending_.push_back([this, var, name, v = std::move(values)] {
      std::vector<const char*> pointers;
      for (const auto& s : v) pointers.push_back(s.c_str());
      check(nc_put_var_string(ncid_, var, pointers.data()), file_, name, "cannot write values");
    });
    return var;
  }

  void finish() {
    check(nc_enddef(ncid_), file_, "", "cannot leave define mode");
    for (const auto& write : pending_) write();
  }

 private:
  int ncid_;
  std::string file_;
  std::vector<std::function<void()>> pending_;
};

// added_mass-like layout (omega, radiating_dof j, influenced_dof i) holding A_k(i, j).
std::vector<double> radiation_values(const std::vector<Eigen::MatrixXd>& tables, std::size_t n) {
  std::vector<double> v(tables.size() * n * n);
  for (std::size_t k = 0; k < tables.size(); ++k) {
    for (std::size_t j = 0; j < n; ++j) {
      for (std::size_t i = 0; i < n; ++i) v[(k * n + j) * n + i] = tables[k](i, j);
    }
  }
  return v;
}

// (influenced_dof i, radiating_dof j) holding M(i, j), Capytaine's hydrostatics layout.
std::vector<double> matrix_values(const Eigen::MatrixXd& m) {
  std::vector<double> v(static_cast<std::size_t>(m.size()));
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    for (Eigen::Index j = 0; j < m.cols(); ++j) v[i * m.cols() + j] = m(i, j);
  }
  return v;
}

// (complex, omega, wave_direction, dof) holding conj(X_k(dof, h)): re then im of Capytaine's
// e^{-iwt} value, the conjugate of hydrobem's e^{+iwt} one (see the header).
std::vector<double> capytaine_complex_values(const ComplexTables& tables) {
  const std::size_t nf = tables.size();
  const auto n = static_cast<std::size_t>(tables.front().rows());
  const auto nh = static_cast<std::size_t>(tables.front().cols());
  std::vector<double> v(2 * nf * nh * n);
  for (std::size_t k = 0; k < nf; ++k) {
    for (std::size_t h = 0; h < nh; ++h) {
      for (std::size_t i = 0; i < n; ++i) {
        const std::complex<double> capytaine = std::conj(tables[k](i, h));
        v[((0 * nf + k) * nh + h) * n + i] = capytaine.real();
        v[((1 * nf + k) * nh + h) * n + i] = capytaine.imag();
      }
    }
  }
  return v;
}

// (omega, wave_direction, influenced_dof) holding D_k(dof, h): a real table per heading.
std::vector<double> heading_values(const std::vector<Eigen::MatrixXd>& tables) {
  const std::size_t nf = tables.size();
  const auto n = static_cast<std::size_t>(tables.front().rows());
  const auto nh = static_cast<std::size_t>(tables.front().cols());
  std::vector<double> v(nf * nh * n);
  for (std::size_t k = 0; k < nf; ++k) {
    for (std::size_t h = 0; h < nh; ++h) {
      for (std::size_t i = 0; i < n; ++i) v[(k * nh + h) * n + i] = tables[k](i, h);
    }
  }
  return v;
}

ComplexTables difference(const ComplexTables& a, const ComplexTables& b) {
  ComplexTables d(a.size());
  for (std::size_t k = 0; k < a.size(); ++k) d[k] = a[k] - b[k];
  return d;
}

void write_dataset(int ncid, const HydroDatabase& db, const std::string& file,
                   const NetcdfOptions& options) {
  DatasetWriter w(ncid, file);
  const auto n = static_cast<std::size_t>(db.modes);
  const std::size_t nf = db.omega.size();
  const std::size_t nh = db.heading_deg.size();
  std::string body =
      !options.body_name.empty() ? options.body_name : (!db.name.empty() ? db.name : "body");
  if (!db.bodies.empty()) {  // Capytaine names a Multibody "a+b+..."
    body.clear();
    for (const HydroDatabase::Body& b : db.bodies) body += (body.empty() ? "" : "+") + b.name;
  }

  // Global attributes.
  w.text(NC_GLOBAL, "creation_of_dataset", iso_time_now());
  w.text(NC_GLOBAL, "source", "hydrobem");
  w.text(NC_GLOBAL, "hydrobem_name", db.name);
  w.number(NC_GLOBAL, "length_scale", db.length_scale);
  w.text(NC_GLOBAL, "time_convention",
         "Capytaine's exp(-i omega t): complex values are the conjugates of hydrobem's "
         "exp(+i omega t) ones");

  // Dimensions and coordinates.
  const int d_omega = w.dimension("omega", nf);
  const int d_rad = w.dimension("radiating_dof", n);
  const int d_inf = w.dimension("influenced_dof", n);
  std::vector<std::string> labels;
  for (std::size_t m = 0; m < n; ++m) labels.push_back(dof_label(m, db));
  w.doubles("omega", {d_omega}, db.omega, "Radial frequency", "rad/s");
  const std::string coordinates = "body_name g rho water_depth";
  if (options.include_period) {
    std::vector<double> period(nf);
    std::transform(db.omega.begin(), db.omega.end(), period.begin(),
                   [](double w_) { return 2.0 * std::numbers::pi / w_; });
    w.doubles("period", {d_omega}, period, "Period", "s");
  }
  w.strings("radiating_dof", {d_rad}, labels, "Radiating DOF");
  w.strings("influenced_dof", {d_inf}, labels, "Influenced DOF");
  w.doubles("rho", {}, {db.rho}, "Fluid density", "kg/m3");
  w.doubles("g", {}, {db.g}, "Gravity acceleration", "m/s2");
  w.doubles("water_depth", {}, {db.depth}, "Water depth", "m");
  w.strings("body_name", {}, {body}, "");

  const auto with_coordinates = [&](int var, bool along_omega) {
    w.text(var, "coordinates",
           along_omega && options.include_period ? coordinates + " period" : coordinates);
  };

  // Radiation.
  with_coordinates(w.doubles("added_mass", {d_omega, d_rad, d_inf},
                             radiation_values(db.added_mass, n), "Added mass", ""),
                   true);
  with_coordinates(w.doubles("radiation_damping", {d_omega, d_rad, d_inf},
                             radiation_values(db.damping, n), "Radiation damping", ""),
                   true);
  const auto limit = [&](const std::optional<Eigen::MatrixXd>& a, const std::string& name,
                         const std::string& long_name) {
    if (a)
      with_coordinates(w.doubles(name, {d_rad, d_inf}, radiation_values({*a}, n), long_name, ""),
                       false);
  };
  limit(db.added_mass_zero, "zero_frequency_added_mass", "Added mass at zero frequency");
  limit(db.added_mass_infinite, "infinite_frequency_added_mass",
        "Added mass at infinite frequency");

  // Excitation: Capytaine's complex encoding, a leading "complex" dimension labelled re, im.
  if (nh > 0) {
    const int d_dir = w.dimension("wave_direction", nh);
    const int d_complex = w.dimension("complex", 2);
    std::vector<double> radians(nh);
    std::transform(db.heading_deg.begin(), db.heading_deg.end(), radians.begin(),
                   [](double deg) { return deg / kDegreesPerRadian; });
    w.doubles("wave_direction", {d_dir}, radians, "Wave direction", "rad");
    w.strings("complex", {d_complex}, {"re", "im"}, "");
    const auto force = [&](const ComplexTables& t, const std::string& name,
                           const std::string& long_name, int last_dim,
                           const std::string& derived_from) {
      if (t.empty()) return;
      const int var = w.doubles(name, {d_complex, d_omega, d_dir, last_dim},
                                capytaine_complex_values(t), long_name, "");
      with_coordinates(var, true);
      if (!derived_from.empty()) w.text(var, "derived_from", derived_from);
    };
    const bool have_fk = !db.froude_krylov.empty();
    const bool have_sc = !db.scattering.empty();
    const bool have_ex = !db.excitation.empty();
    force(db.excitation, "excitation_force", "Excitation force", d_inf, "");
    if (have_sc) {
      force(db.scattering, "diffraction_force", "Diffraction force", d_inf, "");
    } else if (have_fk && have_ex) {
      force(difference(db.excitation, db.froude_krylov), "diffraction_force", "Diffraction force",
            d_inf, "excitation_force - Froude_Krylov_force");
    }
    if (have_fk) {
      force(db.froude_krylov, "Froude_Krylov_force", "Froude Krylov force", d_inf, "");
    } else if (have_sc && have_ex) {
      force(difference(db.excitation, db.scattering), "Froude_Krylov_force", "Froude Krylov force",
            d_inf, "excitation_force - diffraction_force");
    }
    if (have_ex && !have_fk && !have_sc && options.bemio_placeholders) {
      ComplexTables zero(nf, Eigen::MatrixXcd::Zero(db.modes, static_cast<Eigen::Index>(nh)));
      const std::string note = "excitation_force (the split is unknown: Froude_Krylov_force = 0)";
      force(db.excitation, "diffraction_force", "Diffraction force", d_inf, note);
      force(zero, "Froude_Krylov_force", "Froude Krylov force", d_inf, note);
    }
    force(db.haskind, "Haskind_excitation_force", "Excitation force from the Haskind relations",
          d_inf, "");
    force(db.rao, "RAO", "Response amplitude operator", d_rad, "");
    const auto drift = [&](const std::vector<Eigen::MatrixXd>& t, const std::string& name,
                           const std::string& long_name, const std::string& method) {
      if (t.empty()) return;
      const int var = w.doubles(name, {d_omega, d_dir, d_inf}, heading_values(t), long_name, "");
      with_coordinates(var, true);
      w.text(var, "method", method);
      w.text(var, "units_per_mode",
             "N/m2 for forces, N m/m2 for moments (per unit wave amplitude squared)");
    };
    drift(db.mean_drift_far_field, "mean_drift_far_field", "Mean drift force, far field",
          "momentum conservation (Kochin function), WAMIT .8; surge, sway and yaw only, the "
          "other modes 0");
    drift(db.mean_drift_near_field, "mean_drift_near_field", "Mean drift force, near field",
          "pressure integration over the body surface, WAMIT .9");
  }

  // Statics.
  if (db.restoring) {
    with_coordinates(w.doubles("hydrostatic_stiffness", {d_inf, d_rad},
                               matrix_values(*db.restoring), "Hydrostatic stiffness", ""),
                     false);
  }
  if (db.mass) {
    with_coordinates(
        w.doubles("inertia_matrix", {d_inf, d_rad}, matrix_values(*db.mass), "Inertia matrix", ""),
        false);
  }
  if (db.displaced_volumes || db.center_of_buoyancy || db.center_of_gravity) {
    const int d_xyz = w.dimension("xyz", 3);
    const auto vector3 = [&](const std::optional<Eigen::Vector3d>& v, const std::string& name,
                             const std::string& long_name, const std::string& units) {
      if (v) w.doubles(name, {d_xyz}, {v->x(), v->y(), v->z()}, long_name, units);
    };
    vector3(db.displaced_volumes, "displaced_volumes",
            "Displaced volume integrated along x, y, z (WAMIT VOLX, VOLY, VOLZ)", "m3");
    vector3(db.center_of_buoyancy, "center_of_buoyancy", "Center of buoyancy", "m");
    vector3(db.center_of_gravity, "center_of_mass", "Center of mass", "m");
  }
  w.finish();
}

// ------------------------------------------------------------------------------------------------
// Reading

// One numeric variable of the file with its dimension names, read whole as doubles.
struct Array {
  std::string name;
  std::vector<std::string> dims;
  std::vector<std::size_t> lengths;
  std::vector<double> values;
  std::optional<std::string> derived_from;

  // Value at the given (dimension, index) pairs; dimensions not named must have length 1.
  double at(std::initializer_list<std::pair<const char*, std::size_t>> where) const {
    std::size_t offset = 0;
    for (std::size_t d = 0; d < dims.size(); ++d) {
      std::size_t index = 0;
      for (const auto& [dim, i] : where) {
        if (dims[d] == dim) index = i;
      }
      offset = offset * lengths[d] + index;
    }
    return values[offset];
  }
};

class DatasetReader {
 public:
  DatasetReader(int ncid, std::string file) : ncid_(ncid), file_(std::move(file)) {}

  const std::string& file() const { return file_; }

  bool has(const std::string& name) const {
    int id = 0;
    return nc_inq_varid(ncid_, name.c_str(), &id) == NC_NOERR;
  }

  int id(const std::string& name) const {
    int var = 0;
    if (nc_inq_varid(ncid_, name.c_str(), &var) != NC_NOERR) {
      throw InputError(file_, 0, name, "required variable is missing");
    }
    return var;
  }

  std::vector<std::string> dimensions(int var, std::vector<std::size_t>* lengths = nullptr) const {
    int ndims = 0;
    check(nc_inq_varndims(ncid_, var, &ndims), file_, "", "cannot inquire variable");
    std::vector<int> ids(static_cast<std::size_t>(ndims));
    check(nc_inq_vardimid(ncid_, var, ids.data()), file_, "", "cannot inquire variable");
    std::vector<std::string> names;
    for (const int d : ids) {
      char name[NC_MAX_NAME + 1];
      std::size_t length = 0;
      check(nc_inq_dim(ncid_, d, name, &length), file_, "", "cannot inquire dimension");
      names.emplace_back(name);
      if (lengths) lengths->push_back(length);
    }
    return names;
  }

  std::optional<std::string> text_attribute(int var, const std::string& name) const {
    nc_type type = NC_NAT;
    std::size_t length = 0;
    if (nc_inq_att(ncid_, var, name.c_str(), &type, &length) != NC_NOERR || type != NC_CHAR) {
      return std::nullopt;
    }
    std::string value(length, '\0');
    check(nc_get_att_text(ncid_, var, name.c_str(), value.data()), file_, name,
          "cannot read attribute");
    return value;
  }

  std::optional<double> number_attribute(int var, const std::string& name) const {
    double value = 0.0;
    std::size_t length = 0;
    if (nc_inq_attlen(ncid_, var, name.c_str(), &length) != NC_NOERR || length != 1 ||
        nc_get_att_double(ncid_, var, name.c_str(), &value) != NC_NOERR) {
      return std::nullopt;
    }
    return value;
  }

  // Reads a numeric variable whose dimensions are `required` in any order, plus optional ones
  // of length 1 (a Capytaine dataset keeps e.g. body_name as a dimension when not squeezed).
  Array array(const std::string& name, const std::vector<std::string>& required) const {
    const int var = id(name);
    Array a;
    a.name = name;
    a.dims = dimensions(var, &a.lengths);
    for (const auto& want : required) {
      if (std::find(a.dims.begin(), a.dims.end(), want) == a.dims.end()) {
        throw InputError(file_, 0, name, "has no dimension '" + want + "'");
      }
    }
    for (std::size_t d = 0; d < a.dims.size(); ++d) {
      if (std::find(required.begin(), required.end(), a.dims[d]) == required.end() &&
          a.lengths[d] != 1) {
        throw InputError(file_, 0, name,
                         "unexpected dimension '" + a.dims[d] + "' of length " +
                             std::to_string(a.lengths[d]) + " (hydrobem reads one body, one " +
                             "depth, one rho and one g)");
      }
    }
    const std::size_t count =
        std::accumulate(a.lengths.begin(), a.lengths.end(), std::size_t{1}, std::multiplies<>());
    a.values.resize(count);
    check(nc_get_var_double(ncid_, var, a.values.data()), file_, name, "cannot read as numbers");
    a.derived_from = text_attribute(var, "derived_from");
    return a;
  }

  double scalar(const std::string& name) const {
    const Array a = array(name, {});
    if (a.values.size() != 1) throw InputError(file_, 0, name, "is not a single number");
    return a.values.front();
  }

  // Strings of a 1-D NC_STRING variable, or of a 2-D NC_CHAR one (fixed width, NUL padded).
  std::vector<std::string> strings(const std::string& name) const {
    const int var = id(name);
    nc_type type = NC_NAT;
    check(nc_inq_vartype(ncid_, var, &type), file_, name, "cannot inquire variable");
    std::vector<std::size_t> lengths;
    dimensions(var, &lengths);
    std::vector<std::string> result;
    if (type == NC_STRING) {
      const std::size_t count =
          std::accumulate(lengths.begin(), lengths.end(), std::size_t{1}, std::multiplies<>());
      std::vector<char*> pointers(count, nullptr);
      check(nc_get_var_string(ncid_, var, pointers.data()), file_, name, "cannot read strings");
      for (char* p : pointers) result.emplace_back(p ? p : "");
      nc_free_string(count, pointers.data());
    } else if (type == NC_CHAR && !lengths.empty()) {
      const std::size_t width = lengths.back();
      const std::size_t count =
          std::accumulate(lengths.begin(), lengths.end() - 1, std::size_t{1}, std::multiplies<>());
      std::string chars(count * width, '\0');
      check(nc_get_var_text(ncid_, var, chars.data()), file_, name, "cannot read strings");
      for (std::size_t s = 0; s < count; ++s) {
        std::string one = chars.substr(s * width, width);
        one.erase(std::find(one.begin(), one.end(), '\0'), one.end());
        result.push_back(one);
      }
    } else {
      throw InputError(file_, 0, name, "is not a string variable");
    }
    return result;
  }

 private:
  int ncid_;
  std::string file_;
};

// Modes of the DOF labels of `name` (radiating_dof or influenced_dof).
std::vector<std::size_t> read_dof_modes(const DatasetReader& r, const std::string& name,
                                        std::vector<std::string>& bodies) {
  std::vector<std::size_t> modes;
  for (const auto& label : r.strings(name)) {
    const auto mode = mode_of_label(label, bodies);
    if (!mode) {
      throw InputError(r.file(), 0, name,
                       "unknown DOF label '" + label + "' (expected Surge, Sway, Heave, Roll, " +
                           "Pitch, Yaw, mode_N for N > 6, or BODY__Surge ... for several bodies)");
    }
    modes.push_back(*mode);
  }
  if (modes.empty()) throw InputError(r.file(), 0, name, "holds no DOF");
  return modes;
}

HydroDatabase read_dataset(int ncid, const std::string& file, const fs::path& path) {
  const DatasetReader r(ncid, file);
  HydroDatabase db;

  db.rho = r.scalar("rho");
  db.g = r.scalar("g");
  db.depth = r.scalar("water_depth");
  db.length_scale = r.number_attribute(NC_GLOBAL, "length_scale").value_or(1.0);
  if (const auto name = r.text_attribute(NC_GLOBAL, "hydrobem_name")) {
    db.name = *name;
  } else {
    const auto names = r.has("body_name") ? r.strings("body_name") : std::vector<std::string>{};
    db.name = names.size() == 1 ? names.front() : path.stem().string();
  }

  // The frequency dimension is omega's own (Capytaine may have swapped it to period).
  const std::vector<std::string> omega_dims = r.dimensions(r.id("omega"));
  if (omega_dims.size() != 1) throw InputError(file, 0, "omega", "is not one-dimensional");
  const std::string fdim = omega_dims.front();
  const Array omega = r.array("omega", {fdim});

  std::vector<std::string> bodies;  // the body names of "NAME__Dof" labels, in order
  const std::vector<std::size_t> rad_modes = read_dof_modes(r, "radiating_dof", bodies);
  const std::vector<std::size_t> inf_modes = read_dof_modes(r, "influenced_dof", bodies);
  for (const std::string& body : bodies) {
    db.bodies.emplace_back();
    db.bodies.back().name = body;
  }
  if (bodies.size() == 1) db.bodies.clear();  // one named body: a plain database of 6 modes
  // At least the 6 rigid-body modes, as BEMIO reads it; DOFs absent from the file stay zero.
  db.modes = static_cast<int>(
      std::max({kRigidDofNames.size(), *std::max_element(rad_modes.begin(), rad_modes.end()) + 1,
                *std::max_element(inf_modes.begin(), inf_modes.end()) + 1}));
  const auto n = static_cast<Eigen::Index>(db.modes);

  // Finite positive frequencies in ascending order; omega = 0 and inf are the A(0), A(inf) rows.
  std::vector<std::size_t> order;
  std::optional<std::size_t> zero_row, infinite_row;
  for (std::size_t k = 0; k < omega.values.size(); ++k) {
    const double w = omega.values[k];
    if (w == 0.0) {
      zero_row = k;
    } else if (std::isinf(w) && w > 0) {
      infinite_row = k;
    } else if (std::isfinite(w) && w > 0) {
      order.push_back(k);
    } else {
      throw InputError(file, 0, "omega", "value " + std::to_string(w) + " is not >= 0");
    }
  }
  std::sort(order.begin(), order.end(),
            [&](std::size_t a, std::size_t b) { return omega.values[a] < omega.values[b]; });
  for (const std::size_t k : order) db.omega.push_back(omega.values[k]);

  // Radiation: element (k, radiating j, influenced i) is A_k(i, j).
  const auto radiation_at = [&](const Array& a, std::size_t k) {
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t jr = 0; jr < rad_modes.size(); ++jr) {
      for (std::size_t ii = 0; ii < inf_modes.size(); ++ii) {
        m(inf_modes[ii], rad_modes[jr]) =
            a.at({{fdim.c_str(), k}, {"radiating_dof", jr}, {"influenced_dof", ii}});
      }
    }
    return m;
  };
  const Array added_mass = r.array("added_mass", {fdim, "radiating_dof", "influenced_dof"});
  const Array damping = r.array("radiation_damping", {fdim, "radiating_dof", "influenced_dof"});
  for (const std::size_t k : order) {
    db.added_mass.push_back(radiation_at(added_mass, k));
    db.damping.push_back(radiation_at(damping, k));
  }
  if (zero_row) db.added_mass_zero = radiation_at(added_mass, *zero_row);
  if (infinite_row) db.added_mass_infinite = radiation_at(added_mass, *infinite_row);
  const auto limit = [&](const std::string& name, std::optional<Eigen::MatrixXd>& target) {
    if (r.has(name)) target = radiation_at(r.array(name, {"radiating_dof", "influenced_dof"}), 0);
  };
  limit("zero_frequency_added_mass", db.added_mass_zero);
  limit("infinite_frequency_added_mass", db.added_mass_infinite);

  // Excitation and RAOs (complex, Capytaine's e^{-iwt}: conjugated back to hydrobem's).
  if (r.has("wave_direction")) {
    const Array direction = r.array("wave_direction", {"wave_direction"});
    for (const double rad : direction.values) db.heading_deg.push_back(rad * kDegreesPerRadian);
  }
  const bool any_complex = r.has("excitation_force") || r.has("diffraction_force") ||
                           r.has("Froude_Krylov_force") || r.has("Haskind_excitation_force") ||
                           r.has("RAO");
  if (any_complex) {
    const std::vector<std::string> parts = r.strings("complex");
    const auto re = std::find(parts.begin(), parts.end(), "re");
    const auto im = std::find(parts.begin(), parts.end(), "im");
    if (parts.size() != 2 || re == parts.end() || im == parts.end()) {
      throw InputError(file, 0, "complex", "expected the two labels 're' and 'im'");
    }
    const std::size_t i_re = static_cast<std::size_t>(re - parts.begin());
    const std::size_t i_im = static_cast<std::size_t>(im - parts.begin());
    const auto nh = static_cast<Eigen::Index>(db.heading_deg.size());
    const auto complex_tables = [&](const Array& a, const std::string& dof_dim,
                                    const std::vector<std::size_t>& modes) {
      ComplexTables tables;
      for (const std::size_t k : order) {
        Eigen::MatrixXcd x = Eigen::MatrixXcd::Zero(n, nh);
        for (std::size_t h = 0; h < static_cast<std::size_t>(nh); ++h) {
          for (std::size_t d = 0; d < modes.size(); ++d) {
            const double real = a.at({{"complex", i_re},
                                      {fdim.c_str(), k},
                                      {"wave_direction", h},
                                      {dof_dim.c_str(), d}});
            const double imag = a.at({{"complex", i_im},
                                      {fdim.c_str(), k},
                                      {"wave_direction", h},
                                      {dof_dim.c_str(), d}});
            x(modes[d], h) = std::conj(std::complex<double>(real, imag));
          }
        }
        tables.push_back(std::move(x));
      }
      return tables;
    };
    const std::vector<std::string> force_dims = {"complex", fdim, "wave_direction",
                                                 "influenced_dof"};
    // A force of the file that was measured, not derived by the writer from the others.
    const auto force = [&](const std::string& name) -> std::optional<ComplexTables> {
      if (!r.has(name)) return std::nullopt;
      const Array a = r.array(name, force_dims);
      if (a.derived_from) return std::nullopt;
      return complex_tables(a, "influenced_dof", inf_modes);
    };
    const auto froude_krylov = force("Froude_Krylov_force");
    const auto scattering = force("diffraction_force");
    if (froude_krylov) db.froude_krylov = *froude_krylov;
    if (scattering) db.scattering = *scattering;
    if (auto excitation = force("excitation_force")) {
      db.excitation = std::move(*excitation);
    } else if (froude_krylov && scattering) {
      // Capytaine: excitation_force = Froude_Krylov_force + diffraction_force.
      for (std::size_t k = 0; k < order.size(); ++k) {
        db.excitation.push_back((*froude_krylov)[k] + (*scattering)[k]);
      }
    }
    if (auto haskind = force("Haskind_excitation_force")) db.haskind = std::move(*haskind);
    if (r.has("RAO")) {
      db.rao = complex_tables(r.array("RAO", {"complex", fdim, "wave_direction", "radiating_dof"}),
                              "radiating_dof", rad_modes);
    }
  }

  // Mean drift (real): element (k, heading h, influenced i) is D_k(i, h).
  const auto drift = [&](const std::string& name, std::vector<Eigen::MatrixXd>& target) {
    if (!r.has(name)) return;
    const Array a = r.array(name, {fdim, "wave_direction", "influenced_dof"});
    const auto nh = static_cast<Eigen::Index>(db.heading_deg.size());
    for (const std::size_t k : order) {
      Eigen::MatrixXd d = Eigen::MatrixXd::Zero(n, nh);
      for (std::size_t h = 0; h < static_cast<std::size_t>(nh); ++h) {
        for (std::size_t ii = 0; ii < inf_modes.size(); ++ii) {
          d(inf_modes[ii], h) =
              a.at({{fdim.c_str(), k}, {"wave_direction", h}, {"influenced_dof", ii}});
        }
      }
      target.push_back(std::move(d));
    }
  };
  drift("mean_drift_far_field", db.mean_drift_far_field);
  drift("mean_drift_near_field", db.mean_drift_near_field);

  // Statics: (influenced i, radiating j) is M(i, j).
  const auto statics = [&](const std::string& name, std::optional<Eigen::MatrixXd>& target) {
    if (!r.has(name)) return;
    const Array a = r.array(name, {"influenced_dof", "radiating_dof"});
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
    for (std::size_t ii = 0; ii < inf_modes.size(); ++ii) {
      for (std::size_t jr = 0; jr < rad_modes.size(); ++jr) {
        m(inf_modes[ii], rad_modes[jr]) = a.at({{"influenced_dof", ii}, {"radiating_dof", jr}});
      }
    }
    target = m;
  };
  statics("hydrostatic_stiffness", db.restoring);
  statics("inertia_matrix", db.mass);
  const auto vector3 = [&](const std::string& name, std::optional<Eigen::Vector3d>& target) {
    if (!r.has(name)) return;
    const Array a = r.array(name, r.dimensions(r.id(name)));
    if (a.values.size() != 3) throw InputError(file, 0, name, "does not hold 3 values");
    target = Eigen::Vector3d(a.values[0], a.values[1], a.values[2]);
  };
  vector3("displaced_volumes", db.displaced_volumes);
  vector3("center_of_buoyancy", db.center_of_buoyancy);
  vector3("center_of_mass", db.center_of_gravity);
  return db;
}

}  // namespace

void NetcdfOptions::validate() const {
  if (body_name.find('+') != std::string::npos) {
    throw InputError("", 0, "body_name",
                     "'" + body_name + "' contains '+', which Capytaine and BEMIO read as " +
                         "several bodies joined");
  }
}

void write_netcdf(const HydroDatabase& db, const fs::path& path, const NetcdfOptions& options) {
  options.validate();
  const std::string file = path.string();
  validate_database(db, file);
  const std::string temporary = file + ".tmp" + std::to_string(::getpid());
  const std::lock_guard<std::mutex> lock(netcdf_mutex());
  int ncid = 0;
  check(nc_create(temporary.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid), file, "",
        "cannot create " + temporary);
  try {
    write_dataset(ncid, db, file, options);
    check(nc_close(ncid), file, "", "cannot close " + temporary);
  } catch (...) {
    nc_abort(ncid);
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw;
  }
  std::error_code error;
  fs::rename(temporary, path, error);
  if (error) {
    fs::remove(temporary, error);
    throw InputError(file, 0, "", "cannot rename " + temporary + " to it");
  }
}

HydroDatabase read_netcdf(const fs::path& path) {
  const std::string file = path.string();
  const std::lock_guard<std::mutex> lock(netcdf_mutex());
  if (!fs::is_regular_file(path)) throw InputError(file, 0, "", "no such file");
  int ncid = 0;
  check(nc_open(file.c_str(), NC_NOWRITE, &ncid), file, "", "cannot open as NetCDF");
  try {
    HydroDatabase db = read_dataset(ncid, file, path);
    nc_close(ncid);
    return db;
  } catch (...) {
    nc_close(ncid);
    throw;
  }
}

}  // namespace hydrobem::rao
