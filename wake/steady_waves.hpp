#pragma once
// Free waves that keep station with a ship moving at constant speed U (Kelvin's ship waves):
// the dispersion relation and the wedge they fill.
//
// A plane wave exp(i k (x cos theta + y sin theta)) of the ship-fixed frame (x along the ship's
// travel, y to its port side, theta from the direction of travel, counter-clockwise) is steady
// when its phase speed equals U cos theta. With omega^2 = g k tanh(k h) (Airy; Newman 1977,
// "Marine Hydrodynamics", eq. 6.41) that is
//
//     g tanh(k h) = U^2 k cos^2(theta),      deep water:  k = k0 sec^2(theta),  k0 = g / U^2,
//
// and in the earth frame the wave has the frequency omega = k U cos(theta) (deep water
// omega = g / (U cos theta)). A finite-depth root exists for every theta while the depth Froude
// number F_h = U / sqrt(g h) is below 1 (Havelock 1908, "The propagation of groups of waves in
// dispersive media, with application to waves on water produced by a travelling disturbance",
// Proc. R. Soc. A 81, 398-430). Units SI; depth = +infinity for deep water.
namespace hydrobem::wake {

// U / sqrt(g h); 0 in deep water.
double depth_froude_number(double speed, double g, double depth);

// k(theta) (rad/m) of the steady wave above, |theta| < pi/2. Throws InputError when speed,
// g or depth is not positive, or F_h cos(theta) >= 1 (no steady wave: supercritical).
double steady_wave_number(double theta, double speed, double g, double depth);

// The direction |theta| (rad) of the steady wave whose earth-frame frequency is omega:
// cos(theta) = omega / (k(omega) U) (deep water g / (U omega)), k(omega) from core/dispersion.hpp.
// Throws InputError when omega is below the slowest steady wave's frequency k(0) U (g / U in deep
// water).
double steady_wave_angle(double omega, double speed, double g, double depth);

// Group-to-phase velocity ratio n = (1 + 2 k h / sinh(2 k h)) / 2 (1/2 in deep water).
double group_velocity_ratio(double k, double depth);

// Half-angle of the wedge that holds the waves, from the track (rad). In the ship frame the
// energy of the wave theta travels at n U cos(theta) (cos theta, sin theta) - (U, 0); its ray makes
// the angle alpha(theta) = atan(n cos theta sin theta / (1 - n cos^2 theta)) with the track behind
// the ship, and the wedge half-angle is the largest alpha (Havelock 1908): asin(1/3) = 19.47 deg
// in deep water (Kelvin), growing to 90 deg as F_h -> 1. Throws InputError unless 0 <= F_h < 1.
double wedge_half_angle(double depth_froude);

}  // namespace hydrobem::wake
