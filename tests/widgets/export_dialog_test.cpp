// The Export dialog's presets: each fills in what it sets, one for another format is greyed out,
// and a file exported with one is written and read back.
#include "core/io/export_preset.h"
#include "core/io/scene_io.h"
#include "tests/support/temp_dir.h"
#include "tests/widgets/widget_test_support.h"
#include "widgets/dialogs/io_dialogs.h"
#include "widgets/document/document.h"
#include "widgets/main_window.h"

#include <QCheckBox>
#include <QComboBox>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardItemModel>

#include <gtest/gtest.h>

namespace mien::widgets {

namespace {
int presetIndex(QComboBox* combo, const std::string& name) {
  for (size_t i = 0; i < exportPresets().size(); ++i)
    if (exportPresets()[i].name == name) return combo->findData(static_cast<int>(i));
  return -1;
}
bool enabled(QComboBox* combo, int index) { return qobject_cast<QStandardItemModel*>(combo->model())->item(index)->isEnabled(); }
}  // namespace

TEST(ExportDialog, APresetFillsInWhatItSetsAndOneForAnotherFormatIsGreyedOut) {
  QSettings().remove(QStringLiteral("export"));
  ExportDialog glb(QStringLiteral("head.glb"), {"template"});
  auto* preset = glb.findChild<QComboBox*>(QStringLiteral("preset"));
  ASSERT_NE(preset, nullptr);
  EXPECT_FALSE(enabled(preset, presetIndex(preset, "unreal")));
  EXPECT_FALSE(enabled(preset, presetIndex(preset, "unity")));
  EXPECT_TRUE(enabled(preset, presetIndex(preset, "web")));
  // No preset: the defaults.
  EXPECT_EQ(glb.settings().options.quantize, false);
  EXPECT_EQ(glb.settings().options.maxMorphTargets, 0);
  preset->setCurrentIndex(presetIndex(preset, "web"));
  const ExportOptions web = glb.settings().options, want = exportPreset("web").options;
  EXPECT_DOUBLE_EQ(web.scale, want.scale);
  EXPECT_EQ(web.upAxis, want.upAxis);
  EXPECT_EQ(web.quantize, true);
  EXPECT_EQ(web.sourceVertexIds, false);
  EXPECT_EQ(web.sparseMorphs, true);
  EXPECT_EQ(web.morphNormals, true);
  EXPECT_EQ(web.maxInfluences, 4);
  EXPECT_EQ(web.engineNames, true);
  EXPECT_EQ(web.maxMorphTargets, 256);
  // A change after the preset is the user's.
  glb.findChild<QCheckBox*>(QStringLiteral("morphNormals"))->setChecked(false);
  EXPECT_FALSE(glb.settings().options.morphNormals);

  ExportDialog fbx(QStringLiteral("head.fbx"), {"template"});
  auto* fbxPreset = fbx.findChild<QComboBox*>(QStringLiteral("preset"));
  EXPECT_FALSE(enabled(fbxPreset, presetIndex(fbxPreset, "web")));
  fbxPreset->setCurrentIndex(presetIndex(fbxPreset, "unreal"));
  const ExportOptions unreal = fbx.settings().options;
  EXPECT_EQ(unreal.triangulate, true);
  EXPECT_EQ(unreal.maxInfluences, 8);
  EXPECT_EQ(unreal.quantize, false);  // glTF only: greyed out for FBX
  EXPECT_FALSE(fbx.findChild<QCheckBox*>(QStringLiteral("quantize"))->isEnabled());
  fbxPreset->setCurrentIndex(presetIndex(fbxPreset, "unity"));
  EXPECT_EQ(fbx.settings().options.maxInfluences, 4);
}

// Exported with the web preset: 16-bit, no vertex ids, read back as a hundredth of the head.
TEST(ExportDialog, TheWebPresetsFileIsWrittenAndReadBack) {
  test::TempDir dir;
  MainWindow w;
  w.show();
  ASSERT_TRUE(test::openSampleAndWait(w));
  QSignalSpy exported(&w, &MainWindow::exported);
  ExportSettings settings;
  settings.options = exportPreset("web").options;
  const QString file = QString::fromStdString(dir.file("web.glb"));
  w.exportTo(file, settings);
  ASSERT_TRUE(exported.wait(30000));
  const auto args = exported.takeFirst();
  EXPECT_TRUE(args.at(0).toBool()) << args.at(1).toString().toStdString();
  const Box3 back = importScene(file.toStdString()).scene.bounds();
  const Box3 cm = w.document()->project().find("template")->scene->bounds();
  EXPECT_NEAR(back.diagonal(), 0.01 * cm.diagonal(), 1e-3 * back.diagonal());
}

}  // namespace mien::widgets
