#pragma once
// The session's annotations as the analyst edits them (docs/annotations.md): the document, the
// file it is saved to, and an undo stack of edits. Each edit replaces one take's annotation
// (an undoable snapshot: the annotation before and after), so undo and redo restore exactly
// what the file would have said. Owned by the StudioController, which re-runs the analysis of
// the changed takes whenever the model changes.

#include <QObject>
#include <QString>
#include <QStringList>
#include <optional>
#include <string>

#include "stepgraph/analytics/Annotations.h"

class QUndoStack;

namespace stepgraph::studio {

class AnnotationsModel : public QObject {
  Q_OBJECT
 public:
  explicit AnnotationsModel(QObject* parent = nullptr);

  /// The annotations as the analysis applies them: `source` is the file (or "unsaved
  /// annotations"), `sha256` that of the file as loaded, or of what Save would write once edited.
  /// Inactive (empty source) while there is neither a file nor an edit, so that the analysis is
  /// then exactly `stepgraph analyze` without annotations.
  const Annotations& annotations() const { return annotations_; }
  const TakeAnnotation* take(const std::string& id) const { return annotations_.find(id); }
  QUndoStack* undoStack() const { return undo_; }
  /// Where Save writes (empty: ask).
  QString path() const { return path_; }
  /// Edits not yet saved.
  bool modified() const;

  /// A new document (a new session, or a reload) read from `path` (empty `annotations.source`:
  /// none was read, `path` is where Save will write): the undo stack is cleared.
  void reset(Annotations annotations, const QString& path);
  /// Reads `path`; on problems (every one as "file: json.path: message") returns false and
  /// keeps the current document.
  bool load(const QString& path, QStringList& errors);
  /// Writes the document to `path` (atomically) and makes it the file; false with `error`.
  bool save(const QString& path, QString& error);

  /// Replaces one take's annotation (nullopt: no annotation) as one undoable step named `text`.
  void setTake(const std::string& id, std::optional<TakeAnnotation> annotation,
               const QString& text);

 signals:
  /// The document changed (an edit, undo, redo, reset, load): the takes whose annotation
  /// changed, or every take (`all`).
  void changed(const QStringList& takeIds, bool all);
  void modifiedChanged(bool modified);

 private:
  friend class TakeAnnotationCommand;
  void apply(const std::string& id, const std::optional<TakeAnnotation>& annotation);
  void refreshIdentity();

  Annotations annotations_;
  QString path_;
  bool fromFile_ = false;     ///< the document is (or was) a file on disk
  std::string loadedSha256_;  ///< of the file as read (until the first edit)
  QUndoStack* undo_ = nullptr;
};

}  // namespace stepgraph::studio
