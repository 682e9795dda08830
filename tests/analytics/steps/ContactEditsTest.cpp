// Contact edits between detection and steps (ContactEdits.h), on procedural gaits whose strikes
// are known, and the source frame map (SourceFrames.h).

#include <gtest/gtest.h>

#include <algorithm>

#include "ProceduralGait.h"
#include "stepgraph/analytics/ContactEdits.h"
#include "stepgraph/analytics/Kinematics.h"
#include "stepgraph/analytics/Resample.h"

namespace stepgraph {
namespace {

// A 120 Hz file whose first frame was skipped on load, analysed at 60 fps.
SourceFrames cmuLike() {
  SourceFrames f;
  f.firstFileFrame = 1;
  f.loadedFrameCount = 401;
  f.fileFrameTimeS = 1.0 / 120.0;
  f.analysisFrameCount = 201;
  f.analysisFrameTimeS = 1.0 / 60.0;
  return f;
}

// The motion as loaded and analysed at its own rate: file frames are analysis frames.
SourceFrames identity(int frames, double frameTimeS) {
  SourceFrames f;
  f.loadedFrameCount = frames;
  f.fileFrameTimeS = frameTimeS;
  f.analysisFrameCount = frames;
  f.analysisFrameTimeS = frameTimeS;
  return f;
}

TEST(SourceFrames, MapFileFramesThroughSkippingAndResampling) {
  const SourceFrames f = cmuLike();
  EXPECT_EQ(f.lastFileFrame(), 401);
  EXPECT_EQ(f.toAnalysis(1), 0);
  EXPECT_EQ(f.toAnalysis(341), 170);
  EXPECT_EQ(f.toFile(170), 341);
  EXPECT_EQ(f.toFile(0), 1);
  EXPECT_FALSE(f.holdsFileFrame(0));  // skipped on load
  EXPECT_TRUE(f.holdsFileFrame(401));
  EXPECT_FALSE(f.holdsFileFrame(402));
  // Every analysis frame's file frame maps back to it.
  for (int a = 0; a < f.analysisFrameCount; ++a) EXPECT_EQ(f.toAnalysis(f.toFile(a)), a) << a;
}

TEST(SourceFrames, FileRangeOfAContactMapsBackInside) {
  // Bandai and ACCAD: 30 fps files upsampled to 60 fps, two analysis frames per file frame.
  SourceFrames f;
  f.loadedFrameCount = 100;
  f.fileFrameTimeS = 1.0 / 30.0;
  f.analysisFrameCount = 199;
  f.analysisFrameTimeS = 1.0 / 60.0;
  for (int first = 0; first < 40; ++first) {
    for (int last = first; last < first + 12; ++last) {
      int a = 0, b = 0;
      f.toFileRange(first, last, a, b);
      for (int file = a; file <= b; ++file) {
        EXPECT_GE(f.toAnalysis(file), first) << first << "-" << last << ": file " << file;
        EXPECT_LE(f.toAnalysis(file), last) << first << "-" << last << ": file " << file;
      }
      // ... and no file frame outside it does.
      EXPECT_TRUE(a == 0 || f.toAnalysis(a - 1) < first) << first << "-" << last;
      EXPECT_TRUE(f.toAnalysis(b + 1) > last) << first << "-" << last;
    }
  }
}

struct Walk {
  test::Gait gait;
  std::vector<Eigen::Vector3d> positions;
  FootContacts contacts;
  TakeSteps steps;
};

Walk walk() {
  Walk w;
  test::LocomotionParams p;
  p.steps = 8;
  w.gait = test::makeLocomotion(p);
  w.positions = computeAllPositions(w.gait.motion);
  w.contacts = detectContacts(w.gait.motion, w.positions, findFootJoints(w.gait.motion.skeleton()),
                              ContactConfig{});
  w.steps = stepsFromContacts(w.gait.motion, w.positions, w.contacts, StepConfig{});
  return w;
}

ContactEdit removeAt(Foot foot, int frame) {
  ContactEdit e;
  e.kind = ContactEdit::Kind::Remove;
  e.foot = foot;
  e.atFrame = frame;
  e.where = "contacts[remove " + std::to_string(frame) + "]";
  return e;
}

ContactEdit setOn(Foot foot, int on, int off) {
  ContactEdit e;
  e.kind = ContactEdit::Kind::Set;
  e.foot = foot;
  e.onFrame = on;
  e.offFrame = off;
  e.where = "contacts[set " + std::to_string(on) + "]";
  return e;
}

const ContactInterval& middle(const std::vector<ContactInterval>& list) {
  return list[list.size() / 2];
}

TEST(ContactEdits, DetectionAloneMatchesTheKnownStrikes) {
  const Walk w = walk();
  // The gait's strikes give the steps; this test's edits are measured against them.
  ASSERT_EQ(w.steps.steps.size(), w.gait.strikes.size() - 1);
  ASSERT_GE(w.contacts.leftIntervals.size(), 4u);
  // detectSteps is stepsFromContacts over detectContacts.
  const TakeSteps direct = detectSteps(w.gait.motion, StepConfig{});
  ASSERT_EQ(direct.steps.size(), w.steps.steps.size());
  for (size_t i = 0; i < direct.steps.size(); ++i) {
    EXPECT_EQ(direct.steps[i].startFrame, w.steps.steps[i].startFrame);
    EXPECT_EQ(direct.steps[i].endFrame, w.steps.steps[i].endFrame);
  }
}

TEST(ContactEdits, RemovingAContactMergesTheStepsAroundItsStrike) {
  const Walk w = walk();
  const ContactInterval target = middle(w.contacts.leftIntervals);
  FootContacts edited = w.contacts;
  const SourceFrames frames = identity(w.gait.motion.frameCount(), w.gait.motion.frameTimeS());
  ContactEditResult r = applyContactEdits(
      edited, {removeAt(Foot::Left, (target.first + target.last) / 2)}, frames, false);
  ASSERT_TRUE(r.errors.empty()) << r.errors.front().message;
  ASSERT_EQ(r.applied.size(), 1u);
  EXPECT_EQ(r.applied[0].firstFrame, target.first);
  EXPECT_EQ(r.applied[0].lastFrame, target.last);
  EXPECT_EQ(edited.leftIntervals.size(), w.contacts.leftIntervals.size() - 1);
  for (int f = target.first; f <= target.last; ++f) EXPECT_EQ(edited.left[f], 0) << f;

  TakeSteps after = stepsFromContacts(w.gait.motion, w.positions, edited, StepConfig{});
  ASSERT_EQ(after.steps.size() + 1, w.steps.steps.size());
  markEditedSteps(w.steps.steps, after.steps, r.applied);
  // One step now spans the removed strike: from the strike before it to the one after.
  const auto merged =
      std::find_if(after.steps.begin(), after.steps.end(), [](const Step& s) { return s.edited; });
  ASSERT_NE(merged, after.steps.end());
  EXPECT_EQ(
      std::count_if(after.steps.begin(), after.steps.end(), [](const Step& s) { return s.edited; }),
      1);
  EXPECT_LT(merged->startFrame, target.first);
  EXPECT_GT(merged->endFrame, target.first);
  EXPECT_EQ(r.applied[0].stepsBefore.size(), 2u);  // the two steps that met at the strike
  EXPECT_EQ(r.applied[0].stepsBefore[0].endFrame, target.first);
  EXPECT_EQ(r.applied[0].stepsBefore[1].startFrame, target.first);
  ASSERT_EQ(r.applied[0].stepsAfter.size(), 1u);
  EXPECT_EQ(r.applied[0].stepsAfter[0], merged->index);
}

TEST(ContactEdits, SettingAMissedContactAddsTheStepItImplies) {
  const Walk w = walk();
  const SourceFrames frames = identity(w.gait.motion.frameCount(), w.gait.motion.frameTimeS());
  const ContactInterval target = middle(w.contacts.rightIntervals);
  // A detector that missed this contact: the contacts without it.
  FootContacts missed = w.contacts;
  ASSERT_TRUE(applyContactEdits(missed, {removeAt(Foot::Right, target.first + 2)}, frames, false)
                  .errors.empty());
  const TakeSteps missedSteps = stepsFromContacts(w.gait.motion, w.positions, missed, StepConfig{});
  // The analyst sets it where the foot was planted.
  FootContacts corrected = missed;
  ContactEditResult r =
      applyContactEdits(corrected, {setOn(Foot::Right, target.first, target.last)}, frames, false);
  ASSERT_TRUE(r.errors.empty());
  EXPECT_TRUE(r.applied[0].replaced.empty());  // it overlapped nothing left
  TakeSteps after = stepsFromContacts(w.gait.motion, w.positions, corrected, StepConfig{});
  markEditedSteps(missedSteps.steps, after.steps, r.applied);
  ASSERT_EQ(after.steps.size(), missedSteps.steps.size() + 1);
  ASSERT_EQ(after.steps.size(), w.steps.steps.size());
  // The steps are the ones of the known strikes again, and the two around the set strike are
  // marked edited.
  for (size_t i = 0; i < after.steps.size(); ++i) {
    EXPECT_EQ(after.steps[i].startFrame, w.steps.steps[i].startFrame) << i;
    EXPECT_EQ(after.steps[i].endFrame, w.steps.steps[i].endFrame) << i;
    const bool touches =
        after.steps[i].startFrame == target.first || after.steps[i].endFrame == target.first;
    EXPECT_EQ(after.steps[i].edited, touches) << i;
  }
  EXPECT_EQ(r.applied[0].stepsAfter.size(), 2u);
  // Its level is measured like the detected one's.
  const auto set = std::find_if(corrected.rightIntervals.begin(), corrected.rightIntervals.end(),
                                [&](const ContactInterval& c) { return c.first == target.first; });
  ASSERT_NE(set, corrected.rightIntervals.end());
  EXPECT_DOUBLE_EQ(set->levelM, target.levelM);
}

TEST(ContactEdits, ASetIntervalReplacesWhatItOverlaps) {
  const Walk w = walk();
  const SourceFrames frames = identity(w.gait.motion.frameCount(), w.gait.motion.frameTimeS());
  const auto& left = w.contacts.leftIntervals;
  const size_t k = left.size() / 2;
  // From inside one contact to inside the next: both are replaced by one long contact.
  const int on = (left[k].first + left[k].last) / 2;
  const int off = (left[k + 1].first + left[k + 1].last) / 2;
  FootContacts edited = w.contacts;
  const ContactEditResult r =
      applyContactEdits(edited, {setOn(Foot::Left, on, off)}, frames, false);
  ASSERT_TRUE(r.errors.empty());
  ASSERT_EQ(r.applied[0].replaced.size(), 2u);
  EXPECT_EQ(r.applied[0].replaced[0].first, left[k].first);
  EXPECT_EQ(r.applied[0].replaced[1].first, left[k + 1].first);
  EXPECT_EQ(edited.leftIntervals.size(), left.size() - 1);
  const auto set = std::find_if(edited.leftIntervals.begin(), edited.leftIntervals.end(),
                                [&](const ContactInterval& c) { return c.first == on; });
  ASSERT_NE(set, edited.leftIntervals.end());
  EXPECT_EQ(set->last, off);
  // Flags follow: the replaced contacts' outer parts are gone, the set frames are planted.
  EXPECT_EQ(edited.left[left[k].first], 0);
  EXPECT_EQ(edited.left[on], 1);
  EXPECT_EQ(edited.left[off], 1);
  EXPECT_EQ(edited.left[left[k + 1].last], 0);
  // The other foot is untouched.
  EXPECT_EQ(edited.rightIntervals.size(), w.contacts.rightIntervals.size());
}

TEST(ContactEdits, EditsThatMatchNothingAreErrorsNamingTheEdit) {
  const Walk w = walk();
  const SourceFrames frames = identity(w.gait.motion.frameCount(), w.gait.motion.frameTimeS());
  const auto& left = w.contacts.leftIntervals;
  const int swing = (left[1].last + left[2].first) / 2;  // the left foot in the air
  ASSERT_EQ(w.contacts.left[swing], 0);
  FootContacts edited = w.contacts;
  const ContactEditResult r =
      applyContactEdits(edited,
                        {removeAt(Foot::Left, swing),
                         setOn(Foot::Left, frames.lastFileFrame() - 5, frames.lastFileFrame() + 10),
                         removeAt(Foot::Left, left[3].first), removeAt(Foot::Left, left[3].last)},
                        frames, false);
  ASSERT_EQ(r.errors.size(), 3u);
  EXPECT_EQ(r.errors[0].where, "contacts[remove " + std::to_string(swing) + "]");
  EXPECT_NE(r.errors[0].message.find("matches nothing"), std::string::npos);
  EXPECT_NE(r.errors[0].message.find("inspect"), std::string::npos) << "says how to find them";
  EXPECT_NE(r.errors[1].message.find("already removed"), std::string::npos)
      << r.errors[1].message;  // the second removal of contact 3
  EXPECT_NE(r.errors[2].message.find("outside the analysed file frames"), std::string::npos);
  EXPECT_EQ(r.applied.size(), 1u);  // the first removal of contact 3 still applies
  EXPECT_EQ(edited.leftIntervals.size(), left.size() - 1);
}

TEST(ContactEdits, TheMirroredCopyGetsTheEditOnTheOtherFoot) {
  const Walk w = walk();
  const SourceFrames frames = identity(w.gait.motion.frameCount(), w.gait.motion.frameTimeS());
  const ContactInterval target = middle(w.contacts.rightIntervals);
  FootContacts mirroredCopy = w.contacts;  // its left foot is the original's right
  std::swap(mirroredCopy.leftIntervals, mirroredCopy.rightIntervals);
  std::swap(mirroredCopy.left, mirroredCopy.right);
  std::swap(mirroredCopy.leftHeightM, mirroredCopy.rightHeightM);
  const ContactEditResult r = applyContactEdits(
      mirroredCopy, {removeAt(Foot::Right, target.first + 1)}, frames, /*mirrored=*/true);
  ASSERT_TRUE(r.errors.empty()) << r.errors.front().message;
  EXPECT_EQ(r.applied[0].foot, Foot::Left);
  EXPECT_EQ(mirroredCopy.leftIntervals.size(), w.contacts.rightIntervals.size() - 1);
  EXPECT_EQ(mirroredCopy.rightIntervals.size(), w.contacts.leftIntervals.size());
}

TEST(ContactEdits, FramesCountInTheSourceFileWhateverTheResampling) {
  // The same gait at 120 Hz, as a CMU file, analysed at 60 fps: an edit written in 120 Hz file
  // frames removes the same contact as its 60 fps twin.
  test::LocomotionParams p;
  p.fps = 120.0;
  const test::Gait gait = test::makeLocomotion(p);
  const Motion prepared = resample(gait.motion, 1.0 / 60.0);
  const SourceFrames frames = sourceFramesOf(gait.motion, prepared);
  const TakeSteps detected = detectSteps(prepared, StepConfig{});
  const ContactInterval target = middle(detected.contacts.leftIntervals);
  const int fileFrame = frames.toFile((target.first + target.last) / 2);
  EXPECT_NEAR(fileFrame, target.first + target.last, 2);  // twice the 60 fps frame
  const EditedSteps edited = detectStepsWithEdits(prepared, StepConfig{},
                                                  {removeAt(Foot::Left, fileFrame)}, frames, false);
  ASSERT_TRUE(edited.edits.errors.empty()) << edited.edits.errors.front().message;
  EXPECT_EQ(edited.edits.applied[0].firstFrame, target.first);
  EXPECT_EQ(edited.edits.detectedStepCount, static_cast<int>(detected.steps.size()));
  EXPECT_EQ(edited.steps.steps.size() + 1, detected.steps.size());
  // Without edits it is plain detection.
  const EditedSteps none = detectStepsWithEdits(prepared, StepConfig{}, {}, frames, false);
  EXPECT_EQ(none.steps.steps.size(), detected.steps.size());
  EXPECT_TRUE(std::none_of(none.steps.steps.begin(), none.steps.steps.end(),
                           [](const Step& s) { return s.edited; }));
}

TEST(ContactEditsText, RoundTripsThroughTheProvenanceSpelling) {
  const std::vector<ContactEdit> edits = {setOn(Foot::Left, 120, 160), removeAt(Foot::Right, 95)};
  const std::string text = contactEditsText(edits);
  EXPECT_EQ(text, "left on 120 off 160; right remove_at 95");
  const std::vector<ContactEdit> back = contactEditsFromText(text);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].kind, ContactEdit::Kind::Set);
  EXPECT_EQ(back[0].onFrame, 120);
  EXPECT_EQ(back[0].offFrame, 160);
  EXPECT_EQ(back[1].kind, ContactEdit::Kind::Remove);
  EXPECT_EQ(back[1].foot, Foot::Right);
  EXPECT_EQ(back[1].atFrame, 95);
  EXPECT_THROW(contactEditsFromText("left on 120"), std::invalid_argument);
  EXPECT_THROW(contactEditsFromText("middle remove_at 3"), std::invalid_argument);
}

}  // namespace
}  // namespace stepgraph
