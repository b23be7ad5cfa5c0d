#include "lanegeo/eval/drive_evaluation.hpp"

#include <chrono>
#include <stdexcept>

#include "lanegeo/eval/parallel_for.hpp"

namespace lanegeo::eval {

DatasetRow DriveEvaluation::row() const {
  DatasetRow r;
  r.dataset = dataset;
  r.length_km = length_km;
  r.frames = odometry_errors.groundtruth_frames;
  r.methods.push_back(summarize("odometry", odometry_errors));
  for (const auto& m : methods) r.methods.push_back(summarize(m.method, m.errors, m.run.wall_time_s));
  return r;
}

DriveEvaluation evaluateDrive(const DriveInput& drive, const std::vector<std::string>& methods,
                              const StepFactory& make_step,
                              const DriveEvaluationConfig& config) {
  if (!drive.groundtruth || !drive.odometry || !drive.open_frames || !make_step)
    throw std::invalid_argument("evaluateDrive: drive '" + drive.name +
                                "' needs ground truth, odometry, a frame source and steps");
  const auto start = std::chrono::steady_clock::now();
  DriveEvaluation out;
  out.dataset = drive.name;
  out.length_km = pathLength(*drive.groundtruth) / 1000.0;
  out.odometry_errors = evaluateTrajectory(*drive.odometry, *drive.groundtruth, config.matching);
  out.methods.resize(methods.size());

  // Each result lands in its own slot, so the output is the same for any number of threads.
  parallelFor(methods.size(), config.threads, [&](std::size_t i) {
    MethodEvaluation& m = out.methods[i];
    m.method = methods[i];
    const FrameStep step = make_step(methods[i]);
    m.run = runOffline(*drive.odometry, drive.open_frames(), step, config.run);
    m.errors = evaluateTrajectory(m.run.estimate, m.run.estimate_covariance,
                                  *drive.groundtruth, config.matching);
  });
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace lanegeo::eval
