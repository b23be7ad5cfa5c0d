// Sub-commands of the `lanegeo` command line. Each add*Command() registers its
// sub-command on the app; the callback it installs returns through CliExit.
#pragma once

#include <CLI/CLI.hpp>

namespace lanegeo::cli {

/// Thrown by a command's callback to end the program with an exit code
/// (0 success, 1 failure of the work, 2 bad input such as a malformed dataset).
struct CliExit {
  int code = 0;
};

// Offline commands (cmd_sim.cpp, cmd_run.cpp, cmd_eval.cpp, cmd_paper_tables.cpp).
void addSimCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addEvalCommand(CLI::App& app);
void addPaperTablesCommand(CLI::App& app);

#ifdef LANEGEO_WITH_DDS
void addSelftestCommand(CLI::App& app);
// Clients of a running lanegeo-service (cmd_replay.cpp, cmd_load_map.cpp, cmd_echo.cpp,
// cmd_status.cpp, cmd_bench_dds.cpp).
void addReplayCommand(CLI::App& app);
void addLoadMapCommand(CLI::App& app);
void addEchoCommand(CLI::App& app);
void addStatusCommand(CLI::App& app);
void addBenchDdsCommand(CLI::App& app);
void addBenchSoakCommand(CLI::App& app);  // cmd_bench_soak.cpp
// Many vehicles (cmd_fleet_sim.cpp, cmd_bench_fleet.cpp).
void addFleetSimCommand(CLI::App& app);
void addBenchFleetCommand(CLI::App& app);
#endif

/// The `bench` sub-command of `app`, created on first use (several benchmarks share it).
inline CLI::App* benchGroup(CLI::App& app) {
  const auto existing = app.get_subcommands([](CLI::App* a) { return a->get_name() == "bench"; });
  if (!existing.empty()) return existing.front();
  CLI::App* bench = app.add_subcommand("bench", "Benchmarks");
  bench->require_subcommand(1);
  return bench;
}

}  // namespace lanegeo::cli
