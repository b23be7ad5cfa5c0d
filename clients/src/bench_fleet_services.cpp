#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "bench_fleet.hpp"
#include "sim_inputs.hpp"

namespace lanegeo::cli {

namespace {

namespace fs = std::filesystem;

std::string profileOf(const BenchFleetOptions& o) {
  return o.dds.profile_file.empty() ? dds::defaultProfilePath() : o.dds.profile_file;
}

void writeConfig(const std::string& path, const std::string& map, const std::string& extra) {
  std::ofstream f(path);
  f << "service:\n  seed: 1\n  diagnostics_period_s: 1.0\n" << extra << "maps:\n  startup: \"" << map
    << "\"\n  allowed_dirs:\n    - \"" << fs::path(map).parent_path().string()
    << "\"\n  projection:\n    type: local\n    origin: {lat: " << kGeneratedNetworkOrigin.lat_deg
    << ", lon: " << kGeneratedNetworkOrigin.lon_deg << "}\n";
  if (!f) throw std::runtime_error("cannot write " + path);
}

}  // namespace

std::string siblingService() {
  std::error_code ec;
  const fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return (self.parent_path() / "lanegeo-service").string();
}

std::unique_ptr<ServiceProcess> startService(const BenchFleetOptions& o, const std::string& map, int k, int shards) {
  const unsigned cores = std::max(1U, std::thread::hardware_concurrency());
  const std::string cfg = o.work_dir + "/service-" + std::to_string(k) + ".yaml";
  std::vector<std::string> args = {"--config", cfg, "--domain", std::to_string(o.dds.domain_id), "--dds-profile",
                                   profileOf(o)};
  if (shards == 0) {
    writeConfig(cfg, map, "");
    args.insert(args.end(), {"--namespace", "car" + std::to_string(k)});
  } else {
    const unsigned workers = std::max(1U, cores / static_cast<unsigned>(shards));
    writeConfig(cfg, map, "  workers: " + std::to_string(workers) + "\n  fleet:\n    enabled: true\n    shard_id: shard-" +
                              std::to_string(k) + "\n    idle_timeout_s: 120\n");
  }
  return std::make_unique<ServiceProcess>(o.service, args, o.work_dir + "/services.log");
}


}  // namespace lanegeo::cli
