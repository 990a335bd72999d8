#pragma once
// A rotating part's centrifugal preload kept on disk, so that runs of the
// same fan at other impact points start from it instead of relaxing again
// (the "dynamic relaxation once, impacts many" workflow of explicit codes).
// The file carries the fingerprint of the [[shell]] table and the build it
// came from; a file made for anything else is not used.
#include <filesystem>
#include <optional>
#include <string>

#include "shells/preload.h"

namespace foisph::cases {

/// The state in `path` when it exists and was written for `fingerprint`;
/// nothing otherwise (absent, other table, other build). Throws
/// std::runtime_error, naming the file, when it exists but cannot be read.
std::optional<shells::PreloadState> read_preload(const std::filesystem::path& path, const std::string& fingerprint);

/// Write `state` for `fingerprint` (through a temporary file and a rename:
/// an interrupted write leaves no partial file behind).
void write_preload(const std::filesystem::path& path, const std::string& fingerprint,
                   const shells::PreloadState& state);

}  // namespace foisph::cases
