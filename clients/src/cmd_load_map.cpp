// `lanegeo load-map URL`: asks a running lanegeo-service to load a map (its load_map
// service) and prints the reply. Exit 0 on SUCCESS, 1 on any other result or no reply.
#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "commands.hpp"
#include "dds_load_map_client.hpp"

namespace lanegeo::cli {
namespace {

struct LoadMapOptions {
  std::string map_url;
  std::string format;
  std::string origin;  // "LAT,LON"; empty = the service's configured origin
  int timeout_ms = 10000;
  DdsClientOptions dds;
};

void parseOrigin(const std::string& text, LoadMapRequest& request) {
  const auto comma = text.find(',');
  std::size_t used_lat = 0, used_lon = 0;
  try {
    if (comma == std::string::npos) throw std::invalid_argument("no comma");
    const std::string lat = text.substr(0, comma), lon = text.substr(comma + 1);
    request.origin_lat = std::stod(lat, &used_lat);
    request.origin_lon = std::stod(lon, &used_lon);
    if (used_lat != lat.size() || used_lon != lon.size()) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw std::invalid_argument("--origin: expected LAT,LON in degrees, got '" + text + "'");
  }
  if (!(std::abs(request.origin_lat) <= 90.0) || !(std::abs(request.origin_lon) <= 180.0)) {
    throw std::invalid_argument("--origin: " + text + " is not a latitude,longitude");
  }
}

int runLoadMap(const LoadMapOptions& o) {
  LoadMapRequest request;
  request.map_url = o.map_url;
  request.format = o.format;
  try {
    if (!o.origin.empty()) parseOrigin(o.origin, request);
  } catch (const std::invalid_argument& e) {
    std::cerr << "lanegeo load-map: " << e.what() << "\n";
    return 2;
  }
  const auto timeout = std::chrono::milliseconds(o.timeout_ms);
  const auto start = std::chrono::steady_clock::now();
  LoadMapClient client(o.dds, "lanegeo_load_map");
  if (!client.waitForService(timeout)) {
    std::cerr << "lanegeo load-map: no load_map service matched within " << o.timeout_ms
              << " ms (is lanegeo-service running on domain " << o.dds.domain_id << "?)\n";
    return 1;
  }
  const auto left = timeout - std::chrono::duration_cast<std::chrono::milliseconds>(
                                  std::chrono::steady_clock::now() - start);
  const auto reply = client.call(request, std::max(left, std::chrono::milliseconds(1)));
  if (!reply) {
    std::cerr << "lanegeo load-map: no reply within " << o.timeout_ms << " ms\n";
    return 1;
  }
  std::cout << loadMapResultName(reply->result) << ": " << reply->message << "\n"
            << "  markings " << reply->markings << ", length " << std::fixed
            << std::setprecision(1) << reply->length_m << " m\n";
  return reply->result == 0 ? 0 : 1;
}

}  // namespace

void addLoadMapCommand(CLI::App& app) {
  auto o = std::make_shared<LoadMapOptions>();
  auto* cmd = app.add_subcommand("load-map", "Ask a running lanegeo-service to load a map");
  cmd->add_option("url", o->map_url, "Map path or file:// URL (inside the service's allowed dirs)")
      ->required();
  cmd->add_option("--format", o->format, "osm | geojson (default: by extension)");
  cmd->add_option("--origin", o->origin, "UTM origin LAT,LON (default: the service's)");
  cmd->add_option("--timeout-ms", o->timeout_ms, "Wait for the service and its reply")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  addDdsClientOptions(*cmd, o->dds);
  cmd->callback([o] { throw CliExit{runLoadMap(*o)}; });
}

}  // namespace lanegeo::cli
