#include "core/mesh/face_mesh.h"

#include "core/base/errors.h"
#include "core/mesh/normals.h"
#include "core/mesh/openmesh_access.h"

#include <numeric>
#include <string>

namespace mien {

namespace {
// OpenMesh prints "PolyMeshT::add_face: complex edge" to std::cerr for every face it refuses. The
// refusal is reported in our cleanup report instead, so its log is muted while building.
class MuteOpenMeshLog {
 public:
  MuteOpenMeshLog() : m_saved(omerr().is_enabled()) { omerr().disable(); }
  ~MuteOpenMeshLog() {
    if (m_saved) omerr().enable();
  }
  MuteOpenMeshLog(const MuteOpenMeshLog&) = delete;
  MuteOpenMeshLog& operator=(const MuteOpenMeshLog&) = delete;

 private:
  bool m_saved;
};

}  // namespace

FaceMesh::FaceMesh() : m_impl(std::make_unique<Impl>()) {}
FaceMesh::~FaceMesh() = default;
FaceMesh::FaceMesh(const FaceMesh& other)
    : m_impl(std::make_unique<Impl>(*other.m_impl)), m_rejected(other.m_rejected), m_rejectedFaces(other.m_rejectedFaces) {}
FaceMesh& FaceMesh::operator=(const FaceMesh& other) {
  if (this != &other) {
    *m_impl = *other.m_impl;
    m_rejected = other.m_rejected;
    m_rejectedFaces = other.m_rejectedFaces;
  }
  return *this;
}
FaceMesh::FaceMesh(FaceMesh&&) noexcept = default;
FaceMesh& FaceMesh::operator=(FaceMesh&&) noexcept = default;

FaceMesh::FaceMesh(const MatrixX3d& V, const PolygonList& F) : m_impl(std::make_unique<Impl>()) {
  const int nv = static_cast<int>(V.rows());
  for (int f = 0; f < F.size(); ++f) {
    if (F.faceSize(f) < 3) throw InvalidInput("mesh: face " + std::to_string(f) + " has fewer than 3 corners");
    for (int v : F.face(f))
      if (v < 0 || v >= nv)
        throw InvalidInput("mesh: face " + std::to_string(f) + " refers to vertex " + std::to_string(v) + " of " +
                           std::to_string(nv));
  }
  PolyMesh& mesh = m_impl->mesh;
  mesh.reserve(static_cast<size_t>(nv), static_cast<size_t>(F.corners()), static_cast<size_t>(F.size()));
  std::vector<PolyMesh::VertexHandle> handles(static_cast<size_t>(nv));
  for (int i = 0; i < nv; ++i) handles[static_cast<size_t>(i)] = mesh.add_vertex(PolyMesh::Point(V(i, 0), V(i, 1), V(i, 2)));
  MuteOpenMeshLog mute;
  std::vector<PolyMesh::VertexHandle> corners;
  for (int f = 0; f < F.size(); ++f) {
    corners.clear();
    for (int v : F.face(f)) corners.push_back(handles[static_cast<size_t>(v)]);
    if (!mesh.add_face(corners).is_valid()) {
      m_rejected.push_back(f);
      m_rejectedFaces.add(F.face(f));
    }
  }
}

int FaceMesh::vertexCount() const { return static_cast<int>(m_impl->mesh.n_vertices()); }
int FaceMesh::faceCount() const { return static_cast<int>(m_impl->mesh.n_faces()); }
int FaceMesh::edgeCount() const { return static_cast<int>(m_impl->mesh.n_edges()); }

MatrixX3d FaceMesh::positions() const {
  const PolyMesh& mesh = m_impl->mesh;
  MatrixX3d V(vertexCount(), 3);
  for (auto vh : mesh.vertices()) {
    const auto& p = mesh.point(vh);
    V.row(vh.idx()) << p[0], p[1], p[2];
  }
  return V;
}

void FaceMesh::setPositions(const MatrixX3d& V) {
  if (V.rows() != vertexCount())
    throw InvalidInput("mesh: setPositions got " + std::to_string(V.rows()) + " rows for " + std::to_string(vertexCount()) +
                       " vertices");
  PolyMesh& mesh = m_impl->mesh;
  for (auto vh : mesh.vertices()) mesh.set_point(vh, PolyMesh::Point(V(vh.idx(), 0), V(vh.idx(), 1), V(vh.idx(), 2)));
}

Vec3 FaceMesh::position(int v) const {
  const auto& p = m_impl->mesh.point(PolyMesh::VertexHandle(v));
  return {p[0], p[1], p[2]};
}

PolygonList FaceMesh::polygons() const {
  const PolyMesh& mesh = m_impl->mesh;
  PolygonList out;
  out.reserve(faceCount() + m_rejectedFaces.size(), static_cast<int>(mesh.n_halfedges() / 2) + m_rejectedFaces.corners());
  std::vector<int> corners;
  for (auto fh : mesh.faces()) {
    corners.clear();
    for (auto vh : mesh.fv_range(fh)) corners.push_back(vh.idx());
    out.add(corners);
  }
  for (int f = 0; f < m_rejectedFaces.size(); ++f) out.add(m_rejectedFaces.face(f));
  return out;
}

MatrixX3i FaceMesh::triangles(std::vector<int>* triToFace) const { return polygons().triangulate(triToFace); }

MatrixX3d FaceMesh::vertexNormals() const { return mien::vertexNormals(positions(), polygons()); }

Box3 FaceMesh::bounds() const {
  Box3 b;
  for (auto vh : m_impl->mesh.vertices()) {
    const auto& p = m_impl->mesh.point(vh);
    b.extend(Vec3(p[0], p[1], p[2]));
  }
  return b;
}

double FaceMesh::meanEdgeLength() const {
  const PolyMesh& mesh = m_impl->mesh;
  if (mesh.n_edges() == 0) return 0.0;
  double sum = 0.0;
  for (auto eh : mesh.edges()) sum += mesh.calc_edge_length(eh);
  return sum / static_cast<double>(mesh.n_edges());
}

std::vector<int> FaceMesh::connectedComponents(int* count) const {
  return mien::connectedComponents(polygons(), vertexCount(), count);
}

std::vector<std::vector<int>> FaceMesh::boundaryLoops() const {
  const PolyMesh& mesh = m_impl->mesh;
  std::vector<char> seen(mesh.n_halfedges(), 0);
  std::vector<std::vector<int>> loops;
  for (auto heh : mesh.halfedges()) {
    if (!mesh.is_boundary(heh) || seen[static_cast<size_t>(heh.idx())]) continue;
    std::vector<int> loop;
    auto h = heh;
    do {
      seen[static_cast<size_t>(h.idx())] = 1;
      loop.push_back(mesh.from_vertex_handle(h).idx());
      h = mesh.next_halfedge_handle(h);
    } while (h != heh && !seen[static_cast<size_t>(h.idx())]);
    loops.push_back(std::move(loop));
  }
  return loops;
}

std::vector<int> FaceMesh::oneRing(int v) const {
  if (v < 0 || v >= vertexCount()) throw InvalidInput("mesh: oneRing of vertex " + std::to_string(v) + " out of range");
  const PolyMesh& mesh = m_impl->mesh;
  std::vector<int> ring;
  // OpenMesh's vertex circulators start at the vertex's outgoing halfedge, which for a boundary
  // vertex is the boundary one: so the ring of a boundary vertex starts at the boundary.
  for (auto vh : mesh.vv_ccw_range(PolyMesh::VertexHandle(v))) ring.push_back(vh.idx());
  return ring;
}

bool FaceMesh::isBoundaryVertex(int v) const { return m_impl->mesh.is_boundary(PolyMesh::VertexHandle(v)); }

}  // namespace mien
