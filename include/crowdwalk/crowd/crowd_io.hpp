// The crowd file (format version 1, doc/crowd.md): a CSV of people `id,x,y,vx,vy` after a
// comment header with the format version, the seed and the generation settings. Numbers are
// written with %.17g, so a save/load round trip is bit-exact.
#pragma once

#include <filesystem>
#include <iosfwd>
#include <string_view>

#include "crowdwalk/crowd/crowd.hpp"

namespace crowdwalk::crowd {

/// The format version written by write_crowd and the only one read by parse_crowd.
inline constexpr int kCrowdFormatVersion = 1;

/// Writes `crowd` in the crowd format. Throws crowdwalk::InvalidInput if validate_crowd fails.
void write_crowd(std::ostream& out, const Crowd& crowd);
/// Writes to `path` atomically (to "<path>.tmp", then renamed into place): never a half-written
/// file. Throws crowdwalk::InvalidInput if the crowd is invalid or the file cannot be written.
void save_crowd(const std::filesystem::path& path, const Crowd& crowd);

/// Parses a crowd file. Throws crowdwalk::InvalidInput "<source>:<line>: expected …, got …" for
/// malformed content: missing or unknown version, unknown/duplicate header key, bad setting,
/// missing column header, wrong column count, non-number or non-finite number, negative or
/// duplicate id; and "<source>: …" for invalid settings or a row count ≠ settings.size.
[[nodiscard]] Crowd parse_crowd(std::istream& in, std::string_view source_name);
/// Reads a crowd file from disk (throws crowdwalk::InvalidInput if it cannot be opened).
[[nodiscard]] Crowd load_crowd(const std::filesystem::path& path);

}  // namespace crowdwalk::crowd
