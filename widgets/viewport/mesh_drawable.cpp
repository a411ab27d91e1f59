#include "widgets/viewport/mesh_drawable.h"

#include "core/mesh/normals.h"

#include <QOpenGLContext>
#include <QOpenGLFunctions_3_3_Core>
#include <QOpenGLVersionFunctionsFactory>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mien::widgets {

QOpenGLFunctions_3_3_Core* gl() {
  return QOpenGLVersionFunctionsFactory::get<QOpenGLFunctions_3_3_Core>(QOpenGLContext::currentContext());
}

namespace {
// Attributes 0 (position) and 1 (normal) from the bound buffer of interleaved x y z nx ny nz floats.
void positionNormalLayout(QOpenGLFunctions_3_3_Core* f) {
  f->glEnableVertexAttribArray(0);
  f->glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  f->glEnableVertexAttribArray(1);
  // OpenGL takes the offset into the bound buffer as a pointer.
  f->glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                           reinterpret_cast<void*>(3 * sizeof(float)));  // NOLINT(performance-no-int-to-ptr)
}
}  // namespace

MeshDrawable::MeshDrawable(const MeshPart& mesh) {
  const MatrixX3d N = vertexNormals(mesh.positions, mesh.faces, Vec3(0, 1, 0));
  std::vector<float> data;
  data.reserve(static_cast<size_t>(mesh.positions.rows()) * 6);
  for (Eigen::Index i = 0; i < mesh.positions.rows(); ++i) {
    for (int k = 0; k < 3; ++k) data.push_back(static_cast<float>(mesh.positions(i, k)));
    for (int k = 0; k < 3; ++k) data.push_back(static_cast<float>(N(i, k)));
  }
  const MatrixX3i T = mesh.faces.triangulate();
  std::vector<unsigned> idx(T.data(), T.data() + T.size());
  m_triangles = static_cast<int>(T.rows());
  // Polygon edges (not triangulation diagonals) for the wireframe overlay.
  std::vector<std::pair<unsigned, unsigned>> pairs;
  pairs.reserve(static_cast<size_t>(mesh.faces.corners()));
  for (int f = 0; f < mesh.faces.size(); ++f) {
    const auto face = mesh.faces.face(f);
    for (size_t k = 0; k < face.size(); ++k) {
      const auto a = static_cast<unsigned>(face[k]), b = static_cast<unsigned>(face[(k + 1) % face.size()]);
      pairs.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  std::vector<unsigned> edges;
  edges.reserve(pairs.size() * 2);
  for (const auto& [a, b] : pairs) edges.insert(edges.end(), {a, b});
  m_edgeIndexCount = static_cast<int>(edges.size());
  m_vertexCount = static_cast<int>(mesh.positions.rows());
  const Material& mat = mesh.material;
  m_transparent = !mat.empty() && (mat.transmission > 0.0 || mat.baseColor.w() < 1.0);
  if (m_transparent) {
    m_color = QVector3D(static_cast<float>(mat.baseColor.x()), static_cast<float>(mat.baseColor.y()),
                        static_cast<float>(mat.baseColor.z()));
    m_opacity = static_cast<float>(std::clamp((1.0 - mat.transmission) * mat.baseColor.w(), 0.0, 1.0));
    m_ior = static_cast<float>(std::max(1.0, mat.ior));
  }
  if (m_vertexCount > 0) {
    const Vec3 c = 0.5 * (mesh.positions.colwise().minCoeff() + mesh.positions.colwise().maxCoeff()).transpose();
    m_centre = QVector3D(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z()));
  }

  auto* f = gl();
  m_vao.create();
  m_vao.bind();
  m_vertices.create();
  m_vertices.bind();
  m_vertices.allocate(data.data(), static_cast<int>(data.size() * sizeof(float)));
  positionNormalLayout(f);
  m_indices.create();
  m_indices.bind();
  m_indices.allocate(idx.data(), static_cast<int>(idx.size() * sizeof(unsigned)));
  m_vao.release();
  m_positionsNormals = std::move(data);

  m_edgeVao.create();
  m_edgeVao.bind();
  m_vertices.bind();
  positionNormalLayout(f);
  m_edgeIndices.create();
  m_edgeIndices.bind();
  m_edgeIndices.allocate(edges.data(), static_cast<int>(edges.size() * sizeof(unsigned)));
  m_edgeVao.release();
}

void MeshDrawable::setScalars(const std::vector<float>& values) {
  auto* f = gl();
  m_vao.bind();
  if (values.size() == static_cast<size_t>(m_vertexCount) && m_vertexCount > 0) {
    if (!m_scalars.isCreated()) m_scalars.create();
    m_scalars.bind();
    // No value (NaN) goes to the shader as a sentinel far below any ramp: drawn in the base colour.
    std::vector<float> upload(values);
    for (float& v : upload)
      if (!std::isfinite(v)) v = -1e30f;
    m_scalars.allocate(upload.data(), static_cast<int>(upload.size() * sizeof(float)));
    f->glEnableVertexAttribArray(2);
    f->glVertexAttribPointer(2, 1, GL_FLOAT, GL_FALSE, sizeof(float), nullptr);
    m_hasScalars = true;
  } else {
    f->glDisableVertexAttribArray(2);
    m_hasScalars = false;
  }
  m_vao.release();
}

void MeshDrawable::drawNormals(float length) {
  auto* f = gl();
  if (length != m_normalLength) {
    std::vector<float> lines;
    lines.reserve(static_cast<size_t>(m_vertexCount) * 12);
    for (int v = 0; v < m_vertexCount; ++v) {
      const float* pn = m_positionsNormals.data() + 6 * static_cast<ptrdiff_t>(v);
      lines.insert(lines.end(), {pn[0], pn[1], pn[2], pn[3], pn[4], pn[5]});
      lines.insert(lines.end(), {pn[0] + length * pn[3], pn[1] + length * pn[4], pn[2] + length * pn[5], pn[3], pn[4], pn[5]});
    }
    if (!m_normalVao.isCreated()) m_normalVao.create();
    m_normalVao.bind();
    if (!m_normalLines.isCreated()) m_normalLines.create();
    m_normalLines.bind();
    m_normalLines.allocate(lines.data(), static_cast<int>(lines.size() * sizeof(float)));
    positionNormalLayout(f);
    m_normalVao.release();
    m_normalLength = length;
    m_normalVertices = 2 * m_vertexCount;
  }
  m_normalVao.bind();
  f->glDrawArrays(GL_LINES, 0, m_normalVertices);
  m_normalVao.release();
}

MeshDrawable::~MeshDrawable() {
  m_vao.destroy();
  m_edgeVao.destroy();
  if (m_normalVao.isCreated()) m_normalVao.destroy();
  if (m_normalLines.isCreated()) m_normalLines.destroy();
  if (m_scalars.isCreated()) m_scalars.destroy();
  m_vertices.destroy();
  m_indices.destroy();
  m_edgeIndices.destroy();
}

void MeshDrawable::draw() {
  m_vao.bind();
  gl()->glDrawElements(GL_TRIANGLES, m_triangles * 3, GL_UNSIGNED_INT, nullptr);
  m_vao.release();
}

void MeshDrawable::drawEdges() {
  m_edgeVao.bind();
  gl()->glDrawElements(GL_LINES, m_edgeIndexCount, GL_UNSIGNED_INT, nullptr);
  m_edgeVao.release();
}

}  // namespace mien::widgets
