#include "VelocityControl.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <algorithm>
#include <cmath>

namespace stepgraph::studio {

VelocityControl::VelocityControl(const QString& title, QWidget* parent) : QWidget(parent) {
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  auto* label = new QLabel(title, this);
  spin_ = new QDoubleSpinBox(this);
  spin_->setDecimals(2);
  spin_->setSingleStep(0.05);
  spin_->setSuffix(QStringLiteral(" m/s"));
  spin_->setKeyboardTracking(false);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, kSliderSteps);
  boundsLabel_ = new QLabel(this);
  boundsLabel_->setObjectName("boundsLabel");
  boundsLabel_->setEnabled(false);  // greyed: informative, not an input
  label->setBuddy(spin_);
  layout->addWidget(label, 0, 0);
  layout->addWidget(spin_, 0, 1);
  layout->addWidget(slider_, 1, 0, 1, 2);
  layout->addWidget(boundsLabel_, 2, 0, 1, 2);

  connect(spin_, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this](double v) {
    {
      const QSignalBlocker block(slider_);
      slider_->setValue(toSlider(v));
    }
    emit valueChanged(v, true);
  });
  connect(slider_, &QSlider::valueChanged, this, [this](int position) {
    const double v = fromSlider(position);
    {
      const QSignalBlocker block(spin_);
      spin_->setValue(v);
    }
    emit valueChanged(spin_->value(), !slider_->isSliderDown());
  });
  connect(slider_, &QSlider::sliderReleased, this,
          [this] { emit valueChanged(spin_->value(), true); });
  clearBounds();
}

void VelocityControl::setBounds(double minMps, double maxMps, int supportingSteps) {
  if (maxMps < minMps) std::swap(minMps, maxMps);
  minMps_ = minMps;
  maxMps_ = std::max(maxMps, minMps + 1e-6);
  const double old = spin_->value();
  {
    const QSignalBlocker blockSpin(spin_);
    const QSignalBlocker blockSlider(slider_);
    spin_->setRange(minMps_, maxMps_);
    spin_->setValue(std::clamp(old, minMps_, maxMps_));
    slider_->setValue(toSlider(spin_->value()));
  }
  boundsLabel_->setText(tr("bounds %1 - %2 m/s (%3 steps)")
                            .arg(minMps_, 0, 'f', 2)
                            .arg(maxMps_, 0, 'f', 2)
                            .arg(supportingSteps));
  setEnabled(true);
}

void VelocityControl::clearBounds() {
  boundsLabel_->setText(tr("no bounds: choose an action"));
  setEnabled(false);
}

double VelocityControl::valueMps() const {
  return spin_->value();
}

void VelocityControl::setValueMps(double valueMps) {
  spin_->setValue(valueMps);
}

int VelocityControl::toSlider(double valueMps) const {
  const double t = (valueMps - minMps_) / (maxMps_ - minMps_);
  return static_cast<int>(std::lround(std::clamp(t, 0.0, 1.0) * kSliderSteps));
}

double VelocityControl::fromSlider(int position) const {
  return minMps_ + (maxMps_ - minMps_) * position / static_cast<double>(kSliderSteps);
}

}  // namespace stepgraph::studio
