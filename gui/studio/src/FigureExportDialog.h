#pragma once
// File > Export > ... Figure: the studio's side of the one figure model (views/Figure.h) that
// `stepgraph render` uses. The dialog fills a views::FigureOptions (preset column, page, slide
// or a custom width and height in inches or millimetres, DPI, format PNG/TIFF/SVG/PDF/EPS,
// title, legend, font, CSV) and shows the `stepgraph render` command that writes the same
// figure. Nothing of the window's state goes into the figure unless asked: the selected take
// is highlighted only when "Highlight" is ticked, the synthesis overlay only when "Overlay" is.

#include <QDialog>
#include <QString>

#include "stepgraph/views/Figure.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QPlainTextEdit;
class QSpinBox;

namespace stepgraph::studio {

class FigureExportDialog : public QDialog {
  Q_OBJECT
 public:
  /// What the window knows of the figure to export.
  struct Context {
    views::FigureOptions options;  ///< kind, transition and the chart's drawing options
    QString selectedTake;          ///< TakeRef name of the selected take ("" when none)
    bool haveOverlay = false;      ///< a synthesis of this transition exists (bands)
    QString tablePath;             ///< the lookup table the command reads (may not exist yet)
    QString overlayPath;           ///< the synthesis report the command reads
    QString outputPath;            ///< suggested output (its extension is the format's)
  };

  explicit FigureExportDialog(const Context& context, QWidget* parent = nullptr);

  /// The figure as entered (validated by render when exported).
  views::FigureOptions options() const;
  /// The output path with the chosen format's extension.
  QString outputPath() const;
  bool includeOverlay() const;
  /// The `stepgraph render ...` line that writes the same figure (shell-quoted).
  QString commandText() const;

 private:
  void update();
  void browse();

  Context context_;
  QComboBox* preset_ = nullptr;
  QDoubleSpinBox* width_ = nullptr;
  QDoubleSpinBox* height_ = nullptr;
  QComboBox* unit_ = nullptr;
  QSpinBox* dpi_ = nullptr;
  QComboBox* format_ = nullptr;
  QCheckBox* title_ = nullptr;
  QCheckBox* subtitle_ = nullptr;
  QComboBox* legend_ = nullptr;
  QComboBox* font_ = nullptr;
  QCheckBox* csv_ = nullptr;
  QCheckBox* highlight_ = nullptr;
  QCheckBox* overlay_ = nullptr;
  QLineEdit* path_ = nullptr;
  QPlainTextEdit* command_ = nullptr;
  QLabel* note_ = nullptr;
};

}  // namespace stepgraph::studio
