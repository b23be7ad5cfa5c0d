#include "lanegeo/service/service_config.hpp"

#include <cctype>

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <regex>

#include "lanegeo/dds/topics.hpp"
#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/localizer_config_yaml.hpp"
#include "lanegeo/io/yaml_file.hpp"

namespace lanegeo::service {

namespace {

namespace fs = std::filesystem;
using io::IoError;

std::size_t lineOf(const YAML::Node& n) {
  return n ? static_cast<std::size_t>(std::max(n.Mark().line, 0)) + 1 : 0;
}

/// Reads the keys of one map section; every key must be handled, or it is an error.
class Section {
 public:
  Section(const YAML::Node& node, std::string name, std::string file)
      : node_(node), name_(std::move(name)), file_(std::move(file)) {
    if (node_ && !node_.IsNull() && !node_.IsMap()) fail(node_, "", "expected a map");
  }
  template <class T>
  void get(const std::string& key, T& out, std::function<std::string(const T&)> check = {}) {
    seen_.emplace(key, true);
    if (!node_ || !node_.IsMap() || !node_[key]) return;
    const YAML::Node v = node_[key];
    try {
      out = v.as<T>();
    } catch (const YAML::Exception&) {
      fail(v, key, "bad value '" + (v.IsScalar() ? v.Scalar() : std::string("<non-scalar>")) + "'");
    }
    if constexpr (std::is_floating_point_v<T>) {
      if (!std::isfinite(out)) fail(v, key, "expected a finite number");
    }
    if (check) {
      if (const std::string why = check(out); !why.empty()) fail(v, key, why);
    }
  }
  bool has(const std::string& key) const { return node_ && node_.IsMap() && node_[key]; }
  const YAML::Node& node() const { return node_; }
  Section sub(const std::string& key) {
    seen_.emplace(key, true);
    return Section(node_ && node_.IsMap() ? node_[key] : YAML::Node(), name_ + "." + key, file_);
  }
  /// Rejects any key that no get()/sub() asked for.
  void finish() const {
    if (!node_ || !node_.IsMap()) return;
    for (const auto& kv : node_) {
      if (seen_.count(kv.first.Scalar()) == 0) fail(kv.first, kv.first.Scalar(), "unknown parameter");
    }
  }
  [[noreturn]] void fail(const YAML::Node& at, const std::string& key, const std::string& why) const {
    throw IoError(file_, lineOf(at), key.empty() ? name_ : name_ + "." + key, why);
  }

