// lanegeo: command line of the lanegeo localization service.
#include <exception>
#include <iostream>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"lanegeo: lane-marking geo-referencing (offline tools and DDS clients)"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "lanegeo 0.1.0");
  lanegeo::cli::addSimCommand(app);
  lanegeo::cli::addRunCommand(app);
  lanegeo::cli::addEvalCommand(app);
  lanegeo::cli::addPaperTablesCommand(app);
#ifdef LANEGEO_WITH_DDS
  lanegeo::cli::addSelftestCommand(app);
  lanegeo::cli::addReplayCommand(app);
  lanegeo::cli::addLoadMapCommand(app);
  lanegeo::cli::addEchoCommand(app);
  lanegeo::cli::addStatusCommand(app);
  lanegeo::cli::addBenchDdsCommand(app);
  lanegeo::cli::addBenchSoakCommand(app);
  lanegeo::cli::addFleetSimCommand(app);
  lanegeo::cli::addBenchFleetCommand(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const lanegeo::cli::CliExit& e) {
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "lanegeo: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
