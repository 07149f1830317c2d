#include "rao/field_point_csv.hpp"

#include <cmath>
#include <complex>
#include <ostream>
#include <string>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace hydrobem::rao {
namespace {
constexpr int kDigits = 12;
}  // namespace

void write_field_point_csv(const FieldPointTable& t, const std::filesystem::path& path) {
  const auto np = static_cast<Eigen::Index>(t.points.size());
  const auto nh = static_cast<Eigen::Index>(t.heading_deg.size());
  const std::pair<const std::vector<Eigen::MatrixXcd>*, const char*> tables[] = {
      {&t.diffraction_pressure, "diffraction_pressure"}, {&t.pressure, "pressure"},
      {&t.elevation, "elevation"}};
  for (const auto& [table, name] : tables) {
    bool ok = table->size() == t.omega.size();
    for (const auto& m : *table) ok = ok && m.rows() == np && m.cols() == nh;
    if (!ok) {
      throw InputError(path.string(), 0, name,
                       "need one " + std::to_string(np) + " x " + std::to_string(nh) +
                           " (points x headings) table per frequency");
    }
  }
  const bool velocities = !t.velocity.empty();
  if (velocities) {
    bool ok = t.velocity.size() == t.omega.size();
    for (const auto& components : t.velocity) {
      for (const auto& m : components) ok = ok && m.rows() == np && m.cols() == nh;
    }
    if (!ok) {
      throw InputError(path.string(), 0, "velocity",
                       "need three " + std::to_string(np) + " x " + std::to_string(nh) +
                           " (points x headings) tables per frequency");
    }
  }
  write_file_atomically(path, [&](std::ostream& out) {
    out.precision(kDigits);
    out << "omega_rad_s,heading_deg,x_m,y_m,z_m,p_diffraction_re,p_diffraction_im,p_total_re,"
           "p_total_im,eta_total_re,eta_total_im"
        << (velocities ? ",u_re,u_im,v_re,v_im,w_re,w_im" : "") << '\n';
    for (std::size_t k = 0; k < t.omega.size(); ++k) {
      for (Eigen::Index h = 0; h < nh; ++h) {
        for (Eigen::Index i = 0; i < np; ++i) {
          const Eigen::Vector3d& x = t.points[static_cast<std::size_t>(i)];
          const std::complex<double> pd = t.diffraction_pressure[k](i, h), p = t.pressure[k](i, h);
          const std::complex<double> eta = t.elevation[k](i, h);
          out << t.omega[k] << ',' << t.heading_deg[static_cast<std::size_t>(h)] << ',' << x.x()
              << ',' << x.y() << ',' << x.z() << ',' << pd.real() << ',' << pd.imag() << ','
              << p.real() << ',' << p.imag() << ',';
          if (!std::isnan(eta.real())) out << eta.real() << ',' << eta.imag();
          else out << ',';
          if (velocities) {
            for (const Eigen::MatrixXcd& component : t.velocity[k]) {
              out << ',' << component(i, h).real() << ',' << component(i, h).imag();
            }
          }
          out << '\n';
        }
      }
    }
  });
}

}  // namespace hydrobem::rao
