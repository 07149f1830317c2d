#include "core/toml_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

namespace hydrobem {
namespace {

std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table: return "table";
    case toml::node_type::array: return "array";
    case toml::node_type::string: return "string";
    case toml::node_type::integer: return "integer";
    case toml::node_type::floating_point: return "floating-point number";
    case toml::node_type::boolean: return "boolean";
    default: return "date or time";
  }
}

std::string number_text(double value) {
  std::ostringstream out;
  out << value;
  return out.str();
}

}  // namespace

TomlReader::TomlReader(std::filesystem::path path) : path_(std::move(path)) {
  if (!std::filesystem::is_regular_file(path_)) throw InputError(path_.string(), 0, "", "no such file");
  try {
    root_ = toml::parse_file(path_.string());
  } catch (const toml::parse_error& error) {
    throw InputError(path_.string(), static_cast<long>(error.source().begin.line), "", std::string(error.description()));
  }
}

std::string TomlReader::dotted(std::string_view prefix, std::string_view key) {
  return prefix.empty() ? std::string(key) : std::string(prefix) + "." + std::string(key);
}

void TomlReader::fail(const toml::node& node, std::string_view key, std::string_view message) const {
  throw InputError(path_.string(), static_cast<long>(node.source().begin.line), std::string(key), std::string(message));
}

void TomlReader::only_keys(const toml::table& table, std::string_view prefix,
                           std::initializer_list<std::string_view> allowed) const {
  only_keys(table, prefix, std::vector<std::string_view>(allowed));
}

void TomlReader::only_keys(const toml::table& table, std::string_view prefix,
                           const std::vector<std::string_view>& allowed) const {
  for (const auto& [key, value] : table) {
    if (std::find(allowed.begin(), allowed.end(), key.str()) != allowed.end()) continue;
    std::string expected;
    for (auto name : allowed) expected += (expected.empty() ? "" : ", ") + std::string(name);
    fail(value, dotted(prefix, key.str()), "unknown key (expected one of: " + expected + ")");
  }
}

const toml::table* TomlReader::table(const toml::table& parent, std::string_view prefix, std::string_view key) const {
  const toml::node* node = parent.get(key);
  if (!node) return nullptr;
  if (!node->is_table()) fail(*node, dotted(prefix, key), "must be a table, not a " + type_name(*node));
  return node->as_table();
}

const toml::table& TomlReader::required_table(const toml::table& parent, std::string_view prefix, std::string_view key,
                                              std::string_view what_it_needs) const {
  const toml::table* t = table(parent, prefix, key);
  if (!t) fail(parent, dotted(prefix, key), what_it_needs.empty() ? "is required" : "is required: " + std::string(what_it_needs));
  return *t;
}

std::vector<const toml::table*> TomlReader::tables(const toml::table& parent, std::string_view prefix,
                                                   std::string_view key) const {
  std::vector<const toml::table*> list;
  const toml::node* node = parent.get(key);
  if (!node) return list;
  if (!node->is_array_of_tables()) fail(*node, dotted(prefix, key), "must be written as [[" + dotted(prefix, key) + "]] tables");
  for (const auto& item : *node->as_array()) list.push_back(item.as_table());
  return list;
}

double TomlReader::number_of(const toml::node& node, std::string_view key) const {
  if (auto v = node.value_exact<int64_t>()) return static_cast<double>(*v);
  if (auto v = node.value_exact<double>()) {
    if (!std::isfinite(*v)) fail(node, key, "must be a finite number");
    return *v;
  }
  fail(node, key, "must be a number, not a " + type_name(node));
}

std::optional<double> TomlReader::number(const toml::table& t, std::string_view prefix, std::string_view key) const {
  const toml::node* node = t.get(key);
  if (!node) return std::nullopt;
  return number_of(*node, dotted(prefix, key));
}

double TomlReader::required_number(const toml::table& t, std::string_view prefix, std::string_view key) const {
  if (auto v = number(t, prefix, key)) return *v;
  fail(t, dotted(prefix, key), "is required");
}

std::optional<double> TomlReader::positive(const toml::table& t, std::string_view prefix, std::string_view key,
                                           std::string_view unit) const {
  const auto v = number(t, prefix, key);
  if (v && !(*v > 0.0)) {
    fail(*t.get(key), dotted(prefix, key),
         "must be > 0" + (unit.empty() ? "" : " " + std::string(unit)) + ", not " + number_text(*v));
  }
  return v;
}

double TomlReader::required_positive(const toml::table& t, std::string_view prefix, std::string_view key,
                                     std::string_view unit) const {
  if (auto v = positive(t, prefix, key, unit)) return *v;
  fail(t, dotted(prefix, key), "is required");
}

std::optional<long> TomlReader::integer(const toml::table& t, std::string_view prefix, std::string_view key) const {
  const toml::node* node = t.get(key);
  if (!node) return std::nullopt;
  const auto v = node->value_exact<int64_t>();
  if (!v) fail(*node, dotted(prefix, key), "must be an integer, not a " + type_name(*node));
  return static_cast<long>(*v);
}

