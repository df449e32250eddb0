#include "io/vtu_writer.hpp"

#include <cmath>
#include <limits>
#include <sstream>

#include "core/errors.hpp"
#include "core/parallel.hpp"
#include "geometry/polygon.hpp"

namespace pum {

namespace {

void data_array(std::ostringstream& s, const std::string& name, int components, const std::vector<double>& v) {
  s << "        <DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"" << components
    << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < v.size(); ++i) s << v[i] << ((i + 1) % 9 == 0 ? "\n" : " ");
  s << "\n        </DataArray>\n";
}

/// The samples of one part (u_h, ∇u_h, and the exact field with the error when given).
struct PartSamples {
  std::vector<double> uh, guh, ue, gue, err;
};

/// The samples of a chunk of grid rows.
struct RowSamples {
  std::vector<double> xyz, valid;
  std::vector<PartSamples> parts;
  std::vector<double> displacement, sxx, syy, sxy, von_mises;  ///< elasticity only
};

/// Appends `from`'s samples to `to` (rows merged in order, then the crack faces' points).
void append(const RowSamples& from, RowSamples& to) {
  const auto add = [](std::vector<double>& a, const std::vector<double>& b) { a.insert(a.end(), b.begin(), b.end()); };
  add(to.xyz, from.xyz);
  add(to.valid, from.valid);
  for (std::size_t p = 0; p < from.parts.size(); ++p) {
    add(to.parts[p].uh, from.parts[p].uh);
    add(to.parts[p].guh, from.parts[p].guh);
    add(to.parts[p].ue, from.parts[p].ue);
    add(to.parts[p].gue, from.parts[p].gue);
    add(to.parts[p].err, from.parts[p].err);
  }
  add(to.displacement, from.displacement);
  add(to.sxx, from.sxx);
  add(to.syy, from.syy);
  add(to.sxy, from.sxy);
  add(to.von_mises, from.von_mises);
}

/// The line of the crack segment nearest `centre` among those meeting the closed box, as a point
/// and a unit normal; false when no crack meets the box.
bool crack_line_in(std::span<const Crack> cracks, const Box& box, Vec2& origin, Vec2& normal) {
  const Vec2 corners[4] = {box.lo, Vec2(box.hi.x(), box.lo.y()), box.hi, Vec2(box.lo.x(), box.hi.y())};
  const Vec2 centre = 0.5 * (box.lo + box.hi);
  double best = std::numeric_limits<double>::infinity();
  for (const Crack& crack : cracks)
    for (std::size_t k = 0; k + 1 < crack.points().size(); ++k) {
      const Vec2& a = crack.points()[k];
      const Vec2& b = crack.points()[k + 1];
      bool meets = box.contains(a) || box.contains(b);
      for (int e = 0; e < 4 && !meets; ++e) meets = segments_intersect(a, b, corners[e], corners[(e + 1) % 4]);
      if (!meets) continue;
      const double d = project_to_segment(centre, a, b).distance;
      if (d >= best) continue;
      best = d;
      origin = a;
      const Vec2 t = (b - a).normalized();
      normal = Vec2(-t.y(), t.x());
    }
  return std::isfinite(best);
}

/// The part of the convex polygon `ring` where side·(x − origin)·normal ≥ 0 (Sutherland–Hodgman).
std::vector<Vec2> clip(const std::vector<Vec2>& ring, const Vec2& origin, const Vec2& normal, double side) {
  std::vector<Vec2> out;
  for (std::size_t k = 0; k < ring.size(); ++k) {
    const Vec2& p = ring[k];
    const Vec2& q = ring[(k + 1) % ring.size()];
    const double fp = side * (p - origin).dot(normal), fq = side * (q - origin).dot(normal);
    if (fp >= 0.0) out.push_back(p);
    if ((fp > 0.0 && fq < 0.0) || (fp < 0.0 && fq > 0.0)) out.push_back(p + fp / (fp - fq) * (q - p));
  }
  return out;
}

}  // namespace

