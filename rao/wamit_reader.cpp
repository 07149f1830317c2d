#include "rao/wamit_reader.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <numbers>
#include <numeric>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/text_reader.hpp"

namespace hydrobem::rao {
namespace {

// Relative tolerance for matching a period of an excitation file to one of the .1 file.
constexpr double kPeriodMatchTolerance = 1e-5;
// Absolute tolerance (deg) for matching headings between excitation and RAO files.
constexpr double kHeadingMatchToleranceDeg = 1e-4;

bool looks_numeric(std::string_view token) {
  double value = 0.0;
  std::string s(token);
  for (char& c : s) {
    if (c == 'D' || c == 'd') c = 'e';
  }
  const char* first = s.data();
  if (!s.empty() && s.front() == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, s.data() + s.size(), value);
  return ec == std::errc() && ptr == s.data() + s.size();
}

// Reads every data line of a numeric file: blank lines are skipped, and a first line that does
// not start with a number is WAMIT's optional header (NUMHDR = 1).
template <typename RowHandler>
void for_each_row(TextReader& reader, RowHandler&& handle) {
  std::string line;
  bool first = true;
  while (reader.next_line(line)) {
    const auto fields = split_fields(line);
    if (fields.empty()) continue;
    if (first && !looks_numeric(fields.front())) {
      first = false;
      continue;
    }
    first = false;
    handle(fields);
  }
}

// The .1 sets the mode count N (its largest I or J) and every table is N x N per period, so an
// index is capped before it sizes them: 8 GB for a misread I = 33333 (found by fuzz_wamit_1).
// kMaxModes is hydrobem's limit, not WAMIT's: 100 bodies of 6 modes, or generalised modes.
constexpr std::size_t kMaxModes = 600;

std::size_t to_mode(const TextReader& reader, std::string_view token, std::string_view field,
                    std::size_t modes) {
  const long value = reader.to_long(token, field);
  const std::size_t limit = modes > 0 ? modes : kMaxModes;
  if (value < 1 || static_cast<std::size_t>(value) > limit) {
    reader.fail(field, "mode index " + std::to_string(value) + " is outside 1.." + std::to_string(limit) +
                           (modes > 0 ? std::string(" (the modes of the .1)") : std::string(" (hydrobem's limit)")));
  }
  return static_cast<std::size_t>(value - 1);
}

void require_columns(const TextReader& reader, std::size_t found, std::size_t expected,
                     std::string_view layout) {
  if (found != expected) {
    reader.fail("columns", "expected " + std::to_string(expected) + " numbers (" +
                               std::string(layout) + "), found " + std::to_string(found));
  }
}

// One .1 row in WAMIT's units (Bbar = 0 in the PER <= 0 limit rows).
struct RadiationRow {
  double period;
  std::size_t i, j;
  double abar, bbar;
};

// The .1 file, periods > 0 in file order.
struct RadiationTable {
  std::vector<double> periods;
  std::vector<RadiationRow> rows;
  std::size_t modes = 0;
  bool has_zero = false;
  bool has_infinite = false;
};

RadiationTable read_radiation_rows(const std::filesystem::path& path) {
  TextReader reader(path.string());
  RadiationTable table;
  for_each_row(reader, [&](const std::vector<std::string_view>& f) {
    if (f.size() != 4 && f.size() != 5) {
      reader.fail("columns", "expected 4 or 5 numbers (PER I J Abar [Bbar]), found " +
                                 std::to_string(f.size()));
    }
    const double period = reader.to_double(f[0], "PER");
    const std::size_t i = to_mode(reader, f[1], "I", 0);
    const std::size_t j = to_mode(reader, f[2], "J", 0);
    const double abar = reader.to_double(f[3], "Abar");
    double bbar = 0.0;
    if (period > 0.0) {
      if (f.size() != 5) reader.fail("Bbar", "missing: a row with PER > 0 needs Abar and Bbar");
      bbar = reader.to_double(f[4], "Bbar");
      if (std::find(table.periods.begin(), table.periods.end(), period) == table.periods.end()) {
        table.periods.push_back(period);
      }
    } else if (period == 0.0) {
      table.has_infinite = true;
    } else {
      table.has_zero = true;
    }
    table.modes = std::max({table.modes, i + 1, j + 1});
    table.rows.push_back({period, i, j, abar, bbar});
  });
  if (table.rows.empty()) throw InputError(path.string(), 0, "", "no data rows");
  return table;
}

// Index of `period` in `periods` (relative match), or periods.size() when absent.
std::size_t find_period(const std::vector<double>& periods, double period) {
  for (std::size_t k = 0; k < periods.size(); ++k) {
    if (std::abs(periods[k] - period) <= kPeriodMatchTolerance * std::abs(periods[k])) return k;
  }
  return periods.size();
}

// One table entry of a per-period, per-heading file, its value already dimensional.
template <class Value>
struct TableEntry {
  std::size_t frequency, heading, mode;
  Value value;
};

// Index of `beta` in `headings`, appended when new.
std::size_t heading_index(std::vector<double>& headings, double beta) {
  auto h = std::find_if(headings.begin(), headings.end(),
                        [&](double b) { return std::abs(b - beta) <= kHeadingMatchToleranceDeg; });
  if (h != headings.end()) return static_cast<std::size_t>(h - headings.begin());
  headings.push_back(beta);
  return headings.size() - 1;
}

// The entries as per-period modes x headings matrices: the file's headings become the database's
// (`set_headings`) or must equal them (field `heading_field`), and every period of the .1 file
// must have rows.
template <class Matrix, class Value>
std::vector<Matrix> scatter_entries(const std::filesystem::path& path,
                                    const std::vector<TableEntry<Value>>& entries,
                                    const std::vector<double>& file_headings,
                                    const std::vector<double>& period_of, std::vector<double>& headings,
                                    bool set_headings, std::size_t modes, const char* heading_field) {
  if (set_headings) {
    headings = file_headings;
  } else {
    bool same = headings.size() == file_headings.size();
    for (std::size_t h = 0; same && h < headings.size(); ++h) {
      same = std::abs(headings[h] - file_headings[h]) <= kHeadingMatchToleranceDeg;
    }
    if (!same) {
      throw InputError(path.string(), 0, heading_field,
                       "headings differ from those of the first excitation file read");
    }
  }
  std::vector<Matrix> out(period_of.size(), Matrix::Zero(static_cast<Eigen::Index>(modes),
                                                         static_cast<Eigen::Index>(headings.size())));
  std::vector<char> seen(period_of.size(), 0);
  for (const auto& e : entries) {
    out[e.frequency](static_cast<Eigen::Index>(e.mode), static_cast<Eigen::Index>(e.heading)) = e.value;
    seen[e.frequency] = 1;
  }
  for (std::size_t k = 0; k < period_of.size(); ++k) {
    if (!seen[k]) {
      throw InputError(path.string(), 0, "PER",
                       "no rows for period " + std::to_string(period_of[k]) + " s, which the .1 file has");
    }
  }
  return out;
}

// Reads a PER BETA I |X| phase Re Im file into per-period modes x headings matrices.
// `period_of` is the database's period per frequency index; headings are set on first use.
std::vector<Eigen::MatrixXcd> read_complex_table(const std::filesystem::path& path,
                                                 const std::vector<double>& period_of,
                                                 std::vector<double>& headings, bool set_headings,
                                                 std::size_t modes, const WamitScaling& s,
                                                 bool motions) {
  TextReader reader(path.string());
  std::vector<TableEntry<std::complex<double>>> entries;
  std::vector<double> file_headings;
  for_each_row(reader, [&](const std::vector<std::string_view>& f) {
    require_columns(reader, f.size(), 7, "PER BETA I |X| phase Re Im");
    const double period = reader.to_double(f[0], "PER");
    const double beta = reader.to_double(f[1], "BETA");
    const std::size_t mode = to_mode(reader, f[2], "I", modes);
    reader.to_double(f[3], "|X|");
    reader.to_double(f[4], "phase");
    const double re = reader.to_double(f[5], "Re");
    const double im = reader.to_double(f[6], "Im");
    const std::size_t k = find_period(period_of, period);
    if (k == period_of.size()) {
      reader.fail("PER", "period " + std::string(f[0]) + " s is not among the periods of the .1 file");
    }
    const double factor = motions ? motion_factor(s, mode) : excitation_factor(s, mode);
    entries.push_back({k, heading_index(file_headings, beta), mode, factor * std::complex<double>(re, im)});
  });
  if (entries.empty()) throw InputError(path.string(), 0, "", "no data rows");
  return scatter_entries<Eigen::MatrixXcd>(path, entries, file_headings, period_of, headings, set_headings,
                                           modes, "BETA");
}

// A mean-drift file (.7 .8 .9): PER BETA1 BETA2 I |F| phase Re Im. Only the unidirectional rows
// (BETA1 = BETA2) and the modes I >= 1 are kept, as Re (the mean force is real: WAMIT's Im is
// round-off); bidirectional rows and WAMIT v7's I = -4..-6 rows (its second set of mean drift
// moments) are skipped. Headings must equal the database's when it has them already.
std::vector<Eigen::MatrixXd> read_mean_drift_table(const std::filesystem::path& path,
                                                   const std::vector<double>& period_of,
                                                   std::vector<double>& headings,
                                                   bool set_headings, std::size_t modes,
                                                   const WamitScaling& s) {
  TextReader reader(path.string());
  std::vector<TableEntry<double>> entries;
  std::vector<double> file_headings;
  for_each_row(reader, [&](const std::vector<std::string_view>& f) {
    require_columns(reader, f.size(), 8, "PER BETA1 BETA2 I |F| phase Re Im");
    const double period = reader.to_double(f[0], "PER");
    const double beta1 = reader.to_double(f[1], "BETA1");
    const double beta2 = reader.to_double(f[2], "BETA2");
    const long index = reader.to_long(f[3], "I");
    reader.to_double(f[4], "|F|");
    reader.to_double(f[5], "phase");
    const double re = reader.to_double(f[6], "Re");
    reader.to_double(f[7], "Im");
    if (std::abs(beta1 - beta2) > kHeadingMatchToleranceDeg || index < 0) return;
    const std::size_t mode = to_mode(reader, f[3], "I", modes);
    const std::size_t k = find_period(period_of, period);
    if (k == period_of.size()) {
      reader.fail("PER", "period " + std::string(f[0]) + " s is not among the periods of the .1 file");
    }
    entries.push_back({k, heading_index(file_headings, beta1), mode, mean_drift_factor(s, mode) * re});
  });
  if (entries.empty()) throw InputError(path.string(), 0, "", "no unidirectional (BETA1 = BETA2) rows");
  return scatter_entries<Eigen::MatrixXd>(path, entries, file_headings, period_of, headings, set_headings,
                                          modes, "BETA1");
}

Eigen::MatrixXd read_restoring(const std::filesystem::path& path, std::size_t modes,
                               const WamitScaling& s) {
  TextReader reader(path.string());
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(modes),
                                            static_cast<Eigen::Index>(modes));
  for_each_row(reader, [&](const std::vector<std::string_view>& f) {
    require_columns(reader, f.size(), 3, "I J Cbar");
    const std::size_t i = to_mode(reader, f[0], "I", modes);
    const std::size_t j = to_mode(reader, f[1], "J", modes);
    c(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
        restoring_factor(s, i, j) * reader.to_double(f[2], "Cbar");
  });
  return c;
}

// Last three fields of a .mmx summary line as a vector.
Eigen::Vector3d last_three(const TextReader& reader, const std::vector<std::string_view>& f,
                           std::string_view field) {
  if (f.size() < 3) reader.fail(field, "expected three numbers at the end of the line");
  const std::size_t n = f.size();
  return {reader.to_double(f[n - 3], field), reader.to_double(f[n - 2], field),
          reader.to_double(f[n - 1], field)};
}

// WAMIT's .mmx: summary lines, then "I J MASS(I,J)/RHO" rows. Other sections are ignored.
void read_mass_summary(const std::filesystem::path& path, std::size_t modes,
                       const WamitScaling& s, HydroDatabase& db) {
  TextReader reader(path.string());
  Eigen::MatrixXd m = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(modes),
                                            static_cast<Eigen::Index>(modes));
  bool in_mass = false;
  bool any_mass = false;
  // The summary lines fill the body of the last "body N =" line (rao/hydro_database.hpp).
  struct Summary {
    std::optional<Eigen::Vector3d>& displaced_volumes;
    std::optional<Eigen::Vector3d>& center_of_buoyancy;
    std::optional<Eigen::Vector3d>& center_of_gravity;
  };
  const auto summary = [&]() -> Summary {
    if (db.bodies.empty()) return {db.displaced_volumes, db.center_of_buoyancy, db.center_of_gravity};
    HydroDatabase::Body& b = db.bodies.back();
    return {b.displaced_volumes, b.center_of_buoyancy, b.center_of_gravity};
  };
  std::string line;
  while (reader.next_line(line)) {
    const auto f = split_fields(line);
    if (f.empty()) continue;
    if (line.find("body N =") != std::string::npos) {  // WAMIT's "Ouputs for body N = n"
      db.bodies.emplace_back();
      db.bodies.back().name = "body" + std::to_string(db.bodies.size());
    } else if (line.find("Volumes") != std::string::npos) {
      summary().displaced_volumes = std::pow(s.length, 3) * last_three(reader, f, "VOLX VOLY VOLZ");
    } else if (line.find("Center of Buoyancy") != std::string::npos) {
      summary().center_of_buoyancy = s.length * last_three(reader, f, "Xb Yb Zb");
    } else if (line.find("Center of Gravity") != std::string::npos) {
      summary().center_of_gravity = s.length * last_three(reader, f, "Xg Yg Zg");
    } else if (!looks_numeric(f.front())) {
      std::string lower(line);
      std::transform(lower.begin(), lower.end(), lower.begin(),
                     [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
      if (lower.find("mass matrix") != std::string::npos) {
        in_mass = true;
      } else if (lower.find("matrix") != std::string::npos) {
        in_mass = false;
      }
    } else if (in_mass) {
      require_columns(reader, f.size(), 3, "I J MASS(I,J)/RHO");
      const std::size_t i = to_mode(reader, f[0], "I", modes);
      const std::size_t j = to_mode(reader, f[1], "J", modes);
      m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) =
          mass_factor(s, i, j) * reader.to_double(f[2], "MASS(I,J)/RHO");
      any_mass = true;
    }
  }
  if (!any_mass) throw InputError(path.string(), 0, "MASS(I,J)/RHO", "no mass matrix rows");
  db.mass = m;
  if (db.bodies.size() == 1) {  // one body: its summary in the database's own fields
    db.displaced_volumes = db.bodies.front().displaced_volumes;
    db.center_of_buoyancy = db.bodies.front().center_of_buoyancy;
    db.center_of_gravity = db.bodies.front().center_of_gravity;
    db.bodies.clear();
  } else if (!db.bodies.empty() && 6 * db.bodies.size() != modes) {
    throw InputError(path.string(), 0, "NBODY",
                     std::to_string(db.bodies.size()) + " bodies but " + std::to_string(modes) +
                         " modes in the .1 (6 per body)");
  }
}

std::filesystem::path with_extension(const std::filesystem::path& prefix, const char* ext) {
  return std::filesystem::path(prefix.string() + ext);
}

}  // namespace

HydroDatabase read_wamit_tables(const std::filesystem::path& prefix, const WamitScaling& s) {
  s.validate();
  const auto radiation_path = with_extension(prefix, ".1");
  const RadiationTable table = read_radiation_rows(radiation_path);
  const std::size_t n = table.modes;
  const auto ni = static_cast<Eigen::Index>(n);

  HydroDatabase db;
  db.name = prefix.filename().string();
  db.modes = static_cast<int>(n);
  db.rho = s.rho;
  db.g = s.g;
  db.length_scale = s.length;

  // Ascending omega = descending period.
  std::vector<double> periods = table.periods;
  std::sort(periods.begin(), periods.end(), std::greater<>());
  for (double t : periods) db.omega.push_back(2.0 * std::numbers::pi / t);
  db.added_mass.assign(periods.size(), Eigen::MatrixXd::Zero(ni, ni));
  db.damping.assign(periods.size(), Eigen::MatrixXd::Zero(ni, ni));
  if (table.has_zero) db.added_mass_zero = Eigen::MatrixXd::Zero(ni, ni);
  if (table.has_infinite) db.added_mass_infinite = Eigen::MatrixXd::Zero(ni, ni);
  for (const auto& row : table.rows) {
    const double period = row.period;
    const std::size_t i = row.i, j = row.j;
    const auto ii = static_cast<Eigen::Index>(i);
    const auto jj = static_cast<Eigen::Index>(j);
    const double a = added_mass_factor(s, i, j) * row.abar;
    if (period < 0.0) {
      (*db.added_mass_zero)(ii, jj) = a;
    } else if (period == 0.0) {
      (*db.added_mass_infinite)(ii, jj) = a;
    } else {
      const auto k = static_cast<std::size_t>(
          std::find(periods.begin(), periods.end(), period) - periods.begin());
      db.added_mass[k](ii, jj) = a;
      db.damping[k](ii, jj) = damping_factor(s, db.omega[k], i, j) * row.bbar;
    }
  }

  bool headings_set = false;
  auto read_excitation = [&](const char* ext, std::vector<Eigen::MatrixXcd>& target, bool motions) {
    const auto path = with_extension(prefix, ext);
    if (!std::filesystem::exists(path)) return;
    target = read_complex_table(path, periods, db.heading_deg, !headings_set, n, s, motions);
    headings_set = true;
  };
  read_excitation(".3", db.excitation, false);
  read_excitation(".2", db.haskind, false);
  read_excitation(".3fk", db.froude_krylov, false);
  read_excitation(".3sc", db.scattering, false);
  read_excitation(".4", db.rao, true);

  auto read_drift = [&](const char* ext, std::vector<Eigen::MatrixXd>& target) {
    const auto path = with_extension(prefix, ext);
    if (!std::filesystem::exists(path)) return false;
    target = read_mean_drift_table(path, periods, db.heading_deg, !headings_set, n, s);
    headings_set = true;
    return true;
  };
  read_drift(".8", db.mean_drift_far_field);
  if (!read_drift(".9", db.mean_drift_near_field)) read_drift(".7", db.mean_drift_near_field);

  if (const auto path = with_extension(prefix, ".hst"); std::filesystem::exists(path)) {
    db.restoring = read_restoring(path, n, s);
  }
  if (const auto path = with_extension(prefix, ".mmx"); std::filesystem::exists(path)) {
    read_mass_summary(path, n, s, db);
  }
  return db;
}

}  // namespace hydrobem::rao
