// The paper's two result tables (Table II: ATE; Table III: RPE translation / rotation),
// rows = datasets, columns = Odometry + the method presets, plus the coverage and run time
// of every cell so that a method that skipped frames cannot hide it; then the error split
// into lateral / longitudinal RMSE, the longest stretch with lateral error > 0.5 m, and the
// covariance consistency (mean NEES, 95 % ellipse share; see trajectory_errors.hpp).
#pragma once

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

#include "lanegeo/eval/trajectory_errors.hpp"

namespace lanegeo::eval {

/// One cell: a method's summary on one dataset.
struct MethodSummary {
  std::string method;  // column name ("odometry" or a preset name)
  double ate_rmse_m = std::numeric_limits<double>::quiet_NaN();
  double rpe_translation_mean_m = std::numeric_limits<double>::quiet_NaN();
  double rpe_rotation_mean_deg = std::numeric_limits<double>::quiet_NaN();
  double lateral_rmse_m = std::numeric_limits<double>::quiet_NaN();
  double longitudinal_rmse_m = std::numeric_limits<double>::quiet_NaN();
  double longest_lateral_excursion_s = std::numeric_limits<double>::quiet_NaN();
  double nees_mean = std::numeric_limits<double>::quiet_NaN();        // NaN: no covariance
  double ellipse95_share = std::numeric_limits<double>::quiet_NaN();  //   (e.g. odometry)
  double coverage = 0.0;  // matched / ground-truth frames
  std::size_t matched_frames = 0;
  std::size_t groundtruth_frames = 0;
  double run_time_s = std::numeric_limits<double>::quiet_NaN();  // NaN: not measured
};

/// Summary of `errors` under the column name `method`.
MethodSummary summarize(const std::string& method, const TrajectoryErrors& errors,
                        double run_time_s = std::numeric_limits<double>::quiet_NaN());

struct DatasetRow {
  std::string dataset;
  double length_km = std::numeric_limits<double>::quiet_NaN();  // ground-truth length
  std::size_t frames = 0;                                       // ground-truth frames
  std::vector<MethodSummary> methods;  // any order; looked up by column name
};

struct ResultsTable {
  std::vector<std::string> columns;  // column order, e.g. {"odometry", "nn", ...}
  std::vector<DatasetRow> rows;
  /// The cell of `column` in `row`, or nullptr when that method was not run there.
  const MethodSummary* find(const DatasetRow& row, const std::string& column) const;
};

/// Console text: the ATE table and the RPE table side by side, then lateral / longitudinal
/// RMSE, the longest lateral excursion, NEES / 95 % ellipse share, coverage and run time.
std::string renderConsole(const ResultsTable& table);
/// Markdown: the same tables.
std::string renderMarkdown(const ResultsTable& table);
/// JSON: {"columns": [...], "datasets": [{"name", "length_km", "frames",
/// "methods": {name: {ate_rmse_m, rpe_translation_mean_m, rpe_rotation_mean_deg,
/// lateral_rmse_m, longitudinal_rmse_m, longest_lateral_excursion_s, nees_mean,
/// ellipse95_share, coverage, matched_frames, groundtruth_frames, run_time_s}}}]};
/// NaN (and an infinite NEES) becomes null.
std::string renderJson(const ResultsTable& table);

/// Length (m) of the path through the trajectory's positions.
double pathLength(const std::vector<core::StampedPose>& trajectory);

}  // namespace lanegeo::eval