std::optional<std::size_t> TomlReader::count(const toml::table& t, std::string_view prefix, std::string_view key) const {
  const auto v = number(t, prefix, key);
  if (!v) return std::nullopt;
  if (*v < 1.0 || *v != std::floor(*v) || *v > static_cast<double>(std::numeric_limits<long>::max()))
    fail(*t.get(key), dotted(prefix, key), "must be a whole number >= 1");
  return static_cast<std::size_t>(*v);
}

std::optional<bool> TomlReader::boolean(const toml::table& t, std::string_view prefix, std::string_view key) const {
  const toml::node* node = t.get(key);
  if (!node) return std::nullopt;
  if (auto v = node->value_exact<bool>()) return *v;
  fail(*node, dotted(prefix, key), "must be true or false, not a " + type_name(*node));
}

std::optional<std::string> TomlReader::text(const toml::table& t, std::string_view prefix, std::string_view key) const {
  const toml::node* node = t.get(key);
  if (!node) return std::nullopt;
  if (auto v = node->value_exact<std::string>()) return *v;
  fail(*node, dotted(prefix, key), "must be a string, not a " + type_name(*node));
}

std::string TomlReader::required_text(const toml::table& t, std::string_view prefix, std::string_view key) const {
  if (auto v = text(t, prefix, key)) return *v;
  fail(t, dotted(prefix, key), "is required");
}

std::optional<double> TomlReader::depth(const toml::table& t, std::string_view prefix, std::string_view key) const {
  const toml::node* node = t.get(key);
  if (!node) return std::nullopt;
  if (auto word = node->value_exact<std::string>()) {
    if (*word == "infinite") return std::numeric_limits<double>::infinity();
    fail(*node, dotted(prefix, key), "must be \"infinite\" or metres > 0, not \"" + *word + "\"");
  }
  const double metres = number_of(*node, dotted(prefix, key));
  if (!(metres > 0.0)) fail(*node, dotted(prefix, key), "must be > 0 m (or \"infinite\"), not " + number_text(metres));
  return metres;
}

std::vector<double> TomlReader::numbers_of(const toml::node& node, std::string_view key, std::size_t size) const {
  const toml::array* array = node.as_array();
  const std::string how_many = size == 0 ? "" : std::to_string(size) + " ";
  if (!array) fail(node, key, "must be an array of " + how_many + "numbers, not a " + type_name(node));
  if (array->empty()) fail(node, key, "must not be empty");
  if (size != 0 && array->size() != size)
    fail(node, key, "must have " + std::to_string(size) + " numbers, not " + std::to_string(array->size()));
  std::vector<double> values;
  for (std::size_t i = 0; i < array->size(); ++i)
    values.push_back(number_of(*array->get(i), std::string(key) + "[" + std::to_string(i) + "]"));
  return values;
}

std::optional<std::vector<double>> TomlReader::numbers(const toml::table& t, std::string_view prefix,
                                                       std::string_view key, std::size_t size) const {
  const toml::node* node = t.get(key);
  if (!node) return std::nullopt;
  return numbers_of(*node, dotted(prefix, key), size);
}

Eigen::MatrixXd TomlReader::matrix_of(const toml::node& node, std::string_view key, std::size_t rows,
                                      std::size_t cols) const {
  const toml::array* array = node.as_array();
  if (!array || array->empty() || (rows != 0 && array->size() != rows)) {
    fail(node, key, "must be an array of " + (rows == 0 ? std::string() : std::to_string(rows) + " ") + "rows of " +
                        std::to_string(cols) + " numbers");
  }
  Eigen::MatrixXd m(static_cast<Eigen::Index>(array->size()), static_cast<Eigen::Index>(cols));
  for (std::size_t i = 0; i < array->size(); ++i) {
    const auto row = numbers_of(*array->get(i), std::string(key) + "[" + std::to_string(i) + "]", cols);
    for (std::size_t j = 0; j < cols; ++j) m(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = row[j];
  }
  return m;
}

std::optional<Eigen::MatrixXd> TomlReader::matrix(const toml::table& t, std::string_view prefix, std::string_view key,
                                                  std::size_t rows, std::size_t cols) const {
  const toml::node* node = t.get(key);
  if (!node) return std::nullopt;
  return matrix_of(*node, dotted(prefix, key), rows, cols);
}

std::filesystem::path TomlReader::relative_path(const std::string& written) const {
  const std::filesystem::path p(written);
  return p.is_absolute() ? p : path_.parent_path() / p;
}

std::optional<std::filesystem::path> TomlReader::relative_path(const toml::table& t, std::string_view prefix,
                                                               std::string_view key) const {
  const auto written = text(t, prefix, key);
  if (!written) return std::nullopt;
  return relative_path(*written);
}

std::filesystem::path TomlReader::existing_file(const toml::table& t, std::string_view prefix,
                                                std::string_view key) const {
  const std::filesystem::path file = relative_path(required_text(t, prefix, key));
  if (!std::filesystem::is_regular_file(file)) fail(*t.get(key), dotted(prefix, key), "no such file: " + file.string());
  return file;
}

}  // namespace hydrobem
