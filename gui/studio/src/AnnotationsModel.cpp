#include "AnnotationsModel.h"

#include <QUndoCommand>
#include <QUndoStack>

#include "AnnotationEditing.h"
#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/io/Sha256.h"

namespace stepgraph::studio {

/// One take's annotation before and after an edit.
class TakeAnnotationCommand : public QUndoCommand {
 public:
  TakeAnnotationCommand(AnnotationsModel& model, std::string id,
                        std::optional<TakeAnnotation> before, std::optional<TakeAnnotation> after,
                        const QString& text)
      : QUndoCommand(text),
        model_(model),
        id_(std::move(id)),
        before_(std::move(before)),
        after_(std::move(after)) {}
  void redo() override { model_.apply(id_, after_); }
  void undo() override { model_.apply(id_, before_); }

 private:
  AnnotationsModel& model_;
  std::string id_;
  std::optional<TakeAnnotation> before_, after_;
};

namespace {

// JSON paths for messages, as the file would name the edits once saved.
void renumber(const std::string& id, TakeAnnotation& a) {
  a.where = "takes[\"" + id + "\"]";
  for (size_t i = 0; i < a.contacts.size(); ++i)
    a.contacts[i].where = a.where + ".contacts[" + std::to_string(i) + "]";
}

}  // namespace

AnnotationsModel::AnnotationsModel(QObject* parent) : QObject(parent), undo_(new QUndoStack(this)) {
  connect(undo_, &QUndoStack::cleanChanged, this,
          [this](bool clean) { emit modifiedChanged(!clean); });
  refreshIdentity();
}

bool AnnotationsModel::modified() const {
  return !undo_->isClean();
}

void AnnotationsModel::reset(Annotations annotations, const QString& path) {
  fromFile_ = annotations.active();
  annotations_ = std::move(annotations);
  path_ = path;
  loadedSha256_ = annotations_.sha256;
  undo_->clear();
  refreshIdentity();
  emit changed({}, true);
}

bool AnnotationsModel::load(const QString& path, QStringList& errors) {
  try {
    const io::AnnotationsRead read = io::readAnnotations(path.toStdString());
    for (const AnnotationError& e : read.errors)
      errors << QString::fromStdString(annotationErrorText(read.annotations, e));
    if (!read.ok()) return false;
    reset(read.annotations, path);
    return true;
  } catch (const std::exception& e) {
    errors << QString::fromStdString(e.what());
    return false;
  }
}

bool AnnotationsModel::save(const QString& path, QString& error) {
  try {
    io::writeAnnotations(annotations_, path.toStdString());
  } catch (const std::exception& e) {
    error = QString::fromStdString(e.what());
    return false;
  }
  path_ = path;
  fromFile_ = true;
  loadedSha256_.clear();  // the file now holds exactly what annotationsToJson writes
  refreshIdentity();
  undo_->setClean();
  return true;
}

void AnnotationsModel::setTake(const std::string& id, std::optional<TakeAnnotation> annotation,
                               const QString& text) {
  if (annotation && annotationEmpty(*annotation)) annotation.reset();
  const TakeAnnotation* current = annotations_.find(id);
  std::optional<TakeAnnotation> before;
  if (current) before = *current;
  undo_->push(new TakeAnnotationCommand(*this, id, std::move(before), std::move(annotation), text));
}

void AnnotationsModel::apply(const std::string& id,
                             const std::optional<TakeAnnotation>& annotation) {
  if (annotation) {
    TakeAnnotation a = *annotation;
    renumber(id, a);
    annotations_.takes[id] = std::move(a);
  } else {
    annotations_.takes.erase(id);
  }
  loadedSha256_.clear();
  refreshIdentity();
  emit changed({QString::fromStdString(id)}, false);
}

void AnnotationsModel::refreshIdentity() {
  if (!fromFile_ && annotations_.takes.empty()) {
    annotations_.source.clear();
    annotations_.sha256.clear();
    return;
  }
  annotations_.source = path_.isEmpty() ? std::string("unsaved annotations") : path_.toStdString();
  // Once edited, the identity is what Save writes (the file then has exactly that hash).
  annotations_.sha256 =
      loadedSha256_.empty() ? io::sha256Hex(io::annotationsToJson(annotations_)) : loadedSha256_;
}

}  // namespace stepgraph::studio
