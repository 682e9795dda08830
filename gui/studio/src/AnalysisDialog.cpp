#include "AnalysisDialog.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QScrollArea>
#include <QVBoxLayout>
#include <cstdlib>
#include <stdexcept>

#include "stepgraph/analytics/AnalysisOptionTable.h"

namespace stepgraph::studio {

namespace {

QString groupOf(const QString& key) {
  const int dot = key.indexOf(QLatin1Char('.'));
  return dot < 0 ? QString() : key.left(dot);
}

QString groupTitle(const QString& group) {
  if (group == QLatin1String("contact")) return QObject::tr("Foot contacts");
  if (group == QLatin1String("classes")) return QObject::tr("Step classification");
  if (group == QLatin1String("rest")) return QObject::tr("Rest");
  if (group == QLatin1String("feet")) return QObject::tr("Foot joints (empty: find by name)");
  if (group == QLatin1String("steps")) return QObject::tr("Steps");
  if (group == QLatin1String("phases")) return QObject::tr("Phases");
  if (group == QLatin1String("analysis")) return QObject::tr("Method");
  return group;
}

// Options the Preparation group edits with its own widgets.
bool preparationKey(const std::string& key) {
  return key == "analysis.mirror" || key == "analysis.resample" ||
         key == "analysis.target_frame_time_s";
}

}  // namespace

AnalysisDialog::AnalysisDialog(const AnalysisOptions& options, QWidget* parent)
    : QDialog(parent), options_(options) {
  setWindowTitle(tr("Analysis parameters"));
  setObjectName("analysisDialog");
  auto* layout = new QVBoxLayout(this);

  auto* general = new QGroupBox(tr("Preparation"), this);
  auto* generalForm = new QFormLayout(general);
  mirror_ = new QCheckBox(tr("Add a mirrored copy of every take"), general);
  mirror_->setObjectName("mirror");
  resample_ = new QCheckBox(tr("Resample before detecting steps"), general);
  resample_->setObjectName("resample");
  targetFps_ = new QDoubleSpinBox(general);
  targetFps_->setObjectName("targetFps");
  targetFps_->setRange(10.0, 480.0);
  targetFps_->setDecimals(1);
  targetFps_->setSuffix(tr(" fps"));
  connect(resample_, &QCheckBox::toggled, targetFps_, &QWidget::setEnabled);
  generalForm->addRow(mirror_);
  generalForm->addRow(resample_);
  generalForm->addRow(tr("Analysis frame rate"), targetFps_);
  layout->addWidget(general);

  // One group per section of the option table, in its order; the unit in the label, the
  // documentation and the valid range in the tooltip.
  auto* scroll = new QScrollArea(this);
  scroll->setWidgetResizable(true);
  auto* inner = new QWidget(scroll);
  auto* innerLayout = new QVBoxLayout(inner);
  QMap<QString, QFormLayout*> forms;
  for (const OptionSpec& spec : analysisOptionSpecs()) {
    if (preparationKey(spec.key)) continue;
    const QString key = QString::fromStdString(spec.key);
    const QString group = groupOf(key);
    if (!forms.contains(group)) {
      auto* box = new QGroupBox(groupTitle(group), inner);
      forms[group] = new QFormLayout(box);
      innerLayout->addWidget(box);
    }
    auto* edit = new QLineEdit(inner);
    edit->setObjectName(key);
    QString label = key.mid(group.size() + 1);
    if (!spec.unit.empty()) label += QStringLiteral(" (%1)").arg(QString::fromStdString(spec.unit));
    const std::string range = spec.rangeText();
    edit->setToolTip(QString::fromStdString(spec.doc + (range.empty() ? "" : "; " + range)));
    forms[group]->addRow(label, edit);
    edits_[key] = edit;
  }
  innerLayout->addStretch(1);
  scroll->setWidget(inner);
  layout->addWidget(scroll, 1);

  error_ = new QLabel(this);
  error_->setObjectName("errorLabel");
  error_->setWordWrap(true);
  error_->setStyleSheet(QStringLiteral("color: #b00020"));
  error_->hide();
  layout->addWidget(error_);

  auto* buttons = new QDialogButtonBox(
      QDialogButtonBox::Ok | QDialogButtonBox::Cancel | QDialogButtonBox::RestoreDefaults, this);
  buttons->button(QDialogButtonBox::Ok)->setText(tr("Apply and re-run"));
  connect(buttons, &QDialogButtonBox::accepted, this, &AnalysisDialog::accept);
  connect(buttons, &QDialogButtonBox::rejected, this, &AnalysisDialog::reject);
  connect(buttons->button(QDialogButtonBox::RestoreDefaults), &QPushButton::clicked, this,
          &AnalysisDialog::restoreDefaults);
  layout->addWidget(buttons);
  fill(options_);
  resize(520, 640);
}

void AnalysisDialog::fill(const AnalysisOptions& options) {
  mirror_->setChecked(options.mirror);
  resample_->setChecked(options.resample);
  targetFps_->setValue(options.targetFrameTimeS > 0.0 ? 1.0 / options.targetFrameTimeS : 60.0);
  targetFps_->setEnabled(options.resample);
  // Numbers as people read them (0.0333333, not 0.03333333333333333); a field left as shown
  // keeps the exact value it stands for (accept()), so opening and closing the dialog changes
  // nothing.
  exact_.clear();
  for (const auto& [key, value] : analysisOptionValues(options)) {
    const QString name = QString::fromStdString(key);
    QLineEdit* edit = edits_.value(name);
    if (!edit) continue;
    const OptionSpec* spec = findAnalysisOption(key);
    QString shown = QString::fromStdString(value);
    if (spec && spec->type == OptionType::Number) {
      shown = QString::fromStdString(readableNumber(std::strtod(value.c_str(), nullptr)));
    }
    edit->setText(shown);
    exact_[name] = {shown, QString::fromStdString(value)};
  }
}

void AnalysisDialog::restoreDefaults() {
  AnalysisOptions defaults;
  defaults.tableI = options_.tableI;  // Table I is not an analysis threshold: keep it
  fill(defaults);
  error_->hide();
}

bool AnalysisDialog::applyValues(const AnalysisOptions& base, const QMap<QString, QString>& values,
                                 bool mirror, bool resample, double targetFps, AnalysisOptions& out,
                                 QString& error) {
  AnalysisOptions edited = base;
  edited.mirror = mirror;
  edited.resample = resample;
  if (!(targetFps > 0.0)) {
    error = tr("The analysis frame rate must be positive.");
    return false;
  }
  edited.targetFrameTimeS = 1.0 / targetFps;
  for (auto it = values.cbegin(); it != values.cend(); ++it) {
    try {
      setAnalysisOption(edited, it.key().toStdString(), it.value().trimmed().toStdString());
    } catch (const std::exception& e) {
      error = QString::fromStdString(e.what());
      return false;
    }
  }
  try {
    validateAnalysisOptions(edited);
  } catch (const std::exception& e) {
    error = QString::fromStdString(e.what());
    return false;
  }
  out = std::move(edited);
  return true;
}

void AnalysisDialog::accept() {
  QMap<QString, QString> values;
  for (auto it = edits_.cbegin(); it != edits_.cend(); ++it) {
    const QString text = it.value()->text();
    const auto exact = exact_.constFind(it.key());
    const bool asShown = exact != exact_.cend() && text.trimmed() == exact->first;
    values[it.key()] = asShown ? exact->second : text;
  }
  QString error;
  AnalysisOptions edited;
  if (!applyValues(options_, values, mirror_->isChecked(), resample_->isChecked(),
                   targetFps_->value(), edited, error)) {
    error_->setText(error);
    error_->show();
    return;
  }
  options_ = std::move(edited);
  QDialog::accept();
}

}  // namespace stepgraph::studio
