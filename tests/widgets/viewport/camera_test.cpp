#include "widgets/viewport/camera.h"

#include <gtest/gtest.h>

namespace mien::widgets {

TEST(Camera, FrameLooksAtTheCenterFromTheFront) {
  Camera c;
  c.frame(QVector3D(1, 2, 3), 10);
  EXPECT_EQ(c.target(), QVector3D(1, 2, 3));
  EXPECT_GT(c.eye().z(), 3.0f + 10.0f);  // outside the sphere, on +Z (the face looks along +Z)
  EXPECT_NEAR(c.eye().x(), 1.0f, 1e-4f);
  QVector3D o, d;
  c.ray(0, 0, 1.5f, o, d);
  EXPECT_NEAR(d.z(), -1.0f, 1e-4f);  // the centre ray looks at the target
}

TEST(Camera, ViewsOrbitPanZoom) {
  Camera c;
  c.frame(QVector3D(0, 0, 0), 1);
  c.setView(Camera::View::Side);
  EXPECT_GT(c.eye().x(), 1.0f);
  c.setView(Camera::View::Top);
  EXPECT_GT(c.eye().y(), 1.0f);
  c.setView(Camera::View::Front);
  const float d0 = c.distance();
  c.zoom(2.0f);
  EXPECT_FLOAT_EQ(c.distance(), 2 * d0);
  c.orbit(0, 100.0f);  // clamped short of the pole
  EXPECT_LT(c.eye().y(), c.distance());
  c.setView(Camera::View::Front);
  c.pan(0.1f, 0.0f);
  EXPECT_LT(c.target().x(), 0.0f);  // dragging right moves the scene right, the target left
  c.setOrthographic(true);
  EXPECT_TRUE(c.orthographic());
  EXPECT_TRUE(c.projection(1.0f).isAffine());
}

}  // namespace mien::widgets
