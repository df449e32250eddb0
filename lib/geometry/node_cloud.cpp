#include "geometry/node_cloud.hpp"

#include <boost/geometry.hpp>
#include <boost/geometry/index/rtree.hpp>
#include <fstream>
#include <random>
#include <sstream>

#include "core/errors.hpp"

namespace pum {

namespace bg = boost::geometry;
namespace bgi = boost::geometry::index;
using BPoint = bg::model::point<double, 2, bg::cs::cartesian>;

NodeCloud regular_grid(const Box& box, Index nx, Index ny) {
  if (nx < 2 || ny < 2) throw InputError("nodes", "a grid needs at least 2 nodes per direction");
  NodeCloud cloud;
  cloud.points.reserve(static_cast<std::size_t>(nx * ny));
  for (Index j = 0; j < ny; ++j)
    for (Index i = 0; i < nx; ++i)
      cloud.points.emplace_back(box.lo.x() + box.width() * double(i) / double(nx - 1),
                                box.lo.y() + box.height() * double(j) / double(ny - 1));
  return cloud;
}

NodeCloud perturbed_grid(const Box& box, Index nx, Index ny, double fraction, unsigned seed) {
  if (!(fraction >= 0.0 && fraction < 0.5))
    throw InputError("nodes.perturbation", "expected a fraction of the spacing in [0, 0.5)");
  NodeCloud cloud = regular_grid(box, nx, ny);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const double hx = box.width() / double(nx - 1), hy = box.height() / double(ny - 1);
  for (Index j = 0; j < ny; ++j)
    for (Index i = 0; i < nx; ++i) {
      Vec2& p = cloud.points[static_cast<std::size_t>(j * nx + i)];
      const double dx = unit(rng) * fraction * hx, dy = unit(rng) * fraction * hy;
      if (i > 0 && i < nx - 1) p.x() += dx;
      if (j > 0 && j < ny - 1) p.y() += dy;
    }
  return cloud;
}

namespace {
double radical_inverse(Index n, Index base) {
  double inv = 1.0 / double(base), f = inv, r = 0.0;
  while (n > 0) {
    r += f * double(n % base);
    n /= base;
    f *= inv;
  }
  return r;
}
}  // namespace

NodeCloud halton_points(const Box& box, Index count, Index boundary_per_edge, Index skip) {
  NodeCloud cloud;
  for (Index k = 0; k < count; ++k)
    cloud.points.emplace_back(box.lo.x() + box.width() * radical_inverse(k + skip + 1, 2),
                              box.lo.y() + box.height() * radical_inverse(k + skip + 1, 3));
  const Index m = boundary_per_edge;
  for (Index k = 0; k < m; ++k) {  // counter-clockwise, each edge without its end corner
    const double t = double(k) / double(m);
    cloud.points.emplace_back(box.lo.x() + t * box.width(), box.lo.y());
    cloud.points.emplace_back(box.hi.x(), box.lo.y() + t * box.height());
    cloud.points.emplace_back(box.hi.x() - t * box.width(), box.hi.y());
    cloud.points.emplace_back(box.lo.x(), box.hi.y() - t * box.height());
  }
  return cloud;
}

NodeCloud read_nodes_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot open the node file");
  NodeCloud cloud;
  std::string line;
  Index line_number = 0;
  while (std::getline(in, line)) {
    ++line_number;
    if (auto hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    for (char& c : line)
      if (c == ',' || c == ';') c = ' ';
    std::istringstream fields(line);
    double x = 0.0, y = 0.0;
    if (!(fields >> x >> y)) {
      if (cloud.points.empty() && line_number == 1) continue;  // header
      throw InputError(path + ":" + std::to_string(line_number), "expected two numbers \"x,y\"");
    }
    cloud.points.emplace_back(x, y);
  }
  if (cloud.points.empty()) throw InputError(path, "the node file holds no nodes");
  return cloud;
}

std::vector<double> nth_neighbour_distance(const NodeCloud& nodes, Index m) {
  if (m < 1 || m >= nodes.size())
    throw InputError("dilatation.neighbour", "expected 1 <= m < number of nodes");
  bgi::rtree<std::pair<BPoint, Index>, bgi::rstar<16>> tree;
  std::vector<std::pair<BPoint, Index>> values;
  for (Index i = 0; i < nodes.size(); ++i)
    values.emplace_back(BPoint(nodes.points[i].x(), nodes.points[i].y()), i);
  tree = decltype(tree)(values.begin(), values.end());
  std::vector<double> distance(static_cast<std::size_t>(nodes.size()));
  std::vector<std::pair<BPoint, Index>> found;
  for (Index i = 0; i < nodes.size(); ++i) {
    found.clear();
    tree.query(bgi::nearest(values[i].first, static_cast<unsigned>(m + 1)), std::back_inserter(found));
    double d = 0.0;
    for (const auto& f : found) d = std::max(d, (nodes.points[f.second] - nodes.points[i]).norm());
    distance[i] = d;
  }
  return distance;
}

}  // namespace pum
