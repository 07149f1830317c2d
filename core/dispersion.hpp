#pragma once
// The linear dispersion relation of water waves, the one place hydrobem solves it:
//
//     omega^2 = g k tanh(k h)        (Airy; Newman 1977, "Marine Hydrodynamics", sec. 6.2),
//
// and its deep-water limit omega^2 = g k when h is infinite. k is the wave number of the
// propagating wave, the positive real root; K = omega^2 / g is the deep-water wave number of the
// same frequency, so that k tanh(k h) = K.
//
// Arguments are always (frequency, depth, gravity), in SI units: omega in rad/s, depth h in m
// (std::numeric_limits<double>::infinity() for deep water), g in m/s^2, K and k in rad/m.
// Bad arguments (negative, zero where a positive value is needed, NaN, infinite where a finite
// one is) throw hydrobem::InputError whose field names the argument.
namespace hydrobem::core {

// k (rad/m) of omega^2 = g k tanh(k h). omega = 0 gives 0; an infinite depth gives omega^2 / g.
// Needs omega >= 0 and finite, depth > 0 (+infinity allowed), g > 0 and finite.
double wave_number(double omega, double depth, double g);

// The same from K = omega^2 / g (rad/m): the root k of k tanh(k h) = K. K = 0 gives 0; an
// infinite depth gives K. Needs K >= 0 and finite, depth > 0 (+infinity allowed).
double wave_number_from_deep(double K, double depth);

}  // namespace hydrobem::core
