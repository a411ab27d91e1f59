#include "widgets/dialogs/preferences_dialog.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QSpinBox>

namespace mien::widgets {

QLocale interfaceLocale() {
  const QString name = QSettings().value(QStringLiteral("ui/language")).toString();
  return name.isEmpty() ? QLocale::system() : QLocale(name);
}

int autosaveSeconds() { return std::clamp(QSettings().value(QStringLiteral("autosave/seconds"), 60).toInt(), 10, 3600); }

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Preferences"));
  auto* form = new QFormLayout(this);
  m_language = new QComboBox(this);
  m_language->addItem(tr("System default"), QString());
  // Each language in its own name, so it can be found whatever the current one is.
  m_language->addItem(QStringLiteral("English"), QStringLiteral("en"));
  m_language->addItem(QStringLiteral("Deutsch"), QStringLiteral("de"));
  m_language->addItem(QStringLiteral("简体中文"), QStringLiteral("zh_CN"));
  const int current = m_language->findData(QSettings().value(QStringLiteral("ui/language")).toString());
  m_language->setCurrentIndex(std::max(0, current));
  m_language->setToolTip(tr("The language of menus and panels; takes effect when Mien starts next"));
  form->addRow(tr("Language"), m_language);
  m_autosave = new QSpinBox(this);
  m_autosave->setRange(10, 3600);
  m_autosave->setSuffix(tr(" s"));
  m_autosave->setValue(autosaveSeconds());
  m_autosave->setToolTip(tr("How often unsaved work is written to the recovery file"));
  form->addRow(tr("Autosave every"), m_autosave);
  auto* note = new QLabel(tr("A new language applies from the next start."), this);
  form->addRow(note);
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  form->addRow(buttons);
}

void PreferencesDialog::accept() {
  QSettings settings;
  settings.setValue(QStringLiteral("ui/language"), m_language->currentData().toString());
  settings.setValue(QStringLiteral("autosave/seconds"), m_autosave->value());
  QDialog::accept();
}

}  // namespace mien::widgets
