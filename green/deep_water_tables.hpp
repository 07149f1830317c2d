#pragma once
// The deep-water kernel's Chebyshev tables (the regions and their series: green/deep_water.hpp),
// the fit that computes them, and the copy the library ships.
//
// The fit (deep_water_tables.cpp: adaptive quadrature of the slow formula at every Chebyshev
// point, ~0.3 s of CPU on the development machine) runs once, at build time: the program
// deep_water_table_generator (green/CMakeLists.txt) writes the fitted tables, every double in
// hexadecimal floating point, i.e. bit for bit, into a source file compiled into the library.
// A process then loads them by one copy of about 290 kB instead of fitting them (issue 19); the
// build refits them whenever the fit's code changes (the generator is rebuilt and rerun), and
// tests/green/deep_water_tables_test.cpp refits them and compares every bit with the shipped ones.
#include <algorithm>
#include <array>
#include <cstddef>
#include <memory>
#include <type_traits>

#include "green/chebyshev_series.hpp"

namespace hydrobem::green::detail {

constexpr double near_size = 2.0;    // near field: X < 2 and Y < 2, in polar (ρ, μ)
constexpr double table_size = 24.0;  // 2-D tables of (X, Y) up to 24; far field beyond
constexpr double square = 2.0;       // side of the middle squares
constexpr int squares = 12;          // table_size / square
constexpr int near_pieces = 4;       // radial pieces of [0, 2√2]
constexpr int near_mu_pieces = 2;    // pieces of μ ∈ [0, 1]
constexpr double near_radius = 2.8284271247461903;  // near_size √2
constexpr int bessel_pieces = 24;    // J0, J1 on pieces of length 1 up to table_size
constexpr double far_bessel_size = 128.0;  // J0, J1, Y0, Y1 on pieces of length 1 from 24 to 128,
constexpr int far_bessel_pieces = 104;     // (far_bessel_size − table_size); Hankel's expansion beyond
static_assert(far_bessel_pieces == static_cast<int>(far_bessel_size - table_size));
constexpr int far_t_pieces = 6;      // far field: pieces of t = 24/ρ ∈ (0, 1]
constexpr int far_mu_pieces = 3;     // and of μ ∈ [0, 1]

constexpr int near_terms = 8;
constexpr int middle_terms = 10;
constexpr int bessel_terms = 10;
constexpr int far_terms = 5;

struct DeepWaterTables {
  // J0, J1 on [0, 24] (pieces [i, i + 1]).
  std::array<ChebyshevSeries1D<bessel_terms, 2>, bessel_pieces> bessel;
  // J0, J1, Y0, Y1 on [24, 128] (pieces [24 + i, 25 + i]).
  std::array<ChebyshevSeries1D<bessel_terms, 4>, far_bessel_pieces> far_bessel;
  // S = Re F + 2 e^{−Y} J0 ln ρ  and  S_X = (ρ/X)(Re F_X − 2 e^{−Y} J1 ln ρ) + 2 e^{−Y} J0/(Y + ρ)
  // on pieces of [0, 2√2] × [0, 1] in (ρ, μ), index near_mu_pieces · (ρ piece) + (μ piece).
  std::array<ChebyshevSeries2D<near_terms, near_terms, 2>, near_pieces * near_mu_pieces> near;
  // Re F and Re F_X on the squares [2i, 2i + 2] × [2j, 2j + 2] (the square (0, 0) unused).
  std::array<ChebyshevSeries2D<middle_terms, middle_terms, 2>, squares * squares> middle;
  // The non-oscillatory far field (deep_water_tables.cpp) on pieces of (t, μ), index
  // far_mu_pieces · (t piece) + (μ piece).
  std::array<ChebyshevSeries2D<far_terms, far_terms, 2>, far_t_pieces * far_mu_pieces> far;
};

// Only doubles, no padding: the tables are their bits, shipped as an array of doubles.
static_assert(std::is_trivially_copyable_v<DeepWaterTables>);
inline constexpr std::size_t deep_water_table_doubles = sizeof(DeepWaterTables) / sizeof(double);
static_assert(deep_water_table_doubles * sizeof(double) == sizeof(DeepWaterTables));

// The shipped tables, copied into place at the first call (thread-safe; defined, like
// far_bessel_j_y below, in green/deep_water.cpp, which the batched kernel shares them with).
const DeepWaterTables& deep_water_tables();

// {J0, J1}(X) for 0 <= X < table_size from their series (Derivatives false: J0 alone, J1 left 0).
template <bool Derivatives = true>
inline std::array<double, 2> bessel_j0_j1(const DeepWaterTables& t, double X) {
  const int piece = std::min(static_cast<int>(X), bessel_pieces - 1);
  if constexpr (Derivatives) {
    return t.bessel[piece](X);
  } else {
    return {t.bessel[piece].template leading<1>(X)[0], 0.0};
  }
}

// {J0, J1, Y0, Y1}(X) for X >= table_size as the far field takes them: their series up to
// far_bessel_size, Hankel's expansion beyond (green/deep_water.cpp; Derivatives false: Y1 left 0).
template <bool Derivatives>
std::array<double, 4> far_bessel_j_y(double X);

// The fit itself (slow: the generator and the test call it).
std::unique_ptr<DeepWaterTables> fit_deep_water_tables();

// The tables fitted at build time, as doubles (the generated deep_water_table_data.cpp).
extern const std::array<double, deep_water_table_doubles> deep_water_table_data;

}  // namespace hydrobem::green::detail
