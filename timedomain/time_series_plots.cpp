#include "timedomain/time_series_plots.hpp"

#include <cstdio>
#include <numbers>
#include <sstream>
#include <utility>

#include "core/error.hpp"
#include "timedomain/mode_names.hpp"

namespace hydrobem::timedomain {
namespace {


std::size_t stride_for(std::size_t samples, const TimeSeriesPlotOptions& options) {
  return samples <= options.max_points ? 1 : (samples + options.max_points - 1) / options.max_points;
}

// One panel with one curve y(k) for k = 0, stride, 2 stride, ...
template <typename Value>
rao::PlotPanel panel(const std::string& title, const std::string& y_label, std::size_t samples, std::size_t stride,
                     Value&& time_and_value) {
  rao::PlotPanel p;
  p.title = title;
  p.x_label = "t (s)";
  p.y_label = y_label;
  rao::PlotCurve curve;
  for (std::size_t k = 0; k < samples; k += stride) {
    const auto [t, y] = time_and_value(k);
    curve.x.push_back(t);
    curve.y.push_back(y);
  }
  p.curves.push_back(std::move(curve));
  return p;
}

std::filesystem::path with_suffix(const std::filesystem::path& prefix, const char* suffix) {
  return std::filesystem::path(prefix.string() + suffix);
}

}  // namespace

void TimeSeriesPlotOptions::validate() const {
  if (max_points < 2) {
    std::ostringstream m;
    m << "value " << max_points << ": must be >= 2";
    throw InputError("", 0, "plots.max_points", m.str());
  }
}

rao::PlotFigure motions_figure(const SimulationResult& result, const TimeSeriesPlotOptions& options) {
  options.validate();
  rao::PlotFigure figure;
  const int modes = result.position.empty() ? 6 : static_cast<int>(result.position.front().size());
  figure.title = modes > 6 ? "Motions of the body origins" : "Motions of the body origin";
  const std::size_t stride = stride_for(result.time.size(), options);
  for (int mode = 0; mode < modes; ++mode) {
    const bool rotation = mode % 6 >= 3;
    const double scale = rotation ? 180.0 / std::numbers::pi : 1.0;
    const std::string name = modes > 6 ? mode_name(mode, modes) : std::to_string(mode + 1) + " " + rigid_mode_name(mode);
    figure.panels.push_back(panel(name, rotation ? "deg" : "m",
                                  result.time.size(), stride, [&](std::size_t k) {
                                    return std::pair{result.time[k], scale * result.position[k][mode]};
                                  }));
  }
  return figure;
}

rao::PlotFigure channels_figure(const SimulationResult& result, const TimeSeriesPlotOptions& options) {
  options.validate();
  rao::PlotFigure figure;
  figure.title = "Line tensions, fender forces and connection powers";
  const std::size_t stride = stride_for(result.time.size(), options);
  for (std::size_t c = 0; c < result.channel_names.size(); ++c) {
    const auto column = static_cast<Eigen::Index>(c);
    const bool power = result.channel_names[c].ends_with("_power");  // system_forces.hpp
    figure.panels.push_back(panel(result.channel_names[c], power ? "W" : "N", result.time.size(), stride, [&](std::size_t k) {
      return std::pair{result.time[k], result.channels(static_cast<Eigen::Index>(k), column)};
    }));
  }
  return figure;
}

rao::PlotFigure force_figure(const ForceSeries& force, const std::string& title, const TimeSeriesPlotOptions& options) {
  options.validate();
  rao::PlotFigure figure;
  figure.title = title;
  const auto samples = static_cast<std::size_t>(force.values.cols());
  const std::size_t stride = stride_for(samples, options);
  for (int mode = 0; mode < 6; ++mode) {
    char title[16];
    std::snprintf(title, sizeof title, "F%d %s", mode + 1, rigid_mode_name(mode));
    figure.panels.push_back(panel(title, mode >= 3 ? "N m" : "N", samples, stride, [&](std::size_t k) {
                                    return std::pair{force.start + static_cast<double>(k) * force.step,
                                                     force.values(mode, static_cast<Eigen::Index>(k))};
                                  }));
  }
  return figure;
}

std::vector<std::filesystem::path> write_simulation_plots(const SimulationResult& result, const ForceSeries* drift,
                                                          const std::filesystem::path& prefix,
                                                          const TimeSeriesPlotOptions& options) {
  std::vector<std::filesystem::path> written;
  auto write = [&](const rao::PlotFigure& figure, const char* suffix) {
    written.push_back(with_suffix(prefix, suffix));
    rao::write_svg(figure, written.back());
  };
  write(motions_figure(result, options), "_motions.svg");
  if (!result.channel_names.empty()) write(channels_figure(result, options), "_lines.svg");
  if (drift && drift->values.cols() > 0) write(force_figure(*drift, "Second-order drift force", options), "_drift.svg");
  return written;
}

}  // namespace hydrobem::timedomain
