#include "FigureExportDialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFontDatabase>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>

namespace stepgraph::studio {

namespace {

constexpr views::ExportFormat kFormats[] = {views::ExportFormat::Png, views::ExportFormat::Tiff,
                                            views::ExportFormat::Svg, views::ExportFormat::Pdf,
                                            views::ExportFormat::Eps};
const char* const kFormatNames[] = {"PNG", "TIFF", "SVG", "PDF", "EPS"};

constexpr views::LegendPlacement kLegends[] = {
    views::LegendPlacement::Auto,   views::LegendPlacement::Right, views::LegendPlacement::Below,
    views::LegendPlacement::Inside, views::LegendPlacement::Above, views::LegendPlacement::Off};

bool isRaster(views::ExportFormat format) {
  return format == views::ExportFormat::Png || format == views::ExportFormat::Tiff;
}

}  // namespace

FigureExportDialog::FigureExportDialog(const Context& context, QWidget* parent)
    : QDialog(parent), context_(context) {
  setObjectName("figureExportDialog");
  setWindowTitle(tr("Export %1 figure")
                     .arg(context.options.kind == views::FigureKind::Bars ? tr("step bars")
                                                                          : tr("velocity band")));
  auto* layout = new QVBoxLayout(this);
  auto* form = new QFormLayout();
  layout->addLayout(form);

  // Size: the presets of `stepgraph render --figure`, or a width (and height) of one's own.
  preset_ = new QComboBox(this);
  preset_->setObjectName("figurePreset");
  preset_->addItem(tr("Column (3.5 in, 300 dpi)"), "column");
  preset_->addItem(tr("Page (7 in, 300 dpi)"), "page");
  preset_->addItem(tr("Slide (13.3 x 7.5 in, 150 dpi)"), "slide");
  preset_->addItem(tr("Custom width"), "custom");
  preset_->setCurrentIndex(preset_->findData(QString::fromStdString(context.options.preset)));
  form->addRow(tr("Size"), preset_);
  auto* sizeRow = new QHBoxLayout();
  width_ = new QDoubleSpinBox(this);
  width_->setObjectName("figureWidth");
  width_->setDecimals(2);
  width_->setRange(0.5, 1000.0);
  width_->setValue(7.0);
  height_ = new QDoubleSpinBox(this);
  height_->setObjectName("figureHeight");
  height_->setDecimals(2);
  height_->setRange(0.0, 1000.0);
  height_->setSpecialValueText(tr("auto"));
  unit_ = new QComboBox(this);
  unit_->setObjectName("figureUnit");
  unit_->addItem(tr("in"), static_cast<int>(views::LengthUnit::Inches));
  unit_->addItem(tr("mm"), static_cast<int>(views::LengthUnit::Millimetres));
  sizeRow->addWidget(width_);
  sizeRow->addWidget(new QLabel(QStringLiteral("\u00d7"), this));
  sizeRow->addWidget(height_);
  sizeRow->addWidget(unit_);
  form->addRow(tr("Width \u00d7 height"), sizeRow);
  dpi_ = new QSpinBox(this);
  dpi_->setObjectName("figureDpi");
  dpi_->setRange(0, 2400);
  dpi_->setSingleStep(50);
  dpi_->setSpecialValueText(tr("preset's"));
  dpi_->setSuffix(tr(" dpi"));
  form->addRow(tr("Resolution"), dpi_);
  format_ = new QComboBox(this);
  format_->setObjectName("figureFormat");
  for (size_t i = 0; i < std::size(kFormats); ++i)
    format_->addItem(QString::fromLatin1(kFormatNames[i]), static_cast<int>(kFormats[i]));
  form->addRow(tr("Format"), format_);

  // Text and legend.
  title_ = new QCheckBox(tr("Title"), this);
  title_->setObjectName("figureTitle");
  title_->setChecked(context.options.look.showTitle);
  subtitle_ = new QCheckBox(tr("Subtitle"), this);
  subtitle_->setObjectName("figureSubtitle");
  subtitle_->setChecked(context.options.look.showSubtitle);
  auto* textRow = new QHBoxLayout();
  textRow->addWidget(title_);
  textRow->addWidget(subtitle_);
  textRow->addStretch(1);
  form->addRow(tr("Text"), textRow);
  legend_ = new QComboBox(this);
  legend_->setObjectName("figureLegend");
  for (views::LegendPlacement p : kLegends)
    legend_->addItem(QString::fromLatin1(views::legendPlacementName(p)), static_cast<int>(p));
  form->addRow(tr("Legend"), legend_);
  font_ = new QComboBox(this);
  font_->setObjectName("figureFont");
  for (const views::FigureFont& f : views::figureFonts()) {
    font_->addItem(QString::fromStdString(f.family), QString::fromStdString(f.name));
    font_->setItemData(font_->count() - 1,
                       tr("Debian package %1").arg(QString::fromStdString(f.package)),
                       Qt::ToolTipRole);
  }
  form->addRow(tr("Font"), font_);
  csv_ = new QCheckBox(tr("Also write the plotted values (CSV beside the figure)"), this);
  csv_->setObjectName("figureCsv");
  form->addRow(QString(), csv_);

  // The window's state, only when asked.
  highlight_ = new QCheckBox(context.selectedTake.isEmpty()
                                 ? tr("Highlight the selected take (none selected)")
                                 : tr("Highlight the selected take (%1)").arg(context.selectedTake),
                             this);
  highlight_->setObjectName("figureHighlight");
  highlight_->setEnabled(!context.selectedTake.isEmpty());
  form->addRow(tr("Selection"), highlight_);
  overlay_ = new QCheckBox(tr("Synthesis overlay"), this);
  overlay_->setObjectName("figureOverlay");
  overlay_->setEnabled(context.haveOverlay && context.options.kind == views::FigureKind::Bands);
  overlay_->setVisible(context.options.kind == views::FigureKind::Bands);
  form->addRow(QString(), overlay_);

  auto* pathRow = new QHBoxLayout();
  path_ = new QLineEdit(context.outputPath, this);
  path_->setObjectName("figurePath");
  auto* browse = new QPushButton(tr("Browse..."), this);
  pathRow->addWidget(path_, 1);
  pathRow->addWidget(browse);
  form->addRow(tr("File"), pathRow);

  // The command that writes the same figure, to script it.
  command_ = new QPlainTextEdit(this);
  command_->setObjectName("figureCommand");
  command_->setReadOnly(true);
  command_->setFont(QFontDatabase::systemFont(QFontDatabase::FixedFont));
  command_->setMinimumHeight(command_->fontMetrics().lineSpacing() * 4);
  layout->addWidget(new QLabel(tr("The same figure from the command line:"), this));
  layout->addWidget(command_);
  note_ = new QLabel(this);
  note_->setWordWrap(true);
  note_->setEnabled(false);
  layout->addWidget(note_);

  auto* buttons = new QDialogButtonBox(QDialogButtonBox::Cancel, this);
  QPushButton* exportButton = buttons->addButton(tr("Export"), QDialogButtonBox::AcceptRole);
  exportButton->setObjectName("figureExportButton");
  exportButton->setDefault(true);
  layout->addWidget(buttons);
  connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
  connect(browse, &QPushButton::clicked, this, &FigureExportDialog::browse);

  // Format from the suggested file's extension.
  const QString suffix = QFileInfo(context.outputPath).suffix().toLower();
  for (int i = 0; i < format_->count(); ++i) {
    const auto f = static_cast<views::ExportFormat>(format_->itemData(i).toInt());
    if (QString::fromLatin1(views::formatExtension(f)).mid(1) == suffix ||
        (suffix == QLatin1String("tiff") && f == views::ExportFormat::Tiff))
      format_->setCurrentIndex(i);
  }

  // A unit change keeps the length: 7 in becomes 177.8 mm.
  connect(unit_, qOverload<int>(&QComboBox::currentIndexChanged), this, [this] {
    const bool mm =
        unit_->currentData().toInt() == static_cast<int>(views::LengthUnit::Millimetres);
    const double factor = mm ? 25.4 : 1.0 / 25.4;
    for (QDoubleSpinBox* box : {width_, height_}) box->setValue(box->value() * factor);
  });
  for (QComboBox* box : {preset_, unit_, format_, legend_, font_})
    connect(box, qOverload<int>(&QComboBox::currentIndexChanged), this,
            &FigureExportDialog::update);
  for (QDoubleSpinBox* box : {width_, height_})
    connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
            &FigureExportDialog::update);
  connect(dpi_, qOverload<int>(&QSpinBox::valueChanged), this, &FigureExportDialog::update);
  for (QCheckBox* box : {title_, subtitle_, csv_, highlight_, overlay_})
    connect(box, &QCheckBox::toggled, this, &FigureExportDialog::update);
  connect(path_, &QLineEdit::textChanged, this, &FigureExportDialog::update);
  update();
}

