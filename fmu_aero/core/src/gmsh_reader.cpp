// Gmsh MSH 4.1 reader, ASCII and binary (little-endian, data size 8).
#include <algorithm>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <unordered_map>

#include "flexflight/aero/mesh.hpp"

namespace flexflight::aero {
namespace {

class Cursor {
 public:
  Cursor(std::string data, std::string file) : buf_(std::move(data)), file_(std::move(file)) {}
  bool binary = false;

  [[noreturn]] void fail(const std::string& what) const {
    throw MeshError(file_ + " (byte " + std::to_string(pos_) + "): " + what);
  }
  bool atEnd() {
    skipSpace();
    return pos_ >= buf_.size();
  }
  void skipSpace() {
    while (pos_ < buf_.size() && std::isspace(static_cast<unsigned char>(buf_[pos_]))) ++pos_;
  }
  std::string word() {
    skipSpace();
    const std::size_t b = pos_;
    while (pos_ < buf_.size() && !std::isspace(static_cast<unsigned char>(buf_[pos_]))) ++pos_;
    if (b == pos_) fail("unexpected end of file");
    return buf_.substr(b, pos_ - b);
  }
  std::string line() {
    skipSpace();
    const std::size_t b = pos_;
    while (pos_ < buf_.size() && buf_[pos_] != '\n') ++pos_;
    std::string s = buf_.substr(b, pos_ - b);
    while (!s.empty() && (s.back() == '\r' || s.back() == ' ')) s.pop_back();
    return s;
  }
  long long integer() {
    const std::string w = word();
    char* end = nullptr;
    const long long v = std::strtoll(w.c_str(), &end, 10);
    if (*end) fail("expected an integer, found '" + w + "'");
    return v;
  }
  double real() {
    const std::string w = word();
    char* end = nullptr;
    const double v = std::strtod(w.c_str(), &end);
    if (*end) fail("expected a number, found '" + w + "'");
    return v;
  }
  template <class T>
  T raw() {
    if (pos_ + sizeof(T) > buf_.size()) fail("binary data truncated");
    T v;
    std::memcpy(&v, buf_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  // Typed reads that follow the file mode.
  long long i32() { return binary ? raw<std::int32_t>() : integer(); }
  long long sz() { return binary ? static_cast<long long>(raw<std::uint64_t>()) : integer(); }
  double f64() { return binary ? raw<double>() : real(); }
  void skipPastNewline() {
    while (pos_ < buf_.size() && buf_[pos_] != '\n') ++pos_;
    if (pos_ < buf_.size()) ++pos_;
  }
  void expect(const std::string& tag) {
    const std::string w = word();
    if (w != tag) fail("expected " + tag + ", found '" + w + "'");
  }
  void skipSection(const std::string& name) {
    const std::string end = "$End" + name;
    const std::size_t p = buf_.find(end, pos_);
    if (p == std::string::npos) fail("section $" + name + " has no " + end);
    pos_ = p + end.size();
  }

 private:
  std::string buf_;
  std::string file_;
  std::size_t pos_ = 0;
};

int nodesOf(int gmsh_type) {
  switch (gmsh_type) {
    case 2: return 3;   // triangle
    case 3: return 4;   // quadrangle
    case 4: return 4;   // tetrahedron
    case 5: return 8;   // hexahedron
    case 6: return 6;   // prism
    case 7: return 5;   // pyramid
    case 1: return 2;   // line
    case 15: return 1;  // point
    default: return -1;
  }
}

}  // namespace

Mesh readGmsh(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw MeshError(path + ": cannot open mesh file (check the path)");
  std::ostringstream ss;
  ss << in.rdbuf();
  Cursor cur(ss.str(), path);

  Mesh mesh;
  mesh.source = path;
  std::map<int, std::string> phys_name[4];          // dim -> tag -> name
  std::map<int, std::vector<int>> entity_phys[4];   // dim -> entity tag -> physical tags
  std::unordered_map<long long, int> node_index;    // gmsh tag -> index
  bool have_format = false, have_nodes = false, have_elements = false;

  struct RawElem {
    int dim, entity, type;
    long long tag;
    std::vector<long long> nodes;
  };
  std::vector<RawElem> faces_raw;

  while (!cur.atEnd()) {
    const std::string sec = cur.word();
    if (sec == "$MeshFormat") {
      const std::string version = cur.word();
      const long long file_type = cur.integer();
      const long long data_size = cur.integer();
      if (version.rfind("4.1", 0) != 0)
        cur.fail("MSH version " + version + " is not supported; save as MSH 4.1 (gmsh -format msh41)");
      if (data_size != 8) cur.fail("data size " + std::to_string(data_size) + " != 8");
      cur.binary = file_type == 1;
      if (cur.binary) {
        cur.skipPastNewline();
        if (cur.raw<std::int32_t>() != 1) cur.fail("binary mesh has the wrong endianness");
      }
      cur.expect("$EndMeshFormat");
      have_format = true;
    } else if (sec == "$PhysicalNames") {
      const long long n = cur.integer();
      for (long long k = 0; k < n; ++k) {
        const int dim = static_cast<int>(cur.integer());
        const int tag = static_cast<int>(cur.integer());
        std::string name = cur.line();
        if (name.size() >= 2 && name.front() == '"' && name.back() == '"')
          name = name.substr(1, name.size() - 2);
        if (dim < 0 || dim > 3) cur.fail("physical group dimension " + std::to_string(dim));
        phys_name[dim][tag] = name;
      }
      cur.expect("$EndPhysicalNames");
    } else if (sec == "$Entities") {
      if (cur.binary) cur.skipPastNewline();
      long long count[4];
      for (auto& c : count) c = cur.sz();
      for (int dim = 0; dim < 4; ++dim) {
        for (long long k = 0; k < count[dim]; ++k) {
          const int tag = static_cast<int>(cur.i32());
          for (int b = 0; b < (dim == 0 ? 3 : 6); ++b) cur.f64();
          const long long np = cur.sz();
          std::vector<int>& phys = entity_phys[dim][tag];
          for (long long p = 0; p < np; ++p) phys.push_back(static_cast<int>(cur.i32()));
          if (dim > 0) {
            const long long nb = cur.sz();
            for (long long b = 0; b < nb; ++b) cur.i32();
          }
        }
      }
      cur.expect("$EndEntities");
    } else if (sec == "$Nodes") {
      if (cur.binary) cur.skipPastNewline();
      const long long n_blocks = cur.sz();
      const long long n_nodes = cur.sz();
      cur.sz();
      cur.sz();
      mesh.x.reserve(n_nodes);
      mesh.node_tag.reserve(n_nodes);
      for (long long b = 0; b < n_blocks; ++b) {
        const int dim = static_cast<int>(cur.i32());
        cur.i32();
        const bool parametric = cur.i32() != 0;
        const long long n = cur.sz();
        const std::size_t first = mesh.x.size();
        for (long long k = 0; k < n; ++k) {
          const long long tag = cur.sz();
          if (!node_index.emplace(tag, static_cast<int>(mesh.x.size())).second)
            cur.fail("node tag " + std::to_string(tag) + " is defined twice");
          mesh.node_tag.push_back(tag);
          mesh.x.push_back({0, 0, 0});
        }
        for (long long k = 0; k < n; ++k) {
          Vec3& p = mesh.x[first + k];
          p[0] = cur.f64();
          p[1] = cur.f64();
          p[2] = cur.f64();
          if (parametric)
            for (int d = 0; d < dim; ++d) cur.f64();
        }
      }
      cur.expect("$EndNodes");
      have_nodes = true;
    } else if (sec == "$Elements") {
      if (!have_nodes) cur.fail("$Elements before $Nodes");
      if (cur.binary) cur.skipPastNewline();
      const long long n_blocks = cur.sz();
      cur.sz();
      cur.sz();
      cur.sz();
      for (long long b = 0; b < n_blocks; ++b) {
        const int dim = static_cast<int>(cur.i32());
        const int entity = static_cast<int>(cur.i32());
        const int type = static_cast<int>(cur.i32());
        const long long n = cur.sz();
        const int nn = nodesOf(type);
        if (nn < 0)
          cur.fail("element type " + std::to_string(type) + " (entity " + std::to_string(entity) +
                   ") is not supported: use first-order tets, pyramids, prisms, hexes, tris, quads");
        for (long long k = 0; k < n; ++k) {
          RawElem e{dim, entity, type, cur.sz(), std::vector<long long>(nn)};
          for (auto& v : e.nodes) v = cur.sz();
          if (dim == 3) {
            mesh.cell_type.push_back(static_cast<CellType>(nn));
            mesh.cell_tag.push_back(e.tag);
            for (long long v : e.nodes) {
              auto it = node_index.find(v);
              if (it == node_index.end())
                cur.fail("element " + std::to_string(e.tag) + " references undefined node " +
                         std::to_string(v));
              mesh.cell_nodes.push_back(it->second);
            }
            mesh.cell_ptr.push_back(static_cast<int>(mesh.cell_nodes.size()));
          } else if (dim == 2) {
            faces_raw.push_back(std::move(e));
          }
        }
      }
      cur.expect("$EndElements");
      have_elements = true;
    } else if (!sec.empty() && sec[0] == '$') {
      cur.skipSection(sec.substr(1));
    } else {
      cur.fail("unexpected token '" + sec + "' outside a section");
    }
  }
  if (!have_format) throw MeshError(path + ": no $MeshFormat section (not a Gmsh MSH file?)");
  if (!have_elements || mesh.cell_type.empty())
    throw MeshError(path + ": no volume elements; define a Physical Volume in the .geo file "
                    "(Gmsh saves only elements of physical groups)");

  // Boundary markers: physical surface names, in the order of their tags.
  std::map<int, int> marker_of_phys;
  for (const auto& [tag, name] : phys_name[2]) {
    marker_of_phys[tag] = static_cast<int>(mesh.marker_names.size());
    mesh.marker_names.push_back(name);
  }
  for (const RawElem& e : faces_raw) {
    const auto ent = entity_phys[2].find(e.entity);
    if (ent == entity_phys[2].end() || ent->second.empty())
      throw MeshError(path + ": surface element " + std::to_string(e.tag) + " (surface " +
                      std::to_string(e.entity) + ") belongs to no physical surface; add it to a "
                      "Physical Surface (boundary marker)");
    const int phys = std::abs(ent->second.front());
    const auto m = marker_of_phys.find(phys);
    if (m == marker_of_phys.end())
      throw MeshError(path + ": physical surface " + std::to_string(phys) + " of surface element " +
                      std::to_string(e.tag) + " has no name; name it: Physical Surface(\"wall\") = {...}");
    for (long long v : e.nodes) {
      auto it = node_index.find(v);
      if (it == node_index.end())
        throw MeshError(path + ": surface element " + std::to_string(e.tag) +
                        " references undefined node " + std::to_string(v));
      mesh.face_nodes.push_back(it->second);
    }
    mesh.face_ptr.push_back(static_cast<int>(mesh.face_nodes.size()));
    mesh.face_marker.push_back(m->second);
    mesh.face_tag.push_back(e.tag);
  }
  // Nodes of points/curves that no volume element uses are dropped before the checks.
  std::vector<int> used(mesh.x.size(), 0);
  for (int v : mesh.cell_nodes) used[v] = 1;
  std::vector<int> new_of_old(mesh.x.size(), -1);
  int n = 0;
  for (std::size_t i = 0; i < used.size(); ++i)
    if (used[i]) new_of_old[i] = n++;
  for (int v : mesh.face_nodes)
    if (new_of_old[v] < 0)
      throw MeshError(path + ": node " + std::to_string(mesh.node_tag[v]) +
                      " of a boundary face belongs to no volume element");
  std::vector<Vec3> x(n);
  std::vector<std::int64_t> tags(n);
  for (std::size_t i = 0; i < used.size(); ++i)
    if (used[i]) {
      x[new_of_old[i]] = mesh.x[i];
      tags[new_of_old[i]] = mesh.node_tag[i];
    }
  mesh.x = std::move(x);
  mesh.node_tag = std::move(tags);
  for (int& v : mesh.cell_nodes) v = new_of_old[v];
  for (int& v : mesh.face_nodes) v = new_of_old[v];
  checkMesh(mesh);
  return mesh;
}

}  // namespace flexflight::aero
