// Settings of the procedural road network (generateNetwork). Lengths in metres, speeds in m/s.
#pragma once

#include "lanegeo/core/marking.hpp"
#include "lanegeo/sim/dash_pattern.hpp"

namespace lanegeo::sim {

/// Cross-section of a road. Markings, from the centre outwards on each side of a two-way road:
/// centre line (between the directions), lane dividers (between lanes of one direction,
/// dashed), edge line (solid, at the outer bound of the outermost lane).
struct RoadProfileConfig {
  int lanes_per_direction = 2;
  double lane_width_m = 3.5;
  double median_width_m = 0.0;  // gap between the two directions' inner lane bounds
  /// Centre line type. Default Solid: German roads with two lanes per direction separate the
  /// directions with a solid line (StVO sign 295); lane dividers are dashed (sign 340).
  core::MarkingType centre_line_type = core::MarkingType::Solid;
  DashPattern dashes = kUrbanDashes;  // of the lane dividers and a dashed centre line
  bool edge_lines = true;             // solid lines at the outer bounds
  double speed_limit_mps = 50.0 / 3.6;
};

struct TownGridConfig {
  bool enabled = true;
  int nodes_x = 5;  // junctions per row (west -> east)
  int nodes_y = 4;  // junctions per column (south -> north)
  double block_x_m = 170.0;
  double block_y_m = 150.0;
  /// Interior street segments removed at random, turning 4-way junctions into T junctions
  /// (a removal is skipped when it would leave a junction with fewer than 3 arms).
  double removed_street_fraction = 0.25;
  double corner_radius_m = 8.0;  // kerb radius of the edge lines around a junction corner
  RoadProfileConfig road;        // default: 2 lanes per direction, 3 m / 6 m dashes, 50 km/h
};

/// A rural loop leaving the town at its east side and coming back: long straights joined by
/// gentle circular curves (a filleted polygon).
struct RuralRoadConfig {
  bool enabled = true;
  double min_straight_m = 700.0;  // straight part between two curves
  double max_straight_m = 1400.0;
  double min_curve_radius_m = 350.0;
  double max_curve_radius_m = 700.0;
  /// Standalone mode (no town): one road of this length with straights and curves, open ends.
  double standalone_length_m = 3000.0;
  RoadProfileConfig road{1, 3.5, 0.0, core::MarkingType::Dashed, kRuralDashes, true, 90.0 / 3.6};
};

/// A dual-carriageway motorway section, away from the town, open at both ends.
struct MotorwayConfig {
  bool enabled = true;
  double length_m = 6000.0;
  double min_curve_radius_m = 1500.0;
  double max_curve_radius_m = 3000.0;
  double offset_east_m = 0.0;       // where the section starts (west end, centre of the median)
  double offset_north_m = -3000.0;
  RoadProfileConfig road{3, 3.75, 4.0, core::MarkingType::Solid, kMotorwayDashes, true, 120.0 / 3.6};
};

struct NetworkConfig {
  TownGridConfig town;
  RuralRoadConfig rural;
  MotorwayConfig motorway;
  double point_step_m = 2.0;        // vertex spacing of curved polylines
  double junction_min_radius_m = 6.0;  // lanes end at least this far from a junction centre
  // How the drive's map draws dashed lines. true: one marking per painted dash, as a map
  // extracted from aerial imagery does (the paper's maps: every marking annotated); false:
  // one continuous polyline per line, as Lanelet2 draws it. The detections are the same
  // either way: the painted dashes.
  bool map_painted_dashes = true;
  // With map_painted_dashes: the ends of every marking of the map digitised with Gaussian
  // noise of this σ per coordinate (map_digitising.hpp, seeded), as annotating aerial imagery
  // gives. 0 (default): exact ends.
  double map_end_noise_sigma_m = 0.0;
};

}  // namespace lanegeo::sim
