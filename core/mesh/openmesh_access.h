#pragma once
/// \file
/// Core-internal access to the OpenMesh structure behind a FaceMesh, for algorithms that use
/// OpenMesh's own tools (subdivision, decimation). Never include this outside core/.

#include "core/mesh/face_mesh.h"

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>

namespace mien {

struct OpenMeshTraits : OpenMesh::DefaultTraits {
  using Point = OpenMesh::Vec3d;
  using Normal = OpenMesh::Vec3d;
  VertexAttributes(OpenMesh::Attributes::Status);
  FaceAttributes(OpenMesh::Attributes::Status);
  EdgeAttributes(OpenMesh::Attributes::Status);
  HalfedgeAttributes(OpenMesh::Attributes::PrevHalfedge | OpenMesh::Attributes::Status);
};
using PolyMesh = OpenMesh::PolyMesh_ArrayKernelT<OpenMeshTraits>;

struct FaceMesh::Impl {
  PolyMesh mesh;
};

struct OpenMeshAccess {
  static PolyMesh& mesh(FaceMesh& m) { return m.m_impl->mesh; }
  static const PolyMesh& mesh(const FaceMesh& m) { return m.m_impl->mesh; }
};

}  // namespace mien
