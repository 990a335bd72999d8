#pragma once
// Gmsh MSH 4.1 files (ASCII and binary) of shell surfaces: read into a
// MeshedSurface, and a generated QuadMesh written out. The format is the
// one of the Gmsh reference manual, section "MSH file format" (version 4.1):
// $MeshFormat, $PhysicalNames, $Entities, $Nodes, $Elements; other sections
// are skipped. Element types used: 1 (2-node line), 2 (3-node triangle),
// 3 (4-node quadrangle), 15 (1-node point).
#include <stdexcept>
#include <string>

#include "shells/mesh.h"
#include "shells/shell_part_spec.h"

namespace foisph::shells::gmsh {

/// A file that is not a readable MSH 4.1 mesh; the message starts with
/// "file:line:" (ASCII) or "file: section $Name (binary):".
class MshError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct MshReadOptions {
  double metres_per_unit = 1.0;  ///< 1 for a mesh in m, 1e-3 in mm
  /// The physical surface group whose elements form the part (empty: every
  /// triangle and quadrangle of the file).
  std::string surface_group;
};

/// The triangles and quadrangles of `path`, their nodes ordered by node tag.
/// A triangle is split into three quads through its edge midpoints and its
/// centroid (new nodes after the file's, an edge's midpoint shared by its two
/// triangles): the shell element and the particle-shell contact are
/// quadrilateral, and with degenerate quads (n4 = n3) the bird on a
/// triangulated rigid plate did not stay stable (its energy grew a hundredfold
/// in 0.1 ms). A node set per named physical group of
/// any dimension (the nodes of its elements that belong to the part, with the
/// midpoints of its lines and triangles) plus "all", and an element set per
/// named physical surface group (the quads of its elements). Throws MshError.
MeshedSurface read_msh(const std::string& path, const MshReadOptions& options = {});

enum class MshEncoding { ascii, binary };

/// Writes `mesh` (nodes in m) as MSH 4.1: node k gets tag k + 1, element e
/// tag e + 1, all in the physical surface group `part_name`, and each
/// element set in a physical surface group of its name (the elements cut,
/// in their order, into surface entities of one membership each, so they
/// read back in the same order); every node set but "all" becomes a curve entity of 2-node
/// lines between its consecutive nodes (the generators' sets are edge
/// chains) in a physical curve group of its name, a one-node set a point.
/// Coordinates are written to 17 digits, so reading back gives the same
/// doubles. Throws MshError when the file cannot be written.
void write_msh(const std::string& path, const QuadMesh& mesh, const std::string& part_name, MshEncoding encoding);

}  // namespace foisph::shells::gmsh
