#include "widgets/docks/scene_dock.h"

#include "widgets/document/document.h"

#include <QFileInfo>
#include <QHeaderView>
#include <QTreeWidget>

namespace mien::widgets {

SceneDock::SceneDock(Document* doc, QWidget* parent) : QDockWidget(tr("Scene"), parent), m_doc(doc) {
  setObjectName(QStringLiteral("SceneDock"));
  m_tree = new QTreeWidget(this);
  m_tree->setColumnCount(2);
  m_tree->setHeaderLabels({tr("Item"), tr("Details")});
  m_tree->header()->setSectionResizeMode(0, QHeaderView::ResizeToContents);
  m_tree->setToolTip(tr("Meshes of the project by role, with their parts, blend shapes, bones and animations"));
  setWidget(m_tree);
  connect(doc, &Document::projectChanged, this, &SceneDock::rebuild);
  rebuild();
}

void SceneDock::rebuild() {
  m_tree->clear();
  for (const auto& mesh : m_doc->project().meshes) {
    auto* role =
        new QTreeWidgetItem(m_tree, {QString::fromStdString(mesh.role),
                                     mesh.embedded ? tr("embedded") : QFileInfo(QString::fromStdString(mesh.path)).fileName()});
    if (!mesh.scene) continue;
    for (const auto& part : mesh.scene->meshes) {
      // Short enough for the panel at 1280 x 720; the faces are in the tooltip.
      auto* p = new QTreeWidgetItem(role, {QString::fromStdString(part.name), tr("%L1 vertices").arg(part.vertexCount())});
      p->setToolTip(1, tr("%L1 vertices, %L2 faces").arg(part.vertexCount()).arg(part.faces.size()));
      if (!part.morphTargets.empty()) {
        auto* shapes = new QTreeWidgetItem(p, {tr("Blend shapes"), QString::number(part.morphTargets.size())});
        for (const auto& t : part.morphTargets) new QTreeWidgetItem(shapes, {QString::fromStdString(t.name)});
      }
    }
    if (!mesh.scene->skeleton.empty()) {
      auto* bones = new QTreeWidgetItem(role, {tr("Bones"), QString::number(mesh.scene->skeleton.joints.size())});
      for (const auto& j : mesh.scene->skeleton.joints) new QTreeWidgetItem(bones, {QString::fromStdString(j.name)});
    }
    for (const auto& a : mesh.scene->animations)
      new QTreeWidgetItem(role, {QString::fromStdString(a.name), tr("clip, %1 s").arg(a.duration(), 0, 'f', 2)});
    role->setExpanded(true);
  }
}

}  // namespace mien::widgets
