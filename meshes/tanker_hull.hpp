#pragma once
// A parametric tanker hull and the `esso-osaka` preset (the 1:100 model of the seed experiment,
// seed/passing-ship-paper.txt).
//
// Conventions (DESIGN.md): SI units; x forward (bow at x = +L/2, stern at x = -L/2), y port, z up,
// the calm waterplane z = 0; the mesh is the wetted surface, open at z = 0, normals out of the
// body.
//
// Form: half-breadth y(x, z) = f(x) y_mid(z), the midship section scaled by a waterline factor.
//   Midship half-section y_mid: vertical side from the waterline to the bilge, a quarter circle of
//   radius `bilge_radius` (R), a flat bottom to the centreline. Its area coefficient is
//   Cm = 1 - 2 (1 - pi/4) R^2 / (B T).
//   Waterline factor f: 1 on the parallel middle body; over the entrance (the forward
//   `bow_length` x L) f = 1 - t^p_bow, t running from 0 at the shoulder to 1 at the stem; over
//   the run (the aft `stern_length` x L) f = 1 - t^p_stern, p_stern = stern_fullness x p_bow.
//   Knife-edge stems: f = 0 at both ends, so the bow and stern are vertical lines.
// Every section is the midship section scaled in y, so the sectional area is f(x) Am and
//   Cb = V / (L B T) = Cp Cm,   Cp = 1 - lb / (p_bow + 1) - ls / (p_stern + 1)
// (lb, ls the entrance and run fractions); p_bow is solved from the requested Cb.
// This is a simple, smooth form made to hit L, B, T and Cb exactly; it is not a lines plan of a
// particular ship.
#include <cstddef>

#include "meshes/mass_properties.hpp"
#include "meshes/mesh.hpp"

namespace hydrobem::meshes {

struct TankerOptions {
  double length = 3.45;              // L (m), stem to stem at the waterline
  double beam = 0.54;                // B (m)
  double draft = 0.1385;             // T (m)
  double block_coefficient = 0.83;   // Cb = V / (L B T)
  double bilge_radius = 0.035;       // R (m), 0 <= R <= min(T, B/2)
  double bow_length = 0.20;          // entrance length / L
  double stern_length = 0.25;        // run length / L; bow_length + stern_length <= 1
  double stern_fullness = 1.0;       // p_stern / p_bow (> 1: fuller run)
  std::size_t panels = 2000;         // full-body target (within 2 %)
  bool half = false;                 // only y >= 0, Symmetry.y_plane
  // Panels of even size (for fine meshes that must resolve short waves): stations equally spaced
  // and each station's girth split into equal lengths of ITS OWN section, so that the panels of
  // the entrance and the run keep their width where the section narrows toward the knife-edge
  // stems (bounded aspect ratio, no triangles). Off (the default, and the meshes of the seed's
  // tables): stations clustered toward the stems and girth points at equal fractions of the
  // MIDSHIP section's girth, clustered toward the waterline and the centreline, which squeezes
  // the bottom panels next to the stems (aspect ratio up to 58 at 25,000 panels). Even panels
  // trade that for some warp at the stems (up to 0.36 of the panel size at 26,000 panels), where
  // each station's equal girth points slide across the bilge, nearly a corner there.
  bool even_panels = false;
  // Throws InputError naming the field; also when Cb cannot be reached with these lengths
  // (Cb must lie between Cm (1 - bow_length - stern_length) and Cm).
  void validate() const;
};

// The exponent p_bow that gives `options.block_coefficient` (see the file comment).
double tanker_bow_exponent(const TankerOptions& options);

Mesh generate_tanker(const TankerOptions& options);

// The Esso Osaka model of the seed: L = 3.45 m (the paper's total length), B = 0.54 m, floating
// in fresh water (rho = 1000 kg/m^3) with a mass of 214.15 kg and Cb = 0.83. The draft is not
// the paper's 0.23 m (its MAXIMUM draft): it is solved so that the MESH produced displaces
// 214.15 kg (fixed-point iteration on T with the generator's actual volume, to 1e-10 relative),
// about 0.1385 m. Mass properties: 214.15 kg; radii of gyration from the paper's decay tests,
// r44 = 0.1705, r55 = 0.7947 and r66 = 0.80 m (yaw: assumed close to r55, not measured).
// COG: on the centreline (y = 0), above the centre of buoyancy (x = xB, so that the model floats
// level, as in the tank; xB = +0.029 m with the default bow and stern lengths), and at
// KG = 0.127 m above the keel, an ASSUMPTION built from the paper's mass
// breakdown: 152.65 kg of concrete in 8 cubes (about 0.20 m each at 2400 kg/m^3) on the bottom,
// centre about 0.11 m above the keel; 56.06 kg of hull, centre about 0.17 m (0.6 of an assumed
// 0.28 m depth); 5.44 kg of gyroscope at about 0.15 m: KG = 27.1 / 214.15 = 0.127 m.
struct EssoOsakaModel {
  Mesh mesh;                  // wetted surface at the solved draft
  TankerOptions hull;         // the hull parameters, draft included
  double rho = 1000.0;        // fresh water (kg/m^3)
  MassProperties mass;        // mass, COG (body axes, z from the waterline) and radii
};

inline constexpr double kEssoOsakaMass = 214.15;     // kg, the paper's total model mass
inline constexpr double kEssoOsakaKG = 0.127;        // m above the keel (assumption, see above)

// `panels` is the full-body count (1000, 2000, 4000, 6748 as in the paper's Figure 8, or any
// other); `half` returns the half y >= 0; `even_panels` as TankerOptions::even_panels.
EssoOsakaModel esso_osaka(std::size_t panels = 6748, bool half = false, bool even_panels = false);

}  // namespace hydrobem::meshes
