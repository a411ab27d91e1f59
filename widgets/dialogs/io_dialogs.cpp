#include "widgets/dialogs/io_dialogs.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QStandardItemModel>

#include "core/io/export_preset.h"

namespace mien::widgets {

namespace {

// Units offered, as the factor from the file's unit to Mien's centimetres.
struct Unit {
  const char* name;
  double toCentimetres;
};
constexpr Unit kUnits[] = {{QT_TRANSLATE_NOOP("mien::widgets::ImportDialog", "Centimetres"), 1.0},
                           {QT_TRANSLATE_NOOP("mien::widgets::ImportDialog", "Metres"), 100.0},
                           {QT_TRANSLATE_NOOP("mien::widgets::ImportDialog", "Millimetres"), 0.1},
                           {QT_TRANSLATE_NOOP("mien::widgets::ImportDialog", "Inches"), 2.54},
                           {QT_TRANSLATE_NOOP("mien::widgets::ImportDialog", "Custom"), 0.0}};

// The shared "units + scale + up axis" rows; `toFile` inverts the factor (export).
void addUnitRows(QDialog* dialog, QFormLayout* form, QComboBox*& units, QDoubleSpinBox*& scale, QComboBox*& up,
                 const QString& key, bool toFile) {
  units = new QComboBox(dialog);
  for (const Unit& u : kUnits)
    units->addItem(QCoreApplication::translate("mien::widgets::ImportDialog", u.name), u.toCentimetres);
  scale = new QDoubleSpinBox(dialog);
  scale->setDecimals(6);
  scale->setRange(1e-6, 1e6);
  scale->setValue(1.0);
  scale->setToolTip(toFile ? ImportDialog::tr("Every coordinate is multiplied by this on writing")
                           : ImportDialog::tr("Every coordinate is multiplied by this on reading"));
  QObject::connect(units, &QComboBox::currentIndexChanged, dialog, [units, scale, toFile](int) {
    const double f = units->currentData().toDouble();
    scale->setEnabled(f == 0.0);
    if (f > 0.0) scale->setValue(toFile ? 1.0 / f : f);
  });
  up = new QComboBox(dialog);
  up->addItem(ImportDialog::tr("Y up (Maya, Unity, glTF)"), 0);
  up->addItem(ImportDialog::tr("Z up (Blender, 3ds Max, Unreal)"), 1);
  up->setToolTip(toFile ? ImportDialog::tr("The up axis the file gets") : ImportDialog::tr("The up axis the file was made with"));
  QSettings settings;
  units->setCurrentIndex(std::clamp(settings.value(key + QStringLiteral("/units"), 0).toInt(), 0, units->count() - 1));
  scale->setEnabled(units->currentData().toDouble() == 0.0);
  const double f = units->currentData().toDouble();
  scale->setValue(f > 0.0 ? (toFile ? 1.0 / f : f) : settings.value(key + QStringLiteral("/scale"), 1.0).toDouble());
  up->setCurrentIndex(settings.value(key + QStringLiteral("/up"), 0).toInt() == 1 ? 1 : 0);
  form->addRow(toFile ? ImportDialog::tr("Write in") : ImportDialog::tr("File units"), units);
  form->addRow(ImportDialog::tr("Scale"), scale);
  form->addRow(ImportDialog::tr("Up axis"), up);
}

void saveUnitRows(const QComboBox* units, const QDoubleSpinBox* scale, const QComboBox* up, const QString& key) {
  QSettings settings;
  settings.setValue(key + QStringLiteral("/units"), units->currentIndex());
  settings.setValue(key + QStringLiteral("/scale"), scale->value());
  settings.setValue(key + QStringLiteral("/up"), up->currentIndex());
}

QDialogButtonBox* addButtons(QDialog* dialog, QFormLayout* form) {
  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, dialog);
  QObject::connect(buttons, &QDialogButtonBox::accepted, dialog, &QDialog::accept);
  QObject::connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::reject);
  form->addRow(buttons);
  return buttons;
}

}  // namespace

