#include "timedomain/force_series.hpp"

#include <cctype>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/text_reader.hpp"

namespace hydrobem::timedomain {

Eigen::VectorXd ForceSeries::at(double t) const {
  Eigen::VectorXd out = Eigen::VectorXd::Zero(values.rows());
  add_at(t, out);
  return out;
}

UniformSamples read_uniform_csv(const std::filesystem::path& path, const std::vector<std::string>& columns) {
  TextReader reader(path.string());
  const std::size_t width = columns.size() + 1;
  std::vector<double> times, values;
  std::string line;
  while (reader.next_line(line)) {
    const auto hash = line.find('#');
    const auto fields = split_fields(std::string_view(line).substr(0, hash));
    if (fields.empty()) continue;
    if (times.empty() && std::isalpha(static_cast<unsigned char>(fields.front().front())) != 0) continue;  // names
    if (fields.size() != width)
      reader.fail("columns", "expected " + std::to_string(width) + " columns (t and " + std::to_string(columns.size()) +
                                 " values), found " + std::to_string(fields.size()));
    times.push_back(reader.to_double(fields[0], "t"));
    for (std::size_t c = 0; c < columns.size(); ++c) values.push_back(reader.to_double(fields[c + 1], columns[c]));
    const std::size_t n = times.size();
    if (n == 1 && times[0] < 0.0) reader.fail("t", "the series must start at t >= 0 s");
    if (n >= 2 && !(times[n - 1] > times[n - 2])) reader.fail("t", "times must increase");
    if (n >= 3) {
      const double step = times[1] - times[0];
      if (std::abs((times[n - 1] - times[n - 2]) - step) > 1e-6 * step)
        reader.fail("t", "times must be uniformly spaced (step " + std::to_string(step) + " s from the first two rows)");
    }
  }
  if (times.size() < 2) throw InputError(path.string(), 0, "rows", "a time series needs at least 2 rows");
  UniformSamples samples;
  samples.start = times.front();
  samples.step = times[1] - times[0];
  samples.values = Eigen::Map<const Eigen::MatrixXd>(values.data(), static_cast<Eigen::Index>(columns.size()),
                                                      static_cast<Eigen::Index>(times.size()));
  return samples;
}

ForceSeries read_force_series_csv(const std::filesystem::path& path, int modes) {
  std::vector<std::string> columns;
  for (int j = 1; j <= modes; ++j) columns.push_back("F" + std::to_string(j));
  const UniformSamples samples = read_uniform_csv(path, columns);
  ForceSeries series;
  series.start = samples.start;
  series.step = samples.step;
  series.values = samples.values;
  return series;
}

}  // namespace hydrobem::timedomain
