// Reading a YAML configuration file with errors that name the file and the line.
#pragma once

#include <yaml-cpp/yaml.h>

#include <string>

namespace lanegeo::io {

/// Parses `path`; its top level must be a map. Throws IoError ("cannot read the file",
/// the parser's message with its line, or "expected a YAML map at the top level").
YAML::Node loadYamlMapFile(const std::string& path);

}  // namespace lanegeo::io