QString roleLabel(const std::string& role) {
  if (role == "template") return ImportDialog::tr("Template");
  if (role == "target") return ImportDialog::tr("Target");
  if (role == "result") return ImportDialog::tr("Result (target with the transferred expressions)");
  if (role == "rig") return ImportDialog::tr("Rig (the automatic rig, with its clips)");
  if (role == "detail") return ImportDialog::tr("Detail (the baked detail patterns, one morph target per frame)");
  if (role == "tears") return ImportDialog::tr("Tears (the head with its baked tears)");
  return QString::fromStdString(role);
}

ImportDialog::ImportDialog(const QString& path, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Import %1").arg(QFileInfo(path).fileName()));
  auto* form = new QFormLayout(this);
  m_role = new QComboBox(this);
  m_role->addItem(roleLabel("template"), QStringLiteral("template"));
  m_role->addItem(roleLabel("target"), QStringLiteral("target"));
  m_role->setToolTip(tr("Template: the face with the expressions to copy. Target: the new character head."));
  form->addRow(tr("Import as"), m_role);
  addUnitRows(this, form, m_units, m_scale, m_up, QStringLiteral("import"), false);
  m_embed = new QCheckBox(tr("Embed in the project file"), this);
  m_embed->setToolTip(tr("Store the mesh inside the .mien file instead of a reference to this file"));
  form->addRow(QString(), m_embed);
  QSettings settings;
  m_role->setCurrentIndex(settings.value(QStringLiteral("import/role"), 0).toInt() == 1 ? 1 : 0);
  m_embed->setChecked(settings.value(QStringLiteral("import/embed"), false).toBool());
  addButtons(this, form);
}

ImportSettings ImportDialog::settings() const {
  ImportSettings s;
  s.role = m_role->currentData().toString().toStdString();
  s.options.scale = m_scale->value();
  s.options.upAxis = m_up->currentIndex() == 1 ? UpAxis::Z : UpAxis::Y;
  s.embed = m_embed->isChecked();
  return s;
}

void ImportDialog::accept() {
  saveUnitRows(m_units, m_scale, m_up, QStringLiteral("import"));
  QSettings settings;
  settings.setValue(QStringLiteral("import/role"), m_role->currentIndex());
  settings.setValue(QStringLiteral("import/embed"), m_embed->isChecked());
  QDialog::accept();
}

