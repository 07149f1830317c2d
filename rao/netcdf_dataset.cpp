// NetCDF dataset in Capytaine's layout: writer and reader. Layout, units and sign conventions are
// stated in capytaine_layout.hpp; this file only moves numbers between the layout and the file.
#include "rao/netcdf_dataset.hpp"

#include <netcdf.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <cstddef>
#include <functional>
#include <mutex>
#include <numbers>
#include <numeric>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "core/error.hpp"

namespace hydrobem::rao {
namespace {

namespace fs = std::filesystem;

constexpr std::size_t kRigidModes = 6;
constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

// The netCDF C library is not thread-safe: one reader or writer at a time in this process.
std::mutex& netcdf_mutex() {
  static std::mutex mutex;
  return mutex;
}

using ComplexTables = std::vector<Eigen::MatrixXcd>;

void check(int status, const std::string& file, const std::string& field, const std::string& what) {
  if (status != NC_NOERR) throw InputError(file, 0, field, what + ": " + nc_strerror(status));
}

// ------------------------------------------------------------------------------------------------
// Writing: the dataset of rao/capytaine_layout.hpp, as it is, into the file.

void put_attribute(int ncid, int var, const DatasetAttribute& a, const std::string& file) {
  if (const auto* text = std::get_if<std::string>(&a.value)) {
    check(nc_put_att_text(ncid, var, a.name.c_str(), text->size(), text->c_str()), file, a.name,
          "cannot write attribute");
  } else {
    const double number = std::get<double>(a.value);
    check(nc_put_att_double(ncid, var, a.name.c_str(), NC_DOUBLE, 1, &number), file, a.name,
          "cannot write attribute");
  }
}

void write_dataset(int ncid, const CapytaineDataset& data, const std::string& file) {
  std::vector<int> dimension_ids;
  for (const DatasetDimension& d : data.dimensions) {
    int id = 0;
    check(nc_def_dim(ncid, d.name.c_str(), d.length, &id), file, d.name,
          "cannot define dimension");
    dimension_ids.push_back(id);
  }
  const auto dimension_id = [&](const std::string& name) {
    for (std::size_t d = 0; d < data.dimensions.size(); ++d) {
      if (data.dimensions[d].name == name) return dimension_ids[d];
    }
    throw InputError(file, 0, name, "no such dimension");
  };
  std::vector<int> variable_ids;
  for (const DatasetVariable& v : data.variables) {
    std::vector<int> dims;
    for (const auto& name : v.dims) dims.push_back(dimension_id(name));
    int id = 0;
    check(nc_def_var(ncid, v.name.c_str(), v.text ? NC_STRING : NC_DOUBLE,
                     static_cast<int>(dims.size()), dims.data(), &id),
          file, v.name, "cannot define variable");
    for (const DatasetAttribute& a : v.attributes) put_attribute(ncid, id, a, file);
    variable_ids.push_back(id);
  }
  for (const DatasetAttribute& a : data.attributes) put_attribute(ncid, NC_GLOBAL, a, file);
  check(nc_enddef(ncid), file, "", "cannot leave define mode");
  for (std::size_t k = 0; k < data.variables.size(); ++k) {
    const DatasetVariable& v = data.variables[k];
    if (v.text) {
      std::vector<const char*> pointers;
      for (const auto& s : v.strings) pointers.push_back(s.c_str());
      check(nc_put_var_string(ncid, variable_ids[k], pointers.data()), file, v.name,
            "cannot write values");
    } else {
      check(nc_put_var_double(ncid, variable_ids[k], v.numbers.data()), file, v.name,
            "cannot write values");
    }
  }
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
      std::max({kRigidModes, *std::max_element(rad_modes.begin(), rad_modes.end()) + 1,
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


void write_netcdf(const HydroDatabase& db, const fs::path& path, const NetcdfOptions& options) {
  const std::string file = path.string();
  const CapytaineDataset dataset = capytaine_dataset(db, options, file);
  const std::string temporary = file + ".tmp" + std::to_string(::getpid());
  const std::lock_guard<std::mutex> lock(netcdf_mutex());
  int ncid = 0;
  check(nc_create(temporary.c_str(), NC_NETCDF4 | NC_CLOBBER, &ncid), file, "",
        "cannot create " + temporary);
  try {
    write_dataset(ncid, dataset, file);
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
