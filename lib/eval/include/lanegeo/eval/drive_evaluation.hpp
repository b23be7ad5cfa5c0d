// Evaluates Odometry and a list of method presets on one drive: runs every method over the
// drive's frames (one thread per method, up to `threads` at a time; every method has its
// own Localizer and seeded engine, so results do not depend on the thread count or order),
// then scores each estimate and the odometry against the ground truth.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "lanegeo/core/se2.hpp"
#include "lanegeo/eval/offline_runner.hpp"
#include "lanegeo/eval/results_table.hpp"
#include "lanegeo/eval/trajectory_errors.hpp"

namespace lanegeo::eval {

/// One drive to evaluate. `open_frames` must return a fresh source over all frames each
/// time it is called (one per method; they may run concurrently).
struct DriveInput {
  std::string name;
  const std::vector<core::StampedPose>* groundtruth = nullptr;
  const std::vector<core::StampedPose>* odometry = nullptr;
  std::function<FrameSource()> open_frames;
};

struct DriveEvaluationConfig {
  std::size_t threads = 2;   // methods run concurrently (≥ 1)
  MatchConfig matching;      // timestamp matching of estimate and ground truth
  OfflineRunConfig run;      // prior interpolation etc.
};

struct MethodEvaluation {
  std::string method;
  OfflineRunResult run;
  TrajectoryErrors errors;
};

struct DriveEvaluation {
  std::string dataset;
  double length_km = 0.0;            // of the ground truth
  TrajectoryErrors odometry_errors;  // the prior itself, scored the same way
  std::vector<MethodEvaluation> methods;  // in the order asked
  double wall_time_s = 0.0;
  /// The table row: "odometry" then the methods.
  DatasetRow row() const;
};

/// Makes the per-frame step of a method with fresh state (a new Localizer); called once
/// per method and run, possibly from several threads at once. Throws
/// std::invalid_argument for an unknown method name. See localizer_step.hpp.
using StepFactory = std::function<FrameStep(const std::string& method)>;

/// Runs every method of `methods` on `drive` (steps made by `make_step`) and scores them.
/// Throws std::invalid_argument for an incomplete DriveInput; an exception of a method
/// (unknown name, bad dataset line) is rethrown after all threads have ended.
DriveEvaluation evaluateDrive(const DriveInput& drive, const std::vector<std::string>& methods,
                              const StepFactory& make_step,
                              const DriveEvaluationConfig& config = {});

}  // namespace lanegeo::eval