views::FigureOptions FigureExportDialog::options() const {
  views::FigureOptions o = context_.options;
  o.preset = preset_->currentData().toString().toStdString();
  const bool custom = o.preset == "custom";
  o.unit = static_cast<views::LengthUnit>(unit_->currentData().toInt());
  o.width = custom ? width_->value() : 0.0;
  o.height = custom ? height_->value() : 0.0;
  o.format = static_cast<views::ExportFormat>(format_->currentData().toInt());
  o.dpi = isRaster(o.format) ? dpi_->value() : 0.0;
  o.look.showTitle = title_->isChecked();
  o.look.showSubtitle = subtitle_->isChecked();
  o.look.legend = static_cast<views::LegendPlacement>(legend_->currentData().toInt());
  o.font = font_->currentData().toString().toStdString();
  o.csv = csv_->isChecked();
  o.highlight = highlight_->isChecked() ? context_.selectedTake.toStdString() : std::string();
  return o;
}

QString FigureExportDialog::outputPath() const {
  const std::filesystem::path fixed =
      views::fixFigureExtension(path_->text().trimmed().toStdString(), options().format);
  return QString::fromStdString(fixed.string());
}

bool FigureExportDialog::includeOverlay() const {
  return overlay_->isEnabled() && overlay_->isChecked();
}

