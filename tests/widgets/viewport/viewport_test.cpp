#include "widgets/viewport/viewport.h"

#include "core/sample/sample_head.h"

#include <QSignalSpy>
#include <QTest>

#include <gtest/gtest.h>

namespace mien::widgets {

namespace {
// Shows the viewport as a size by size window and waits until it can draw.
bool showSquare(Viewport& v, int size) {
  v.resize(size, size);
  v.show();
  return QTest::qWaitForWindowExposed(&v);
}

// Share of pixels that differ from the background colour.
double coverage(const QImage& img) {
  const QRgb bg = img.pixel(2, 2);
  long n = 0;
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) n += img.pixel(x, y) != bg;
  return static_cast<double>(n) / (img.width() * img.height());
}
}  // namespace

TEST(Viewport, DrawsTheSampleHeadFramed) {
  Viewport v;
  ASSERT_TRUE(showSquare(v, 400));
  v.setScene(makeSampleHead().scene);
  const QImage img = v.grabFramebuffer();
  const double c = coverage(img);
  EXPECT_GT(c, 0.10);  // the head fills a good part of the view...
  EXPECT_LT(c, 0.90);  // ...and is framed, not cropped
  const QColor centre = img.pixelColor(200, 200);
  EXPECT_GT(centre.red(), centre.blue());  // skin colour, lit
  EXPECT_GT(v.meanFrameMs(), 0.0);
}

TEST(Viewport, WireframeAddsEdgesAndEmptySceneIsBlank) {
  Viewport v;
  ASSERT_TRUE(showSquare(v, 300));
  EXPECT_LT(coverage(v.grabFramebuffer()), 0.001);
  SampleHeadOptions o;
  o.eyeballs = false;
  v.setScene(makeSampleHead(o).scene);
  const QImage shaded = v.grabFramebuffer();
  v.setWireframe(true);
  const QImage wire = v.grabFramebuffer();
  EXPECT_NE(shaded, wire);
}

}  // namespace mien::widgets

namespace mien::widgets {

TEST(Viewport, ColourMapLegendXRayAndNormalsChangeThePicture) {
  Viewport v;
  ASSERT_TRUE(showSquare(v, 500));
  const SampleHead head = makeSampleHead();
  v.setScene(head.scene);
  const QImage plain = v.grabFramebuffer();
  const MatrixX3d& d = head.scene.meshes[0].morphTargets[0].deltas;  // jawOpen
  std::vector<float> magnitude(static_cast<size_t>(d.rows()));
  for (Eigen::Index i = 0; i < d.rows(); ++i) magnitude[static_cast<size_t>(i)] = static_cast<float>(d.row(i).norm());
  v.setScalarField(0, magnitude, "jawOpen");
  const QImage coloured = v.grabFramebuffer();
  EXPECT_NE(coloured, plain);
  // The legend sits in a strip along the bottom edge, where the background was, and ends in the
  // ramp's yellow on the right.
  EXPECT_NE(coloured.pixelColor(5, 495), plain.pixelColor(5, 495));
  bool yellow = false;
  for (int x = 250; x < 495; ++x) {
    const QColor c = coloured.pixelColor(x, 500 - 8 - 6);
    yellow = yellow || (c.red() > 200 && c.green() > 180 && c.blue() < 90);
  }
  EXPECT_TRUE(yellow);
  v.setScalarField(-1, {}, {});
  EXPECT_EQ(v.grabFramebuffer(), plain);
  v.setXRay(true);
  EXPECT_NE(v.grabFramebuffer(), plain);
  v.setXRay(false);
  v.setShowNormals(true);
  EXPECT_NE(v.grabFramebuffer(), plain);
}

}  // namespace mien::widgets

