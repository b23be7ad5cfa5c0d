// The client side of the service's load_map request-reply, as rmw_fastrtps does it: one
// request writer (rq/<ns>/load_mapRequest), one reply reader (rr/<ns>/load_mapReply); the
// request carries the reply reader's GUID in related_sample_identity, and the reply is the
// one whose related_sample_identity is {that GUID, the request's sequence number}.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "dds_client.hpp"

namespace lanegeo::cli {

struct LoadMapRequest {
  std::string map_url;   // path or file:// URL inside the service's maps.allowed_dirs
  std::string format;    // "" = by extension
  double origin_lat = std::nan("");  // NaN = keep the configured origin
  double origin_lon = std::nan("");
};

struct LoadMapReply {
  std::uint8_t result = 255;
  std::string message;
  std::uint32_t markings = 0;
  double length_m = 0.0;
};

/// Name of a LoadMap result code ("SUCCESS", "MAP_DOES_NOT_EXIST", ...; "CODE_<n>" else).
std::string loadMapResultName(std::uint8_t code);

class LoadMapClient {
 public:
  LoadMapClient(const DdsClientOptions& options, const std::string& participant_name);
  ~LoadMapClient();
  LoadMapClient(const LoadMapClient&) = delete;
  LoadMapClient& operator=(const LoadMapClient&) = delete;

  /// Waits until the request writer and the reply reader have both matched the service
  /// (at most `timeout`); false otherwise.
  bool waitForService(std::chrono::milliseconds timeout);
  /// Sends the request and waits for its reply; nullopt after `timeout`. Throws DdsError
  /// when the write fails.
  std::optional<LoadMapReply> call(const LoadMapRequest& request, std::chrono::milliseconds timeout);

 private:
  struct Endpoints;
  std::unique_ptr<Endpoints> endpoints_;
};

}  // namespace lanegeo::cli
