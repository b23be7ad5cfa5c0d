// A one-line progress bar on stderr, drawn only when stderr is a terminal (so logs and
// pipes get no control characters).
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace lanegeo::cli {

class ProgressBar {
 public:
  /// `total`: number of steps (0: unknown, only the count is shown).
  ProgressBar(std::string label, std::size_t total);
  ~ProgressBar();  // ends the line if anything was drawn

  /// Records that `done` steps are complete; redraws at most every 100 ms.
  void update(std::size_t done);
  bool enabled() const { return enabled_; }

  ProgressBar(const ProgressBar&) = delete;
  ProgressBar& operator=(const ProgressBar&) = delete;

 private:
  void draw(std::size_t done);

  std::string label_;
  std::size_t total_;
  bool enabled_;
  bool drawn_ = false;
  std::chrono::steady_clock::time_point last_draw_{};
};

}  // namespace lanegeo::cli
