#include "shells/gmsh/cad.h"

#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace foisph::shells::gmsh {
namespace {

/// `s` as one word for /bin/sh.
std::string shell_quoted(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string last_lines(const std::filesystem::path& file, int n) {
  std::ifstream in(file);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  std::string out;
  for (std::size_t k = lines.size() > static_cast<std::size_t>(n) ? lines.size() - n : 0; k < lines.size(); ++k)
    out += "\n  " + lines[k];
  return out;
}

}  // namespace

bool is_cad_file(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".step" || ext == ".stp" || ext == ".iges" || ext == ".igs" || ext == ".brep";
}

MeshedSurface mesh_cad(const std::string& path, double element_size_m, MshReadOptions options) {
  if (!std::filesystem::exists(path)) throw MshError(path + ": no such CAD file");
  const char* env = std::getenv("FOISPH_GMSH");
  const std::string gmsh = env && *env ? env : "gmsh";
  static int count = 0;
  const std::filesystem::path base = std::filesystem::temp_directory_path() /
                                     ("foisph_cad_" + std::to_string(::getpid()) + "_" + std::to_string(++count));
  const std::filesystem::path msh = base.string() + ".msh", log = base.string() + ".log";
  std::ostringstream size;
  size.precision(17);
  size << element_size_m;
  // OCCTargetUnit: coordinates in metres whatever unit the file declares;
  // RecombineAll: quads (the shell element and the contact are quadrilateral).
  const std::string command = shell_quoted(gmsh) + " " + shell_quoted(path) + " -2 -format msh41 -clmax " + size.str() +
                              " -string \"Geometry.OCCTargetUnit='M';\" -string \"Mesh.RecombineAll=1;\"" + " -o " +
                              shell_quoted(msh.string()) + " > " + shell_quoted(log.string()) + " 2>&1";
  const int status = std::system(command.c_str());
  auto cleanup = [&] {
    std::error_code ec;
    std::filesystem::remove(msh, ec);
    std::filesystem::remove(log, ec);
  };
  if (status != 0 || !std::filesystem::exists(msh)) {
    const std::string tail = last_lines(log, 5);
    cleanup();
    if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
      throw MshError(path +
                     ": a CAD file is meshed by the gmsh command, which was not found (Debian: apt-get "
                     "install gmsh; or set FOISPH_GMSH to its path)");
    throw MshError(path + ": gmsh could not mesh the CAD file (exit status " + std::to_string(status) + "):" + tail);
  }
  options.metres_per_unit = 1.0;
  try {
    MeshedSurface mesh = read_msh(msh.string(), options);
    mesh.file = path;
    cleanup();
    return mesh;
  } catch (...) {
    cleanup();
    throw;
  }
}

}  // namespace foisph::shells::gmsh
