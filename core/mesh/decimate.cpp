#include "core/mesh/decimate.h"

#include "core/base/errors.h"

#include <OpenMesh/Core/Mesh/TriMesh_ArrayKernelT.hh>
#include <OpenMesh/Tools/Decimater/DecimaterT.hh>
#include <OpenMesh/Tools/Decimater/ModQuadricT.hh>

namespace mien {

namespace {
struct TriTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status | OpenMesh::Attributes::Normal);
  EdgeAttributes(OpenMesh::Attributes::Status);
};
using TriMesh = OpenMesh::TriMesh_ArrayKernelT<TriTraits>;
}  // namespace

DecimateResult decimate(const MatrixX3d& V, const PolygonList& F, const DecimateOptions& options, Progress* progress) {
  if (options.targetVertices <= 0 || options.targetVertices > V.rows())
    throw InvalidInput("decimate: the target vertex count must be between 1 and " + std::to_string(V.rows()));
  checkpoint(progress, 0.0, "decimating");
  TriMesh mesh;
  OpenMesh::VPropHandleT<int> source;
  mesh.add_property(source);
  std::vector<TriMesh::VertexHandle> handles;
  handles.reserve(static_cast<size_t>(V.rows()));
  for (Eigen::Index i = 0; i < V.rows(); ++i) {
    handles.push_back(mesh.add_vertex(TriMesh::Point(V(i, 0), V(i, 1), V(i, 2))));
    mesh.property(source, handles.back()) = static_cast<int>(i);
  }
  const MatrixX3i T = F.triangulate();
  int refused = 0;
  for (Eigen::Index t = 0; t < T.rows(); ++t) {
    const auto f = mesh.add_face(handles[static_cast<size_t>(T(t, 0))], handles[static_cast<size_t>(T(t, 1))],
                                 handles[static_cast<size_t>(T(t, 2))]);
    refused += !f.is_valid();
  }
  if (refused > 0)
    throw InvalidInput("decimate: " + std::to_string(refused) + " triangles are not manifold (clean the mesh first)");
  // Isolated vertices cannot be collapsed away: remove them first.
  for (auto v : mesh.vertices())
    if (mesh.is_isolated(v)) mesh.delete_vertex(v, false);
  mesh.garbage_collection();
  mesh.update_face_normals();
  OpenMesh::Decimater::DecimaterT<TriMesh> decimater(mesh);
  OpenMesh::Decimater::ModQuadricT<TriMesh>::Handle quadric;
  decimater.add(quadric);
  decimater.module(quadric).unset_max_err();
  if (!decimater.initialize()) throw InvalidInput("decimate: the decimater could not start on this mesh");
  decimater.decimate_to(static_cast<size_t>(options.targetVertices));
  mesh.garbage_collection();
  checkpoint(progress, 0.9, "decimating");
  DecimateResult r;
  r.positions.resize(static_cast<Eigen::Index>(mesh.n_vertices()), 3);
  r.sourceVertex.resize(mesh.n_vertices());
  for (auto v : mesh.vertices()) {
    const auto& p = mesh.point(v);
    r.positions.row(v.idx()) << p[0], p[1], p[2];
    r.sourceVertex[static_cast<size_t>(v.idx())] = mesh.property(source, v);
  }
  r.triangles.resize(static_cast<Eigen::Index>(mesh.n_faces()), 3);
  for (auto f : mesh.faces()) {
    int k = 0;
    for (auto v : mesh.fv_range(f)) r.triangles(f.idx(), k++) = v.idx();
  }
  checkpoint(progress, 1.0, "decimated");
  return r;
}

}  // namespace mien
