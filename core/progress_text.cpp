#include "core/progress_text.hpp"

#include <cstdio>

namespace hydrobem {

std::string progress_text(const std::string& label, std::size_t done, std::size_t total,
                          double elapsed_s, std::size_t resumed) {
  const std::size_t solved = done > resumed ? done - resumed : 0;
  const double remaining = solved > 0 ? elapsed_s * double(total - done) / double(solved) : 0.0;
  char resumed_text[48] = "";
  if (resumed > 0) std::snprintf(resumed_text, sizeof resumed_text, " (%zu resumed)", resumed);
  char text[320];
  std::snprintf(text, sizeof text, "%s %zu of %zu%s, elapsed %.1f s, remaining %.1f s",
                label.c_str(), done, total, resumed_text, elapsed_s, remaining);
  return text;
}

}  // namespace hydrobem
