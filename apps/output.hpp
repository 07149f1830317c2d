#pragma once
// What a person or a script sees: JSON on stdout for --json, progress and warnings on stderr.
#include <chrono>
#include <string>

#include <nlohmann/json.hpp>

namespace hydrobem::app {

// Prints one JSON object on stdout (the --json contract scripts depend on).
void print_json(const nlohmann::json& object);

// Prints "warning: ..." on stderr (never on stdout, which may carry JSON).
void print_warning(const std::string& message);

// True when progress should be shown: stderr is a terminal and --quiet was not given.
bool progress_wanted(bool quiet);

// "step k of n, elapsed, remaining" on one self-overwriting stderr line, only on a terminal.
class Progress {
 public:
  Progress(std::string label, std::size_t total, bool enabled);
  void update(std::size_t done);  // done = steps finished so far
  void update(std::size_t done, std::size_t total);  // ... of `total` steps now
  // ... `resumed` of them from a checkpoint (core/progress_text.hpp)
  void update(std::size_t done, std::size_t total, std::size_t resumed);
  void finish();

 private:
  std::string label_;
  std::size_t total_;
  std::size_t resumed_ = 0;
  bool enabled_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace hydrobem::app