ExportDialog::ExportDialog(const QString& path, const std::vector<std::string>& roles, QWidget* parent) : QDialog(parent) {
  setWindowTitle(tr("Export %1").arg(QFileInfo(path).fileName()));
  const QString ext = QFileInfo(path).suffix().toLower();
  auto* form = new QFormLayout(this);
  m_role = new QComboBox(this);
  for (const auto& r : roles) m_role->addItem(roleLabel(r), QString::fromStdString(r));
  form->addRow(tr("Mesh"), m_role);
  // A preset fills in the rows below; one for another format is listed, but greyed out.
  m_preset = new QComboBox(this);
  m_preset->setObjectName(QStringLiteral("preset"));
  m_preset->addItem(tr("None: the settings below"), -1);
  for (size_t i = 0; i < exportPresets().size(); ++i) {
    const ExportPreset& p = exportPresets()[i];
    m_preset->addItem(
        tr("%1 (.%2): %3")
            .arg(QString::fromStdString(p.name), QString::fromStdString(p.format), QString::fromStdString(p.client)),
        static_cast<int>(i));
    if (QString::fromStdString(p.format) != ext)
      if (auto* model = qobject_cast<QStandardItemModel*>(m_preset->model())) {
        QStandardItem* item = model->item(m_preset->count() - 1);
        item->setEnabled(false);
        item->setToolTip(tr("Writes .%1 files: choose a .%1 file name to use it").arg(QString::fromStdString(p.format)));
      }
  }
  m_preset->setToolTip(
      tr("Units, axes, influences, names and blend-shape data as the client expects (docs/formats.md, Presets)"));
  form->addRow(tr("Preset"), m_preset);
  addUnitRows(this, form, m_units, m_scale, m_up, QStringLiteral("export"), true);
  m_normals = new QCheckBox(tr("Normals"), this);
  m_normals->setToolTip(tr("Write vertex normals (smooth ones are computed when the mesh has none)"));
  m_uvs = new QCheckBox(tr("UVs"), this);
  m_uvs->setToolTip(tr("Write texture coordinates when the mesh has them"));
  m_vertexIds = new QCheckBox(tr("Source vertex ids (glTF)"), this);
  m_vertexIds->setToolTip(tr("The _MIEN_VERTEX attribute: lets Mien weld the file's UV seams back to the original vertices"));
  m_sparse = new QCheckBox(tr("Sparse blend shapes (glTF)"), this);
  m_sparse->setToolTip(
      tr("Write each blend shape as the vertices it moves, where that makes the file smaller; off writes "
         "every vertex's offset, for a reader without sparse accessors"));
  m_morphNormals = new QCheckBox(tr("Blend-shape normals"), this);
  m_morphNormals->setObjectName(QStringLiteral("morphNormals"));
  m_morphNormals->setToolTip(tr("Each blend shape's normal offsets too, so shapes shade as they move"));
  m_quantize = new QCheckBox(tr("Quantize (glTF, KHR_mesh_quantization)"), this);
  m_quantize->setObjectName(QStringLiteral("quantize"));
  m_quantize->setToolTip(
      tr("16-bit positions and offsets, 8-bit normals: about half the size, within 1/65,534 of "
         "the head's width; skinned meshes keep float positions"));
  m_influences = new QComboBox(this);
  m_influences->setObjectName(QStringLiteral("influences"));
  m_influences->addItem(tr("4 (Unity, Godot, three.js)"), 4);
  m_influences->addItem(tr("8 (Unreal, Blender)"), 8);
  m_influences->addItem(tr("Every one (FBX; glTF writes 4)"), 0);
  m_influences->setToolTip(tr("Bones per vertex: the strongest are kept and their weights renormalised"));
  m_engineNames = new QCheckBox(tr("Engine-safe names"), this);
  m_engineNames->setObjectName(QStringLiteral("engineNames"));
  m_engineNames->setToolTip(
      tr("Only ASCII letters, digits, _ and - in names, and no mesh named like a bone; ARKit "
         "names pass unchanged"));
  m_triangulate = new QCheckBox(tr("Triangulate (FBX)"), this);
  m_triangulate->setObjectName(QStringLiteral("triangulate"));
  m_triangulate->setToolTip(tr("Write Mien's triangles, so the engine shades and deforms the triangles Mien showed"));
  const bool gltf = ext == QLatin1String("glb") || ext == QLatin1String("gltf");
  const bool fbx = ext == QLatin1String("fbx");
  const bool geometryOnly = ext == QLatin1String("stl");
  QSettings settings;
  m_normals->setChecked(settings.value(QStringLiteral("export/normals"), true).toBool());
  m_uvs->setChecked(settings.value(QStringLiteral("export/uvs"), true).toBool());
  m_vertexIds->setChecked(gltf && settings.value(QStringLiteral("export/vertexIds"), true).toBool());
  m_vertexIds->setEnabled(gltf);
  m_sparse->setChecked(gltf && settings.value(QStringLiteral("export/sparseMorphs"), true).toBool());
  m_sparse->setEnabled(gltf);
  m_uvs->setEnabled(!geometryOnly);
  m_morphNormals->setChecked(settings.value(QStringLiteral("export/morphNormals"), false).toBool());
  m_morphNormals->setEnabled(gltf || fbx);
  m_quantize->setChecked(gltf && settings.value(QStringLiteral("export/quantize"), false).toBool());
  m_quantize->setEnabled(gltf);
  m_influences->setCurrentIndex(std::clamp(settings.value(QStringLiteral("export/influences"), 2).toInt(), 0, 2));
  m_influences->setEnabled(gltf || fbx);
  m_engineNames->setChecked(settings.value(QStringLiteral("export/engineNames"), false).toBool());
  m_triangulate->setChecked(fbx && settings.value(QStringLiteral("export/triangulate"), false).toBool());
  m_triangulate->setEnabled(fbx);
  form->addRow(tr("Write"), m_normals);
  form->addRow(QString(), m_uvs);
  form->addRow(QString(), m_vertexIds);
  form->addRow(QString(), m_sparse);
  form->addRow(QString(), m_morphNormals);
  form->addRow(QString(), m_quantize);
  form->addRow(QString(), m_engineNames);
  form->addRow(QString(), m_triangulate);
  form->addRow(tr("Influences"), m_influences);
  const int preset = settings.value(QStringLiteral("export/preset"), 0).toInt();
  if (preset > 0 && preset < m_preset->count() &&
      m_preset->model()->flags(m_preset->model()->index(preset, 0)) & Qt::ItemIsEnabled)
    m_preset->setCurrentIndex(preset);
  applyPreset(m_preset->currentIndex());
  connect(m_preset, &QComboBox::currentIndexChanged, this, &ExportDialog::applyPreset);
  auto* note = new QLabel(tr("The file is read back after writing and the result is reported."), this);
  note->setWordWrap(true);
  form->addRow(note);
  addButtons(this, form);
}

