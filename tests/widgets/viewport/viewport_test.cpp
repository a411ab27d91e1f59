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
  // The legend bar sits at the lower right, where the background was.
  const QColor legendTop = coloured.pixelColor(500 - 70 - 9, 500 - 30 - 200);
  EXPECT_NE(legendTop, plain.pixelColor(500 - 70 - 9, 500 - 30 - 200));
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
