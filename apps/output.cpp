#include "apps/output.hpp"

#include <unistd.h>

#include <cstdio>
#include <iostream>

#include "core/progress_text.hpp"

namespace hydrobem::app {

void print_json(const nlohmann::json& object) { std::cout << object.dump(2) << std::endl; }

void print_warning(const std::string& message) { std::cerr << "warning: " << message << "\n"; }

bool progress_wanted(bool quiet) { return !quiet && ::isatty(STDERR_FILENO); }

Progress::Progress(std::string label, std::size_t total, bool enabled)
    : label_(std::move(label)), total_(total), enabled_(enabled),
      start_(std::chrono::steady_clock::now()) {}

void Progress::update(std::size_t done) {
  if (!enabled_) return;
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::fprintf(stderr, "\r%s   ", progress_text(label_, done, total_, elapsed, resumed_).c_str());
  std::fflush(stderr);
}

void Progress::update(std::size_t done, std::size_t total) {
  total_ = total;
  update(done);
}

void Progress::update(std::size_t done, std::size_t total, std::size_t resumed) {
  resumed_ = resumed;
  update(done, total);
}

void Progress::finish() {
  if (enabled_) std::fprintf(stderr, "\n");
}

}  // namespace hydrobem::app
