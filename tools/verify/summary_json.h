#pragma once
// The figures of one run, from its `summary.json` (the typed record of
// cases/run_summary.h).
#include <filesystem>

#include "cases/run_summary.h"

namespace foisph::verify {

using cases::RunSummary;

/// Parses summary.json. Throws std::runtime_error if unreadable, not JSON or
/// not a summary this foisph reads.
RunSummary read_summary(const std::filesystem::path& path);

/// True if `path` exists, parses, and has "status": "ok" (a finished run a
/// resumed sweep may reuse).
bool summary_is_ok(const std::filesystem::path& path);

}  // namespace foisph::verify
