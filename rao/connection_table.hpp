#pragma once
// The [[connections]] tables of a TOML input (the run file of `hydrobem solve`, the simulation
// file of `hydrobem simulate`), one reader for both:
//
//   [[connections]] bodies = ["float", "spar"] (names or 1-based numbers), points = [[x, y, z],
//                   [x, y, z]] (m, each in its own body's coordinates), stiffness = k (N/m),
//                   damping = c (N s/m), axis = [ex, ey, ez] (global axes; left out: every
//                   direction), as WEC-Sim's translational PTO (rao/body_connections.hpp)
#include <string>
#include <vector>

#include "core/toml_reader.hpp"
#include "rao/body_connections.hpp"

namespace hydrobem::rao {

// The connections of `root` between the bodies named `body_names` (in order). InputError (file,
// line, "connections[i].key") for an unknown key, a missing or unknown body, a body joined to
// itself, bad points, axis, stiffness or damping, and for connections with fewer than two bodies.
std::vector<BodyConnection> read_connections(const TomlReader& r, const toml::table& root,
                                             const std::vector<std::string>& body_names);

}  // namespace hydrobem::rao
