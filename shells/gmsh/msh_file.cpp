#include "shells/gmsh/msh_file.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <unordered_map>
#include <utility>
#include <vector>

namespace foisph::shells::gmsh {
namespace {

using EntityKey = std::pair<int, int>;  ///< (dimension, entity tag)

struct ElementBlock {
  int dim = 0, entity = 0, type = 0;
  int nodes_per_element = 0;
  std::vector<std::uint64_t> element_tags;
  std::vector<std::uint64_t> node_tags;  ///< nodes_per_element per element
  std::string where;                     ///< for messages
};

/// Nodes per element of the types a shell surface uses (0: not supported).
int nodes_of_type(int type) {
  switch (type) {
    case 1: return 2;   // line
    case 2: return 3;   // triangle
    case 3: return 4;   // quadrangle
    case 15: return 1;  // point
    default: return 0;
  }
}

/// Tokens of an MSH file: words and numbers of the ASCII parts, raw
/// little-endian values of the binary sections.
class MshParser {
 public:
  MshParser(std::string file, std::string text) : file_(std::move(file)), text_(std::move(text)) {}

  [[noreturn]] void fail(const std::string& message) const {
    if (binary_data_) throw MshError(file_ + ": section $" + section_ + " (binary): " + message);
    throw MshError(file_ + ":" + std::to_string(line()) + ": " + message);
  }
  std::string where() const {
    return binary_data_ ? file_ + ": section $" + section_ + " (binary)" : file_ + ":" + std::to_string(line());
  }

