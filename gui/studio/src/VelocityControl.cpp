#include "VelocityControl.h"

#include <QDoubleSpinBox>
#include <QGridLayout>
#include <QLabel>
#include <QSignalBlocker>
#include <QSlider>
#include <algorithm>
#include <cmath>
#include <initializer_list>

namespace stepgraph::studio {

VelocityControl::VelocityControl(const QString& title, QWidget* parent) : QWidget(parent) {
  auto* layout = new QGridLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setVerticalSpacing(2);
  auto* label = new QLabel(title, this);
  spin_ = new QDoubleSpinBox(this);
  spin_->setDecimals(2);
  spin_->setSingleStep(0.05);
  spin_->setSuffix(QStringLiteral(" m/s"));
  spin_->setKeyboardTracking(false);
  slider_ = new QSlider(Qt::Horizontal, this);
  slider_->setRange(0, kSliderSteps);
  // The bounds sit at the ends of the slider, where they limit it.
  minLabel_ = new QLabel(this);
  minLabel_->setObjectName("minBound");
  maxLabel_ = new QLabel(this);
  maxLabel_->setObjectName("maxBound");
  boundsLabel_ = new QLabel(this);
  boundsLabel_->setObjectName("boundsLabel");
  for (QLabel* l : {minLabel_, maxLabel_, boundsLabel_}) l->setEnabled(false);  // greyed: info
  label->setBuddy(spin_);
  layout->addWidget(label, 0, 0);
  layout->addWidget(boundsLabel_, 0, 1, Qt::AlignRight);
  layout->addWidget(spin_, 0, 2, 1, 2);
  layout->addWidget(minLabel_, 1, 0, Qt::AlignLeft);
  layout->addWidget(slider_, 1, 1, 1, 2);
  layout->addWidget(maxLabel_, 1, 3, Qt::AlignRight);
  layout->setColumnStretch(1, 1);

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
  minLabel_->setText(QString::number(minMps_, 'f', 2));
  maxLabel_->setText(QString::number(maxMps_, 'f', 2));
  boundsLabel_->setText(tr("%n step(s)", nullptr, supportingSteps));
  const QString tip = tr("The action's velocity bounds in the lookup table: %1 - %2 m/s, from "
                         "%3 classified steps")
                          .arg(minMps_, 0, 'f', 2)
                          .arg(maxMps_, 0, 'f', 2)
                          .arg(supportingSteps);
  for (QWidget* w :
       std::initializer_list<QWidget*>{slider_, spin_, minLabel_, maxLabel_, boundsLabel_})
    w->setToolTip(tip);
  setEnabled(true);
}

void VelocityControl::clearBounds() {
  minLabel_->clear();
  maxLabel_->clear();
  boundsLabel_->setText(tr("no bounds"));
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
