#include "PlaybackPanel.h"

#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkRenderer.h>
#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPainter>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <algorithm>
#include <functional>

#include "ContactTrack.h"
#include "Timeline.h"
#include "VtkHost.h"
#include "stepgraph/views/Export.h"

namespace stepgraph::studio {

namespace {

/// A one-line label that gives up width before the controls beside it do: it draws as much of
/// its text as fits, with an ellipsis, and keeps the whole text in its tooltip.
class ElidedLabel : public QLabel {
 public:
  using QLabel::QLabel;
  QSize minimumSizeHint() const override { return {0, QLabel::minimumSizeHint().height()}; }

 protected:
  void paintEvent(QPaintEvent*) override {
    QPainter painter(this);
    const QString shown = fontMetrics().elidedText(text(), Qt::ElideRight, contentsRect().width());
    painter.drawText(contentsRect(), Qt::AlignVCenter | Qt::AlignLeft, shown);
  }
};

}  // namespace

PlaybackPanel::PlaybackPanel(QWidget* parent)
    : QWidget(parent), view_(std::make_unique<views::SkeletonView>()) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  layout->setSpacing(0);

  auto* bar = new QWidget(this);
  auto* barLayout = new QHBoxLayout(bar);
  barLayout->setContentsMargins(4, 2, 4, 2);
  auto addBox = [this, bar, barLayout](const QString& text, const char* name, bool on) {
    auto* box = new QCheckBox(text, bar);
    box->setObjectName(name);
    box->setChecked(on);
    barLayout->addWidget(box);
    connect(box, &QCheckBox::toggled, this, &PlaybackPanel::applyOptions);
    return box;
  };
  follow_ = addBox(tr("Follow root"), "followRoot", true);
  follow_->setToolTip(
      tr("The camera follows the root. Off: a fixed camera you can orbit with "
         "the mouse"));
  connect(follow_, &QCheckBox::toggled, this, &PlaybackPanel::followRootChanged);
  contacts_ = addBox(tr("Contacts"), "showContacts", true);
  trail_ = addBox(tr("Root trail"), "showTrail", true);
  labels_ = addBox(tr("Labels"), "showLabels", true);
  barLayout->addStretch(1);
  layout->addWidget(bar);
  // Its own row under the options: beside them it was cut to "step 4: left ..." in a 1024 px
  // window.
  stepLabel_ = new ElidedLabel(this);
  stepLabel_->setObjectName("stepReadout");
  stepLabel_->setToolTip(tr("The step of the first character at the current frame"));
  stepLabel_->setContentsMargins(6, 0, 6, 2);
  stepLabel_->setFixedHeight(stepLabel_->fontMetrics().height() + 2);  // the 3D view keeps its size
  layout->addWidget(stepLabel_);

  stack_ = new QStackedWidget(this);
  auto* placeholder =
      new QLabel(tr("Select a take in the session browser, or synthesise a transition."), stack_);
  placeholder->setAlignment(Qt::AlignCenter);
  placeholder->setObjectName("placeholder");
  host_ = new VtkHost(*view_, stack_);
  stack_->addWidget(placeholder);
  stack_->addWidget(host_);
  layout->addWidget(stack_, 1);

  // Always there (empty for a synthesis), so that the 3D view keeps its size.
  track_ = new ContactTrack(this);
  layout->addWidget(track_);
  timeline_ = new Timeline(this);
  layout->addWidget(timeline_);
  connect(timeline_, &Timeline::frameChanged, this, &PlaybackPanel::showFrame);
  connect(track_, &ContactTrack::frameClicked, this, [this](int frame) {
    timeline_->pause();
    timeline_->setFrame(frame);
  });
  applyOptions();
}

// The host detaches the view when destroyed: it must go before the view.
PlaybackPanel::~PlaybackPanel() {
  delete host_;
}

void PlaybackPanel::applyOptions() {
  views::SkeletonViewOptions options = view_->options();
  // Switching the camera mode frames the scene afresh; other options keep a free camera.
  if (options.followRoot != follow_->isChecked()) freeCameraReady_ = false;
  options.followRoot = follow_->isChecked();
  options.showContacts = contacts_->isChecked();
  options.showTrail = trail_->isChecked();
  options.showLabels = labels_->isChecked();
  // Further characters are comparisons (the nearest real take beside a synthesis): each starts
  // where the first does, sets off on its heading, and walks one lane to the side, wherever
  // and whichever way it was captured.
  options.alignStarts = true;
  options.laneSpacingM = kLaneSpacingM;
  keepingFreeCamera([&] {
    view_->setOptions(options);
    if (hasCharacters()) view_->update();
  });
  if (hasCharacters()) host_->refresh();
}

void PlaybackPanel::keepingFreeCamera(const std::function<void()>& change) {
  if (follow_->isChecked() || !freeCameraReady_) {
    change();
    freeCameraReady_ = !follow_->isChecked() && hasCharacters();
    return;
  }
  // Free camera: the view frames the whole path once; after that the camera is the user's
  // (orbit, pan, zoom with the mouse), so it survives frame changes and option toggles.
  vtkNew<vtkCamera> saved;
  saved->DeepCopy(view_->renderer()->GetActiveCamera());
  change();
  view_->renderer()->GetActiveCamera()->DeepCopy(saved);
  view_->renderer()->ResetCameraClippingRange();
}

void PlaybackPanel::setFollowRoot(bool follow) {
  follow_->setChecked(follow);
}

bool PlaybackPanel::followRoot() const {
  return follow_->isChecked();
}

