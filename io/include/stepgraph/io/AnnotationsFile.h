#pragma once
// The annotations file (JSON, schema "stepgraph.annotations/1"; docs/annotations.md): per take,
// by the manifest's `file` value, an exclusion with its reason, contact edits in source file
// frames, a label override and a note. The schema is fixed so that other tools can write it.
//
// Reading is strict: unknown keys, wrong types, missing fields and contradictory edits are
// errors naming the JSON path (takes["cmu_asfamc/16/16_15.amc"].contacts[1].remove_at_frame)
// and what was expected. Every problem of the file is collected, not only the first, so that an
// analyst fixes them in one go. Whether the takes exist and the edits match a detected contact
// is checked against the dataset later (pipeline/DatasetAnnotations.h).

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "stepgraph/analytics/Annotations.h"
#include "stepgraph/io/ParseError.h"

namespace stepgraph::io {

inline constexpr const char* kAnnotationsSchema = "stepgraph.annotations/1";
/// The file `stepgraph analyze` picks up beside a manifest.
inline constexpr const char* kAnnotationsFileName = "annotations.json";

struct AnnotationsRead {
  Annotations annotations;  ///< what could be read (source and sha256 set)
  std::vector<AnnotationError> errors;
  bool ok() const { return errors.empty(); }
};

/// Parses the text; `displayName` becomes Annotations::source. JSON that is not JSON throws
/// ParseError with the line; everything else goes to `errors`.
AnnotationsRead annotationsFromJson(std::string_view text, const std::string& displayName);
/// Reads the file (its SHA-256 is taken over its bytes). Throws ParseError when it cannot be
/// read or is not JSON.
AnnotationsRead readAnnotations(const std::filesystem::path& path);

/// The document for `annotations`, in the schema (takes in id order; one contact edit per line,
/// as people write them). annotationsFromJson reads it back to the same annotations.
std::string annotationsToJson(const Annotations& annotations);
/// Writes annotationsToJson atomically.
void writeAnnotations(const Annotations& annotations, const std::filesystem::path& path);

}  // namespace stepgraph::io
