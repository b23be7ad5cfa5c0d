// Every parameter of lanegeo-service, from config/lanegeo.yaml (sections `service`, `maps`,
// `localizer`; the file documents each key with its default and unit).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "lanegeo/core/initial_pose.hpp"
#include "lanegeo/core/localizer_config.hpp"
#include "lanegeo/dds/ros_names.hpp"
#include "lanegeo/io/projection.hpp"
#include "lanegeo/service/markers.hpp"

namespace lanegeo::service {

struct OdometryConfig {
  std::size_t buffer_size = 2000;     // odometry samples kept (200 s at 10 Hz)
  double max_gap_s = 1.0;             // never interpolate across a longer gap (s)
  double max_extrapolation_s = 0.05;  // hold the newest pose this far past its stamp (s)
  double wait_ms = 100.0;             // a frame not yet covered by odometry waits this long (ms)
  double timeout_s = 1.0;             // no odometry for longer: state DEGRADED (s)
  // A clock jump back: `clock_jump_samples` consecutive samples (in order among themselves)
  // stamped more than clock_jump_s before the newest pose restart the buffer from them,
  // and the track restarts around its last pose. A lone old sample is only rejected.
  double clock_jump_s = 10.0;         // s; 0 = never (every older sample is rejected)
  std::size_t clock_jump_samples = 3;
};

struct DetectionsConfig {
  std::size_t queue_size = 10;  // frames waiting for the worker; the oldest is dropped beyond
  double timeout_s = 2.0;       // no detections for longer: state DEGRADED (s)
};

struct MapsConfig {
  std::vector<std::string> allowed_dirs;  // load_map paths must resolve inside one of these
  double max_file_mb = 200.0;             // larger map files are refused (MB)
  std::size_t max_points = 4000000;       // DA-LMR points of a map; more: INVALID_MAP_DATA before it is built
  double max_requests_per_s = 2.0;        // load_map requests admitted per second (token bucket rate, 1/s)
  std::size_t request_burst = 5;          // requests admitted at once after a quiet spell (bucket size)
  std::size_t max_pending_loads = 2;      // admitted requests unanswered at once (loads run one at a time)
  io::Projection projection;              // origin used unless a request gives its own
  bool untagged_ways_as_unknown = false;  // OSM ways without tags count as markings
  std::string startup;                    // map loaded at start-up ("" = none)
};

/// Many vehicles in one process (off by default: the single-vehicle service).
struct FleetConfig {
  bool enabled = false;                // serve every vehicle discovered (lanegeo-service --fleet)
  std::vector<std::string> vehicles;   // allow-list of namespaces ("car17" or "/car17"); empty = any
  std::string pattern;                 // ECMAScript regex a namespace (without "/") must match; "" = any
  std::size_t max_vehicles = 1000;     // vehicles served at once; further ones are ignored (counted)
  double idle_timeout_s = 30.0;        // a vehicle silent this long is retired, its DDS entities deleted (s)
  double max_frame_rate_hz = 50.0;     // a vehicle's frames start at most this often (Hz; 0 = no cap): one
                                       // flooding frames costs at most this share of a worker
  // Shards (several fleet processes split the vehicles; rendezvous.hpp, fleet_shards.hpp).
  std::string shard_id;                // this shard's id on lanegeo/fleet/shards ("" = <host>-<pid>)
  double shard_lease_s = 1.0;          // liveliness lease of a shard's announcement: silent this long = dead (s)
  double join_grace_s = 2.0;           // a starting shard serves no vehicle until it has seen another shard
                                       // (live set unchanged for a quarter of this) or this long (s)
  double snapshot_period_s = 1.0;      // each served vehicle's state on lanegeo/fleet/state this often (s)
  double warm_start_max_age_s = 10.0;  // a gained vehicle warm-starts from a snapshot at most this old,
                                       // in detection stamps at its first frame; else cold (s)
};

/// What goes on /tf per pose (REP 105 frames, FramesConfig).
enum class TfPublish {
  MapToOdom,      // map -> odom = pose ⊕ prior⁻¹: map -> odom -> base_link is the pose
  MapToBaseLink,  // map -> base_link = the pose (no odom frame in the tree)
  Off,
};

struct FramesConfig {
  std::string map = "map";              // the world frame (also the poses' frame_id)
  std::string odom = "odom";            // the prior's (odometry's) frame
  std::string base_link = "base_link";  // the vehicle
  TfPublish publish = TfPublish::MapToOdom;
};

/// ROS 2 names of the interface before remapping (relative, absolute or ~, resolved as ROS 2
/// does against the namespace: topic_names.hpp).
struct TopicsConfig {
  std::string odometry = "odometry";
  std::string lane_markings = "lane_markings";
  std::string georeferenced_pose = "georeferenced_pose";
  std::string status = "lanegeo/status";
  std::string diagnostics = "/diagnostics";
  std::string load_map = "load_map";  // a service: rq/...Request, rr/...Reply
  std::string tf;                     // "" = "/tf" (one vehicle) or "tf" (fleet: /<vehicle>/tf)
  std::string initialpose = "initialpose";
  std::string markers = "lanegeo/markers";  // out, visualization_msgs/MarkerArray (markers.enabled)
};

struct ServiceConfig {
  std::string ns;                // ROS 2 namespace ("" = none)
  std::uint32_t domain_id = 0;   // DDS domain (ROS_DOMAIN_ID)
  std::string dds_profile;       // Fast DDS XML profile ("" = the loopback profile)
  std::string frame_id = "map";  // frame_id of the published poses (= frames.map)
  bool reliable_inputs = false;  // input readers RELIABLE (false: BEST_EFFORT, matches both)
  std::uint64_t seed = 1;        // seed of the Localizer's random engine
  double reply_wait_ms = 1000.0; // wait for a client's reply reader before replying (ms)
  double diagnostics_period_s = 1.0;  // /diagnostics publication period (s)
  std::size_t workers = 0;       // fleet: worker threads running frames (0 = one per core)
  std::string node_name = "lanegeo_service";  // what '~' in a topic name expands with
  FramesConfig frames;
  TopicsConfig topics;
  std::vector<dds::RemapRule> remaps;  // --remap FROM:=TO (command line only), in order
  core::InitialPoseSearch initial_pose;  // initialpose: covariance -> search area
  MarkersConfig markers;                 // RViz markers on lanegeo/markers (off by default)
  FleetConfig fleet;
  OdometryConfig odometry;
  DetectionsConfig detections;
  MapsConfig maps;
  core::LocalizerConfig localizer;
};

/// Reads and validates a service config. Relative paths (maps.allowed_dirs, maps.startup,
/// service.dds_profile) are relative to the file's directory. Unknown keys and bad values
/// throw io::IoError naming the file, the dotted key and the line.
ServiceConfig loadServiceConfig(const std::string& path);

}  // namespace lanegeo::service
