#include "timedomain/mode_names.hpp"

#include <array>

namespace hydrobem::timedomain {

const char* rigid_mode_name(int j) {
  static constexpr std::array<const char*, 6> kNames{"surge", "sway", "heave", "roll", "pitch", "yaw"};
  return j >= 0 && j < 6 ? kNames[static_cast<std::size_t>(j)] : "?";
}

std::string mode_name(int mode, int modes) {
  if (modes <= 6) return rigid_mode_name(mode);
  return "mode " + std::to_string(mode + 1) + " (body " + std::to_string(mode / 6 + 1) + " " + rigid_mode_name(mode % 6) + ")";
}

}  // namespace hydrobem::timedomain
