#pragma once
/// \file
/// Preferences: the interface language (following the system unless chosen here; applied at the
/// next start) and the autosave interval. Stored with QSettings.

#include <QDialog>
#include <QLocale>

class QComboBox;
class QSpinBox;

namespace mien::widgets {

/// The locale the interface should use: the one chosen in Preferences, else the system's.
[[nodiscard]] QLocale interfaceLocale();
/// The autosave interval chosen in Preferences, in seconds (60 by default).
[[nodiscard]] int autosaveSeconds();

class PreferencesDialog : public QDialog {
  Q_OBJECT
 public:
  explicit PreferencesDialog(QWidget* parent = nullptr);
  void accept() override;

 private:
  QComboBox* m_language;
  QSpinBox* m_autosave;
};

}  // namespace mien::widgets