namespace mien::widgets {

TEST(Viewport, LargeMeshesNavigateOnAProxyThatLooksTheSame) {
  Viewport v;
  ASSERT_TRUE(showSquare(v, 400));
  SampleHeadOptions o;
  o.vertices = 200000;  // 400k triangles: above the proxy threshold
  o.eyeballs = o.expressions = o.rig = false;
  v.setScene(makeSampleHead(o).scene);
  const QImage rest = v.grabFramebuffer();
  v.setInteractive(true);
  const QImage moving = v.grabFramebuffer();
  v.setInteractive(false);
  EXPECT_NE(rest, moving);                              // a different mesh is drawn...
  EXPECT_NEAR(coverage(moving), coverage(rest), 0.01);  // ...with the same silhouette
  EXPECT_EQ(v.grabFramebuffer(), rest);                 // and full detail comes back
}

}  // namespace mien::widgets

namespace mien::widgets {

namespace {
// A square facing +z (the front view's camera) at depth z, half-width h.
MeshPart square(const std::string& name, double z, double h) {
  MeshPart m;
  m.name = name;
  m.positions.resize(4, 3);
  m.positions << -h, -h, z, h, -h, z, h, h, z, -h, h, z;
  MatrixX3i f(2, 3);
  f << 0, 1, 2, 0, 2, 3;
  m.faces = PolygonList::fromTriangles(f);
  return m;
}
MeshPart water(double z, double h) {
  MeshPart m = square("tear", z, h);
  m.material.name = "water";
  m.material.transmission = 1.0;
  m.material.ior = 1.333;
  return m;
}
QImage drawn(Viewport& v, const std::vector<MeshPart>& meshes) {
  Scene s;
  s.meshes = meshes;
  v.setScene(s, false);
  v.camera().setView(Camera::View::Front);
  v.camera().frame(QVector3D(0, 0, 0), 2.0f);
  return v.grabFramebuffer();
}
}  // namespace

TEST(Viewport, WaterIsSeeThroughInFrontOfTheSkinHiddenBehindItAndDrawnAfterIt) {
  Viewport v;
  ASSERT_TRUE(showSquare(v, 200));
  const QImage skin = drawn(v, {square("skin", 0.0, 1.0)});
  const QImage alone = drawn(v, {water(0.5, 0.5)});
  const QImage front = drawn(v, {square("skin", 0.0, 1.0), water(0.5, 0.5)});
  const QImage behind = drawn(v, {square("skin", 0.0, 1.0), water(-0.5, 0.5)});
  const QImage first = drawn(v, {water(0.5, 0.5), square("skin", 0.0, 1.0)});
  const QColor bg = alone.pixelColor(2, 2);
  const QColor s = skin.pixelColor(100, 100), f = front.pixelColor(100, 100), a = alone.pixelColor(100, 100);
  EXPECT_NE(a, bg);  // the water shows over the background...
  EXPECT_NE(f, s);   // ...and over the skin...
  EXPECT_NE(f, a);   // ...which shows through it: not an opaque sheet
  // Mostly clear: closer to the skin than to the water over the background.
  const auto distance = [](const QColor& p, const QColor& q) {
    return std::abs(p.red() - q.red()) + std::abs(p.green() - q.green()) + std::abs(p.blue() - q.blue());
  };
  EXPECT_LT(distance(f, s), distance(f, a) + distance(s, a));
  EXPECT_EQ(behind, skin);  // hidden by the skin in front of it
  // Listed before the skin it is still drawn after it: the skin shows through, and outside the water
  // the picture is the skin's (in its second-part colour, drawn beside an empty first part).
  MeshPart none = square("none", 0.0, 0.0);
  const QImage second = drawn(v, {none, square("skin", 0.0, 1.0)});
  EXPECT_NE(first.pixelColor(100, 100), second.pixelColor(100, 100));
  EXPECT_NE(first.pixelColor(100, 100), a);
  ASSERT_EQ(alone.pixelColor(100, 70), bg);  // outside the water, on the skin
  ASSERT_NE(second.pixelColor(100, 70), bg);
  EXPECT_EQ(first.pixelColor(100, 70), second.pixelColor(100, 70));
}

}  // namespace mien::widgets
