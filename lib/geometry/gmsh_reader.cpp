#include "geometry/gmsh_reader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <unordered_map>

#include "core/errors.hpp"

namespace pum {

namespace {

class Reader {
 public:
  Reader(const std::string& file, const std::string& path) : in_(file), file_(file), path_(path) {
    if (!in_) fail("cannot open the file");
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(path_, "\"" + file_ + "\"" + (section_.empty() ? "" : " (" + section_ + ")") + ": " + what);
  }
  void enter(const std::string& section) { section_ = section; }

  bool next_word(std::string& word) { return static_cast<bool>(in_ >> word); }
  template <class T>
  T read(const char* what) {
    T value{};
    if (!(in_ >> value)) fail(std::string("expected ") + what);
    return value;
  }
  /// Skips to the line "$End<name>".
  void skip_section(const std::string& name) {
    std::string word;
    while (in_ >> word)
      if (word == "$End" + name) return;
    fail("no $End" + name);
  }
  void expect_end(const std::string& name) {
    std::string word;
    if (!(in_ >> word) || word != "$End" + name) fail("expected $End" + name + (word.empty() ? "" : ", got \"" + word + "\""));
  }

 private:
  std::ifstream in_;
  std::string file_, path_, section_;
};

/// Nodes per element of the types this reader knows (Gmsh's numbering), 0 otherwise.
int nodes_of_type(int type) {
  switch (type) {
    case 1: return 2;   // 2-node line
    case 2: return 3;   // 3-node triangle
    case 15: return 1;  // point
    default: return 0;
  }
}

}  // namespace

TriangleMesh read_gmsh_mesh(const std::string& file, const std::string& path) {
  Reader r(file, path);
  std::string word;
  bool format_seen = false, nodes_seen = false, elements_seen = false;
  std::unordered_map<long long, Index> node_index;  // Gmsh tag → position in `points`
  std::vector<Vec2> points;
  std::vector<double> z;
  std::vector<std::array<Index, 3>> triangles;  // positions in `points`
  while (r.next_word(word)) {
    if (word.size() < 2 || word[0] != '$') {
      r.enter("");
      r.fail("expected a section such as $MeshFormat, got \"" + word + "\"");
    }
    const std::string name = word.substr(1);
    r.enter(word);
    if (name == "MeshFormat") {
      const std::string version = r.read<std::string>("the version");
      const int type = r.read<int>("the file type");
      r.read<int>("the data size");
      if (version.empty() || version[0] != '4' || type != 0)
        r.fail("expected Gmsh format 4 ASCII (version 4.x, file type 0), got version " + version + ", file type " +
               std::to_string(type) + (type != 0 ? " (binary)" : "") + ": export with Gmsh's -format msh4");
      r.expect_end(name);
      format_seen = true;
    } else if (!format_seen) {
      r.fail("expected Gmsh format 4 ASCII: the file must start with $MeshFormat");
    } else if (name == "Nodes") {
      const auto blocks = r.read<long long>("numEntityBlocks");
      const auto count = r.read<long long>("numNodes");
      r.read<long long>("minNodeTag");
      r.read<long long>("maxNodeTag");
      if (blocks < 0 || count < 0) r.fail("negative counts");
      points.reserve(static_cast<std::size_t>(count));
      for (long long b = 0; b < blocks; ++b) {
        const int dim = r.read<int>("entityDim");
        r.read<int>("entityTag");
        const int parametric = r.read<int>("parametric");
        const auto n = r.read<long long>("numNodesInBlock");
        if (n < 0) r.fail("negative numNodesInBlock");
        std::vector<long long> tags(static_cast<std::size_t>(n));
        for (auto& t : tags) t = r.read<long long>("a node tag");
        for (long long t : tags) {
          const double x = r.read<double>("x"), y = r.read<double>("y"), zz = r.read<double>("z");
          for (int p = 0; parametric != 0 && p < dim; ++p) r.read<double>("a parametric coordinate");
          if (!node_index.emplace(t, static_cast<Index>(points.size())).second)
            r.fail("node tag " + std::to_string(t) + " appears twice");
          points.emplace_back(x, y);
          z.push_back(zz);
        }
      }
      if (static_cast<long long>(points.size()) != count)
        r.fail("numNodes is " + std::to_string(count) + ", the blocks hold " + std::to_string(points.size()));
      r.expect_end(name);
      nodes_seen = true;
    } else if (name == "Elements") {
      if (!nodes_seen) r.fail("$Elements before $Nodes");
      const auto blocks = r.read<long long>("numEntityBlocks");
      r.read<long long>("numElements");
      r.read<long long>("minElementTag");
      r.read<long long>("maxElementTag");
      for (long long b = 0; b < blocks; ++b) {
        r.read<int>("entityDim");
        r.read<int>("entityTag");
        const int type = r.read<int>("elementType");
        const auto n = r.read<long long>("numElementsInBlock");
        const int per = nodes_of_type(type);
        if (per == 0)
          r.fail("element type " + std::to_string(type) +
                 " is not supported: only 3-node triangles (type 2) are read, 2-node lines (1) and points (15) "
                 "skipped");
        for (long long e = 0; e < n; ++e) {
          r.read<long long>("an element tag");
          std::array<Index, 3> t{};
          for (int k = 0; k < per; ++k) {
            const auto tag = r.read<long long>("a node tag");
            const auto it = node_index.find(tag);
            if (it == node_index.end()) r.fail("element node tag " + std::to_string(tag) + " is not in $Nodes");
            if (type == 2) t[static_cast<std::size_t>(k)] = it->second;
          }
          if (type == 2) triangles.push_back(t);
        }
      }
      r.expect_end(name);
      elements_seen = true;
    } else {
      r.skip_section(name);
    }
  }
  r.enter("");
  if (!format_seen) r.fail("expected Gmsh format 4 ASCII: no $MeshFormat section");
  if (!nodes_seen || !elements_seen) r.fail("no $Nodes or no $Elements section");
  if (triangles.empty()) r.fail("no 3-node triangle (element type 2)");
  // Planar meshes only; then the used nodes, in file order.
  Box box{points[0], points[0]};
  for (const Vec2& p : points) box.lo = box.lo.cwiseMin(p), box.hi = box.hi.cwiseMax(p);
  const double extent = std::max({box.width(), box.height(), 1e-300});
  std::vector<Index> renumber(points.size(), -1);
  for (const auto& t : triangles)
    for (Index v : t) renumber[static_cast<std::size_t>(v)] = 0;
  std::vector<Vec2> nodes;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (renumber[i] < 0) continue;
    if (!(std::abs(z[i]) <= 1e-9 * extent))
      r.fail("node " + std::to_string(i) + " has z = " + std::to_string(z[i]) + ": expected a planar mesh in z = 0");
    renumber[i] = static_cast<Index>(nodes.size());
    nodes.push_back(points[i]);
  }
  for (auto& t : triangles) {
    for (Index& v : t) v = renumber[static_cast<std::size_t>(v)];
    const Vec2 a = nodes[static_cast<std::size_t>(t[1])] - nodes[static_cast<std::size_t>(t[0])];
    const Vec2 b = nodes[static_cast<std::size_t>(t[2])] - nodes[static_cast<std::size_t>(t[0])];
    if (a.x() * b.y() - a.y() * b.x() < 0.0) std::swap(t[1], t[2]);
  }
  return TriangleMesh(std::move(nodes), std::move(triangles), path + " (\"" + file + "\")");
}

}  // namespace pum
