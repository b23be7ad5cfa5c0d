// lanegeo-service: the long-running localization participant.
//   lanegeo-service --config config/lanegeo.yaml [--namespace NS] [--domain N] [--dds-profile FILE]
//                   [--fleet] [--workers N] [--remap FROM:=TO ...]
// Exit codes: 0 clean shutdown (SIGINT/SIGTERM), 2 bad command line or configuration,
// 1 start-up failure (DDS, start-up map).
#include <CLI/CLI.hpp>
#include <csignal>
#include <iostream>
#include <optional>
#include <sstream>
#include <pthread.h>

#include "lanegeo/dds/participant.hpp"
#include "lanegeo/dds/topics.hpp"
#include "lanegeo/io/io_error.hpp"
#include "lanegeo/service/fleet_service.hpp"
#include "lanegeo/service/localization_service.hpp"
#include "lanegeo/service/topic_names.hpp"

namespace {

/// Blocks SIGINT and SIGTERM in this thread and every thread started after it, so that
/// only sigwait() in main sees them: no work in a signal handler.
sigset_t blockShutdownSignals() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  return set;
}

void waitForShutdown(const sigset_t& signals) {
  int received = 0;
  sigwait(&signals, &received);
  std::cerr << "lanegeo-service: " << (received == SIGINT ? "SIGINT" : "SIGTERM")
            << ": draining and shutting down\n";
}

/// The resolved ROS 2 names under `ns`, one log line each ("topic odometry: /odometry");
/// `fleet_names`: only diagnostics and load_map (true) or only the others (false).
void logTopics(const lanegeo::service::ServiceConfig& config, const std::string& ns, const std::string& what,
               std::optional<bool> fleet_names = std::nullopt) {
  std::istringstream topics(lanegeo::service::describeTopics(config, ns));
  for (std::string line; std::getline(topics, line);) {
    const bool is_fleet_name = line.rfind("diagnostics:", 0) == 0 || line.rfind("load_map:", 0) == 0;
    if (!fleet_names || *fleet_names == is_fleet_name) std::cerr << "lanegeo-service: " << what << " " << line << "\n";
  }
}

/// --fleet: every vehicle discovered, one session each (lanegeo/service/fleet_service.hpp).
int runFleet(const lanegeo::service::ServiceConfig& config, const sigset_t& signals) {
  lanegeo::service::FleetService service(config);
  service.start();
  std::cerr << "lanegeo-service: running as fleet (domain " << config.domain_id << ", namespace '"
            << config.ns << "', profile " << service.profilePath() << ")\n"
            << "lanegeo-service: map: " << service.mapSummary() << "\n";
  logTopics(config, config.ns, "topic", true);
  logTopics(config, "/VEHICLE", "vehicle topic", false);  // resolved in each vehicle's namespace
  waitForShutdown(signals);
  const auto vehicles = service.vehicles();
  std::uint64_t processed = 0, dropped = 0;
  service.stop();
  for (const auto& ns : vehicles) {
    if (const auto* s = service.vehicleStats(ns)) {
      processed += s->frames_processed;
      dropped += s->droppedTotal();
    }
  }
  std::cerr << "lanegeo-service: vehicles served " << service.counters().vehicles_admitted
            << " (retired " << service.counters().vehicles_retired << "), frames processed "
            << processed << ", dropped " << dropped << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const sigset_t signals = blockShutdownSignals();
  CLI::App app{"lanegeo-service: lane-marking geo-referencing over DDS (ROS 2 names and types)"};
  std::string config_path;
  std::string ns;
  std::string profile;
  long domain = -1;
  bool fleet = false;
  std::size_t workers = 0;
  std::vector<std::string> remaps;
  app.add_option("--config", config_path, "service configuration (YAML)")->required();
  app.add_option("--namespace", ns, "ROS 2 namespace (overrides service.namespace)");
  app.add_option("--domain", domain, "DDS domain id (overrides service.domain_id)")->check(CLI::Range(0, 232));
  app.add_option("--dds-profile", profile, "Fast DDS XML profile (overrides service.dds_profile)");
  app.add_flag("--fleet", fleet, "serve every vehicle discovered (service.fleet.enabled)");
  app.add_option("--workers", workers, "fleet: worker threads (overrides service.workers; 0 = cores)");
  app.add_option("--remap,-r", remaps,
                 "ROS 2 remap rule FROM:=TO (as --ros-args -r; also NODE:FROM:=TO, __ns:=NS, __node:=NAME); "
                 "repeatable, the first match wins");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  lanegeo::service::ServiceConfig config;
  try {
    config = lanegeo::service::loadServiceConfig(config_path);
    if (app.count("--namespace") > 0) config.ns = ns;
    for (const auto& text : remaps) {
      const auto rule = lanegeo::dds::parseRemapRule(text);
      if (!rule.node.empty() && rule.node != config.node_name) continue;  // another node's
      if (rule.from == "__ns") config.ns = rule.to;
      else if (rule.from == "__node") config.node_name = rule.to;
      else config.remaps.push_back(rule);
    }
    config.ns = lanegeo::dds::normaliseNamespace(config.ns);
    lanegeo::service::resolveTopics(config, config.ns);  // every name resolves, or exit 2
    if (fleet) config.fleet.enabled = true;
    if (config.fleet.enabled) lanegeo::service::checkFleetTopics(config);
    if (domain >= 0) config.domain_id = static_cast<std::uint32_t>(domain);
    if (!profile.empty()) config.dds_profile = profile;
    if (app.count("--workers") > 0) config.workers = workers;
  } catch (const std::exception& e) {
    std::cerr << "lanegeo-service: configuration error: " << e.what() << "\n";
    return 2;
  }

  try {
    if (config.fleet.enabled) return runFleet(config, signals);
    lanegeo::service::LocalizationService service(config);
    service.start();
    std::cerr << "lanegeo-service: running (domain " << config.domain_id << ", namespace '"
              << config.ns << "', profile " << service.profilePath() << ")\n"
              << "lanegeo-service: map: " << service.mapSummary() << "\n";
    logTopics(config, config.ns, "topic");
    waitForShutdown(signals);
    service.stop();
    const auto& s = service.stats();
    std::cerr << "lanegeo-service: frames received " << s.frames_received << ", processed "
              << s.frames_processed << ", dropped " << s.droppedTotal() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "lanegeo-service: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
