#include "lanegeo/io/io_error.hpp"

#include <utility>

namespace lanegeo::io {
namespace {

std::string compose(const std::string& file, std::size_t line, const std::string& where,
                    const std::string& reason) {
  std::string text = file;
  if (line > 0) text += ":" + std::to_string(line);
  text += ": ";
  if (!where.empty()) text += where + ": ";
  return text + reason;
}

}  // namespace

IoError::IoError(std::string file, std::string where, std::string reason)
    : IoError(std::move(file), 0, std::move(where), std::move(reason)) {}

IoError::IoError(std::string file, std::size_t line, std::string where, std::string reason)
    : std::runtime_error(compose(file, line, where, reason)),
      file_(std::move(file)),
      line_(line),
      where_(std::move(where)),
      reason_(std::move(reason)) {}

}  // namespace lanegeo::io
