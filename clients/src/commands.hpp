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

#ifdef LANEGEO_WITH_DDS
void addSelftestCommand(CLI::App& app);
#endif

}  // namespace lanegeo::cli