std::string solution_vtu(const ApproximationSpace& space, const Eigen::MatrixXd& c, std::span<const std::string> suffixes,
                         const Domain& domain, std::span<const AnalyticFieldParams> exact, Index nx, Index ny,
                         const ElasticMaterial* material, std::span<const Crack> cracks) {
  if (nx < 2 || ny < 2) throw InputError("output.resolution", "expected at least [2, 2]");
  const std::size_t parts = static_cast<std::size_t>(c.cols());
  if (material && parts != 2) throw InputError("output", "the elastic fields need the two displacement parts");
  if (suffixes.size() != parts) throw InputError("output", "one field name suffix per solution part expected");
  const bool has_exact = !exact.empty();
  const Box box = domain.bounding_box();
  const auto point = [&](Index i, Index j) {
    return Vec2(box.lo.x() + box.width() * double(i) / double(nx - 1), box.lo.y() + box.height() * double(j) / double(ny - 1));
  };
  // One point: placed at `x`, evaluated at `at` (x moved off a crack onto the face it stands for).
  const auto sample = [&](const Vec2& x, const Vec2& at, RowSamples& r) {
    thread_local ShapeEvaluation shapes;
    r.xyz.insert(r.xyz.end(), {x.x(), x.y(), 0.0});
    bool ok = true;
    try {
      space.evaluate(at, Derivatives::gradients, shapes);
    } catch (const NumericalError&) {
      ok = false;
    }
    r.valid.push_back(ok ? 1.0 : 0.0);
    Vec2 displacement = Vec2::Zero(), gradient[2] = {Vec2::Zero(), Vec2::Zero()};
    for (std::size_t p = 0; p < parts; ++p) {
      PartSamples& s = r.parts[p];
      const Eigen::VectorXd column = c.col(static_cast<Index>(p));
      const double u = ok ? space.value(column, shapes) : 0.0;
      const Vec2 g = ok ? space.gradient(column, shapes) : Vec2::Zero();
      s.uh.push_back(u);
      s.guh.insert(s.guh.end(), {g.x(), g.y(), 0.0});
      if (material) displacement[static_cast<Index>(p)] = u, gradient[p] = g;
      if (has_exact) {
        const FieldValue f = evaluate(exact[p], at);
        s.ue.push_back(f.value);
        s.gue.insert(s.gue.end(), {f.gradient.x(), f.gradient.y(), 0.0});
        s.err.push_back(ok ? f.value - u : 0.0);
      }
    }
    if (material) {
      const Voigt sigma = material->stress(strain(gradient[0], gradient[1]));
      r.displacement.insert(r.displacement.end(), {displacement.x(), displacement.y(), 0.0});
      r.sxx.push_back(sigma[0]);
      r.syy.push_back(sigma[1]);
      r.sxy.push_back(sigma[2]);
      r.von_mises.push_back(material->von_mises(sigma));
    }
  };
  constexpr Index rows_per_chunk = 4;
  std::vector<RowSamples> chunks(static_cast<std::size_t>(chunk_count(ny, rows_per_chunk)));
  for_each_chunk(ny, rows_per_chunk, [&](Index chunk, ChunkRange rows) {
    RowSamples& r = chunks[static_cast<std::size_t>(chunk)];
    r.parts.resize(parts);
    for (Index j = rows.begin; j < rows.end; ++j)
      for (Index i = 0; i < nx; ++i) {
        const Vec2 x = point(i, j);
        if (domain.contains(x)) sample(x, x, r);
      }
  });
  // Merge in row order; number the points in the domain.
  RowSamples all;
  all.parts.resize(parts);
  for (const RowSamples& r : chunks) append(r, all);
  std::vector<Index> id(static_cast<std::size_t>(nx * ny), -1);
  Index next = 0;
  for (Index j = 0; j < ny; ++j)
    for (Index i = 0; i < nx; ++i)
      if (domain.contains(point(i, j))) id[static_cast<std::size_t>(j * nx + i)] = next++;
  std::vector<Index> connectivity, offsets;
  std::vector<int> types;
  RowSamples faces;  // the points of the halves of the quads a crack cuts, sampled after the grid
  faces.parts.resize(parts);
  const double cell = std::max(box.width() / double(nx - 1), box.height() / double(ny - 1));
  for (Index j = 0; j + 1 < ny; ++j)
    for (Index i = 0; i + 1 < nx; ++i) {
      const Index v[4] = {id[static_cast<std::size_t>(j * nx + i)], id[static_cast<std::size_t>(j * nx + i + 1)],
                          id[static_cast<std::size_t>((j + 1) * nx + i + 1)], id[static_cast<std::size_t>((j + 1) * nx + i)]};
      if (v[0] < 0 || v[1] < 0 || v[2] < 0 || v[3] < 0) continue;
      Vec2 origin = Vec2::Zero(), normal = Vec2::Zero();  // set by crack_line_in when it returns true
      if (!crack_line_in(cracks, Box{point(i, j), point(i + 1, j + 1)}, origin, normal)) {
        connectivity.insert(connectivity.end(), v, v + 4);
        offsets.push_back(static_cast<Index>(connectivity.size()));
        types.push_back(9);  // VTK_QUAD
        continue;
      }
      const std::vector<Vec2> quad{point(i, j), point(i + 1, j), point(i + 1, j + 1), point(i, j + 1)};
      for (const double side : {1.0, -1.0}) {
        const std::vector<Vec2> half = clip(quad, origin, normal, side);
        double twice_area = 0.0;
        for (std::size_t k = 0; k < half.size(); ++k) {
          const Vec2& a = half[k];
          const Vec2& b = half[(k + 1) % half.size()];
          twice_area += a.x() * b.y() - a.y() * b.x();
        }
        if (half.size() < 3 || std::abs(twice_area) < 1e-12 * cell * cell) continue;  // the line along an edge
        for (const Vec2& x : half) {
          // On the line (the cut points, or a grid point the crack passes through): evaluate a hair
          // off it on this half's side, where the enriched functions take this face's values.
          const double off = side * (x - origin).dot(normal);
          const Vec2 at = off < 1e-9 * cell ? Vec2(x + side * 1e-9 * cell * normal) : x;
          connectivity.push_back(next + static_cast<Index>(faces.valid.size()));
          sample(x, at, faces);
        }
        offsets.push_back(static_cast<Index>(connectivity.size()));
        types.push_back(7);  // VTK_POLYGON
      }
    }
  append(faces, all);
  std::ostringstream s;
  s.precision(12);
  const std::size_t points = all.xyz.size() / 3, cells = types.size();
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << points << "\" NumberOfCells=\"" << cells << "\">\n"
    << "      <PointData Scalars=\"u_h" << suffixes[0] << "\">\n";
  for (std::size_t p = 0; p < parts; ++p) {
    const std::string& x = suffixes[p];
    data_array(s, "u_h" + x, 1, all.parts[p].uh);
    data_array(s, "grad_u_h" + x, 3, all.parts[p].guh);
    if (has_exact) {
      data_array(s, "u_exact" + x, 1, all.parts[p].ue);
      data_array(s, "grad_u_exact" + x, 3, all.parts[p].gue);
      data_array(s, "error" + x, 1, all.parts[p].err);
    }
  }
  if (material) {
    data_array(s, "displacement", 3, all.displacement);
    data_array(s, "sigma_xx", 1, all.sxx);
    data_array(s, "sigma_yy", 1, all.syy);
    data_array(s, "sigma_xy", 1, all.sxy);
    data_array(s, "von_mises", 1, all.von_mises);
  }
  data_array(s, "valid", 1, all.valid);
  s << "      </PointData>\n      <Points>\n";
  data_array(s, "coordinates", 3, all.xyz);
  s << "      </Points>\n      <Cells>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (Index v : connectivity) s << v << ' ';
  s << "\n        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (Index o : offsets) s << o << ' ';
  s << "\n        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (int t : types) s << t << ' ';
  s << "\n        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return s.str();
}

}  // namespace pum
