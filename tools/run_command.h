#pragma once
#include <string>

namespace foisph::cli {
class CommandLine;
}

namespace foisph::tools {

/// Registers `foisph run SCENE [--set k=v]... [--out DIR] [--threads N]
/// [--quiet] [--force-new] [--max-memory BYTES]` (or `--restart RUNDIR`).
/// Exit codes: 0 ok, 2 bad input (scene, options, a run directory that is
/// busy, read-only or holds another run), 3 aborted or interrupted (SIGINT,
/// SIGTERM, SIGHUP), 4 output failed.
void add_run_command(cli::CommandLine& line);

/// `foisph help scene`: the reference of every scene key.
int scene_help_command();

/// Runs `python3 <script> <args>` from tools/ when python3 with matplotlib
/// is present; returns false (and says why on stderr) when it is not.
bool run_plot_script(const std::string& script, const std::string& args);

}  // namespace foisph::tools
