#pragma once
/// \file
/// The import and export option dialogs over core/io: which role a mesh takes, the file's units
/// and up axis, embedding, and the attributes to write. They only gather settings (remembered in
/// QSettings); MainWindow runs the work.

#include "core/io/scene_io.h"
#include "core/project/project.h"

#include <QDialog>

#include <optional>
#include <string>
#include <vector>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;

namespace mien::widgets {

struct ImportSettings {
  std::string role = "template";  ///< the project role the mesh takes
  ImportOptions options;          ///< scale and up axis of the file
  bool embed = false;             ///< store the mesh inside the project file instead of referencing it
  /// What becomes of the landmarks, mask edits, pins, regions and tears of the head it replaces when
  /// the vertices differ; unset: asked (Clear when no dialogs are shown).
  std::optional<Belongings> belongings;
};

struct ExportSettings {
  std::string role = "template";  ///< the mesh to write
  ExportOptions options;
};

/// Asks how to read a mesh file.
class ImportDialog : public QDialog {
  Q_OBJECT
 public:
  ImportDialog(const QString& path, QWidget* parent = nullptr);
  [[nodiscard]] ImportSettings settings() const;
  void accept() override;

 private:
  QComboBox* m_role;
  QComboBox* m_units;
  QDoubleSpinBox* m_scale;
  QComboBox* m_up;
  QCheckBox* m_embed;
};

/// Asks what to write and how: the mesh (among `roles`), units, up axis and attributes for the format of `path`.
class ExportDialog : public QDialog {
  Q_OBJECT
 public:
  ExportDialog(const QString& path, const std::vector<std::string>& roles, QWidget* parent = nullptr);
  [[nodiscard]] ExportSettings settings() const;
  void accept() override;

 private:
  QComboBox* m_role;
  QComboBox* m_units;
  QDoubleSpinBox* m_scale;
  QComboBox* m_up;
  QCheckBox* m_normals;
  QCheckBox* m_uvs;
  QCheckBox* m_vertexIds;
  QCheckBox* m_sparse;
  QComboBox* m_preset;
  QCheckBox* m_morphNormals;
  QCheckBox* m_quantize;
  QComboBox* m_influences;
  QCheckBox* m_engineNames;
  QCheckBox* m_triangulate;
  int m_morphLimit = 0;  ///< the chosen preset's morph target limit
  void applyPreset(int index);
};

/// The user-facing name of a role ("Template", "Target").
QString roleLabel(const std::string& role);

}  // namespace mien::widgets
