#include "widgets/document/commands.h"

#include <QSignalSpy>

#include <gtest/gtest.h>

namespace mien::widgets {

namespace {
Project projectWith(const std::string& role) {
  Project p;
  p.setMesh({role, role + ".obj", false, std::make_shared<const Scene>()});
  return p;
}
}  // namespace

TEST(Commands, UndoThenRedoRestoresAnEqualProject) {
  Document doc;
  QSignalSpy changed(&doc, &Document::projectChanged);
  doc.undoStack()->push(new ProjectCommand(&doc, projectWith("template"), "open template"));
  const Project afterFirst = doc.project();
  Project second = doc.project();
  second.setMesh({"target", "t.obj", false, std::make_shared<const Scene>()});
  doc.undoStack()->push(new ProjectCommand(&doc, second, "open target"));
  const Project afterSecond = doc.project();
  EXPECT_EQ(afterSecond.meshes.size(), 2u);
  doc.undoStack()->undo();
  EXPECT_EQ(doc.project(), afterFirst);
  doc.undoStack()->undo();
  EXPECT_EQ(doc.project(), Project{});
  doc.undoStack()->redo();
  doc.undoStack()->redo();
  EXPECT_EQ(doc.project(), afterSecond);
  EXPECT_EQ(changed.count(), 6);
  EXPECT_TRUE(doc.isModified());
}

TEST(Commands, ContinuingSelectionsMergeIntoOneStep) {
  Document doc;
  doc.undoStack()->push(new SelectionCommand(&doc, {"template", 0, {1}, {}}, false, "select"));
  doc.undoStack()->push(new SelectionCommand(&doc, {"template", 0, {1, 2}, {}}, true, "brush"));
  doc.undoStack()->push(new SelectionCommand(&doc, {"template", 0, {1, 2, 3}, {}}, true, "brush"));
  EXPECT_EQ(doc.undoStack()->count(), 1);
  EXPECT_EQ(doc.selection().vertices, (std::vector<int>{1, 2, 3}));
  doc.undoStack()->undo();
  EXPECT_TRUE(doc.selection().empty());
  doc.undoStack()->redo();
  EXPECT_EQ(doc.selection().vertices, (std::vector<int>{1, 2, 3}));
  doc.undoStack()->push(new SelectionCommand(&doc, {"template", 0, {7}, {}}, false, "select"));
  EXPECT_EQ(doc.undoStack()->count(), 2);
}

TEST(Commands, ResetClearsHistoryAndMarksSaved) {
  Document doc;
  doc.undoStack()->push(new ProjectCommand(&doc, projectWith("template"), "open"));
  EXPECT_TRUE(doc.isModified());
  doc.reset(projectWith("target"), "/tmp/x.mien");
  EXPECT_FALSE(doc.isModified());
  EXPECT_EQ(doc.undoStack()->count(), 0);
  EXPECT_EQ(doc.primaryMesh()->role, "target");  // no template: the first mesh
  doc.undoStack()->push(new ProjectCommand(&doc, projectWith("template"), "open"));
  EXPECT_EQ(doc.primaryMesh()->role, "template");
  doc.markSaved("/tmp/y.mien");
  EXPECT_FALSE(doc.isModified());
  EXPECT_EQ(doc.filePath(), "/tmp/y.mien");
}

}  // namespace mien::widgets
