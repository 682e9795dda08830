#pragma once
// The annotations' part of the window (docs/annotations.md): the File entries (save, save as,
// reload), the Edit menu (undo, redo, add and remove a contact, exclude and include a take),
// the contact track's drags, the session tree's exclude/include requests, the unsaved-edits
// prompt and the status line. The editing state and its undo stack are the controller's
// (AnnotationsModel); this group turns user input into controller calls.

#include <QObject>
#include <QString>
#include <functional>
#include <optional>

#include "WindowStatus.h"
#include "stepgraph/analytics/TakeRef.h"

class QAction;
class QLabel;
class QMainWindow;
class QMenu;

namespace stepgraph::studio {

class PlaybackPanel;
class SessionBrowser;
class StudioController;

class AnnotationActions : public QObject {
  Q_OBJECT
 public:
  /// `shownTake`: the take the 3D view shows and edits apply to (none while it shows the
  /// synthesis). The status label joins `window`'s status bar.
  AnnotationActions(QMainWindow* window, StudioController* controller, PlaybackPanel* playback,
                    SessionBrowser* browser, std::function<std::optional<TakeRef>()> shownTake,
                    WindowStatus status);

  /// Adds the File menu's entries (save, save as, reload) to `file`.
  void addFileActions(QMenu* file);
  /// Adds the Edit menu to the window's menu bar.
  void addEditMenu();
  /// Enables what the session, the shown take, the selection and a running job allow.
  void update();

  /// With unsaved edits, asks whether to save them (Save, Discard, Cancel); false when the user
  /// cancels (or saving failed). True at once without unsaved edits.
  bool confirmUnsaved();
  /// File > Save Annotations: to the session's file (asking for one when it has none).
  bool save(bool askPath);
  /// Asks the reason, then excludes the take from the analysis.
  void excludeTakeDialog(const TakeRef& take);

 private:
  void showStatus();
  void addContactFromSelection();
  void removeSelectedContact();

  QMainWindow* window_;
  StudioController* controller_;
  PlaybackPanel* playback_;
  std::function<std::optional<TakeRef>()> shownTake_;
  WindowStatus status_;
  QAction* addContact_ = nullptr;
  QAction* removeContact_ = nullptr;
  QAction* excludeTake_ = nullptr;
  QAction* includeTake_ = nullptr;
  QAction* save_ = nullptr;
  QAction* saveAs_ = nullptr;
  QAction* reload_ = nullptr;
  QLabel* statusLabel_ = nullptr;
};

}  // namespace stepgraph::studio
