#pragma once
/// \file
/// The orbit camera of the viewport: a target, a distance and two angles, perspective or
/// orthographic. Plain value type so tools and tests can reason about it without GL.

#include <QMatrix4x4>
#include <QVector3D>

namespace mien::widgets {

class Camera {
 public:
  enum class View { Front, Side, Top };

  /// Frames a bounding sphere from the current direction.
  void frame(const QVector3D& center, float radius);
  /// Looks from a canonical direction (front = from +Z, side = from +X, top = from +Y).
  void setView(View view);
  /// Rotates around the target (radians): yaw about +Y, pitch clamped short of the poles.
  void orbit(float dYaw, float dPitch);
  /// Moves the target in the view plane by a fraction of the visible height.
  void pan(float dxFraction, float dyFraction);
  /// Scales the distance (factor > 1 moves away).
  void zoom(float factor);
  void setOrthographic(bool ortho) { m_ortho = ortho; }
  [[nodiscard]] bool orthographic() const { return m_ortho; }

  [[nodiscard]] QMatrix4x4 view() const;
  [[nodiscard]] QMatrix4x4 projection(float aspect) const;
  [[nodiscard]] QVector3D eye() const;
  [[nodiscard]] QVector3D target() const { return m_target; }
  [[nodiscard]] float distance() const { return m_distance; }
  /// World-space ray through a point given in normalised device coordinates ([-1, 1] each).
  void ray(float ndcX, float ndcY, float aspect, QVector3D& origin, QVector3D& direction) const;

 private:
  QVector3D m_target{0, 0, 0};
  float m_distance = 50.0f;
  float m_radius = 20.0f;
  float m_yaw = 0.0f;
  float m_pitch = 0.0f;
  float m_fovY = 35.0f;
  bool m_ortho = false;
};

}  // namespace mien::widgets
