// SVG of one dataset: the map's lane markings, the ground truth, the odometry and the
// estimates, in world coordinates. The viewBox is in metres (x east; SVG y = −north so
// north is up), strokes do not scale, so a browser can zoom from the whole drive down to a
// single lane.
#pragma once

#include <string>
#include <vector>

#include "lanegeo/core/marking.hpp"
#include "lanegeo/core/se2.hpp"

namespace lanegeo::eval {

struct PlottedTrajectory {
  std::string label;   // legend text, also the element id (sanitised)
  std::string colour;  // any SVG colour, e.g. "#d62728"
  std::vector<core::StampedPose> poses;
  double stroke_px = 1.5;
};

struct TrajectorySvgConfig {
  double margin_m = 20.0;        // free border around everything drawn
  double image_width_px = 1200;  // width attribute; height follows the aspect ratio
  double max_gap_s = 1.0;        // a trajectory line is broken where stamps jump more
  double min_aspect = 0.5;       // the shorter side is at least this fraction of the longer
};

struct TrajectoryPlot {
  std::string title;
  std::vector<core::MapMarking> markings;     // world frame
  std::vector<PlottedTrajectory> trajectories;  // drawn in order (last on top)
};

/// The complete SVG document. Throws std::invalid_argument if nothing finite is drawn.
std::string renderTrajectorySvg(const TrajectoryPlot& plot,
                                const TrajectorySvgConfig& config = {});

}  // namespace lanegeo::eval
