// Contact edits between detection and steps (ContactEdits.h), and the source frame map.
#include "stepgraph/analytics/ContactEdits.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "stepgraph/analytics/Kinematics.h"

namespace stepgraph {

namespace {

Foot otherFoot(Foot f) {
  return f == Foot::Left ? Foot::Right : Foot::Left;
}

std::string fileRange(const SourceFrames& frames) {
  return std::to_string(frames.firstFileFrame) + ".." + std::to_string(frames.lastFileFrame());
}

// Why a file frame cannot be edited, or empty when it can.
std::string outsideReason(const SourceFrames& frames, int fileFrame) {
  if (frames.holdsFileFrame(fileFrame)) return {};
  std::string why = "file frame " + std::to_string(fileFrame) + " is outside the analysed file " +
                    "frames " + fileRange(frames);
  if (fileFrame < frames.firstFileFrame && fileFrame >= 0) {
    why += " (frames before " + std::to_string(frames.firstFileFrame) +
           " are skipped on load: the manifest's skip_frames or first_frame, or an anomaly)";
  }
  return why;
}

bool overlaps(int a0, int a1, int b0, int b1) {
  return a0 <= b1 && b0 <= a1;
}

}  // namespace

int SourceFrames::toAnalysis(int fileFrame) const {
  if (!(analysisFrameTimeS > 0.0) || analysisFrameCount <= 0) return 0;
  const double timeS = (fileFrame - firstFileFrame) * fileFrameTimeS;
  const long frame = std::lround(timeS / analysisFrameTimeS);
  return static_cast<int>(std::clamp<long>(frame, 0, analysisFrameCount - 1));
}

int SourceFrames::toFile(int analysisFrame) const {
  if (!(fileFrameTimeS > 0.0)) return firstFileFrame;
  const double timeS = analysisFrame * analysisFrameTimeS;
  const long frame = std::lround(timeS / fileFrameTimeS);
  return firstFileFrame + static_cast<int>(std::clamp<long>(frame, 0, loadedFrameCount - 1));
}

void SourceFrames::toFileRange(int first, int last, int& fileFirst, int& fileLast) const {
  // Start from the nearest file frames and move to the outermost ones that still map inside
  // (toAnalysis is monotonic), so the range is exact for any pair of frame rates.
  fileFirst = toFile(first);
  while (fileFirst > firstFileFrame && toAnalysis(fileFirst - 1) >= first) --fileFirst;
  while (fileFirst <= lastFileFrame() && toAnalysis(fileFirst) < first) ++fileFirst;
  fileLast = toFile(last);
  while (fileLast < lastFileFrame() && toAnalysis(fileLast + 1) <= last) ++fileLast;
  while (fileLast >= firstFileFrame && toAnalysis(fileLast) > last) --fileLast;
}

SourceFrames sourceFramesOf(const Motion& loaded, const Motion& prepared) {
  SourceFrames f;
  f.firstFileFrame = loaded.source().fileFrameOffset;
  f.loadedFrameCount = loaded.frameCount();
  f.fileFrameTimeS = loaded.frameTimeS();
  f.analysisFrameCount = prepared.frameCount();
  f.analysisFrameTimeS = prepared.frameTimeS();
  return f;
}

ContactEditResult applyContactEdits(FootContacts& contacts, const std::vector<ContactEdit>& edits,
                                    const SourceFrames& frames, bool mirrored) {
  ContactEditResult result;
  auto fail = [&](const ContactEdit& e, const std::string& message) {
    result.errors.push_back({e.where, message});
  };
  // Removals first, against the contacts as detected.
  const FootContacts detected = contacts;
  struct Removed {
    Foot foot;
    int first;
    std::string by;
  };
  std::vector<Removed> removed;
  std::vector<size_t> order;  // of result.applied, into edits
  for (size_t i = 0; i < edits.size(); ++i) {
    const ContactEdit& e = edits[i];
    if (e.kind != ContactEdit::Kind::Remove) continue;
    if (const std::string why = outsideReason(frames, e.atFrame); !why.empty()) {
      fail(e, "remove_at_frame: " + why);
      continue;
    }
    const Foot foot = mirrored ? otherFoot(e.foot) : e.foot;
    const int at = frames.toAnalysis(e.atFrame);
    const auto& list = detected.intervals(foot);
    const auto hit = std::find_if(list.begin(), list.end(), [at](const ContactInterval& c) {
      return at >= c.first && at <= c.last;
    });
    if (hit == list.end()) {
      std::string message = "remove_at_frame " + std::to_string(e.atFrame) +
                            " matches nothing: no detected " + footName(e.foot) +
                            " contact holds file frame " + std::to_string(e.atFrame);
      if (mirrored)
        message += " in the mirrored copy (its " + std::string(footName(foot)) + " foot)";
      message += "; `stepgraph inspect FILE --contacts` lists the detected contacts";
      fail(e, message);
      continue;
    }
    const auto twice = std::find_if(removed.begin(), removed.end(), [&](const Removed& r) {
      return r.foot == foot && r.first == hit->first;
    });
    if (twice != removed.end()) {
      fail(e, "remove_at_frame " + std::to_string(e.atFrame) + " matches nothing: the " +
                  footName(e.foot) + " contact holding it was already removed by " + twice->by);
      continue;
    }
    removed.push_back({foot, hit->first, e.where});
    auto& mine = contacts.intervals(foot);
    mine.erase(std::remove_if(mine.begin(), mine.end(),
                              [&](const ContactInterval& c) { return c.first == hit->first; }),
               mine.end());
    AppliedContactEdit a;
    a.edit = e;
    a.foot = foot;
    a.firstFrame = hit->first;
    a.lastFrame = hit->last;
    a.replaced.push_back(*hit);
    result.applied.push_back(std::move(a));
    order.push_back(i);
  }
  // Then the set intervals: each replaces the (remaining) contacts of its foot it overlaps.
  for (size_t i = 0; i < edits.size(); ++i) {
    const ContactEdit& e = edits[i];
    if (e.kind != ContactEdit::Kind::Set) continue;
    std::string why = outsideReason(frames, e.onFrame);
    if (why.empty()) why = outsideReason(frames, e.offFrame);
    if (!why.empty()) {
      fail(e, "on_frame/off_frame: " + why);
      continue;
    }
    const Foot foot = mirrored ? otherFoot(e.foot) : e.foot;
    AppliedContactEdit a;
    a.edit = e;
    a.foot = foot;
    a.firstFrame = frames.toAnalysis(e.onFrame);
    a.lastFrame = frames.toAnalysis(e.offFrame);
    auto& mine = contacts.intervals(foot);
    std::vector<ContactInterval> kept;
    for (const ContactInterval& c : mine) {
      if (overlaps(c.first, c.last, a.firstFrame, a.lastFrame)) {
        a.replaced.push_back(c);
      } else {
        kept.push_back(c);
      }
    }
    kept.push_back(
        {a.firstFrame, a.lastFrame, contactLevelM(contacts, foot, a.firstFrame, a.lastFrame)});
    std::sort(kept.begin(), kept.end(),
              [](const ContactInterval& x, const ContactInterval& y) { return x.first < y.first; });
    mine = std::move(kept);
    result.applied.push_back(std::move(a));
    order.push_back(i);
  }
  // Report the applied edits in the file's order (removals were applied first).
  std::vector<size_t> byFile(order.size());
  for (size_t k = 0; k < byFile.size(); ++k) byFile[k] = k;
  std::stable_sort(byFile.begin(), byFile.end(),
                   [&](size_t x, size_t y) { return order[x] < order[y]; });
  std::vector<AppliedContactEdit> sorted;
  for (size_t k : byFile) sorted.push_back(std::move(result.applied[k]));
  result.applied = std::move(sorted);
  // The per-frame flags follow the intervals.
  for (const Foot foot : {Foot::Left, Foot::Right}) {
    std::vector<unsigned char>& flags = foot == Foot::Left ? contacts.left : contacts.right;
    std::fill(flags.begin(), flags.end(), 0);
    for (const ContactInterval& c : contacts.intervals(foot)) {
      const int last = std::min(c.last, static_cast<int>(flags.size()) - 1);
      for (int f = std::max(c.first, 0); f <= last; ++f) flags[static_cast<size_t>(f)] = 1;
    }
  }
  updateSupportHeights(contacts);
  return result;
}

void markEditedSteps(const std::vector<Step>& detected, std::vector<Step>& edited,
                     std::vector<AppliedContactEdit>& applied) {
  auto sameBounds = [](const Step& a, const Step& b) {
    return a.startFrame == b.startFrame && a.endFrame == b.endFrame;
  };
  for (Step& s : edited) {
    s.edited = std::none_of(detected.begin(), detected.end(),
                            [&](const Step& d) { return sameBounds(d, s); });
  }
  for (AppliedContactEdit& a : applied) {
    // What the edit touched: its own frames and those of the contacts it replaced. A step
    // changed by it overlaps them (closed ranges: a step ending at a new strike counts).
    int first = a.firstFrame, last = a.lastFrame;
    for (const ContactInterval& c : a.replaced) {
      first = std::min(first, c.first);
      last = std::max(last, c.last);
    }
    a.stepsBefore.clear();
    a.stepsAfter.clear();
    for (const Step& d : detected) {
      const bool gone = std::none_of(edited.begin(), edited.end(),
                                     [&](const Step& s) { return sameBounds(d, s); });
      if (gone && overlaps(d.startFrame, d.endFrame, first, last)) a.stepsBefore.push_back(d);
    }
    for (const Step& s : edited) {
      if (s.edited && overlaps(s.startFrame, s.endFrame, first, last))
        a.stepsAfter.push_back(s.index);
    }
  }
}

EditedSteps detectStepsWithEdits(const Motion& prepared, const StepConfig& config,
                                 const std::vector<ContactEdit>& edits, const SourceFrames& frames,
                                 bool mirrored) {
  EditedSteps out;
  if (edits.empty()) {
    out.steps = detectSteps(prepared, config);
    return out;
  }
  validateStepConfig(config);
  if (!(prepared.frameTimeS() > 0.0))
    throw std::invalid_argument("detectSteps: frame time must be > 0");
  const std::vector<Eigen::Vector3d> positions = computeAllPositions(prepared);
  const FootJoints joints = findFootJoints(prepared.skeleton(), config.feet);
  FootContacts contacts = detectContacts(prepared, positions, joints, config.contact);
  const TakeSteps detected = stepsFromContacts(prepared, positions, contacts, config);
  out.edits = applyContactEdits(contacts, edits, frames, mirrored);
  out.edits.detectedStepCount = static_cast<int>(detected.steps.size());
  out.steps = stepsFromContacts(prepared, positions, std::move(contacts), config);
  markEditedSteps(detected.steps, out.steps.steps, out.edits.applied);
  return out;
}

}  // namespace stepgraph