 private:
  YAML::Node node_;
  std::string name_;
  std::string file_;
  std::map<std::string, bool> seen_;
};

constexpr std::size_t kMaxPatternChars = 256;  // service.fleet.pattern

std::string positive(const double& v) { return v > 0.0 ? "" : "must be > 0"; }
std::string nonNegative(const double& v) { return v >= 0.0 ? "" : "must be >= 0"; }
std::string atLeastOne(const std::size_t& v) { return v >= 1 ? "" : "must be >= 1"; }

std::string namespaceProblem(const std::string& ns) {
  try {
    dds::normaliseNamespace(ns);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

std::string frameIdProblem(const std::string& f) {
  if (f.empty()) return "must not be empty";
  if (f.front() == '/') return "must not start with '/' (tf2 frame ids do not)";
  return "";
}

std::string topicProblem(const std::string& name) {
  const std::string why = dds::topicNameProblem(name);
  return why.empty() ? "" : "topic name " + why;
}

/// service.node_name, service.frames, service.topics, service.initial_pose, service.markers.
void readRosInterface(Section& s, ServiceConfig& c) {
  s.get<std::string>("node_name", c.node_name, dds::nodeNameProblem);
  Section f = s.sub("frames");
  const bool frame_id_given = s.has("frame_id"), map_given = f.has("map");
  f.get<std::string>("map", c.frames.map, frameIdProblem);
  f.get<std::string>("odom", c.frames.odom, frameIdProblem);
  f.get<std::string>("base_link", c.frames.base_link, frameIdProblem);
  std::string publish = "map_to_odom";
  f.get<std::string>("publish", publish, [](const std::string& p) {
    return p == "map_to_odom" || p == "map_to_base_link" || p == "off"
               ? "" : "expected map_to_odom, map_to_base_link or off";
  });
  c.frames.publish = publish == "off" ? TfPublish::Off
                     : publish == "map_to_base_link" ? TfPublish::MapToBaseLink : TfPublish::MapToOdom;
  if (c.frames.map == c.frames.odom || c.frames.map == c.frames.base_link || c.frames.odom == c.frames.base_link)
    f.fail(f.node(), "", "map, odom and base_link must be three different frames");
  // The poses' frame_id is the map frame: one of the two keys sets both.
  if (frame_id_given && map_given && c.frame_id != c.frames.map)
    f.fail(f.node(), "map", "differs from service.frame_id ('" + c.frame_id + "'); give one of them");
  if (map_given) c.frame_id = c.frames.map;
  else c.frames.map = c.frame_id;
  f.finish();
  Section t = s.sub("topics");
  TopicsConfig& n = c.topics;
  for (auto& [key, value] : std::vector<std::pair<const char*, std::string*>>{
           {"odometry", &n.odometry}, {"lane_markings", &n.lane_markings},
           {"georeferenced_pose", &n.georeferenced_pose}, {"status", &n.status},
           {"diagnostics", &n.diagnostics}, {"load_map", &n.load_map}, {"initialpose", &n.initialpose},
           {"markers", &n.markers}})
    t.get<std::string>(key, *value, topicProblem);
  t.get<std::string>("tf", n.tf, [](const std::string& v) { return v.empty() ? "" : topicProblem(v); });
  t.finish();
  Section i = s.sub("initial_pose");
  core::InitialPoseSearch& ip = c.initial_pose;
  i.get<double>("search_sigmas", ip.sigmas, positive);
  i.get<double>("min_search_m", ip.min_translation_m, nonNegative);
  i.get<double>("max_search_m", ip.max_translation_m, nonNegative);
  i.get<double>("min_search_yaw_rad", ip.min_yaw_rad, nonNegative);
  i.get<double>("max_search_yaw_rad", ip.max_yaw_rad, nonNegative);
  try {
    core::validateInitialPoseSearch(ip);
  } catch (const std::invalid_argument& e) {
    i.fail(i.node(), "", e.what());
  }
  i.finish();
  Section m = s.sub("markers");
  m.get<bool>("enabled", c.markers.enabled);
  m.get<double>("max_rate_hz", c.markers.max_rate_hz,
                [](const double& v) { return v > 0.0 && v <= 2.0 ? "" : "must be in (0, 2] (Hz)"; });
  m.get<double>("map_radius_m", c.markers.map_radius_m, positive);
  m.finish();
}

std::string resolve(const fs::path& base, const std::string& p) {
  if (p.empty()) return p;
  const fs::path path(p);
  return path.is_absolute() ? path.string() : (base / path).lexically_normal().string();
}

void readService(Section s, ServiceConfig& c) {
  s.get<std::string>("namespace", c.ns, namespaceProblem);
  s.get<std::uint32_t>("domain_id", c.domain_id,
                       [](const std::uint32_t& d) { return d <= 232 ? "" : "must be 0..232"; });
  s.get<std::string>("dds_profile", c.dds_profile);
  s.get<std::string>("frame_id", c.frame_id, frameIdProblem);
  readRosInterface(s, c);
  std::string reliability = c.reliable_inputs ? "reliable" : "best_effort";
  s.get<std::string>("input_reliability", reliability, [](const std::string& r) {
    return r == "reliable" || r == "best_effort" ? "" : "expected best_effort or reliable";
  });
  c.reliable_inputs = reliability == "reliable";
  s.get<std::uint64_t>("seed", c.seed);
  s.get<double>("reply_wait_ms", c.reply_wait_ms, nonNegative);
  s.get<double>("diagnostics_period_s", c.diagnostics_period_s, positive);
  s.get<std::size_t>("workers", c.workers);
  Section f = s.sub("fleet");
  f.get<bool>("enabled", c.fleet.enabled);
  f.get<std::vector<std::string>>("vehicles", c.fleet.vehicles, [](const std::vector<std::string>& v) {
    for (const auto& ns : v) {
      if (const std::string why = namespaceProblem(ns); !why.empty()) return ns + ": " + why;
    }
    return std::string();
  });
  f.get<std::string>("pattern", c.fleet.pattern, [](const std::string& p) {
    // libstdc++'s std::regex compiles (and matches) recursively: 8000 nested groups, or a
    // 30 000-character literal, overflowed the stack and killed the start (tests/fuzz).
    if (p.size() > kMaxPatternChars) {
      return "at most " + std::to_string(kMaxPatternChars) + " characters (" + std::to_string(p.size()) + " given)";
    }
    try {
      std::regex re(p, std::regex::ECMAScript);
    } catch (const std::regex_error& e) {
      return std::string("bad regular expression: ") + e.what();
    }
    return std::string();
  });
  f.get<std::size_t>("max_vehicles", c.fleet.max_vehicles, atLeastOne);
  f.get<double>("idle_timeout_s", c.fleet.idle_timeout_s, positive);
  f.get<double>("max_frame_rate_hz", c.fleet.max_frame_rate_hz, nonNegative);
  f.get<std::string>("shard_id", c.fleet.shard_id, [](const std::string& id) {
    if (id.size() > 63) return std::string("at most 63 characters");
    for (const char ch : id)
      if (std::isalnum(static_cast<unsigned char>(ch)) == 0 && ch != '-' && ch != '_' && ch != '.')
        return std::string("letters, digits, '-', '_' and '.' only");
    return std::string();
  });
  f.get<double>("shard_lease_s", c.fleet.shard_lease_s, positive);
  f.get<double>("join_grace_s", c.fleet.join_grace_s, nonNegative);
  f.get<double>("snapshot_period_s", c.fleet.snapshot_period_s, positive);
  f.get<double>("warm_start_max_age_s", c.fleet.warm_start_max_age_s, nonNegative);
  f.finish();
  Section o = s.sub("odometry");
  o.get<std::size_t>("buffer_size", c.odometry.buffer_size, atLeastOne);
  o.get<double>("max_gap_s", c.odometry.max_gap_s, positive);
  o.get<double>("max_extrapolation_s", c.odometry.max_extrapolation_s, nonNegative);
  o.get<double>("wait_ms", c.odometry.wait_ms, nonNegative);
  o.get<double>("timeout_s", c.odometry.timeout_s, positive);
  o.get<double>("clock_jump_s", c.odometry.clock_jump_s, nonNegative);
  o.get<std::size_t>("clock_jump_samples", c.odometry.clock_jump_samples, atLeastOne);
  o.finish();
  Section d = s.sub("detections");
  d.get<std::size_t>("queue_size", c.detections.queue_size, atLeastOne);
  d.get<double>("timeout_s", c.detections.timeout_s, positive);
  d.finish();
  s.finish();
}

void readMaps(Section s, MapsConfig& m) {
  s.get<std::vector<std::string>>("allowed_dirs", m.allowed_dirs);
  s.get<double>("max_file_mb", m.max_file_mb, positive);
  s.get<std::size_t>("max_points", m.max_points, atLeastOne);
  s.get<double>("max_requests_per_s", m.max_requests_per_s, positive);
  s.get<std::size_t>("request_burst", m.request_burst, atLeastOne);
  s.get<std::size_t>("max_pending_loads", m.max_pending_loads, atLeastOne);
  s.get<bool>("untagged_ways_as_unknown", m.untagged_ways_as_unknown);
  s.get<std::string>("startup", m.startup);
  Section p = s.sub("projection");
  std::string type = io::projectionTypeName(m.projection.type);
  p.get<std::string>("type", type, [](const std::string& t) {
    return t == "utm" || t == "local" ? "" : "expected utm or local";
  });
  m.projection.type = type == "utm" ? io::Projection::Type::Utm : io::Projection::Type::Local;
  Section o = p.sub("origin");
  o.get<double>("lat", m.projection.origin.lat_deg,
                [](const double& v) { return std::abs(v) <= 84.0 ? "" : "must be in [-84, 84]"; });
  o.get<double>("lon", m.projection.origin.lon_deg,
                [](const double& v) { return std::abs(v) <= 180.0 ? "" : "must be in [-180, 180]"; });
  o.finish();
  p.finish();
  s.finish();
}

}  // namespace

ServiceConfig loadServiceConfig(const std::string& path) {
  const YAML::Node root = io::loadYamlMapFile(path);
  for (const auto& kv : root) {
    const std::string& k = kv.first.Scalar();
    if (k != "service" && k != "maps" && k != "localizer") {
      throw IoError(path, lineOf(kv.first), k, "unknown section (expected service, maps, localizer)");
    }
  }
  ServiceConfig c;
  readService(Section(root["service"], "service", path), c);
  readMaps(Section(root["maps"], "maps", path), c.maps);
  c.localizer = io::localizerConfigFromYaml(root["localizer"], path);
  if (c.localizer.graph.robust_loss == core::RobustLoss::ConvexRelaxation)
    throw IoError(path, lineOf(root["localizer"]), "localizer",
                  "convex_relaxation is an offline baseline (lanegeo eval / run), not served: "
                  "its semidefinite program takes 20-50 ms per frame");
  const fs::path base = fs::absolute(fs::path(path)).parent_path();
  for (auto& d : c.maps.allowed_dirs) d = resolve(base, d);
  c.maps.startup = resolve(base, c.maps.startup);
  c.dds_profile = resolve(base, c.dds_profile);
  return c;
}

}  // namespace lanegeo::service
