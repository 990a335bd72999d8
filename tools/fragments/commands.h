#pragma once
#include <string>
#include <vector>

namespace foisph::cli {
class CommandLine;
}

namespace foisph::fragments {

/// `foisph fragments RUNDIR [options]`: fragments, trajectories and
/// fragment mass density of a finished run. args are the words after
/// "fragments" (args[0] is RUNDIR). Reads RUNDIR/particles.h5; writes
/// RUNDIR/fragments.csv, fragments_snapshots.csv, fragment_trajectories.vtk,
/// fragments_NNNNNN.vdb, fragments_summary.json, with --probe also
/// ingestion.csv and ingestion.vdb, and, when matplotlib is present,
/// fragments.png. Returns 0 on success, 2 on bad input (missing
/// directory or file, bad option: the message names it and its allowed
/// range), 1 when an output cannot be written. add_fragments_command
/// registers it on the `foisph` command line; fragments_command runs it
/// alone.
void add_fragments_command(cli::CommandLine& line);
int fragments_command(const std::vector<std::string>& args);

/// The usage text of fragments_command.
std::string fragments_usage();

}  // namespace foisph::fragments
