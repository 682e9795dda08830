#include "ContactTrack.h"

#include <QHelpEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QToolTip>
#include <algorithm>
#include <cmath>

namespace stepgraph::studio {

namespace {

constexpr int kGutterPx = 44;  // the row labels
constexpr int kMarginPx = 3;
constexpr int kRowPx = 15;
constexpr int kGapPx = 4;
constexpr int kHandlePx = 4;  // how near an end a press grabs it

// The 3D view's contact colour (views::Theme::contact), so the two read as one thing.
const QColor kContact(0xd5, 0x5e, 0x00);
const QColor kEditedOutline(0x20, 0x20, 0x20);
const QColor kSelection(0x00, 0x72, 0xb2);
// Lab events: told apart by shape first (filled down / hollow up), colour second.
const QColor kStrikeTick(0x1a, 0x1a, 0x1a);
const QColor kOffTick(0x88, 0x22, 0x55);
constexpr int kLegendPx = 13;
constexpr int kTickHalfPx = 4;  // half the triangle's width, and how near a hover finds it

bool onRow(const LabEventTick& t, Foot foot) {
  return t.side == EventSide::None || (t.side == EventSide::Left) == (foot == Foot::Left);
}

// A triangle at x pointing down from `top` (a strike) or up from `bottom` (a foot off).
QPolygon tickShape(int x, int top, int bottom, bool strike) {
  const int h = kTickHalfPx + 1;
  if (strike)
    return QPolygon(
        {QPoint(x - kTickHalfPx, top), QPoint(x + kTickHalfPx, top), QPoint(x, top + h)});
  return QPolygon(
      {QPoint(x - kTickHalfPx, bottom), QPoint(x + kTickHalfPx, bottom), QPoint(x, bottom - h)});
}

void drawTick(QPainter& p, int x, int top, int bottom, GaitEventKind kind) {
  const bool strike = kind != GaitEventKind::FootOff;
  const QColor colour = strike ? kStrikeTick : kOffTick;
  p.setPen(QPen(colour, 1, strike ? Qt::SolidLine : Qt::DashLine));
  p.drawLine(x, top, x, bottom);
  p.setPen(QPen(colour, 1.2));
  p.setBrush(strike ? QBrush(colour) : QBrush(Qt::white));
  p.drawPolygon(tickShape(x, top, bottom, strike));
  p.setBrush(Qt::NoBrush);
}

bool sameInterval(const ContactInterval& a, const ContactInterval& b) {
  return a.first == b.first && a.last == b.last;
}

bool listed(const std::vector<ContactInterval>& list, const ContactInterval& c) {
  return std::any_of(list.begin(), list.end(),
                     [&](const ContactInterval& x) { return sameInterval(x, c); });
}

}  // namespace

ContactTrack::ContactTrack(QWidget* parent) : QWidget(parent) {
  setObjectName("contactTrack");
  setMouseTracking(true);
  setSizePolicy(QSizePolicy::Expanding, QSizePolicy::Fixed);
  setToolTip(
      tr("Foot contacts: drag an end to move it, drag across empty frames to select a "
         "range (Edit > Add Contact, A), click a contact to select it (Edit > Remove "
         "Contact, Delete)"));
}

QSize ContactTrack::sizeHint() const {
  return {400, 2 * kMarginPx + 2 * kRowPx + kGapPx + (showsLegend() ? kLegendPx : 0)};
}

bool ContactTrack::showsLegend() const {
  return content_ && (!content_->events.empty() || content_->eventsOutside > 0);
}

QSize ContactTrack::minimumSizeHint() const {
  return {120, sizeHint().height()};
}

void ContactTrack::setContent(std::optional<ContactTrackContent> content) {
  content_ = std::move(content);
  range_.reset();
  selected_.reset();
  drag_ = Drag::None;
  updateGeometry();  // the legend row comes and goes with the lab events
  emit selectionChanged();
  update();
}

void ContactTrack::setEditable(bool editable) {
  if (editable == editable_) return;
  editable_ = editable;
  if (!editable_) drag_ = Drag::None;
  update();
}

void ContactTrack::setFrame(int frame) {
  if (frame == frame_) return;
  frame_ = frame;
  update();
}

QRect ContactTrack::plotRect() const {
  return QRect(kGutterPx, kMarginPx, std::max(1, width() - kGutterPx - kMarginPx),
               2 * kRowPx + kGapPx);
}

int ContactTrack::xForFrame(int frame) const {
  const QRect r = plotRect();
  const int n = content_ ? std::max(1, content_->frameCount) : 1;
  return r.left() + static_cast<int>(std::lround((frame + 0.5) * r.width() / n));
}

int ContactTrack::frameAt(int x) const {
  const QRect r = plotRect();
  const int n = content_ ? std::max(1, content_->frameCount) : 1;
  const int frame =
      static_cast<int>(std::floor((x - r.left()) * static_cast<double>(n) / r.width()));
  return std::clamp(frame, 0, n - 1);
}

int ContactTrack::edgeX(int frame) const {
  const QRect r = plotRect();
  const int n = content_ ? std::max(1, content_->frameCount) : 1;
  return r.left() + static_cast<int>(std::lround(frame * static_cast<double>(r.width()) / n));
}

QPoint ContactTrack::endPoint(Foot foot, const ContactInterval& contact, bool last) const {
  return {last ? edgeX(contact.last + 1) - 1 : edgeX(contact.first) + 1, rowY(foot)};
}

int ContactTrack::rowY(Foot foot) const {
  const QRect r = plotRect();
  return r.top() + (foot == Foot::Left ? kRowPx / 2 : kRowPx + kGapPx + kRowPx / 2);
}

std::optional<Foot> ContactTrack::footAt(int y) const {
  const QRect r = plotRect();
  if (y < r.top() - kMarginPx || y > r.bottom() + kMarginPx) return std::nullopt;
  return y < r.top() + kRowPx + kGapPx / 2 ? Foot::Left : Foot::Right;
}

const std::vector<ContactInterval>& ContactTrack::contacts(Foot foot) const {
  static const std::vector<ContactInterval> none;
  if (!content_) return none;
  return foot == Foot::Left ? content_->left : content_->right;
}

std::optional<ContactInterval> ContactTrack::contactAt(Foot foot, int x, Drag* end) const {
  if (end) *end = Drag::None;
  for (const ContactInterval& c : contacts(foot)) {
    const int x0 = edgeX(c.first), x1 = edgeX(c.last + 1);
    if (x < x0 - kHandlePx || x > x1 + kHandlePx) continue;
    if (end) {
      // The nearer end, when the contact is too narrow for both handles.
      if (std::abs(x - x0) <= kHandlePx && std::abs(x - x0) <= std::abs(x - x1)) {
        *end = Drag::First;
      } else if (std::abs(x - x1) <= kHandlePx) {
        *end = Drag::Last;
      } else if (x < x0 || x > x1) {
        continue;  // beside the contact, not on it
      }
    } else if (x < x0 || x > x1) {
      continue;
    }
    return c;
  }
  return std::nullopt;
}

void ContactTrack::mousePressEvent(QMouseEvent* event) {
  if (!content_ || event->button() != Qt::LeftButton) return;
  const std::optional<Foot> foot = footAt(event->pos().y());
  if (!foot || event->pos().x() < kGutterPx) return;
  const int frame = frameAt(event->pos().x());
  Drag end = Drag::None;
  const std::optional<ContactInterval> contact = contactAt(*foot, event->pos().x(), &end);
  moved_ = false;
  dragFoot_ = *foot;
  dragFrame_ = frame;
  if (editable_ && contact && end != Drag::None) {
    drag_ = end;
    dragContact_ = *contact;
    return;
  }
  if (contact) {
    selected_ = Selected{*foot, *contact};
    range_.reset();
    drag_ = Drag::None;
    emit selectionChanged();
    emit frameClicked(frame);
    update();
    return;
  }
  selected_.reset();
  range_.reset();
  drag_ = editable_ ? Drag::Range : Drag::None;
  dragAnchor_ = frame;
  emit selectionChanged();
  emit frameClicked(frame);
  update();
}

void ContactTrack::mouseMoveEvent(QMouseEvent* event) {
  if (!content_) return;
  if (drag_ == Drag::None) {
    // Show where an end can be grabbed.
    Drag end = Drag::None;
    const std::optional<Foot> foot = footAt(event->pos().y());
    if (editable_ && foot) contactAt(*foot, event->pos().x(), &end);
    setCursor(end == Drag::None ? Qt::ArrowCursor : Qt::SizeHorCursor);
    return;
  }
  const int frame = frameAt(event->pos().x());
  if (frame == dragFrame_) return;
  dragFrame_ = frame;
  moved_ = true;
  if (drag_ == Drag::Range) {
    range_ = Range{dragFoot_, std::min(dragAnchor_, frame), std::max(dragAnchor_, frame)};
    emit selectionChanged();
  }
  update();
}

void ContactTrack::mouseReleaseEvent(QMouseEvent* event) {
  if (event->button() != Qt::LeftButton || drag_ == Drag::None) return;
  const Drag drag = drag_;
  drag_ = Drag::None;
  if (drag == Drag::First || drag == Drag::Last) {
    const int first =
        drag == Drag::First ? std::min(dragFrame_, dragContact_.last) : dragContact_.first;
    const int last =
        drag == Drag::Last ? std::max(dragFrame_, dragContact_.first) : dragContact_.last;
    if (moved_ && (first != dragContact_.first || last != dragContact_.last))
      emit contactResized(dragFoot_, dragContact_, first, last);
  }
  update();
}

bool ContactTrack::event(QEvent* event) {
  if (event->type() != QEvent::ToolTip || !content_) return QWidget::event(event);
  const auto* help = static_cast<QHelpEvent*>(event);
  QToolTip::showText(help->globalPos(), toolTipAt(help->pos()), this);
  return true;
}

QString ContactTrack::eventText(const LabEventTick& tick, Foot row) const {
  const bool strike = tick.kind == GaitEventKind::FootStrike;
  const bool off = tick.kind == GaitEventKind::FootOff;
  QString text = tr("lab event %1 (%2): %3 at %4 s, file frame %5, frame %6")
                     .arg(strike ? tr("foot strike")
                          : off  ? tr("foot off")
                                 : tr("(other)"))
                     .arg(QString::fromStdString(tick.label))
                     .arg(QString::fromLatin1(
                         tick.side == EventSide::None ? "no side" : eventSideName(tick.side)))
                     .arg(tick.timeS, 0, 'f', 3)
                     .arg(tick.fileFrame)
                     .arg(tick.frame);
  if (!strike && !off) return text;
  // The detected event of the same foot nearest it: a contact's start for a strike, its end
  // for a foot off (what inspect --events compares).
  std::optional<int> nearest;
  for (const ContactInterval& c : contacts(row)) {
    const int at = strike ? c.first : c.last + 1;
    if (!nearest || std::abs(at - tick.frame) < std::abs(*nearest - tick.frame)) nearest = at;
  }
  if (nearest) {
    text += tr("; detected %1 nearest: frame %2 (%3%4 frames)")
                .arg(strike ? tr("strike") : tr("contact end"))
                .arg(*nearest)
                .arg(*nearest >= tick.frame ? QStringLiteral("+") : QString())
                .arg(*nearest - tick.frame);
  }
  return text;
}

QString ContactTrack::toolTipAt(const QPoint& pos) const {
  if (!content_) return toolTip();
  const std::optional<Foot> foot = footAt(pos.y());
  QString text;
  if (foot) {
    const int x = pos.x();
    // A lab event's tick first: it sits on top of the contacts.
    for (const LabEventTick& t : content_->events) {
      if (onRow(t, *foot) && std::abs(xForFrame(t.frame) - x) <= kTickHalfPx) {
        text += (text.isEmpty() ? QString() : QStringLiteral("\n")) + eventText(t, *foot);
      }
    }
    if (!text.isEmpty()) return text;
    std::optional<ContactInterval> c = contactAt(*foot, x, nullptr);
    QString kind;
    if (c) {
      const auto& edited = *foot == Foot::Left ? content_->editedLeft : content_->editedRight;
      kind = listed(edited, *c) ? tr("set by an annotation") : tr("detected");
    } else {
      const auto& removed = *foot == Foot::Left ? content_->removedLeft : content_->removedRight;
      const int frame = frameAt(x);
      for (const ContactInterval& r : removed) {
        if (frame >= r.first && frame <= r.last) c = r;
      }
      if (c) kind = tr("detected, removed by an annotation");
    }
    if (c) {
      text = tr("%1 contact, frames %2-%3")
                 .arg(QString::fromLatin1(footName(*foot)))
                 .arg(c->first)
                 .arg(c->last);
      if (content_->sourceFrames) {
        int a = 0, b = 0;
        content_->sourceFrames->toFileRange(c->first, c->last, a, b);
        text += tr(" (file frames %1-%2)").arg(a).arg(b);
      }
      text += QStringLiteral(": ") + kind;
    }
  } else if (showsLegend() && pos.y() > plotRect().bottom()) {
    text = tr("Lab events from the file: a filled triangle from the top of a foot's row is a "
              "foot strike, a hollow one from its bottom a foot off. %1 of the file's events "
              "lie outside the analysed frames.")
               .arg(content_->eventsOutside);
  }
  if (text.isEmpty()) text = toolTip();
  return text;
}

void ContactTrack::paintEvent(QPaintEvent*) {
  QPainter p(this);
  p.fillRect(rect(), palette().window());
  const QRect r = plotRect();
  p.setPen(palette().color(QPalette::WindowText));
  QFont font = p.font();
  font.setPointSizeF(font.pointSizeF() * 0.85);
  p.setFont(font);
  for (const Foot foot : {Foot::Left, Foot::Right}) {
    const QRect row(r.left(), rowY(foot) - kRowPx / 2, r.width(), kRowPx);
    p.fillRect(row, palette().base());
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(QRect(0, row.top(), kGutterPx - 4, kRowPx), Qt::AlignRight | Qt::AlignVCenter,
               foot == Foot::Left ? tr("left") : tr("right"));
  }
  paintedTicks_ = 0;
  if (!content_) return;
  const int n = std::max(1, content_->frameCount);
  auto span = [&](Foot foot, int first, int last, int inset) {
    const int x0 = edgeX(first), x1 = edgeX(last + 1);
    return QRect(x0, rowY(foot) - kRowPx / 2 + inset, std::max(2, x1 - x0), kRowPx - 2 * inset);
  };
  const QColor fill = editable_ ? kContact : kContact.lighter(140);
  for (const Foot foot : {Foot::Left, Foot::Right}) {
    const auto& edited = foot == Foot::Left ? content_->editedLeft : content_->editedRight;
    const auto& removed = foot == Foot::Left ? content_->removedLeft : content_->removedRight;
    p.setBrush(Qt::NoBrush);
    p.setPen(QPen(kContact, 1, Qt::DashLine));
    for (const ContactInterval& c : removed) p.drawRect(span(foot, c.first, c.last, 2));
    for (const ContactInterval& c : contacts(foot)) {
      const bool dragged = drag_ != Drag::None && drag_ != Drag::Range && dragFoot_ == foot &&
                           sameInterval(c, dragContact_);
      int first = c.first, last = c.last;
      if (dragged) {
        first = drag_ == Drag::First ? std::min(dragFrame_, c.last) : c.first;
        last = drag_ == Drag::Last ? std::max(dragFrame_, c.first) : c.last;
      }
      const QRect box = span(foot, first, last, 1);
      p.fillRect(box, dragged ? fill.lighter(120) : fill);
      if (listed(edited, c)) {
        p.setPen(QPen(kEditedOutline, 2));
        p.drawRect(box.adjusted(1, 1, -1, -1));
      }
      if (selected_ && selected_->foot == foot && sameInterval(selected_->contact, c)) {
        p.setPen(QPen(kSelection, 2));
        p.drawRect(box.adjusted(-1, -1, 1, 1));
      }
    }
  }
  if (range_) {
    QColor shade = kSelection;
    shade.setAlpha(70);
    const QRect box = span(range_->foot, range_->first, range_->last, 0);
    p.fillRect(box, shade);
    p.setPen(QPen(kSelection, 1));
    p.drawRect(box);
  }
  // The lab's events over the contacts, so that a strike reads against the detected start.
  p.setRenderHint(QPainter::Antialiasing, true);
  for (const Foot foot : {Foot::Left, Foot::Right}) {
    const int top = rowY(foot) - kRowPx / 2, bottom = top + kRowPx - 1;
    for (const LabEventTick& t : content_->events) {
      if (!onRow(t, foot)) continue;
      drawTick(p, xForFrame(std::clamp(t.frame, 0, n - 1)), top, bottom, t.kind);
      ++paintedTicks_;
    }
  }
  if (showsLegend()) {
    const int y = r.bottom() + 2, h = kLegendPx - 2;
    p.setPen(palette().color(QPalette::WindowText));
    p.drawText(QRect(0, y, kGutterPx - 4, h), Qt::AlignRight | Qt::AlignVCenter, tr("lab"));
    int x = r.left() + kTickHalfPx + 1;
    const auto entry = [&](GaitEventKind kind, const QString& text) {
      drawTick(p, x, y, y + h - 1, kind);
      x += kTickHalfPx + 4;
      p.setPen(palette().color(QPalette::WindowText));
      const int w = p.fontMetrics().horizontalAdvance(text);
      p.drawText(QRect(x, y, w + 2, h), Qt::AlignLeft | Qt::AlignVCenter, text);
      x += w + 14;
    };
    entry(GaitEventKind::FootStrike, tr("foot strike"));
    entry(GaitEventKind::FootOff, tr("foot off"));
    if (content_->eventsOutside > 0) {
      p.setPen(palette().color(QPalette::WindowText));
      p.drawText(QRect(x, y, r.right() - x, h), Qt::AlignLeft | Qt::AlignVCenter,
                 tr("(%1 outside the analysed frames)").arg(content_->eventsOutside));
    }
  }
  p.setRenderHint(QPainter::Antialiasing, false);
  // The current frame.
  p.setPen(QPen(palette().color(QPalette::Highlight), 1));
  const int x = xForFrame(std::clamp(frame_, 0, n - 1));
  p.drawLine(x, r.top() - 2, x, r.bottom() + 2);
}

}  // namespace stepgraph::studio
