#pragma once
// The verification subcommands of `foisph`, registered on the one command
// line (add_*_command), and each alone on the words after its name (the
// *_command functions; a leading subcommand name is skipped). Exit codes:
// 0 ok, 2 bad input (the message names the argument and allowed values),
// 3 (converge) a child run failed.
#include <string>
#include <vector>

namespace foisph::cli {
class CommandLine;
}

namespace foisph::verify {

/// `foisph gci --phi F1,F2,F3 (--r R21,R32 | --n N1,N2,N3 [--dim 3])`
/// or `foisph gci --csv convergence.csv [--column peak_force_N] [--dim 3]`:
/// prints p, φ_ext, e_a, e_ext, GCI21, GCI32 and the asymptotic ratio.
void add_gci_command(cli::CommandLine& line);
int gci_command(const std::vector<std::string>& args);

/// `foisph filter history.csv --column force_N --cutoff 10e3 [--out PREFIX] [--dt S]`:
/// writes PREFIX_filtered.csv (time, raw, filtered on a uniform base) and
/// PREFIX_spectrum.csv, prints raw/filtered peaks and 5 dominant frequencies.
void add_filter_command(cli::CommandLine& line);
int filter_command(const std::vector<std::string>& args);

/// `foisph converge SCENE --set-sweep body.<name>.pitch=V1,V2,... [--set k=v]...
/// [--out DIR] [--threads N] [--cutoff HZ] [--column force_N] [--production VALUE]`:
/// runs `foisph_exe run` per value (reusing finished runs), then writes
/// DIR/convergence.csv, DIR/convergence.md and (with matplotlib) DIR/convergence.png.
void add_converge_command(cli::CommandLine& line, std::string foisph_exe);
int converge_command(const std::vector<std::string>& args, const std::string& foisph_exe);

/// `foisph compare RUNDIR --exact sod|noh|sedov|slab [options]`: bins the
/// last snapshot of RUNDIR/particles.h5 along x or radially, prints the L1
/// errors of rho, u, p against the exact solution at the snapshot time and
/// writes compare.csv, compare_exact.csv and (with matplotlib) compare.png.
void add_compare_command(cli::CommandLine& line);
int compare_command(const std::vector<std::string>& args);

}  // namespace foisph::verify
