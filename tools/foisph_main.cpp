// The `foisph` command: run a scene, and the post-processing tools.
//   foisph run SCENE [--set k=v]... [--out DIR] [--threads N] [--quiet]
//   foisph converge | gci | filter | compare | fragments ...   (see `foisph help`)
// Exit codes: 0 ok, 2 bad input (scene, option, file), 3 run aborted by a guard.
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "tools/run_command.h"
#ifdef FOISPH_HAVE_VERIFY
#include "tools/verify/commands.h"
#endif
#ifdef FOISPH_HAVE_FRAGMENTS
#include "tools/fragments/commands.h"
#endif

namespace {

void print_usage(std::FILE* to) {
  std::fprintf(to,
               "usage: foisph <command> [options]\n"
               "  run SCENE [--set key=value]... [--out DIR] [--threads N] [--quiet]\n"
               "                       run a scene file; DIR gets summary.json, history.csv,\n"
               "                       particles.h5/.xdmf and force.png\n"
               "  converge SCENE --set-sweep body.<name>.pitch=v1,v2,...  [--out DIR]\n"
               "                       pitch sweep: convergence.csv/.md/.png (L2, GCI, cost)\n"
               "  gci --phi F1,F2,F3 (--r R21,R32 | --n N1,N2,N3)   grid convergence index\n"
               "  filter HISTORY.csv --column force_N --cutoff HZ   zero-phase low-pass + spectrum\n"
               "  compare RUNDIR --exact sod|noh|sedov|slab   last snapshot against an exact\n"
               "                       solution: L1 of rho, u, p, compare.csv/.png\n"
               "  fragments RUNDIR     fragments, trajectories and mass grids of a finished run\n"
               "  help scene           every scene key with unit, range and default\n"
               "exit codes: 0 ok, 2 bad input, 3 run aborted by a stability guard\n");
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  if (command == "run") return foisph::tools::run_command(args);
  if (command == "help" || command == "--help" || command == "-h") {
    if (!args.empty() && args[0] == "scene") return foisph::tools::scene_help_command();
    print_usage(stdout);
    return 0;
  }
#ifdef FOISPH_HAVE_VERIFY
  if (command == "converge") return foisph::verify::converge_command(args, "/proc/self/exe");
  if (command == "gci") return foisph::verify::gci_command(args);
  if (command == "filter") return foisph::verify::filter_command(args);
  if (command == "compare") return foisph::verify::compare_command(args);
#endif
#ifdef FOISPH_HAVE_FRAGMENTS
  if (command == "fragments") return foisph::fragments::fragments_command(args);
#endif
  std::fprintf(stderr, "foisph: unknown command '%s'\n", command.c_str());
  print_usage(stderr);
  return 2;
}