void PlaybackPanel::clear() {
  timeline_->pause();
  characters_.clear();
  view_->clearCharacters();
  timeline_->setClip(0, 1.0 / 60.0);
  track_->setContent(std::nullopt);
  stack_->setCurrentIndex(0);
  stepLabel_->clear();
  lastStep_ = -2;
}

void PlaybackPanel::setCharacters(std::vector<PlaybackCharacter> characters, bool keepFrame) {
  const int frame = keepFrame ? timeline_->frame() : 0;
  view_->clearCharacters();
  characters_.clear();
  for (PlaybackCharacter& character : characters) {
    if (!character.motion || character.motion->frameCount() == 0) continue;
    views::CharacterStyle style;
    style.label = character.label.toStdString();
    style.offsetM = character.offsetM;
    const int index = view_->addCharacter(*character.motion, style);
    if (character.contacts) {
      try {
        view_->setContacts(index, *character.contacts);
      } catch (const std::exception&) {
        character.contacts.reset();  // flags from another frame rate: show no contacts
      }
    }
    if (character.markers) {
      try {
        view_->setMarkers(index, *character.markers);
      } catch (const std::exception&) {
        character.markers.reset();  // frames of another motion: show the marker skeleton
      }
    }
    characters_.push_back(std::move(character));
  }
  if (characters_.empty()) {
    clear();
    return;
  }
  stack_->setCurrentIndex(1);
  lastStep_ = -2;
  freeCameraReady_ = false;
  const bool playing = timeline_->isPlaying();
  timeline_->pause();
  timeline_->setFrame(0);
  timeline_->setClip(view_->frameCount(), view_->frameTimeS());
  timeline_->setFrame(std::min(frame, view_->frameCount() - 1));
  track_->setContent(characters_.front().track);
  showFrame(timeline_->frame());
  if (playing && keepFrame) timeline_->play();
}

bool PlaybackPanel::hasEvents() const {
  return !characters_.empty() && characters_.front().track &&
         !characters_.front().track->events.empty();
}

bool PlaybackPanel::seekToEvent(bool forward) {
  if (!hasEvents()) return false;
  // The first character is the timeline's clock: its analysis frames are timeline frames.
  const int now = timeline_->frame();
  std::optional<int> target;
  for (const LabEventTick& e : characters_.front().track->events) {
    if (forward && e.frame > now && (!target || e.frame < *target)) target = e.frame;
    if (!forward && e.frame < now && (!target || e.frame > *target)) target = e.frame;
  }
  if (!target) return false;
  timeline_->pause();
  timeline_->setFrame(*target);
  return true;
}

void PlaybackPanel::setMarkerLinks(bool on) {
  if (on == markerLinks()) return;
  views::SkeletonViewOptions options = view_->options();
  options.showMarkerLinks = on;
  keepingFreeCamera([&] {
    view_->setOptions(options);
    if (hasCharacters()) view_->update();
  });
  if (hasCharacters()) host_->refresh();
}

int PlaybackPanel::currentStep() const {
  if (characters_.empty()) return -1;
  const auto& steps = characters_.front().steps;
  const int frame = view_->characterFrame(0, timeline_->frame());
  for (size_t i = 0; i < steps.size(); ++i) {
    if (frame >= steps[i].startFrame && frame < steps[i].endFrame) return static_cast<int>(i);
  }
  return -1;
}

void PlaybackPanel::seekToStep(int stepIndex) {
  if (characters_.empty()) return;
  const auto& steps = characters_.front().steps;
  if (stepIndex < 0 || stepIndex >= static_cast<int>(steps.size())) return;
  timeline_->pause();
  // The first character is the timeline's clock: its frames are timeline frames.
  timeline_->setFrame(steps[static_cast<size_t>(stepIndex)].startFrame);
}

void PlaybackPanel::showFrame(int frame) {
  if (characters_.empty()) return;
  keepingFreeCamera([&] { view_->setFrame(frame); });
  host_->refresh();
  track_->setFrame(frame);
  const int step = currentStep();
  if (step != lastStep_) {
    lastStep_ = step;
    QString text = tr("between steps");
    if (step >= 0) {
      const PlaybackCharacter& first = characters_.front();
      const Step& s = first.steps[static_cast<size_t>(step)];
      text = tr("step %1: %2 foot").arg(step).arg(QString::fromLatin1(footName(s.foot)));
      if (static_cast<size_t>(step) < first.stepActions.size() &&
          !first.stepActions[static_cast<size_t>(step)].empty())
        text += QStringLiteral(", ") +
                QString::fromStdString(first.stepActions[static_cast<size_t>(step)]);
      text += tr(", %1 m/s").arg(s.speedMps, 0, 'f', 2);
    }
    stepLabel_->setText(text);
    stepLabel_->setToolTip(text + tr("\n(the step of the first character at this frame)"));
  }
  emit frameChanged(frame);
}

views::ImageSize PlaybackPanel::viewSizePx() const {
  const double ratio = host_->devicePixelRatioF();
  return {std::max(16, static_cast<int>(host_->width() * ratio)),
          std::max(16, static_cast<int>(host_->height() * ratio))};
}

void PlaybackPanel::exportFramePng(const std::filesystem::path& path,
                                   std::optional<views::ImageSize> sizePx) {
  views::ExportOptions options;
  options.size = sizePx ? *sizePx : viewSizePx();
  views::exportPng(*view_, path, options);
  host_->refresh();
}

}  // namespace stepgraph::studio
