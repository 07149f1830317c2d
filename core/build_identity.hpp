#pragma once
// Which build of hydrobem is running, for a file that only the same build may read back (a
// sweep's checkpoint, run/sweep_checkpoint.hpp: another build may round differently).
#include <string>

namespace hydrobem {

// "hydrobem 0.1.0, build 3f9c...": the project's version and the GNU build ID (the linker's
// hash of the code and data, `ld --build-id`) of the executable or shared library this code is
// linked into, in hexadecimal; "build unknown" where the linker wrote none.
std::string build_identity();

}  // namespace hydrobem