QString FigureExportDialog::commandText() const {
  views::FigureSources sources;
  sources.table = context_.tablePath.toStdString();
  if (includeOverlay()) sources.overlay = context_.overlayPath.toStdString();
  return QString::fromStdString(
      views::figureCommandText(options(), sources, outputPath().toStdString()));
}

void FigureExportDialog::update() {
  const bool custom = preset_->currentData().toString() == QLatin1String("custom");
  width_->setEnabled(custom);
  height_->setEnabled(custom);
  unit_->setEnabled(custom);
  dpi_->setEnabled(isRaster(static_cast<views::ExportFormat>(format_->currentData().toInt())));
  command_->setPlainText(commandText());
  QStringList notes;
  notes << tr("The command reads the session's lookup table: File > Save Lookup Table writes it "
              "(%1).")
               .arg(context_.tablePath);
  if (includeOverlay())
    notes << tr("The overlay comes from the synthesis report: Export report... in the Synthesis "
                "panel writes it (%1).")
                 .arg(context_.overlayPath);
  note_->setText(notes.join(QLatin1Char(' ')));
}

void FigureExportDialog::browse() {
  const QString path = QFileDialog::getSaveFileName(this, windowTitle(), path_->text());
  if (!path.isEmpty()) path_->setText(path);
}

}  // namespace stepgraph::studio
