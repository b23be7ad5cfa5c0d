// Admission of load_map requests (issue 12): a token bucket of maps.max_requests_per_s with
// maps.request_burst tokens, and at most maps.max_pending_loads admitted requests
// unanswered at a request's arrival. Decided on the map thread in arrival order from the
// arrival stamps the queue records, so it needs no lock and tests give it hand-made times.
#pragma once

#include <chrono>
#include <cstddef>
#include <deque>
#include <string>

#include "lanegeo/service/service_config.hpp"

namespace lanegeo::service {

enum class Admission { Admitted, RateLimited, TooManyPending };

struct AdmissionDecision {
  Admission admission = Admission::Admitted;
  std::string message;  // why it was refused ("" when admitted)
};

class LoadMapAdmission {
 public:
  using Clock = std::chrono::steady_clock;

  explicit LoadMapAdmission(const MapsConfig& maps);

  /// A request that arrived at `arrival` (calls in arrival order). A refused request takes
  /// no token. Every admitted request must be followed by answered().
  AdmissionDecision admit(Clock::time_point arrival);
  /// The last admitted request was answered (loaded or failed, reply sent) at `now`.
  void answered(Clock::time_point now);

 private:
  double rate_per_s_;
  double burst_;
  std::size_t max_pending_;
  double tokens_;
  bool started_ = false;
  Clock::time_point last_arrival_;
  std::deque<Clock::time_point> answered_at_;  // of the last max_pending_ admitted requests
};

}  // namespace lanegeo::service
