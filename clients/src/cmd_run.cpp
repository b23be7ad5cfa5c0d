// `lanegeo run`: runs one method over a dataset directory frame by frame and writes
// DIR/estimate.tum and DIR/frames.csv (with the pose covariance the service would publish,
// columns cov_xx, cov_xy, cov_yy, cov_yawyaw; frame_log.hpp).
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <stdexcept>

#include "commands.hpp"
#include "dataset_input.hpp"
#include "lanegeo/eval/frame_log.hpp"
#include "lanegeo/eval/localizer_step.hpp"
#include "lanegeo/eval/trajectory_errors.hpp"
#include "lanegeo/io/io_error.hpp"
#include "lanegeo/io/localizer_config_yaml.hpp"
#include "lanegeo/io/tum.hpp"
#include "progress_bar.hpp"

namespace lanegeo::cli {
namespace {

struct RunOptions {
  std::string dataset_dir;
  std::string method = "self_tuning_cov";
  std::string out_dir;
  std::optional<std::uint64_t> seed;
  std::string config_path;     // empty: the preset's defaults
  bool method_given = false;   // --method on the command line overrides the file's preset
};

[[noreturn]] void badInput(const std::string& message) {
  std::cerr << "lanegeo run: " << message << "\n";
  throw CliExit{2};
}

void runRun(const RunOptions& o) {
  // 1. Inputs (exit 2 on a bad dataset, naming file and line).
  DatasetInput in;
  try {
    in = openDatasetInput(o.dataset_dir);
  } catch (const io::IoError& e) {
    badInput(e.what());
  }
  for (const auto& w : in.map.warnings) std::cerr << "lanegeo run: map: " << w << "\n";
  eval::FrameStep step;
  try {
    const eval::LocalizerSteps steps(in.map.markings);
    const core::LocalizerConfig config =
        o.config_path.empty()
            ? core::presetConfig(o.method)
            : io::loadLocalizerConfig(o.config_path, o.method_given ? o.method : "");
    step = steps.make(config, o.seed.value_or(1));
  } catch (const std::invalid_argument& e) {
    badInput(e.what());
  } catch (const io::IoError& e) {
    badInput(e.what());
  }

  // 2. The run, streaming the detections.
  eval::OfflineRunResult result;
  std::optional<std::string> failure;
  {
    ProgressBar bar("run " + o.method, in.odometry.size());  // ends its line when closed
    try {
      result = eval::runOffline(in.odometry, detectionSource(in.dataset), step, {},
                                [&bar](std::size_t n) { bar.update(n); });
    } catch (const io::IoError& e) {
      failure = e.what();
    }
  }
  if (failure) badInput(*failure);
  for (const auto& w : result.warnings) std::cerr << "lanegeo run: warning: " << w << "\n";
  if (result.warnings_suppressed > 0)
    std::cerr << "lanegeo run: " << result.warnings_suppressed << " more warnings\n";

  // 3. Outputs.
  std::filesystem::create_directories(o.out_dir);
  const std::filesystem::path out(o.out_dir);
  io::writeTum((out / "estimate.tum").string(), result.estimate);
  std::ofstream csv(out / "frames.csv");
  eval::writeFramesCsv(csv, result.frames);
  csv.close();
  if (!csv) throw std::runtime_error("cannot write " + (out / "frames.csv").string());

  std::cout << o.method << " on " << in.dataset.info.name << ": " << result.frames.size()
            << " frames (" << result.frames_without_prior << " without prior), "
            << result.estimate.size() << " poses, " << result.wall_time_s << " s\n";
  if (in.groundtruth) {
    const auto e = eval::evaluateTrajectory(result.estimate, result.estimate_covariance,
                                            *in.groundtruth);
    std::cout << "ATE " << e.ate_rmse_m << " m, RPE " << e.rpe_translation_mean_m << " m / "
              << e.rpe_rotation_mean_deg << " deg, coverage " << 100.0 * e.coverage << " %\n"
              << "lateral RMSE " << e.lateral_rmse_m << " m, longitudinal RMSE "
              << e.longitudinal_rmse_m << " m, mean NEES " << e.nees_mean << ", "
              << 100.0 * e.ellipse95_share << " % inside the 95 % ellipse\n";
  }
  std::cout << "wrote " << (out / "estimate.tum").string() << " and "
            << (out / "frames.csv").string() << "\n";
}

}  // namespace

void addRunCommand(CLI::App& app) {
  auto opts = std::make_shared<RunOptions>();
  auto* cmd = app.add_subcommand("run", "Run one method over a dataset directory");
  cmd->add_option("dataset", opts->dataset_dir, "Dataset directory (dataset-format.md)")
      ->required();
  auto* method = cmd->add_option("--method", opts->method,
                                 "Method preset: " + eval::methodPresetList())
                      ->capture_default_str();
  cmd->add_option("--config", opts->config_path,
                  "YAML file with a localizer: section (config/lanegeo.yaml); --method, when "
                  "given, replaces its preset")
      ->check(CLI::ExistingFile);
  cmd->add_option("--out", opts->out_dir, "Output directory (estimate.tum, frames.csv)")
      ->required();
  cmd->add_option("--seed", opts->seed, "Seed of the method's random engine (default 1)");
  cmd->callback([opts, method] {
    opts->method_given = method->count() > 0;
    runRun(*opts);
  });
}

}  // namespace lanegeo::cli
