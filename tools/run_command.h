#pragma once
#include <string>
#include <vector>

namespace foisph::tools {

/// `foisph run SCENE [--set k=v]... [--out DIR] [--threads N] [--quiet]`.
/// Returns the exit code: 0 ok, 2 bad input (scene, options, a run directory
/// that is busy, read-only or holds another run), 3 aborted or interrupted
/// (SIGINT, SIGTERM, SIGHUP), 4 output failed.
int run_command(const std::vector<std::string>& args);

/// `foisph help scene`: the reference of every scene key.
int scene_help_command();

/// Runs `python3 <script> <args>` from tools/ when python3 with matplotlib
/// is present; returns false (and says why on stderr) when it is not.
bool run_plot_script(const std::string& script, const std::string& args);

}  // namespace foisph::tools
