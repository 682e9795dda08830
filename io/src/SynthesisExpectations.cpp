// Reading back from a synthesis report what its motion was meant to do: where its seams and
// steps are, the frames its foot lock plants, what was asked. Its measurements are not read: the
// quality of a written motion is measured again on the motion (MotionQuality.h).
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "JsonRead.h"
#include "stepgraph/analytics/Limits.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/io/SynthesisReport.h"

namespace stepgraph::io {

namespace {

using Json = nlohmann::json;

struct Reader {
  const std::string& file;
  [[noreturn]] void fail(const std::string& where, const std::string& expected) const {
    throw ParseError(file, 0, where + ": expected " + expected);
  }
  int frame(const Json& object, const char* key, const std::string& where) const {
    const auto it = object.find(key);
    if (it == object.end() || !it->is_number_integer() || it->get<long long>() < 0 ||
        it->get<long long>() > limits().frames)
      fail(where + "." + key, "a frame number in [0, " + std::to_string(limits().frames) + "]");
    return it->get<int>();
  }
  double speed(const Json& object, const char* key, const std::string& where) const {
    const auto it = object.find(key);
    if (it == object.end() || !it->is_number() || !std::isfinite(it->get<double>()))
      fail(where + "." + key, "a finite number (m/s)");
    return it->get<double>();
  }
};

}  // namespace

QualityExpectations synthesisExpectationsFromJson(std::string_view text,
                                                  const std::string& displayName) {
  const Json doc = detail::parseJsonStrict<Json>(text, displayName, false);
  const Reader r{displayName};
  if (!doc.is_object()) r.fail("the document", "a JSON object (a synthesis report)");
  const std::string schema = doc.value("schema", std::string());
  if (schema.rfind("stepgraph.synthesis/", 0) != 0)
    r.fail("schema '" + schema + "'", "\"" + std::string(kSynthesisReportSchema) + "\"");
  QualityExpectations e;
  const auto steps = doc.find("steps");
  if (steps == doc.end() || !steps->is_array() || steps->empty())
    r.fail("steps", "one entry per synthesised step");
  int index = 0;
  for (const Json& step : *steps) {
    const std::string where = "steps[" + std::to_string(index++) + "]";
    if (!step.is_object()) r.fail(where, "an object");
    QualityExpectations::IntendedStep s;
    s.startFrame = r.frame(step, "start_frame", where);
    s.endFrame = r.frame(step, "end_frame", where);
    s.wantedMps = r.speed(step, "wanted_mps", where);
    if (s.endFrame <= s.startFrame) r.fail(where, "end_frame after start_frame");
    e.steps.push_back(s);
  }
  const Json& first = steps->front();
  const Json& last = steps->back();
  e.restAtStart = first.value("rest", std::string()) == "from";
  e.restAtEnd = last.value("rest", std::string()) == "to";
  if (const auto seams = doc.find("seams"); seams != doc.end()) {
    if (!seams->is_array()) r.fail("seams", "an array of frames");
    for (const Json& s : *seams) {
      if (!s.is_number_integer() || s.get<long long>() < 0 || s.get<long long>() > limits().frames)
        r.fail("seams", "frame numbers");
      e.seamFrames.push_back(s.get<int>());
    }
  }
  // The ends of a hold at rest are seams too: there the held pose meets the first or last step.
  if (doc.value("lead_hold_frames", 0) > 0) e.seamFrames.push_back(e.steps.front().startFrame);
  if (doc.value("tail_hold_frames", 0) > 0) e.seamFrames.push_back(e.steps.back().endFrame);
  std::sort(e.seamFrames.begin(), e.seamFrames.end());
  e.seamFrames.erase(std::unique(e.seamFrames.begin(), e.seamFrames.end()), e.seamFrames.end());
  // The foot lock's spans: the contacts synthesis planted (metrics.contacts).
  if (const auto metrics = doc.find("metrics"); metrics != doc.end() && metrics->is_object()) {
    if (const auto contacts = metrics->find("contacts");
        contacts != metrics->end() && contacts->is_array()) {
      int c = 0;
      for (const Json& contact : *contacts) {
        const std::string where = "metrics.contacts[" + std::to_string(c++) + "]";
        if (!contact.is_object()) r.fail(where, "an object");
        const std::string foot = contact.value("foot", std::string());
        if (foot != "left" && foot != "right") r.fail(where + ".foot", "\"left\" or \"right\"");
        PlantSpan span;
        span.foot = foot == "left" ? Foot::Left : Foot::Right;
        span.firstFrame = r.frame(contact, "first_frame", where);
        span.lastFrame = r.frame(contact, "last_frame", where);
        if (span.lastFrame < span.firstFrame) r.fail(where, "last_frame at or after first_frame");
        e.plantedSpans.push_back(span);
      }
    }
  }
  if (doc.contains("v_from_mps")) e.vFromMps = r.speed(doc, "v_from_mps", "the report");
  if (doc.contains("v_to_mps")) e.vToMps = r.speed(doc, "v_to_mps", "the report");
  return e;
}

QualityExpectations readSynthesisExpectations(const std::filesystem::path& path) {
  return synthesisExpectationsFromJson(readFileText(path), path.string());
}

}  // namespace stepgraph::io
