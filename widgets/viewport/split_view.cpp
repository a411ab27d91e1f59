#include "widgets/viewport/split_view.h"

#include "widgets/viewport/viewport.h"

#include <QHBoxLayout>
#include <QSplitter>

namespace mien::widgets {

SplitView::SplitView(QWidget* parent) : QWidget(parent) {
  auto* layout = new QHBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  m_splitter = new QSplitter(Qt::Horizontal, this);
  m_splitter->setChildrenCollapsible(false);
  m_splitter->setHandleWidth(3);
  m_left = new Viewport(m_splitter);
  m_left->setObjectName(QStringLiteral("TemplateViewport"));
  m_left->setRole("template");
  m_right = new Viewport(m_splitter);
  m_right->setObjectName(QStringLiteral("TargetViewport"));
  m_right->setRole("target");
  m_splitter->addWidget(m_left);
  m_splitter->addWidget(m_right);
  layout->addWidget(m_splitter);
  m_active = m_left;
  m_right->hide();
  for (Viewport* v : viewports()) {
    connect(v, &Viewport::cameraChanged, this, [this, v] { follow(v); });
    connect(v, &Viewport::activated, this, [this, v] {
      if (m_active == v) return;
      m_active = v;
      emit activeChanged(v);
    });
  }
}

Viewport* SplitView::active() const { return m_split ? m_active : m_left; }

Viewport* SplitView::forRole(const std::string& role) const {
  if (role == m_left->role()) return m_left;
  if (role == m_right->role()) return m_right;
  return nullptr;
}

void SplitView::setSplit(bool on) {
  if (on == m_split) return;
  m_split = on;
  m_right->setVisible(on);
  m_left->setCaption(on ? tr("Template") : QString());
  m_right->setCaption(on ? tr("Target") : QString());
  if (on) {
    m_splitter->setSizes({1, 1});
    if (m_linked) follow(m_left);
  } else if (m_active != m_left) {
    m_active = m_left;
    emit activeChanged(m_left);
  }
  emit splitChanged(on);
}

void SplitView::setLinked(bool on) {
  m_linked = on;
  if (on) follow(active());
}

void SplitView::follow(Viewport* source) {
  if (!m_linked || !m_split || m_following) return;
  Viewport* other = source == m_left ? m_right : m_left;
  m_following = true;  // the copy must not echo back
  other->camera() = source->camera();
  other->update();
  m_following = false;
}

}  // namespace mien::widgets
