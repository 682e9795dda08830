#pragma once
// An analyst's corrections to a dataset, as the analysis applies them (docs/annotations.md):
// takes excluded with a reason, contact edits applied after detection and before steps, and
// labels that override the manifest's actions. io reads them from the annotations file
// (schema "stepgraph.annotations/1"); this header knows no file format. Frames are the source
// file's own 0-based frames, whatever the resampling, so that an annotation survives a change
// of analysis settings (SourceFrames.h converts them).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "stepgraph/analytics/Steps.h"

namespace stepgraph {

/// One contact edit of one foot.
struct ContactEdit {
  enum class Kind : unsigned char {
    Set,     ///< the foot is planted on file frames [onFrame, offFrame]; replaces what it overlaps
    Remove,  ///< the detected contact holding file frame atFrame is deleted
  };
  Kind kind = Kind::Set;
  Foot foot = Foot::Left;
  int onFrame = 0;   ///< Set: first file frame in contact
  int offFrame = 0;  ///< Set: last file frame in contact (inclusive, as `inspect --contacts`)
  int atFrame = 0;   ///< Remove
  /// Where the edit was written, for messages: the annotations file's JSON path
  /// (takes["cmu_asfamc/16/16_15.amc"].contacts[1]).
  std::string where;
};

/// The annotations of one take.
struct TakeAnnotation {
  std::optional<std::string> excludeReason;  ///< set: the take is left out of every graph
  std::vector<ContactEdit> contacts;
  std::optional<std::vector<std::string>> labels;  ///< overrides the manifest's actions
  std::string note;                                ///< free text, shown in the report
  std::string where;                               ///< JSON path of the take's entry
};

/// A problem with an annotation: where it was written and what is wrong. Parsing, checking
/// against a dataset and applying to the detected contacts all report these.
struct AnnotationError {
  std::string where;    ///< JSON path, e.g. takes["x.amc"].contacts[0].on_frame
  std::string message;  ///< what is wrong and what was expected
};

struct Annotations {
  std::map<std::string, TakeAnnotation> takes;  ///< by take id (the manifest's `file` value)
  std::string source;  ///< the file, for messages and the report; empty: no annotations
  std::string sha256;  ///< of the file's bytes (recorded in the provenance)

  bool active() const { return !source.empty(); }
  const TakeAnnotation* find(const std::string& takeId) const {
    const auto it = takes.find(takeId);
    return it == takes.end() ? nullptr : &it->second;
  }
};

/// The edits as one line of text, "left on 120 off 160; right remove_at 95": how the lookup
/// table's provenance records them (parameter "annotations.contacts.<take>"), so that the
/// synthesis cuts its clip contacts as the analysis did.
std::string contactEditsText(const std::vector<ContactEdit>& edits);
/// The inverse of contactEditsText; throws std::invalid_argument saying what was expected.
std::vector<ContactEdit> contactEditsFromText(const std::string& text);

/// "<source>: <where>: <message>", the one spelling every front end prints.
std::string annotationErrorText(const Annotations& annotations, const AnnotationError& error);

/// Errors for annotated takes the dataset does not have (`takeIds`: every take id of the
/// dataset, loaded or not), in take order; `datasetName` names the dataset in the message.
std::vector<AnnotationError> unknownAnnotatedTakes(const Annotations& annotations,
                                                   const std::vector<std::string>& takeIds,
                                                   const std::string& datasetName);

}  // namespace stepgraph
