#pragma once
// The main dimensions of a ship estimated from its hydrostatics, for the passing-ship suction
// (diagnosis/model_extension.hpp) when an experiment states no length, beam and draft.
//
// The hull is taken from the equal-exponent family of wake/hull_form.hpp (waterline y = B/2 (1 -
// |2x/L|^s), block coefficient Cb = (s / (s + 1))^2). For that waterplane
//   A_wp = L B s / (s + 1),   I_L = (L^3 B / 4) (1/3 - 1/(s + 3)),  so  I_L / A_wp = L^2 (s + 1) / (12 (s + 3))
// (the box s -> inf gives L^2 / 12, Wigley's s = 2 gives L^2 / 20). From the tables:
//   V    = m / rho                                   (the displaced volume of the stated mass)
//   A_wp = C33 / (rho g)                             (WAMIT manual v7.4, eq. 3.2: C33 = rho g A_wp)
//   I_L  = C55 / (rho g)                             (C55 = rho g (I_L + V z_b) - m g z_g: the last two
//                                                     terms, V (z_b - z_g) beside V BM_L, are a per cent
//                                                     or two of a ship's I_L and are left out)
// and V = Cb L B T. These are three equations for L, B, T and s; the fourth is an assumed beam to
// draft ratio B / T = 3 (tankers and FPSOs lie at 2.7-3.9), so the estimate is rough: the fitted
// suction gain absorbs what it misses, and the report says the dimensions were estimated.
#include <optional>
#include <string>

namespace hydrobem::diagnosis {

struct MainDimensions {
  double length = 0.0, beam = 0.0, draft = 0.0;  // m
  double block_coefficient = 0.0;
};

inline constexpr double kAssumedBeamToDraft = 3.0;

// Empty, with the reason in `why_not`, when C33 or C55 is not positive or no family member fits.
std::optional<MainDimensions> main_dimensions_from_hydrostatics(double mass, double rho, double g, double c33, double c55,
                                                               std::string& why_not);

}  // namespace hydrobem::diagnosis
