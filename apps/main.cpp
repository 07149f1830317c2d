// hydrobem: the command-line program. Thin by design (DESIGN.md): it parses arguments, calls the
// libraries and prints; no physics here. Each subcommand lives in its own apps/*_command.cpp.
#include <malloc.h>

#include <algorithm>
#include <iostream>
#include <string>

#include "apps/command_registry.hpp"
#include "core/error.hpp"
#include "core/process_group.hpp"

namespace hydrobem::app {
std::vector<CommandEntry>& command_registry() {
  static std::vector<CommandEntry> registry;
  return registry;
}
}  // namespace hydrobem::app

int main(int argc, char** argv) {
  using namespace hydrobem::app;
#ifdef __GLIBC__
  // Each frequency allocates matrices of the same sizes as the one before (tens of MB on a
  // 1,000-panel mesh). glibc hands blocks that large to mmap, or, once its dynamic threshold has
  // risen, to a heap it trims after each free, so that every frequency faults its matrices in
  // again, 4 KiB at a time: 4-9 % of the wall time of a 968-panel sweep (bench/RESULTS.md,
  // issue 19). Blocks up to 32 MiB (glibc's largest threshold) come from the heap, and up to 1 GiB
  // freed at its top stays there. Either setting alone turns the dynamic threshold off, so both.
  // A process policy, hence here and not in the libraries.
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
#endif
  CLI::App app{"hydrobem: frequency-domain panel method (BEM) for floating bodies, its tables, "
               "and the time-domain tools that use them"};
  app.require_subcommand(1);
  auto& registry = command_registry();
  std::sort(registry.begin(), registry.end(),
            [](const CommandEntry& a, const CommandEntry& b) { return a.order < b.order; });
  for (const auto& entry : registry) entry.setup(app);
  // Under an MPI launcher only `solve` shares its work among the ranks (README: Many machines);
  // any other subcommand would run once per rank, each copy writing the same files: refused,
  // rank 0 saying why.
  if (argc > 1 && hydrobem::started_by_mpi_launcher()) {
    const std::string command = argv[1];
    const bool other = std::any_of(registry.begin(), registry.end(), [&](const CommandEntry& e) {
      return e.name.substr(0, e.name.find(' ')) == command;
    });
    if (other && command != "solve") {
      if (hydrobem::launcher_rank() == 0) {
        std::cerr << "hydrobem: error: `hydrobem " << command
                  << "` runs in one process (with OMP_NUM_THREADS threads); only `hydrobem solve` "
                     "spreads its work over MPI ranks: run it without mpirun\n";
      }
      return 1;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const hydrobem::Error& e) {
    std::cerr << "hydrobem: error: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "hydrobem: unexpected error: " << e.what() << "\n";
    return 3;
  }
  return 0;
}
