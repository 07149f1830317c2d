#pragma once
// One checked reader for every TOML input file of hydrobem (run files, simulation files, wake
// cases, experiment folders, synthesis files). It parses the file once and reads typed values
// from it; every problem is an InputError "FILE:LINE: DOTTED.KEY: RULE", the line taken from
// toml++'s source position of the offending value (or of its table when the key is missing).
//
// How to use it:
//
//   const TomlReader r(path);                          // InputError if missing or not TOML
//   const toml::table& root = r.root();
//   r.only_keys(root, "", {"title", "environment"});   // unknown keys are errors
//   std::string title = r.text(root, "", "title").value_or("");
//   if (const toml::table* env = r.table(root, "", "environment")) {
//     r.only_keys(*env, "environment", {"depth", "rho"});
//     double depth = r.depth(*env, "environment", "depth").value_or(inf);  // "infinite" | m > 0
//     double rho = r.positive(*env, "environment", "rho", "kg/m^3").value_or(1025.0);
//   }
//   auto kind = r.choice(t, "waves", "type", &wave_input_kind_from_string);  // enum via from_string
//   r.checked(t, "passing_ship", [&] { track.validate(); });  // validate() errors get file + line
//
// Conventions: `prefix` is the dotted name of the table that holds `key` ("" for the root,
// "mesh.transform", "waves.component"); numbers accept integers and floats but never NaN or
// infinity; getters named after a type return std::nullopt when the key is absent and fail when
// it has another type; `required_*` fail with "is required" at the table's line when absent.
// Relative paths are relative to the folder of the file. Units are the caller's: the reader only
// quotes the unit it is given in a message.
#include <cstddef>
#include <filesystem>
#include <initializer_list>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <Eigen/Core>
#include <toml++/toml.h>

#include "core/error.hpp"

namespace hydrobem {

class TomlReader {
 public:
  // Parses `path`. InputError(path, 0, "", "no such file") when it is not a file, and
  // InputError(path, line, "", what toml++ says) when it is not valid TOML. Messages name the
  // file as `path` is written.
  explicit TomlReader(std::filesystem::path path);

  const std::filesystem::path& path() const { return path_; }
  const toml::table& root() const { return root_; }

  // "prefix.key", or "key" when prefix is empty.
  static std::string dotted(std::string_view prefix, std::string_view key);

  // Throws InputError(file, line of `node`, key, message).
  [[noreturn]] void fail(const toml::node& node, std::string_view key, std::string_view message) const;

  // Rejects the first key of `table` that is not in `allowed`: "unknown key (expected one of: ...)".
  void only_keys(const toml::table& table, std::string_view prefix,
                 std::initializer_list<std::string_view> allowed) const;
  void only_keys(const toml::table& table, std::string_view prefix,
                 const std::vector<std::string_view>& allowed) const;

  // A sub-table; nullptr when absent.
  const toml::table* table(const toml::table& parent, std::string_view prefix, std::string_view key) const;
  // A sub-table that must be there: "is required" (then `what_it_needs`, when given).
  const toml::table& required_table(const toml::table& parent, std::string_view prefix, std::string_view key,
                                    std::string_view what_it_needs = "") const;
  // [[key]] tables, in file order; empty when absent.
  std::vector<const toml::table*> tables(const toml::table& parent, std::string_view prefix,
                                         std::string_view key) const;

  // A finite number (integer or float) at `node`.
  double number_of(const toml::node& node, std::string_view key) const;
  std::optional<double> number(const toml::table& t, std::string_view prefix, std::string_view key) const;
  double required_number(const toml::table& t, std::string_view prefix, std::string_view key) const;
  // A number > 0: "must be > 0 UNIT, not VALUE".
  std::optional<double> positive(const toml::table& t, std::string_view prefix, std::string_view key,
                                 std::string_view unit) const;
  double required_positive(const toml::table& t, std::string_view prefix, std::string_view key,
                           std::string_view unit) const;
  // A TOML integer (a float is refused).
  std::optional<long> integer(const toml::table& t, std::string_view prefix, std::string_view key) const;
  // A whole number >= 1, written as an integer or a float without a fraction (a count).
  std::optional<std::size_t> count(const toml::table& t, std::string_view prefix, std::string_view key) const;
  std::optional<bool> boolean(const toml::table& t, std::string_view prefix, std::string_view key) const;
  std::optional<std::string> text(const toml::table& t, std::string_view prefix, std::string_view key) const;
  std::string required_text(const toml::table& t, std::string_view prefix, std::string_view key) const;

  // A water depth in metres: a number > 0 or the word "infinite" (returned as +infinity).
  std::optional<double> depth(const toml::table& t, std::string_view prefix, std::string_view key) const;

  // An array of numbers; `size` 0 accepts any non-empty length. Elements are named "key[i]".
  std::vector<double> numbers_of(const toml::node& node, std::string_view key, std::size_t size) const;
  std::optional<std::vector<double>> numbers(const toml::table& t, std::string_view prefix, std::string_view key,
                                             std::size_t size = 0) const;
  // A fixed-size vector, e.g. vector<3>(t, "mass", "cog").
  template <int Size>
  std::optional<Eigen::Matrix<double, Size, 1>> vector(const toml::table& t, std::string_view prefix,
                                                       std::string_view key) const {
    const auto values = numbers(t, prefix, key, Size);
    if (!values) return std::nullopt;
    return Eigen::Matrix<double, Size, 1>(values->data());
  }
  // A rows x cols matrix written as an array of rows; `rows` 0 accepts any non-empty count.
  Eigen::MatrixXd matrix_of(const toml::node& node, std::string_view key, std::size_t rows, std::size_t cols) const;
  std::optional<Eigen::MatrixXd> matrix(const toml::table& t, std::string_view prefix, std::string_view key,
                                        std::size_t rows, std::size_t cols) const;

  // A path relative to the folder of this file (an absolute one is kept).
  std::filesystem::path relative_path(const std::string& written) const;
  std::optional<std::filesystem::path> relative_path(const toml::table& t, std::string_view prefix,
                                                    std::string_view key) const;
  // A required path that must name an existing file: "no such file: PATH".
  std::filesystem::path existing_file(const toml::table& t, std::string_view prefix, std::string_view key) const;

  // A string read through `parse` (an enum's from_string): its InputError becomes one at the key.
  template <typename Parse>
  auto choice(const toml::table& t, std::string_view prefix, std::string_view key, Parse&& parse) const
      -> std::optional<decltype(parse(std::string()))> {
    const auto word = text(t, prefix, key);
    if (!word) return std::nullopt;
    try {
      return parse(*word);
    } catch (const InputError& error) {
      if (!error.file().empty()) throw;
      fail(*t.get(key), dotted(prefix, key), error.message());
    }
  }

  // Runs `check` (a library's validate(), a constructor that checks its input); an InputError
  // from it that names no file is rethrown at `node`'s line with the key "prefix.FIELD".
  template <typename Check>
  void checked(const toml::node& node, std::string_view prefix, Check&& check) const {
    try {
      check();
    } catch (const InputError& error) {
      if (!error.file().empty()) throw;
      fail(node, error.field().empty() ? std::string(prefix) : dotted(prefix, error.field()), error.message());
    }
  }

 private:
  std::filesystem::path path_;
  toml::table root_;
};

}  // namespace hydrobem
