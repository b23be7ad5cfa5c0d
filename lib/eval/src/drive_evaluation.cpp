#include "lanegeo/eval/drive_evaluation.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <stdexcept>
#include <thread>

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

  // Workers take the next method index; each result lands in its own slot, so the output
  // is the same for any number of threads.
  std::atomic<std::size_t> next{0};
  std::vector<std::exception_ptr> failures(methods.size());
  const auto worker = [&] {
    for (std::size_t i = next++; i < methods.size(); i = next++) {
      try {
        MethodEvaluation& m = out.methods[i];
        m.method = methods[i];
        const FrameStep step = make_step(methods[i]);
        m.run = runOffline(*drive.odometry, drive.open_frames(), step, config.run);
        m.errors = evaluateTrajectory(m.run.estimate, *drive.groundtruth, config.matching);
      } catch (...) {
        failures[i] = std::current_exception();
      }
    }
  };
  const std::size_t threads = std::clamp<std::size_t>(config.threads, 1, std::max<std::size_t>(methods.size(), 1));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (const auto& f : failures)
    if (f) std::rethrow_exception(f);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace lanegeo::eval