  bool at_end() {
    skip_space();
    return pos_ >= text_.size();
  }
  std::string word() {
    skip_space();
    const std::size_t start = pos_;
    while (pos_ < text_.size() && !std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    if (start == pos_) fail("unexpected end of file" + (section_.empty() ? "" : " in section $" + section_));
    return text_.substr(start, pos_ - start);
  }
  /// The rest of the current line, newline included (binary data starts after it).
  void end_line() {
    while (pos_ < text_.size() && text_[pos_] != '\n') ++pos_;
    if (pos_ < text_.size()) ++pos_;
  }
  void begin_section(const std::string& name, bool binary_data) {
    section_ = name;
    end_line();
    binary_data_ = binary_data;
  }
  void end_section() {
    binary_data_ = false;
    const std::string w = word();
    if (w != "$End" + section_) fail("expected $End" + section_ + ", found '" + w.substr(0, 40) + "'");
    section_.clear();
  }
  /// Skips an unknown section up to its $End line.
  void skip_section(const std::string& name) {
    const std::string end = "\n$End" + name;
    const std::size_t at = text_.find(end, pos_);
    if (at == std::string::npos) fail("section $" + name + " has no $End" + name);
    pos_ = at + end.size();
    section_.clear();
  }

  long long integer(const char* what) {
    const std::string w = word();
    char* end = nullptr;
    errno = 0;
    const long long v = std::strtoll(w.c_str(), &end, 10);
    if (*end != '\0' || errno != 0)
      fail("expected an integer (" + std::string(what) + "), found '" + w.substr(0, 40) + "'");
    return v;
  }
  double real(const char* what) {
    if (binary_data_) return raw<double>(what);
    const std::string w = word();
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (*end != '\0') fail("expected a number (" + std::string(what) + "), found '" + w.substr(0, 40) + "'");
    return v;
  }
  /// A count (size_t of the format): at most `per_item` bytes each must still fit in the file.
  std::uint64_t count(const char* what, std::size_t min_bytes_per_item = 1) {
    std::uint64_t n = 0;
    if (binary_data_) {
      n = raw<std::uint64_t>(what);
    } else {
      const long long v = integer(what);
      if (v < 0) fail(std::string(what) + " = " + std::to_string(v) + " must be >= 0");
      n = static_cast<std::uint64_t>(v);
    }
    if (n > (text_.size() - pos_) / std::max<std::size_t>(1, min_bytes_per_item))
      fail(std::string(what) + " = " + std::to_string(n) + " is more than the rest of the file holds");
    return n;
  }
  std::uint64_t tag64(const char* what) {
    if (binary_data_) return raw<std::uint64_t>(what);
    const long long v = integer(what);
    if (v < 0) fail(std::string(what) + " = " + std::to_string(v) + " must be >= 0");
    return static_cast<std::uint64_t>(v);
  }
  int tag(const char* what) {
    if (binary_data_) return raw<std::int32_t>(what);
    const long long v = integer(what);
    if (v < -2147483647LL || v > 2147483647LL) fail(std::string(what) + " = " + std::to_string(v) + " is out of range");
    return static_cast<int>(v);
  }
  std::string quoted(const char* what) {
    skip_space();
    if (pos_ >= text_.size() || text_[pos_] != '"') fail(std::string("expected a quoted ") + what);
    const std::size_t close = text_.find('"', pos_ + 1);
    if (close == std::string::npos || text_.find('\n', pos_) < close) fail(std::string("unterminated ") + what);
    std::string s = text_.substr(pos_ + 1, close - pos_ - 1);
    pos_ = close + 1;
    return s;
  }
  template <class T>
  T raw(const char* what) {
    if (pos_ + sizeof(T) > text_.size()) fail(std::string("file ends inside ") + what);
    T v;
    std::memcpy(&v, text_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }

 private:
  int line() const {
    return 1 + static_cast<int>(
                   std::count(text_.begin(), text_.begin() + static_cast<long>(std::min(pos_, text_.size())), '\n'));
  }
  void skip_space() {
    while (pos_ < text_.size() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
  }

  std::string file_, text_;
  std::size_t pos_ = 0;
  bool binary_data_ = false;
  std::string section_;
};

struct MshContents {
  bool binary = false;
  std::map<EntityKey, std::string> physical_names;  ///< (dim, physical tag) -> name
  std::map<EntityKey, std::vector<int>> entity_physicals;
  std::vector<std::pair<std::uint64_t, Eigen::Vector3d>> nodes;
  std::vector<ElementBlock> blocks;
};

void read_format(MshParser& p, MshContents& c) {
  p.begin_section("MeshFormat", false);
  const std::string version = p.word();
  if (version != "4.1")
    p.fail("MSH version " + version.substr(0, 20) + " is not supported (4.1 only; Gmsh: -format msh41)");
  const long long type = p.integer("file-type");
  if (type != 0 && type != 1) p.fail("file-type " + std::to_string(type) + " (allowed 0 ASCII, 1 binary)");
  const long long size = p.integer("data-size");
  if (size != 8) p.fail("data-size " + std::to_string(size) + " is not supported (8 only)");
  c.binary = type == 1;
  if (c.binary) {
    p.end_line();
    if (p.raw<std::int32_t>("the endianness check") != 1) p.fail("binary file of the other byte order");
  }
  p.end_section();
}

void read_physical_names(MshParser& p, MshContents& c) {
  p.begin_section("PhysicalNames", false);
  const std::uint64_t n = p.count("numPhysicalNames", 6);
  for (std::uint64_t k = 0; k < n; ++k) {
    const int dim = p.tag("physical dimension");
    const int tag = p.tag("physical tag");
    if (dim < 0 || dim > 3) p.fail("physical dimension " + std::to_string(dim) + " (allowed 0..3)");
    c.physical_names[{dim, tag}] = p.quoted("physical name");
  }
  p.end_section();
}

void read_entities(MshParser& p, MshContents& c) {
  p.begin_section("Entities", c.binary);
  std::uint64_t n[4];
  for (auto& v : n) v = p.count("number of entities", 8);
  for (int dim = 0; dim < 4; ++dim)
    for (std::uint64_t k = 0; k < n[dim]; ++k) {
      const int tag = p.tag("entity tag");
      for (int i = 0; i < (dim == 0 ? 3 : 6); ++i) p.real("bounding box");
      const std::uint64_t n_phys = p.count("numPhysicalTags", 4);
      std::vector<int>& phys = c.entity_physicals[{dim, tag}];
      for (std::uint64_t i = 0; i < n_phys; ++i) phys.push_back(std::abs(p.tag("physical tag")));
      if (dim > 0) {
        const std::uint64_t n_bound = p.count("number of bounding entities", 4);
        for (std::uint64_t i = 0; i < n_bound; ++i) p.tag("bounding entity tag");
      }
    }
  p.end_section();
}

void read_nodes(MshParser& p, MshContents& c) {
  p.begin_section("Nodes", c.binary);
  const std::uint64_t n_blocks = p.count("numEntityBlocks", 4);
  const std::uint64_t n_nodes = p.count("numNodes", 8);
  p.tag64("minNodeTag");
  p.tag64("maxNodeTag");
  c.nodes.reserve(n_nodes);
  for (std::uint64_t b = 0; b < n_blocks; ++b) {
    const int dim = p.tag("entityDim");
    p.tag("entityTag");
    const int parametric = p.tag("parametric");
    if (parametric != 0 && parametric != 1) p.fail("parametric = " + std::to_string(parametric) + " (allowed 0, 1)");
    const std::uint64_t n = p.count("numNodesInBlock", 8);
    std::vector<std::uint64_t> tags(n);
    for (auto& t : tags) t = p.tag64("nodeTag");
    for (std::uint64_t k = 0; k < n; ++k) {
      Eigen::Vector3d x;
      for (int i = 0; i < 3; ++i) x[i] = p.real("node coordinate");
      for (int i = 0; i < parametric * dim; ++i) p.real("parametric coordinate");
      c.nodes.emplace_back(tags[k], x);
    }
  }
  if (c.nodes.size() != n_nodes)
    p.fail("numNodes = " + std::to_string(n_nodes) + " but the blocks hold " + std::to_string(c.nodes.size()));
  p.end_section();
}

void read_elements(MshParser& p, MshContents& c) {
  p.begin_section("Elements", c.binary);
  const std::uint64_t n_blocks = p.count("numEntityBlocks", 4);
  p.count("numElements", 8);
  p.tag64("minElementTag");
  p.tag64("maxElementTag");
  for (std::uint64_t b = 0; b < n_blocks; ++b) {
    ElementBlock block;
    block.where = p.where();
    block.dim = p.tag("entityDim");
    block.entity = p.tag("entityTag");
    block.type = p.tag("elementType");
    block.nodes_per_element = nodes_of_type(block.type);
    if (block.nodes_per_element == 0)
      p.fail("element type " + std::to_string(block.type) +
             " is not supported (1 line, 2 triangle, 3 quadrangle, 15 point; first-order meshes only)");
    const std::uint64_t n = p.count("numElementsInBlock", 8);
    block.element_tags.reserve(n);
    block.node_tags.reserve(n * block.nodes_per_element);
    for (std::uint64_t k = 0; k < n; ++k) {
      block.element_tags.push_back(p.tag64("elementTag"));
      for (int i = 0; i < block.nodes_per_element; ++i) block.node_tags.push_back(p.tag64("nodeTag"));
    }
    c.blocks.push_back(std::move(block));
  }
  p.end_section();
}

MshContents parse(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MshError(path + ": cannot open the mesh file");
  std::ostringstream s;
  s << in.rdbuf();
  MshParser p(path, s.str());
  MshContents c;
  bool format = false;
  while (!p.at_end()) {
    const std::string header = p.word();
    if (header.size() < 2 || header[0] != '$')
      p.fail("expected a section header ($Name), found '" + header.substr(0, 40) + "'");
    const std::string name = header.substr(1);
    if (!format && name != "MeshFormat") p.fail("the file must start with $MeshFormat");
    if (name == "MeshFormat") {
      read_format(p, c);
      format = true;
    } else if (name == "PhysicalNames") {
      read_physical_names(p, c);
    } else if (name == "Entities") {
      read_entities(p, c);
    } else if (name == "Nodes") {
      read_nodes(p, c);
    } else if (name == "Elements") {
      read_elements(p, c);
    } else {
      p.skip_section(name);
    }
  }
  if (!format) throw MshError(path + ": empty file (no $MeshFormat)");
  return c;
}

std::string physical_names_of_dim(const MshContents& c, int dim) {
  std::string s;
  for (const auto& [key, name] : c.physical_names)
    if (key.first == dim) s += (s.empty() ? "" : ", ") + name;
  return s.empty() ? "none" : s;
}

}  // namespace

MeshedSurface read_msh(const std::string& path, const MshReadOptions& options) {
  const MshContents c = parse(path);
  auto groups_of = [&c](const ElementBlock& b) {
    const auto it = c.entity_physicals.find({b.dim, b.entity});
    return it == c.entity_physicals.end() ? std::vector<int>{} : it->second;
  };
  auto named = [&c](int dim, int tag) -> const std::string* {
    const auto it = c.physical_names.find({dim, tag});
    return it == c.physical_names.end() ? nullptr : &it->second;
  };
  // The shell elements of the part.
  int surface_tag = 0;
  if (!options.surface_group.empty()) {
    for (const auto& [key, name] : c.physical_names)
      if (key.first == 2 && name == options.surface_group) surface_tag = key.second;
    if (surface_tag == 0)
      throw MshError(path + ": no physical surface group '" + options.surface_group +
                     "' (its surface groups: " + physical_names_of_dim(c, 2) + ")");
  }
  auto in_part = [&](const ElementBlock& b) {
    if (b.dim != 2 || (b.type != 2 && b.type != 3)) return false;
    if (surface_tag == 0) return true;
    const std::vector<int> g = groups_of(b);
    return std::find(g.begin(), g.end(), surface_tag) != g.end();
  };

  std::vector<std::pair<std::uint64_t, Eigen::Vector3d>> nodes = c.nodes;
  std::sort(nodes.begin(), nodes.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::unordered_map<std::uint64_t, std::size_t> position;
  for (std::size_t k = 0; k < nodes.size(); ++k)
    if (!position.emplace(nodes[k].first, k).second)
      throw MshError(path + ": node tag " + std::to_string(nodes[k].first) + " appears twice in $Nodes");
  auto node_position = [&](const ElementBlock& b, std::size_t k) {
    const std::uint64_t t = b.node_tags[k];
    const auto it = position.find(t);
    if (it == position.end())
      throw MshError(b.where + ": element " + std::to_string(b.element_tags[k / b.nodes_per_element]) +
                     " refers to node " + std::to_string(t) + ", which is not in $Nodes");
    return it->second;
  };

  std::vector<int> index(nodes.size(), -1);  // position in the tag-sorted list -> part node
  for (const ElementBlock& b : c.blocks)
    if (in_part(b))
      for (std::size_t k = 0; k < b.node_tags.size(); ++k) index[node_position(b, k)] = 0;
  MeshedSurface mesh;
  mesh.file = path;
  for (std::size_t k = 0; k < nodes.size(); ++k)
    if (index[k] == 0) {
      index[k] = static_cast<int>(mesh.x.size());
      mesh.x.push_back(options.metres_per_unit * nodes[k].second);
    }
  // A triangle a b c becomes three quads about its centroid g through the
  // edge midpoints (shared with the neighbour): (a, m_ab, g, m_ca), (b, m_bc,
  // g, m_ab), (c, m_ca, g, m_bc), counter-clockwise as the triangle.
  std::map<std::pair<int, int>, int> midpoint;
  std::map<std::array<int, 3>, int> centroid;
  auto edge_node = [&](int a, int b) {
    const auto [it, added] = midpoint.try_emplace({std::min(a, b), std::max(a, b)}, static_cast<int>(mesh.x.size()));
    if (added) mesh.x.push_back(0.5 * (mesh.x[a] + mesh.x[b]));
    return it->second;
  };
  auto centre_node = [&](std::array<int, 3> t) {
    const Eigen::Vector3d g = (mesh.x[t[0]] + mesh.x[t[1]] + mesh.x[t[2]]) / 3.0;
    std::sort(t.begin(), t.end());
    const auto [it, added] = centroid.try_emplace(t, static_cast<int>(mesh.x.size()));
    if (added) mesh.x.push_back(g);
    return it->second;
  };
  auto element_nodes = [&](const ElementBlock& b, std::size_t e) {
    std::array<int, 4> q{-1, -1, -1, -1};
    for (int i = 0; i < b.nodes_per_element; ++i) q[i] = index[node_position(b, e * b.nodes_per_element + i)];
    return q;
  };
  for (const ElementBlock& b : c.blocks) {
    if (!in_part(b)) continue;
    const int first = static_cast<int>(mesh.conn.size());
    for (std::size_t e = 0; e < b.element_tags.size(); ++e) {
      const std::array<int, 4> q = element_nodes(b, e);
      if (b.type == 3) {
        mesh.conn.push_back(q);
        continue;
      }
      const int a = q[0], bb = q[1], cc = q[2];
      const int m_ab = edge_node(a, bb), m_bc = edge_node(bb, cc), m_ca = edge_node(cc, a);
      const int g = centre_node({a, bb, cc});
      mesh.conn.push_back({a, m_ab, g, m_ca});
      mesh.conn.push_back({bb, m_bc, g, m_ab});
      mesh.conn.push_back({cc, m_ca, g, m_bc});
    }
    // Element sets: the block's elements (a triangle's three quads) in each
    // named physical surface group of its entity.
    for (int g : groups_of(b))
      if (const std::string* name = named(2, g))
        for (int e = first; e < static_cast<int>(mesh.conn.size()); ++e) mesh.element_sets[*name].push_back(e);
  }
  if (mesh.conn.empty())
    throw MshError(path + ": no triangles or quadrangles" +
                   (options.surface_group.empty() ? std::string() : " in group '" + options.surface_group + "'"));

  // Node sets: the part's nodes of each named physical group's elements,
  // with the midpoints of its lines' and triangles' edges and its triangles' centroids.
  std::map<std::string, std::set<int>> sets;
  auto add_midpoint = [&](std::set<int>& s, int a, int b) {
    if (const auto it = midpoint.find({std::min(a, b), std::max(a, b)}); a >= 0 && b >= 0 && it != midpoint.end())
      s.insert(it->second);
  };
  for (const ElementBlock& b : c.blocks)
    for (int g : groups_of(b))
      if (const std::string* name = named(b.dim, g)) {
        std::set<int>& s = sets[*name];
        for (std::size_t e = 0; e < b.element_tags.size(); ++e) {
          const std::array<int, 4> q = element_nodes(b, e);
          for (int i = 0; i < b.nodes_per_element; ++i)
            if (q[i] >= 0) s.insert(q[i]);
          if (b.type == 1) add_midpoint(s, q[0], q[1]);
          if (b.type == 2) {
            for (int i = 0; i < 3; ++i) add_midpoint(s, q[i], q[(i + 1) % 3]);
            std::array<int, 3> t{q[0], q[1], q[2]};
            std::sort(t.begin(), t.end());
            if (const auto it = centroid.find(t); it != centroid.end()) s.insert(it->second);
          }
        }
      }
  for (const auto& [name, s] : sets) mesh.node_sets[name] = std::vector<int>(s.begin(), s.end());
  if (!mesh.node_sets.contains("all")) {
    std::vector<int>& all = mesh.node_sets["all"];
    for (int i = 0; i < static_cast<int>(mesh.x.size()); ++i) all.push_back(i);
  }
  return mesh;
}

namespace {

/// Writes the numbers of an MSH 4.1 section as text or as binary values.
class MshWriter {
 public:
  MshWriter(std::ostream& out, bool binary) : out_(out), binary_(binary) {}
  void section(const char* name) { out_ << '$' << name << '\n'; }
  void end(const char* name) {
    if (!line_start_) out_ << '\n';
    out_ << "$End" << name << '\n';
    line_start_ = true;
  }
  void newline() {
    if (!binary_) out_ << '\n';
    line_start_ = !binary_;
  }
  void i32(int v) { binary_ ? put(static_cast<std::int32_t>(v)) : text(std::to_string(v)); }
  void u64(std::uint64_t v) { binary_ ? put(v) : text(std::to_string(v)); }
  void f64(double v) {
    if (binary_) return put(v);
    char b[32];
    std::snprintf(b, sizeof b, "%.17g", v);
    text(b);
  }

 private:
  template <class T>
  void put(T v) {
    out_.write(reinterpret_cast<const char*>(&v), sizeof v);
    line_start_ = false;
  }
  void text(const std::string& s) {
    if (!line_start_) out_ << ' ';
    out_ << s;
    line_start_ = false;
  }
  std::ostream& out_;
  bool binary_;
  bool line_start_ = true;
};

}  // namespace

void write_msh(const std::string& path, const QuadMesh& mesh, const std::string& part_name, MshEncoding encoding) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw MshError(path + ": cannot write the mesh file");
  const bool binary = encoding == MshEncoding::binary;
  struct NodeSet {
    const std::string* name;
    const std::vector<int>* nodes;
  };
  std::vector<NodeSet> sets;
  for (const auto& [name, nodes] : mesh.node_sets)
    if (name != "all" && !nodes.empty()) sets.push_back({&name, &nodes});
  // Element sets become physical surface groups. An element's groups are
  // those of its surface entity, so the elements are cut, in their own
  // order, into runs of the same membership, one surface entity each.
  std::vector<std::pair<const std::string*, const std::vector<int>*>> element_sets;
  for (const auto& [name, elements] : mesh.element_sets)
    if (name != part_name && !elements.empty()) element_sets.emplace_back(&name, &elements);
  std::vector<std::vector<int>> membership(mesh.conn.size());
  for (std::size_t j = 0; j < element_sets.size(); ++j)
    for (int e : *element_sets[j].second) membership.at(static_cast<std::size_t>(e)).push_back(static_cast<int>(j));
  struct Run {
    std::size_t begin, end;
  };
  std::vector<Run> runs;
  for (std::size_t e = 0; e < mesh.conn.size(); ++e)
    if (runs.empty() || membership[e] != membership[runs.back().begin])
      runs.push_back({e, e + 1});
    else
      runs.back().end = e + 1;
  const int first_element_tag = static_cast<int>(sets.size()) + 2;  // physical tags of the element sets

  out << "$MeshFormat\n4.1 " << (binary ? 1 : 0) << " 8\n";
  if (binary) {
    const std::int32_t one = 1;
    out.write(reinterpret_cast<const char*>(&one), sizeof one);
    out << '\n';
  }
  out << "$EndMeshFormat\n$PhysicalNames\n" << sets.size() + element_sets.size() + 1 << '\n';
  out << "2 1 \"" << part_name << "\"\n";
  for (std::size_t k = 0; k < sets.size(); ++k)
    out << (sets[k].nodes->size() == 1 ? 0 : 1) << ' ' << k + 2 << " \"" << *sets[k].name << "\"\n";
  for (std::size_t j = 0; j < element_sets.size(); ++j)
    out << "2 " << first_element_tag + static_cast<int>(j) << " \"" << *element_sets[j].first << "\"\n";
  out << "$EndPhysicalNames\n";

  MshWriter w(out, binary);
  auto box = [&](const std::vector<int>& ids) {
    Eigen::Vector3d lo = mesh.x[ids[0]], hi = lo;
    for (int i : ids) {
      lo = lo.cwiseMin(mesh.x[i]);
      hi = hi.cwiseMax(mesh.x[i]);
    }
    for (int i = 0; i < 3; ++i) w.f64(lo[i]);
    for (int i = 0; i < 3; ++i) w.f64(hi[i]);
  };
  std::vector<int> all(mesh.x.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  // Entity k + 1 of dimension 0 or 1 holds set k, surface r + 1 the run r of elements.
  w.section("Entities");
  std::uint64_t n_points = 0, n_curves = 0;
  for (const NodeSet& s : sets) (s.nodes->size() == 1 ? n_points : n_curves) += 1;
  w.u64(n_points), w.u64(n_curves), w.u64(runs.size()), w.u64(0), w.newline();
  for (int dim : {0, 1})
    for (std::size_t k = 0; k < sets.size(); ++k) {
      if ((sets[k].nodes->size() == 1) != (dim == 0)) continue;
      w.i32(static_cast<int>(k + 1));
      if (dim == 0)
        for (int i = 0; i < 3; ++i) w.f64(mesh.x[(*sets[k].nodes)[0]][i]);
      else
        box(*sets[k].nodes);
      w.u64(1), w.i32(static_cast<int>(k + 2));
      if (dim == 1) w.u64(0);
      w.newline();
    }
  for (std::size_t r = 0; r < runs.size(); ++r) {
    const std::vector<int>& groups = membership[runs[r].begin];
    w.i32(static_cast<int>(r + 1)), box(all), w.u64(1 + groups.size()), w.i32(1);
    for (int j : groups) w.i32(first_element_tag + j);
    w.u64(0), w.newline();
  }
  w.end("Entities");

  const std::uint64_t nn = mesh.x.size();
  w.section("Nodes");
  w.u64(1), w.u64(nn), w.u64(1), w.u64(nn), w.newline();
  w.i32(2), w.i32(1), w.i32(0), w.u64(nn), w.newline();
  for (std::uint64_t i = 0; i < nn; ++i) w.u64(i + 1), w.newline();
  for (const Eigen::Vector3d& x : mesh.x) w.f64(x.x()), w.f64(x.y()), w.f64(x.z()), w.newline();
  w.end("Nodes");

  std::uint64_t n_elements = mesh.conn.size();
  for (const NodeSet& s : sets) n_elements += s.nodes->size() == 1 ? 1 : s.nodes->size() - 1;
  w.section("Elements");
  w.u64(runs.size() + sets.size()), w.u64(n_elements), w.u64(1), w.u64(n_elements), w.newline();
  std::uint64_t tag = 0;
  for (std::size_t r = 0; r < runs.size(); ++r) {
    w.i32(2), w.i32(static_cast<int>(r + 1)), w.i32(3), w.u64(runs[r].end - runs[r].begin), w.newline();
    for (std::size_t e = runs[r].begin; e < runs[r].end; ++e) {
      w.u64(++tag);
      for (int i : mesh.conn[e]) w.u64(static_cast<std::uint64_t>(i) + 1);
      w.newline();
    }
  }
  for (std::size_t k = 0; k < sets.size(); ++k) {
    const std::vector<int>& ids = *sets[k].nodes;
    const bool point = ids.size() == 1;
    w.i32(point ? 0 : 1), w.i32(static_cast<int>(k + 1)), w.i32(point ? 15 : 1);
    w.u64(point ? 1 : ids.size() - 1), w.newline();
    if (point) w.u64(++tag), w.u64(static_cast<std::uint64_t>(ids[0]) + 1), w.newline();
    for (std::size_t i = 0; !point && i + 1 < ids.size(); ++i)
      w.u64(++tag), w.u64(static_cast<std::uint64_t>(ids[i]) + 1), w.u64(static_cast<std::uint64_t>(ids[i + 1]) + 1),
          w.newline();
  }
  w.end("Elements");
  if (!out) throw MshError(path + ": writing the mesh file failed");
}

}  // namespace foisph::shells::gmsh
