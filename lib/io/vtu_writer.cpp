#include "io/vtu_writer.hpp"

#include <sstream>

#include "core/errors.hpp"
#include "core/parallel.hpp"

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

}  // namespace

std::string solution_vtu(const ApproximationSpace& space, const Eigen::MatrixXd& c, std::span<const std::string> suffixes,
                         const Domain& domain, std::span<const AnalyticFieldParams> exact, Index nx, Index ny,
                         const ElasticMaterial* material) {
  if (nx < 2 || ny < 2) throw InputError("output.resolution", "expected at least [2, 2]");
  const std::size_t parts = static_cast<std::size_t>(c.cols());
  if (material && parts != 2) throw InputError("output", "the elastic fields need the two displacement parts");
  if (suffixes.size() != parts) throw InputError("output", "one field name suffix per solution part expected");
  const bool has_exact = !exact.empty();
  const Box box = domain.bounding_box();
  const auto point = [&](Index i, Index j) {
    return Vec2(box.lo.x() + box.width() * double(i) / double(nx - 1), box.lo.y() + box.height() * double(j) / double(ny - 1));
  };
  constexpr Index rows_per_chunk = 4;
  std::vector<RowSamples> chunks(static_cast<std::size_t>(chunk_count(ny, rows_per_chunk)));
  for_each_chunk(ny, rows_per_chunk, [&](Index chunk, ChunkRange rows) {
    RowSamples& r = chunks[static_cast<std::size_t>(chunk)];
    r.parts.resize(parts);
    thread_local ShapeEvaluation shapes;
    for (Index j = rows.begin; j < rows.end; ++j)
      for (Index i = 0; i < nx; ++i) {
        const Vec2 x = point(i, j);
        if (!domain.contains(x)) continue;
        r.xyz.insert(r.xyz.end(), {x.x(), x.y(), 0.0});
        bool ok = true;
        try {
          space.evaluate(x, Derivatives::gradients, shapes);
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
            const FieldValue f = evaluate(exact[p], x);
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
      }
  });
  // Merge in row order; number the points in the domain.
  std::vector<double> xyz, valid;
  std::vector<PartSamples> all(parts);
  RowSamples elastic;
  for (const RowSamples& r : chunks) {
    xyz.insert(xyz.end(), r.xyz.begin(), r.xyz.end());
    for (auto [from, to] : {std::pair{&r.displacement, &elastic.displacement}, std::pair{&r.sxx, &elastic.sxx},
                            std::pair{&r.syy, &elastic.syy}, std::pair{&r.sxy, &elastic.sxy},
                            std::pair{&r.von_mises, &elastic.von_mises}})
      to->insert(to->end(), from->begin(), from->end());
    valid.insert(valid.end(), r.valid.begin(), r.valid.end());
    for (std::size_t p = 0; p < parts; ++p) {
      const PartSamples& from = r.parts[p];
      PartSamples& to = all[p];
      to.uh.insert(to.uh.end(), from.uh.begin(), from.uh.end());
      to.guh.insert(to.guh.end(), from.guh.begin(), from.guh.end());
      to.ue.insert(to.ue.end(), from.ue.begin(), from.ue.end());
      to.gue.insert(to.gue.end(), from.gue.begin(), from.gue.end());
      to.err.insert(to.err.end(), from.err.begin(), from.err.end());
    }
  }
  std::vector<Index> id(static_cast<std::size_t>(nx * ny), -1);
  Index next = 0;
  for (Index j = 0; j < ny; ++j)
    for (Index i = 0; i < nx; ++i)
      if (domain.contains(point(i, j))) id[static_cast<std::size_t>(j * nx + i)] = next++;
  std::vector<Index> quads;
  for (Index j = 0; j + 1 < ny; ++j)
    for (Index i = 0; i + 1 < nx; ++i) {
      const Index v[4] = {id[static_cast<std::size_t>(j * nx + i)], id[static_cast<std::size_t>(j * nx + i + 1)],
                          id[static_cast<std::size_t>((j + 1) * nx + i + 1)], id[static_cast<std::size_t>((j + 1) * nx + i)]};
      if (v[0] >= 0 && v[1] >= 0 && v[2] >= 0 && v[3] >= 0) quads.insert(quads.end(), v, v + 4);
    }
  std::ostringstream s;
  s.precision(12);
  const std::size_t points = xyz.size() / 3, cells = quads.size() / 4;
  s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
    << "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << points << "\" NumberOfCells=\"" << cells << "\">\n"
    << "      <PointData Scalars=\"u_h" << suffixes[0] << "\">\n";
  for (std::size_t p = 0; p < parts; ++p) {
    const std::string& x = suffixes[p];
    data_array(s, "u_h" + x, 1, all[p].uh);
    data_array(s, "grad_u_h" + x, 3, all[p].guh);
    if (has_exact) {
      data_array(s, "u_exact" + x, 1, all[p].ue);
      data_array(s, "grad_u_exact" + x, 3, all[p].gue);
      data_array(s, "error" + x, 1, all[p].err);
    }
  }
  if (material) {
    data_array(s, "displacement", 3, elastic.displacement);
    data_array(s, "sigma_xx", 1, elastic.sxx);
    data_array(s, "sigma_yy", 1, elastic.syy);
    data_array(s, "sigma_xy", 1, elastic.sxy);
    data_array(s, "von_mises", 1, elastic.von_mises);
  }
  data_array(s, "valid", 1, valid);
  s << "      </PointData>\n      <Points>\n";
  data_array(s, "coordinates", 3, xyz);
  s << "      </Points>\n      <Cells>\n        <DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
  for (Index v : quads) s << v << ' ';
  s << "\n        </DataArray>\n        <DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
  for (std::size_t k = 1; k <= cells; ++k) s << 4 * k << ' ';
  s << "\n        </DataArray>\n        <DataArray type=\"UInt8\" Name=\"types\" format=\"ascii\">\n";
  for (std::size_t k = 0; k < cells; ++k) s << "9 ";
  s << "\n        </DataArray>\n      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
  return s.str();
}

}  // namespace pum
