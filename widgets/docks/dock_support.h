#pragma once
/// \file What the panels that edit the template view's head share: a spin box set up the same way, and
/// the project role of the head a view shows.

#include "core/project/project.h"

#include <QDoubleSpinBox>
#include <QString>

#include <string>

namespace mien::widgets {

/// A spin box that applies its value when editing ends or an arrow is used (not on every keystroke).
inline QDoubleSpinBox* makeSpin(QWidget* parent, double lo, double hi, double step, int decimals, const QString& tip) {
  auto* s = new QDoubleSpinBox(parent);
  s->setRange(lo, hi);
  s->setSingleStep(step);
  s->setDecimals(decimals);
  s->setToolTip(tip);
  s->setKeyboardTracking(false);
  return s;
}

/// The role of the head a view showing `shown` works on: the template for the project's baked results
/// (rig, detail, tears), else the role shown.
inline std::string headRole(const Project& p, const std::string& shown) {
  if (shown == "rig" || shown == "detail" || shown == "tears" || shown.empty()) return p.find("template") ? "template" : shown;
  return shown;
}

}  // namespace mien::widgets
