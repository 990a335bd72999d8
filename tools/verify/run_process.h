#pragma once
// Child processes of the verification commands: `foisph run` for a sweep,
// the matplotlib plot scripts.
#include <filesystem>
#include <string>
#include <vector>

namespace foisph::verify {

/// Runs argv (PATH searched) with stdout and stderr sent to `log`
/// (appended); returns the exit status, or 127 if it could not start.
int run_process(const std::vector<std::string>& argv, const std::filesystem::path& log);

/// Whether the interpreter the plot scripts run with imports matplotlib.
bool have_matplotlib();

/// Runs `python SCRIPT DIR` with its output in DIR/plot.log; returns its
/// exit status.
int run_plot_script(const std::string& script, const std::filesystem::path& dir);

}  // namespace foisph::verify
