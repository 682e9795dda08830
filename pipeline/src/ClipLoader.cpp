#include "stepgraph/pipeline/ClipLoader.h"

#include <set>
#include <stdexcept>

#include "stepgraph/analytics/AnalysisOptionTable.h"
#include "stepgraph/analytics/StepDetection.h"
#include "stepgraph/analytics/SynthesisRequest.h"
#include "stepgraph/io/ParseError.h"
#include "stepgraph/io/TakeLoad.h"

namespace stepgraph::pipeline {

namespace fs = std::filesystem;

namespace {

StepConfig takeConfig(const AnalysisOptions& options, const std::string& take) {
  StepConfig config = options.steps;
  const auto it = options.takeOverrides.find(take);
  if (it != options.takeOverrides.end()) {
    for (const auto& [key, value] : it->second) setStepConfigValue(config, key, value);
  }
  return config;
}

const std::vector<ContactEdit>& contactEditsOf(const AnalysisOptions& options,
                                               const std::string& take) {
  static const std::vector<ContactEdit> none;
  const TakeAnnotation* note = options.annotations.find(take);
  return note ? note->contacts : none;
}

std::string label(const std::string& take, bool mirrored) {
  return "'" + take + "'" + (mirrored ? " (mirrored)" : "");
}

}  // namespace

AnalysisOptions analysisOptionsFromProvenance(const Provenance& provenance) {
  std::vector<std::string> ids;
  for (const TakeSource& t : provenance.takes) ids.push_back(t.id);
  return optionsFromParameters(provenance.parameters, ids);
}

ClipSource makeClipSource(const Motion& loaded, Motion prepared, const StepConfig& config,
                          const std::vector<ContactEdit>& edits, bool mirrored) {
  ClipSource source;
  // Edits that fail here failed in the analysis too, which then wrote nothing: applying the
  // rest is all that can be done.
  const TakeSteps steps =
      detectStepsWithEdits(prepared, config, edits, sourceFramesOf(loaded, prepared), mirrored)
          .steps;
  source.leftContact = steps.contacts.left;
  source.rightContact = steps.contacts.right;
  source.supportHeightM = steps.contacts.supportHeightM;
  source.floorHeightM = steps.contacts.floorHeightM;
  source.motion = std::move(prepared);
  return source;
}

ClipLoader::ClipLoader(fs::path tablePath, const LookupTable& table)
    : ClipLoader(std::move(tablePath), table, analysisOptionsFromProvenance(table.provenance)) {}

ClipLoader::ClipLoader(fs::path tablePath, const LookupTable& table, AnalysisOptions options)
    : tablePath_(std::move(tablePath)), options_(std::move(options)) {
  for (const TakeSource& t : table.provenance.takes) takes_[t.id] = t;
  std::set<TakeRef> used;
  for (const StepClip& clip : table.clips) used.insert(clip.take);
  used_.assign(used.begin(), used.end());
}

void ClipLoader::preloadAll() {
  for (const TakeRef& take : used_) source(take);
}

const ClipSource& ClipLoader::source(const TakeRef& ref) {
  const std::string& take = ref.id;
  const bool mirrored = ref.mirrored;
  const TakeRef& key = ref;
  if (const auto it = sources_.find(key); it != sources_.end()) return *it->second;

  const auto t = takes_.find(take);
  if (t == takes_.end()) {
    throw SynthesisError(SynthesisError::Kind::ClipSource,
                         tablePath_.string() + ": a step clip names take '" + take +
                             "', which the table's provenance does not list");
  }
  auto& loaded = loaded_[take];
  if (!loaded) {
    const fs::path path = io::resolveTakePath(tablePath_, t->second);
    if (!fs::exists(path)) {
      throw SynthesisError(
          SynthesisError::Kind::ClipSource,
          "source take " + label(take, false) + " is not at " + path.string() + " (path '" +
              t->second.path + "' in " + tablePath_.string() +
              ", relative to the table's folder): the take has moved or the table was copied "
              "without its takes; re-run `stepgraph analyze` or restore the file");
    }
    try {
      TakeSource located = t->second;
      located.path = path.string();
      loaded = std::make_unique<Motion>(io::loadTake(located).motion);
    } catch (const std::exception& e) {
      throw SynthesisError(
          SynthesisError::Kind::ClipSource,
          "source take " + label(take, false) + " could not be loaded: " + e.what());
    }
  }
  try {
    auto source = std::make_unique<ClipSource>(
        makeClipSource(*loaded, prepareMotion(*loaded, mirrored, options_),
                       takeConfig(options_, take), contactEditsOf(options_, take), mirrored));
    return *sources_.emplace(key, std::move(source)).first->second;
  } catch (const SynthesisError&) {
    throw;
  } catch (const std::exception& e) {
    throw SynthesisError(SynthesisError::Kind::ClipSource,
                         "source take " + label(take, mirrored) + ": " + e.what());
  }
}

DatasetClipProvider::DatasetClipProvider(const std::vector<TakeInput>& takes,
                                         AnalysisOptions options)
    : options_(std::move(options)) {
  for (const TakeInput& t : takes) takes_[t.source.id] = &t;
}

const ClipSource& DatasetClipProvider::source(const TakeRef& ref) {
  const std::string& take = ref.id;
  const bool mirrored = ref.mirrored;
  const TakeRef& key = ref;
  if (const auto it = sources_.find(key); it != sources_.end()) return *it->second;
  const auto t = takes_.find(take);
  if (t == takes_.end()) {
    throw SynthesisError(SynthesisError::Kind::ClipSource,
                         "take '" + take + "' is not in the loaded dataset");
  }
  try {
    const Motion& loaded = t->second->motion;
    auto source = std::make_unique<ClipSource>(
        makeClipSource(loaded, prepareMotion(loaded, mirrored, options_),
                       takeConfig(options_, take), contactEditsOf(options_, take), mirrored));
    return *sources_.emplace(key, std::move(source)).first->second;
  } catch (const std::exception& e) {
    throw SynthesisError(SynthesisError::Kind::ClipSource,
                         "source take " + label(take, mirrored) + ": " + e.what());
  }
}

}  // namespace stepgraph::pipeline
