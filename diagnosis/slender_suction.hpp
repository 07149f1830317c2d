#pragma once
// The passing ship's suction on a ship at rest, for the exact synthesizer
// (diagnosis/exact_synthesis.hpp): slender-body theory of Tuck & Newman (1974, "Hydrodynamic
// interactions between ships", 10th Symp. on Naval Hydrodynamics, 35-70) for a ship at rest, as
// Wang (1975, "Dynamic effects of ship passage on moored vessels", J. Waterways, Harbors and
// Coastal Eng. Div., ASCE 101(WW3), 247-258) gives it. Written apart from wake/suction_force.hpp
// (the diagnosis's model), with its own hull description and quadrature.
//
// Low Froude number: the free surface is a rigid wall, each hull a double body of section 2 S(x).
// The passing hull, moving at velocity V along x (V = +-U), is a line of sources of strength
// -V d(2 S_1)/dx_1, whose potential at the ship at rest is phi = (V / 2 pi) int S_1'(x_1) / r dx_1.
// The unsteady pressure p = -rho phi_t (phi_t = -V phi_x: the pattern moves with the hull),
// integrated over the ship at rest (Gauss: rho int S_2(x) grad phi_t dx along its axis, then by
// parts with S_2 = 0 at the ends), gives (Wang 1975, eqs. 13-15, in this file's signs):
//
//   F_x = -(rho V^2 / 2 pi) sum_n c_n int int S_1'(x_1) S_2'(x) (x - x_1) / r_n^3 dx_1 dx
//   F_y =  (rho V^2 / 2 pi) sum_n c_n int int S_1'(x_1) S_2'(x) eta / r_n^3 dx_1 dx
//   N_z =  (rho V^2 / 2 pi) sum_n c_n int int S_1'(x_1) [S_2(x) + x S_2'(x)] eta / r_n^3 dx_1 dx
//
// r_n^2 = (x - x_1)^2 + eta^2 + (2 n h)^2; eta = the track's y (centre line to centre line);
// deep water: n = 0 only; depth h: the bottom is a wall too, its images at z = +-2 n h (c_0 = 1,
// c_n = 2), summed until a term changes no component by more than 1e-6 of the largest. Forces
// about the midship of the ship at rest (the origin), F_y > 0 toward +y, N_z CCW from above.
//
// Hulls: a parabolic sectional-area curve S(x) = S_m (1 - (2 x / L)^2) on -L/2 <= x <= L/2
// (prismatic coefficient 2/3), S_m = 3 V / (2 L) so that it displaces the hull's volume V; the
// integrals by composite Simpson's rule on `intervals` intervals per hull. Far from the track
// (|eta| >> L) F_y(abeam) -> 3 rho U^2 V_1 V_2 / (2 pi eta^4), whatever the area curves: the
// identity the tests check. Beside wake/suction_force.hpp (the same theory on Wigley-family
// hulls) for a 250 m ship 300 m off: sway within 6 %, surge within 7 %, the yaw moment about 30 %
// smaller (tests/diagnosis/slender_suction_test.cpp).
#include <vector>

namespace hydrobem::diagnosis {

struct SlenderHull {
  double length = 0.0;  // m
  double volume = 0.0;  // m^3, displaced
};

struct SuctionLoad {
  double surge = 0.0, sway = 0.0, yaw = 0.0;  // N, N, N m
};

class SlenderSuction {
 public:
  // depth: m, +infinity for deep water. InputError naming the field for a bad length or volume,
  // a depth <= 0 or intervals < 4.
  SlenderSuction(SlenderHull passing, SlenderHull at_rest, double density, double depth, int intervals = 64);

  // The load when the passing midship is at x = stagger, its track at y = offset, velocity V
  // (m/s, signed along x). InputError when |offset| is zero.
  SuctionLoad at(double stagger, double offset, double velocity) const;

 private:
  double density_, depth_;
  std::vector<double> x1_, w1_;       // passing stations about its midship, Simpson weight * S_1'
  std::vector<double> x2_, w2_, m2_;  // at-rest stations, weight * S_2', weight * (S_2 + x S_2')
};

}  // namespace hydrobem::diagnosis
