#pragma once
// The contacts of the take in the 3D view, one row per foot, frame by frame under the timeline:
// where the analyst checks them and corrects them (docs/annotations.md).
//   - drag a contact's end to move it;
//   - drag across a row's empty frames to select a range (then Edit > Add Contact, key A);
//   - click a contact to select it (then Edit > Remove Contact, key Delete);
//   - a click anywhere seeks the 3D view there.
// Contacts an edit set are outlined dark; detected contacts an edit removed are drawn as dashed
// ghosts. A marker take's lab events are ticks on their foot's row (a side-less event on both):
// a foot strike a filled triangle pointing down from the row's top, a foot off a hollow one
// pointing up from its bottom, each with a line across the row; a legend row under the feet
// names them, and a tick's tooltip gives the event, its frames and the detected one nearest. The
// widget only reports what the user did (signals); the controller edits the annotations and re-runs
// the analysis, which then comes back here as new contacts.

#include <QWidget>
#include <optional>
#include <vector>

#include "ContactTrackContent.h"

namespace stepgraph::studio {

class ContactTrack : public QWidget {
  Q_OBJECT
 public:
  struct Range {
    Foot foot = Foot::Left;
    int first = 0, last = 0;  ///< analysis frames, inclusive
  };
  struct Selected {
    Foot foot = Foot::Left;
    ContactInterval contact;
  };

  explicit ContactTrack(QWidget* parent = nullptr);

  /// nullopt: nothing to show (a synthesis, no take).
  void setContent(std::optional<ContactTrackContent> content);
  bool hasContent() const { return content_.has_value(); }
  const std::optional<ContactTrackContent>& content() const { return content_; }
  /// Editing is off while the analysis re-runs and for what is not a take.
  void setEditable(bool editable);
  bool editable() const { return editable_; }
  void setFrame(int frame);

  std::optional<Range> selectedRange() const { return range_; }
  std::optional<Selected> selectedContact() const { return selected_; }

  // Geometry (the tests drive the mouse with it).
  int xForFrame(int frame) const;  ///< the centre of the frame's column
  int frameAt(int x) const;
  int rowY(Foot foot) const;  ///< the centre of the foot's row
  /// Lab event ticks drawn by the last paint (one per event and row it is drawn on).
  int paintedEventTicks() const { return paintedTicks_; }
  /// The tooltip text at a point (what hovering there shows).
  QString toolTipAt(const QPoint& pos) const;
  /// Where a contact's first (last) end can be grabbed.
  QPoint endPoint(Foot foot, const ContactInterval& contact, bool last) const;
  QSize sizeHint() const override;
  QSize minimumSizeHint() const override;

 signals:
  void frameClicked(int frame);
  void contactResized(Foot foot, ContactInterval before, int first, int last);
  void selectionChanged();

 protected:
  void paintEvent(QPaintEvent* event) override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  bool event(QEvent* event) override;  ///< tooltips

 private:
  enum class Drag { None, First, Last, Range };
  const std::vector<ContactInterval>& contacts(Foot foot) const;
  std::optional<Foot> footAt(int y) const;
  /// The contact of `foot` at x, and whether x is on one of its ends.
  std::optional<ContactInterval> contactAt(Foot foot, int x, Drag* end) const;
  QRect plotRect() const;
  bool showsLegend() const;
  QString eventText(const LabEventTick& tick, Foot row) const;
  int edgeX(int frame) const;  ///< the left edge of a frame's column

  std::optional<ContactTrackContent> content_;
  bool editable_ = false;
  int frame_ = 0;
  std::optional<Range> range_;
  std::optional<Selected> selected_;
  // An end being dragged (or a range being selected): where it started and where it is.
  Drag drag_ = Drag::None;
  Foot dragFoot_ = Foot::Left;
  ContactInterval dragContact_;
  int dragAnchor_ = 0;
  int dragFrame_ = 0;
  bool moved_ = false;
  int paintedTicks_ = 0;
};

}  // namespace stepgraph::studio
