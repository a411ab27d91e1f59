#pragma once
/// \file
/// GPU buffers of one mesh: positions, normals and triangle indices. Created and freed while
/// the viewport's GL context is current.

#include "core/mesh/scene.h"

#include <QOpenGLBuffer>
#include <QOpenGLVertexArrayObject>
#include <QVector3D>

class QOpenGLFunctions_3_3_Core;

namespace mien::widgets {

/// The OpenGL 3.3 core functions of the current context (the viewports draw with them).
QOpenGLFunctions_3_3_Core* gl();

class MeshDrawable {
 public:
  /// Uploads the mesh (fan-triangulated, smooth normals). Needs a current context.
  explicit MeshDrawable(const MeshPart& mesh);
  ~MeshDrawable();
  MeshDrawable(const MeshDrawable&) = delete;
  MeshDrawable& operator=(const MeshDrawable&) = delete;

  void draw();
  void drawEdges();
  /// Normals as line segments of the given length (built on first use).
  void drawNormals(float length);
  /// Per-vertex scalars at attribute 2 (#V values); an empty list removes them.
  void setScalars(const std::vector<float>& values);
  [[nodiscard]] bool hasScalars() const { return m_hasScalars; }
  [[nodiscard]] int triangleCount() const { return m_triangles; }
  [[nodiscard]] QVector3D color() const { return m_color; }
  void setColor(const QVector3D& c) { m_color = c; }
  /// The part's material lets light through (transmission > 0 or alpha < 1): drawn as water, after the
  /// opaque parts, far to near.
  [[nodiscard]] bool transparent() const { return m_transparent; }
  /// 1 − transmission, times the base colour's alpha.
  [[nodiscard]] float opacity() const { return m_opacity; }
  [[nodiscard]] float ior() const { return m_ior; }
  /// The centre of the part's bounds (world), for sorting transparent parts.
  [[nodiscard]] QVector3D centre() const { return m_centre; }

 private:
  QOpenGLVertexArrayObject m_vao;
  QOpenGLBuffer m_vertices{QOpenGLBuffer::VertexBuffer};
  QOpenGLBuffer m_indices{QOpenGLBuffer::IndexBuffer};
  QOpenGLVertexArrayObject m_edgeVao;
  QOpenGLBuffer m_edgeIndices{QOpenGLBuffer::IndexBuffer};
  QOpenGLBuffer m_scalars{QOpenGLBuffer::VertexBuffer};
  QOpenGLVertexArrayObject m_normalVao;
  QOpenGLBuffer m_normalLines{QOpenGLBuffer::VertexBuffer};
  std::vector<float> m_positionsNormals;  // kept for building the normal lines on demand
  float m_normalLength = -1;
  int m_normalVertices = 0;
  bool m_hasScalars = false;
  int m_vertexCount = 0;
  int m_triangles = 0;
  int m_edgeIndexCount = 0;
  QVector3D m_color{0.78f, 0.72f, 0.66f};
  bool m_transparent = false;
  float m_opacity = 1.0f, m_ior = 1.5f;
  QVector3D m_centre;
};

}  // namespace mien::widgets
