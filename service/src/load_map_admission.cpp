#include "lanegeo/service/load_map_admission.hpp"

#include <algorithm>
#include <cstdio>

namespace lanegeo::service {

LoadMapAdmission::LoadMapAdmission(const MapsConfig& maps)
    : rate_per_s_(maps.max_requests_per_s),
      burst_(static_cast<double>(maps.request_burst)),
      max_pending_(maps.max_pending_loads),
      tokens_(static_cast<double>(maps.request_burst)) {}

AdmissionDecision LoadMapAdmission::admit(Clock::time_point arrival) {
  if (started_ && arrival > last_arrival_) {
    const double elapsed_s = std::chrono::duration<double>(arrival - last_arrival_).count();
    tokens_ = std::min(burst_, tokens_ + elapsed_s * rate_per_s_);
  }
  if (!started_ || arrival > last_arrival_) last_arrival_ = arrival;
  started_ = true;
  // Requests admitted before and answered after this one arrived were pending at its arrival.
  const auto pending = static_cast<std::size_t>(
      std::count_if(answered_at_.begin(), answered_at_.end(), [&](auto t) { return t > arrival; }));
  char text[200];
  if (pending >= max_pending_) {
    std::snprintf(text, sizeof text,
                  "refused: %zu load_map requests still pending (maps.max_pending_loads = %zu); retry later",
                  pending, max_pending_);
    return {Admission::TooManyPending, text};
  }
  if (tokens_ < 1.0) {
    std::snprintf(text, sizeof text,
                  "refused: more than maps.max_requests_per_s = %g requests per second (burst %g); "
                  "retry in %.2f s",
                  rate_per_s_, burst_, (1.0 - tokens_) / rate_per_s_);
    return {Admission::RateLimited, text};
  }
  tokens_ -= 1.0;
  return {Admission::Admitted, ""};
}

void LoadMapAdmission::answered(Clock::time_point now) {
  answered_at_.push_back(now);
  while (answered_at_.size() > max_pending_) answered_at_.pop_front();
}

}  // namespace lanegeo::service
