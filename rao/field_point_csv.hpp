#pragma once
// The field-point table of a run (panel/field_points.hpp computes it) and its CSV file,
// <prefix>_field_points.csv: one row per frequency, heading and point, per unit wave amplitude,
// DESIGN.md conventions (e^{iwt}, phases relative to the incident elevation at the origin):
//   omega_rad_s, heading_deg, x_m, y_m, z_m,
//   p_diffraction_re, p_diffraction_im   (Pa/m, the body held fixed: incident + scattered),
//   p_total_re, p_total_im               (Pa/m, with the body's motions: + radiated),
//   eta_total_re, eta_total_im           (m/m, free-surface elevation; empty for z < 0),
// and when the table has velocities (panel/source_formulation.hpp), with the body's motions:
//   u_re, u_im, v_re, v_im, w_re, w_im   (m/s per m, the fluid velocity along x, y, z).
// Kept free of the panel library: plain tables in, a file out (written atomically).
#include <array>
#include <filesystem>
#include <vector>

#include <Eigen/Core>

namespace hydrobem::rao {

struct FieldPointTable {
  std::vector<Eigen::Vector3d> points;  // m
  std::vector<double> omega;            // rad/s
  std::vector<double> heading_deg;      // deg
  // Per frequency: points x headings.
  std::vector<Eigen::MatrixXcd> diffraction_pressure, pressure, elevation;
  // Per frequency, when requested (else empty): the x, y, z velocity, each points x headings.
  std::vector<std::array<Eigen::MatrixXcd, 3>> velocity;
};

// Throws InputError naming the table whose sizes do not match the points, headings or frequencies.
void write_field_point_csv(const FieldPointTable& table, const std::filesystem::path& path);

}  // namespace hydrobem::rao
