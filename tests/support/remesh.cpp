#include "tests/support/remesh.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/remesh.h>
#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace mien::test {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;
namespace PMP = CGAL::Polygon_mesh_processing;
}  // namespace

RemeshResult remeshIsotropic(const MatrixX3d& positions, const MatrixX3i& triangles, int vertices, int iterations) {
  Mesh mesh;
  std::vector<Mesh::Vertex_index> id(static_cast<size_t>(positions.rows()));
  for (Eigen::Index v = 0; v < positions.rows(); ++v)
    id[static_cast<size_t>(v)] = mesh.add_vertex({positions(v, 0), positions(v, 1), positions(v, 2)});
  double area = 0.0;
  for (Eigen::Index f = 0; f < triangles.rows(); ++f) {
    const Vec3 a = positions.row(triangles(f, 0)).transpose(), b = positions.row(triangles(f, 1)).transpose(),
               c = positions.row(triangles(f, 2)).transpose();
    area += 0.5 * (b - a).cross(c - a).norm();
    if (mesh.add_face(id[static_cast<size_t>(triangles(f, 0))], id[static_cast<size_t>(triangles(f, 1))],
                      id[static_cast<size_t>(triangles(f, 2))]) == Mesh::null_face())
      throw std::runtime_error("remesh: the input is not a manifold surface");
  }
  // An even triangulation of n vertices has about 2n triangles of area sqrt(3)/4 l^2.
  const double length = std::sqrt(2.0 * area / (std::sqrt(3.0) * vertices));
  PMP::isotropic_remeshing(faces(mesh), length, mesh, CGAL::parameters::number_of_iterations(iterations));
  mesh.collect_garbage();
  RemeshResult out;
  out.positions.resize(static_cast<Eigen::Index>(mesh.number_of_vertices()), 3);
  for (Mesh::Vertex_index v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    out.positions.row(static_cast<Eigen::Index>(v.idx())) << p.x(), p.y(), p.z();
  }
  out.triangles.resize(static_cast<Eigen::Index>(mesh.number_of_faces()), 3);
  Eigen::Index f = 0;
  for (Mesh::Face_index face : mesh.faces()) {
    int k = 0;
    for (Mesh::Vertex_index v : vertices_around_face(mesh.halfedge(face), mesh))
      out.triangles(f, k++) = static_cast<int>(v.idx());
    ++f;
  }
  return out;
}

}  // namespace mien::test