ExportSettings ExportDialog::settings() const {
  ExportSettings s;
  s.role = m_role->currentData().toString().toStdString();
  s.options.scale = m_scale->value();
  s.options.upAxis = m_up->currentIndex() == 1 ? UpAxis::Z : UpAxis::Y;
  s.options.normals = m_normals->isChecked();
  s.options.uvs = m_uvs->isChecked();
  s.options.sourceVertexIds = m_vertexIds->isChecked();
  s.options.sparseMorphs = m_sparse->isChecked();
  s.options.morphNormals = m_morphNormals->isChecked();
  s.options.quantize = m_quantize->isChecked();
  s.options.maxInfluences = m_influences->currentData().toInt();
  s.options.engineNames = m_engineNames->isChecked();
  s.options.triangulate = m_triangulate->isChecked();
  s.options.maxMorphTargets = m_morphLimit;
  return s;
}

void ExportDialog::applyPreset(int index) {
  const int i = m_preset->itemData(index).toInt();
  m_morphLimit = 0;
  if (i < 0 || static_cast<size_t>(i) >= exportPresets().size()) return;
  const ExportOptions& o = exportPresets()[static_cast<size_t>(i)].options;
  int unit = m_units->count() - 1;  // custom, unless a named unit gives the preset's scale
  for (int u = 0; u < m_units->count(); ++u)
    if (const double f = m_units->itemData(u).toDouble(); f > 0 && std::abs(1.0 / f - o.scale) < 1e-12 * o.scale) unit = u;
  m_units->setCurrentIndex(unit);
  m_scale->setValue(o.scale);
  m_up->setCurrentIndex(o.upAxis == UpAxis::Z ? 1 : 0);
  m_normals->setChecked(o.normals);
  m_uvs->setChecked(o.uvs && m_uvs->isEnabled());
  m_vertexIds->setChecked(o.sourceVertexIds && m_vertexIds->isEnabled());
  m_sparse->setChecked(o.sparseMorphs && m_sparse->isEnabled());
  m_morphNormals->setChecked(o.morphNormals);
  m_quantize->setChecked(o.quantize && m_quantize->isEnabled());
  m_influences->setCurrentIndex(std::max(0, m_influences->findData(o.maxInfluences)));
  m_engineNames->setChecked(o.engineNames);
  m_triangulate->setChecked(o.triangulate && m_triangulate->isEnabled());
  m_morphLimit = o.maxMorphTargets;
}

void ExportDialog::accept() {
  saveUnitRows(m_units, m_scale, m_up, QStringLiteral("export"));
  QSettings settings;
  settings.setValue(QStringLiteral("export/normals"), m_normals->isChecked());
  settings.setValue(QStringLiteral("export/uvs"), m_uvs->isChecked());
  if (m_vertexIds->isEnabled()) settings.setValue(QStringLiteral("export/vertexIds"), m_vertexIds->isChecked());
  if (m_sparse->isEnabled()) settings.setValue(QStringLiteral("export/sparseMorphs"), m_sparse->isChecked());
  if (m_quantize->isEnabled()) settings.setValue(QStringLiteral("export/quantize"), m_quantize->isChecked());
  if (m_triangulate->isEnabled()) settings.setValue(QStringLiteral("export/triangulate"), m_triangulate->isChecked());
  settings.setValue(QStringLiteral("export/morphNormals"), m_morphNormals->isChecked());
  settings.setValue(QStringLiteral("export/influences"), m_influences->currentIndex());
  settings.setValue(QStringLiteral("export/engineNames"), m_engineNames->isChecked());
  settings.setValue(QStringLiteral("export/preset"), m_preset->currentIndex());
  QDialog::accept();
}

}  // namespace mien::widgets
