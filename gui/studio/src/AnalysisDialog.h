#pragma once
// The analysis parameters: every option of the core's option table (AnalysisOptionTable.h:
// contact, classification and rest thresholds, foot joint names, phases, the method), with
// mirroring and resampling up front. The form is generated from the table, so a new option
// appears here without a change to the studio, validated as everywhere else.

#include <QDialog>
#include <QMap>
#include <QPair>

#include "stepgraph/analytics/Analysis.h"

class QCheckBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace stepgraph::studio {

class AnalysisDialog : public QDialog {
  Q_OBJECT
 public:
  explicit AnalysisDialog(const AnalysisOptions& options, QWidget* parent = nullptr);

  /// The edited options (valid after accept()).
  const AnalysisOptions& options() const { return options_; }

  /// Applies text values to a copy of `base`; returns false and fills `error` (naming the key)
  /// when a value is rejected by the core.
  static bool applyValues(const AnalysisOptions& base, const QMap<QString, QString>& values,
                          bool mirror, bool resample, double targetFps, AnalysisOptions& out,
                          QString& error);

 public slots:
  void accept() override;
  void restoreDefaults();

 private:
  void fill(const AnalysisOptions& options);

  AnalysisOptions options_;
  QMap<QString, QLineEdit*> edits_;
  /// Per field: the text shown and the exact value it stands for.
  QMap<QString, QPair<QString, QString>> exact_;
  QCheckBox* mirror_ = nullptr;
  QCheckBox* resample_ = nullptr;
  QDoubleSpinBox* targetFps_ = nullptr;
  QLabel* error_ = nullptr;
};

}  // namespace stepgraph::studio
