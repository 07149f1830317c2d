#include "core/progress_text.hpp"

#include <cstdio>

namespace hydrobem {

std::string progress_text(const std::string& label, std::size_t done, std::size_t total,
                          double elapsed_s) {
  const double remaining = done > 0 ? elapsed_s * double(total - done) / double(done) : 0.0;
  char text[256];
  std::snprintf(text, sizeof text, "%s %zu of %zu, elapsed %.1f s, remaining %.1f s",
                label.c_str(), done, total, elapsed_s, remaining);
  return text;
}

}  // namespace hydrobem
