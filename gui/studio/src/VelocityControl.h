#pragma once
// A velocity input: a spin box and a slider kept in sync, limited to an action's bounds, with
// the bounds shown at the ends of the slider. The slider emits while dragged, so previews can
// update live.

#include <QWidget>

class QDoubleSpinBox;
class QLabel;
class QSlider;

namespace stepgraph::studio {

class VelocityControl : public QWidget {
  Q_OBJECT
 public:
  explicit VelocityControl(const QString& title, QWidget* parent = nullptr);

  /// Limits input to [minMps, maxMps]; keeps the value when inside, else clamps it.
  void setBounds(double minMps, double maxMps, int supportingSteps);
  void clearBounds();  ///< no action selected: disabled
  double valueMps() const;
  void setValueMps(double valueMps);
  double minMps() const { return minMps_; }
  double maxMps() const { return maxMps_; }
  QSlider* slider() const { return slider_; }
  QDoubleSpinBox* spinBox() const { return spin_; }

 signals:
  /// Emitted on every change; `final` is false while the slider is being dragged.
  void valueChanged(double valueMps, bool final);

 private:
  int toSlider(double valueMps) const;
  double fromSlider(int position) const;

  static constexpr int kSliderSteps = 1000;
  double minMps_ = 0.0, maxMps_ = 1.0;
  QDoubleSpinBox* spin_ = nullptr;
  QSlider* slider_ = nullptr;
  QLabel* boundsLabel_ = nullptr;  ///< how many steps support the bounds
  QLabel* minLabel_ = nullptr;
  QLabel* maxLabel_ = nullptr;
};

}  // namespace stepgraph::studio
