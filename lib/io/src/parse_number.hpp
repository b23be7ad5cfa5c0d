// Strict text -> number conversion shared by the readers (internal header).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace lanegeo::io::detail {

/// The whole text must be one finite decimal number (leading/trailing blanks allowed).
std::optional<double> parseFiniteDouble(std::string_view text);

/// The whole text must be a signed 64-bit integer.
std::optional<std::int64_t> parseInt64(std::string_view text);

/// An OSM-style id: a decimal 64-bit integer; negative ids (JOSM's unsaved objects) map to
/// uint64 by two's complement, so every id stays distinct.
std::optional<std::uint64_t> parseId64(std::string_view text);

/// Appends the shortest text (fixed notation where it fits in 64 characters) that reads
/// back as exactly `value` (std::to_chars).
void appendShortest(std::string& out, double value);

}  // namespace lanegeo::io::detail
