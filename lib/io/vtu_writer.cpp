#include "io/vtu_writer.hpp"

#include <sstream>

#include "core/errors.hpp"

namespace pum {

namespace {
void data_array(std::ostringstream& s, const char* name, int components, const std::vector<double>& v) {
  s << "        <DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"" << components
    << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < v.size(); ++i) s << v[i] << ((i + 1) % 9 == 0 ? "\n" : " ");
  s << "\n        </DataArray>\n";
}
}  // namespace

std::string solution_vtu(const ApproximationSpace& space, const Eigen::VectorXd& c, const Domain& domain,
                         const AnalyticFieldParams* exact, Index nx, Index ny) {
  if (nx < 2 || ny < 2) throw InputError("output.resolution", "expected at least [2, 2]");
  const Box box = domain.bounding_box();
  std::vector<Index> id(static_cast<std::size_t>(nx * ny), -1);
  std::vector<double> xyz, uh, guh, ue, gue, err, valid;
  ShapeEvaluation shapes;
  for (Index j = 0; j < ny; ++j)
    for (Index i = 0; i < nx; ++i) {
      const Vec2 x(box.lo.x() + box.width() * double(i) / double(nx - 1),
                   box.lo.y() + box.height() * double(j) / double(ny - 1));
      if (!domain.contains(x)) continue;
      id[static_cast<std::size_t>(j * nx + i)] = static_cast<Index>(xyz.size() / 3);
      xyz.insert(xyz.end(), {x.x(), x.y(), 0.0});
      double u = 0.0;
      Vec2 g = Vec2::Zero();
      bool ok = true;
      try {
        space.evaluate(x, Derivatives::gradients, shapes);
        u = space.value(c, shapes);
        g = space.gradient(c, shapes);
      } catch (const NumericalError&) {
        ok = false;
      }
      uh.push_back(u);
      guh.insert(guh.end(), {g.x(), g.y(), 0.0});
      valid.push_back(ok ? 1.0 : 0.0);
      if (exact) {
        const FieldValue f = evaluate(*exact, x);
        ue.push_back(f.value);
        gue.insert(gue.end(), {f.gradient.x(), f.gradient.y(), 0.0});
        err.push_back(ok ? f.value - u : 0.0);
      }
    }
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
    << "      <PointData Scalars=\"u_h\">\n";
  data_array(s, "u_h", 1, uh);
  data_array(s, "grad_u_h", 3, guh);
  data_array(s, "valid", 1, valid);
  if (exact) {
    data_array(s, "u_exact", 1, ue);
    data_array(s, "grad_u_exact", 3, gue);
    data_array(s, "error", 1, err);
  }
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
