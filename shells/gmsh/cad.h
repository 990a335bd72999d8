#pragma once
// CAD files (STEP, IGES, BREP) meshed by the Gmsh command into shell quads:
// `gmsh FILE -2 -clmax SIZE` with OpenCASCADE converting the file's unit to
// metres and every triangle recombined into quads, then read as a .msh.
// Gmsh is a Debian package (apt-get install gmsh); foisph calls the command
// only for a CAD file and says so when it is missing.
#include <string>

#include "shells/gmsh/msh_file.h"

namespace foisph::shells::gmsh {

/// True for a file name ending in .step, .stp, .iges, .igs or .brep (any case).
bool is_cad_file(const std::string& path);

/// Meshes `path` with the gmsh command (FOISPH_GMSH in the environment, else
/// `gmsh` on PATH) at element size `element_size_m` (m) and reads the result
/// (options.metres_per_unit is ignored: Gmsh writes metres). Throws MshError
/// naming the file when Gmsh is missing, fails, or leaves no quadrangles.
MeshedSurface mesh_cad(const std::string& path, double element_size_m, MshReadOptions options = {});

}  // namespace foisph::shells::gmsh
