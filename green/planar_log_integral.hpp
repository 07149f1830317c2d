#pragma once
// The exact integral of the two-dimensional Rankine kernel ln r over a flat panel, for a point in
// the panel's plane:
//     L(p) = ∫_P ln |ξ − p| dS_ξ        (m² ln m; p projected onto the panel's mean plane).
// Used to take the logarithmic singularity of the deep-water wave Green function on the free
// surface (Re G_wave = −2K ln R + a smooth remainder as R → 0 with v = 0, green/deep_water.hpp)
// out of a lid panel's self-integral analytically, so that quadrature sees only the remainder.
//
// Method: the polygon is the signed sum of the triangles (p, v_k, v_k+1). In polar coordinates
// about p, with h the signed distance from p to side k's line and φ the angle from the foot of
// the perpendicular (r = h / cos φ on the side, t = h tan φ along it),
//     ∫_triangle ln r dS = ∫ [r²/2 (ln r − 1/2)]_{r = h sec φ} dφ
//                        = (h²/2) ∫ sec²φ (ln h − ln cos φ − 1/2) dφ,
// and with ∫ sec²φ ln cos φ dφ = tan φ ln cos φ + tan φ − φ (differentiate to check) this is
//     [ (h t / 2)(ln √(h² + t²) − 3/2) + (h² / 2) atan(t / h) ]  from t_a to t_b
// (t_a, t_b: the side's ends along its direction, measured from the foot). The sign of h makes
// the triangles' signed areas; a side whose line passes through p adds nothing.
#include <Eigen/Core>

#include "green/rankine_panel.hpp"

namespace hydrobem::green {

double planar_log_integral(const FlatPanel& panel, const Vec3& point);

// The like integral of the distance itself, for the next term of the wave Green function on the
// free surface (Re G_wave = -2K ln R - 2K^2 R + ...: -pi H0(X) = -2X + O(X^3)):
//     P(p) = int_P |xi - p| dS_xi        (m^3; p projected onto the panel's mean plane).
// Per triangle, int_0^{h sec phi} r r dr dphi = (h^3 / 3) int sec^3 phi dphi, i.e. in t = h tan phi
//     [ (h / 6) (t sqrt(h^2 + t^2) + h^2 asinh(t / |h|)) ]  from t_a to t_b,
// with the same signed h and sides as above.
double planar_distance_integral(const FlatPanel& panel, const Vec3& point);

}  // namespace hydrobem::green
