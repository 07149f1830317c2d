#pragma once
// Numbers and strings as hydrobem writes them into the TOML and CSV files it makes (experiment
// folders, run summaries): ten significant digits, and TOML values that read back as what they
// are (a float always with a '.' or an exponent, never an integer).
#include <string>

#include <Eigen/Core>

namespace hydrobem {

std::string number_text(double value);                // "%.10g"
std::string toml_number(double value);                // number_text, with ".0" where it would read as an integer
std::string toml_string(const std::string& text);     // double-quoted, '"' and '\' escaped
std::string toml_vector(const Eigen::Vector3d& v);    // "[x, y, z]" of toml_number

}  // namespace hydrobem
