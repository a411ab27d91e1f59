#include "widgets/viewport/camera.h"

#include <QtMath>

#include <algorithm>
#include <cmath>

namespace mien::widgets {

void Camera::frame(const QVector3D& center, float radius) {
  m_target = center;
  m_radius = std::max(radius, 1e-4f);
  m_distance = m_radius / std::sin(qDegreesToRadians(m_fovY) * 0.5f) * 1.05f;
}

void Camera::setView(View view) {
  switch (view) {
    case View::Front:
      m_yaw = 0;
      m_pitch = 0;
      break;
    case View::Side:
      m_yaw = static_cast<float>(M_PI / 2);
      m_pitch = 0;
      break;
    case View::Top:
      m_yaw = 0;
      m_pitch = static_cast<float>(M_PI / 2 - 1e-3);
      break;
  }
}

void Camera::orbit(float dYaw, float dPitch) {
  m_yaw += dYaw;
  m_pitch = std::clamp(m_pitch + dPitch, static_cast<float>(-M_PI / 2 + 1e-3), static_cast<float>(M_PI / 2 - 1e-3));
}

void Camera::pan(float dxFraction, float dyFraction) {
  const QMatrix4x4 v = view();
  const QVector3D right(v(0, 0), v(0, 1), v(0, 2)), up(v(1, 0), v(1, 1), v(1, 2));
  const float height = 2.0f * m_distance * std::tan(qDegreesToRadians(m_fovY) * 0.5f);
  m_target += (-dxFraction * right + dyFraction * up) * height;
}

void Camera::zoom(float factor) { m_distance = std::clamp(m_distance * factor, m_radius * 1e-3f, m_radius * 1e3f); }

QVector3D Camera::eye() const {
  const QVector3D dir(std::cos(m_pitch) * std::sin(m_yaw), std::sin(m_pitch), std::cos(m_pitch) * std::cos(m_yaw));
  return m_target + dir * m_distance;
}

QMatrix4x4 Camera::view() const {
  QMatrix4x4 v;
  v.lookAt(eye(), m_target, QVector3D(0, 1, 0));
  return v;
}

QMatrix4x4 Camera::projection(float aspect) const {
  QMatrix4x4 p;
  const float nearPlane = std::max(m_distance - 4 * m_radius, m_distance * 0.01f);
  const float farPlane = m_distance + 4 * m_radius;
  if (m_ortho) {
    const float h = m_distance * std::tan(qDegreesToRadians(m_fovY) * 0.5f);
    p.ortho(-h * aspect, h * aspect, -h, h, nearPlane, farPlane);
  } else {
    p.perspective(m_fovY, aspect, nearPlane, farPlane);
  }
  return p;
}

void Camera::ray(float ndcX, float ndcY, float aspect, QVector3D& origin, QVector3D& direction) const {
  const QMatrix4x4 inv = (projection(aspect) * view()).inverted();
  const QVector3D nearP = inv.map(QVector3D(ndcX, ndcY, -1.0f));
  const QVector3D farP = inv.map(QVector3D(ndcX, ndcY, 1.0f));
  origin = nearP;
  direction = (farP - nearP).normalized();
}

}  // namespace mien::widgets
