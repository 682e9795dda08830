#include "stepgraph/analytics/Annotations.h"
#include "stepgraph/analytics/TakeRef.h"

#include <set>
#include <sstream>
#include <stdexcept>

#include "stepgraph/analytics/Text.h"

namespace stepgraph {

std::string contactEditsText(const std::vector<ContactEdit>& edits) {
  std::string out;
  for (const ContactEdit& e : edits) {
    if (!out.empty()) out += "; ";
    out += footName(e.foot);
    if (e.kind == ContactEdit::Kind::Set) {
      out += " on " + std::to_string(e.onFrame) + " off " + std::to_string(e.offFrame);
    } else {
      out += " remove_at " + std::to_string(e.atFrame);
    }
  }
  return out;
}

std::vector<ContactEdit> contactEditsFromText(const std::string& text) {
  std::vector<ContactEdit> out;
  std::stringstream items(text);
  std::string item;
  int index = 0;
  while (std::getline(items, item, ';')) {
    std::istringstream in(item);
    std::string foot, word, word2;
    ContactEdit e;
    in >> foot >> word;
    if (foot == "left" || foot == "right") e.foot = foot == "left" ? Foot::Left : Foot::Right;
    bool ok = foot == "left" || foot == "right";
    if (ok && word == "on") {
      e.kind = ContactEdit::Kind::Set;
      ok = static_cast<bool>(in >> e.onFrame >> word2 >> e.offFrame) && word2 == "off";
    } else if (ok && word == "remove_at") {
      e.kind = ContactEdit::Kind::Remove;
      ok = static_cast<bool>(in >> e.atFrame);
    } else {
      ok = false;
    }
    std::string rest;
    if (!ok || (in >> rest)) {
      throw std::invalid_argument(
          "contact edit '" + item +
          "': expected 'left|right on N off M' or 'left|right remove_at N'");
    }
    e.where = "contacts[" + std::to_string(index++) + "]";
    out.push_back(e);
  }
  return out;
}

std::string annotationErrorText(const Annotations& annotations, const AnnotationError& error) {
  std::string text = annotations.source.empty() ? "annotations" : annotations.source;
  if (!error.where.empty()) text += ": " + error.where;
  return text + ": " + error.message;
}

std::vector<AnnotationError> unknownAnnotatedTakes(const Annotations& annotations,
                                                   const std::vector<std::string>& takeIds,
                                                   const std::string& datasetName) {
  const std::set<std::string> known(takeIds.begin(), takeIds.end());
  std::vector<AnnotationError> out;
  for (const auto& [id, take] : annotations.takes) {
    if (known.count(id)) continue;
    std::string message = "unknown take '" + shortened(id) + "': " + datasetName +
                          " has no take with that file value (take keys are the manifest's "
                          "`file` values, e.g. cmu_asfamc/16/16_15.amc)";
    // The commonest slip: the mirrored copy's name, which the analysis makes itself.
    if (TakeRef::fromName(id).mirrored)
      message += "; annotate the original take: its mirrored copy follows it";
    out.push_back({take.where.empty() ? "takes[\"" + shortened(id) + "\"]" : take.where, message});
  }
  return out;
}

}  // namespace stepgraph
