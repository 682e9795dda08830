#include "stepgraph/pipeline/DatasetAnnotations.h"

#include <algorithm>

#include "stepgraph/io/AnnotationsFile.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/TakeLoad.h"
#include "stepgraph/pipeline/Dataset.h"

namespace stepgraph::pipeline {

namespace fs = std::filesystem;

fs::path annotationsBeside(const fs::path& manifestOrFolder) {
  std::error_code ec;
  const fs::path folder =
      fs::is_directory(manifestOrFolder, ec) ? manifestOrFolder : manifestOrFolder.parent_path();
  return (folder.empty() ? fs::path(".") : folder) / io::kAnnotationsFileName;
}

namespace {

std::string datasetName(const DatasetPlan& plan) {
  return (plan.load.manifest.empty() ? plan.load.root : plan.load.manifest).string();
}

std::vector<AnnotationError> unknownTakesOf(const DatasetPlan& plan,
                                            const Annotations& annotations) {
  std::vector<std::string> ids;
  for (const TakeSource& t : plan.takes) ids.push_back(t.id);
  return stepgraph::unknownAnnotatedTakes(annotations, ids, datasetName(plan));
}

}  // namespace

std::vector<AnnotationError> unknownAnnotatedTakes(const fs::path& manifestOrFolder,
                                                   const Annotations& annotations) {
  return unknownTakesOf(planDataset(manifestOrFolder), annotations);
}

AnnotationCheck checkAnnotations(const fs::path& manifestOrFolder, const AnalysisOptions& options) {
  AnnotationCheck out;
  const DatasetPlan plan = planDataset(manifestOrFolder);
  out.dataset = datasetName(plan);
  out.datasetTakes = static_cast<int>(plan.takes.size());
  out.errors = unknownTakesOf(plan, options.annotations);
  for (size_t i = 0; i < plan.takes.size(); ++i) {
    const TakeAnnotation* note = options.annotations.find(plan.takes[i].id);
    if (!note || note->contacts.empty()) continue;
    try {
      const TakeInput in = io::loadTake(plan.takes[i]);
      for (TakeAnalysis& t : analyzeTakeCopies(in, 0, options)) {
        for (const AnnotationError& e : t.annotationErrors) {
          // The mirrored copy repeats its original's errors; keep only its own.
          const bool known = t.take.mirrored && std::any_of(out.errors.begin(), out.errors.end(),
                                                            [&](const AnnotationError& k) {
                                                              return k.where == e.where;
                                                            });
          if (!known) out.errors.push_back(e);
        }
        if (t.failed)
          out.errors.push_back({note->where, "the take could not be analysed: " + t.error});
        out.edited.push_back(std::move(t));
      }
    } catch (const io::ParseError& e) {
      out.failures.push_back({e.file(), e.message(), plan.lines[i]});
    } catch (const std::exception& e) {
      out.failures.push_back({plan.takes[i].path, e.what(), plan.lines[i]});
    }
  }
  return out;
}

}  // namespace stepgraph::pipeline
