#pragma once
// Source file frames <-> analysis frames. The analysis measures a prepared motion (frames
// skipped and cropped on load, then resampled to 60 fps), but analysts and their annotations
// count the source file's own 0-based frames, as `stepgraph inspect` and every other mocap tool
// does: CMU's 120 Hz frame 340 is analysis frame 170 (one frame skipped: 169).

namespace stepgraph {

struct SourceFrames {
  int firstFileFrame = 0;       ///< file frame of the loaded motion's frame 0 (skipped frames)
  int loadedFrameCount = 0;     ///< file frames kept on load
  double fileFrameTimeS = 0.0;  ///< of the loaded motion (the file's, or the manifest's override)
  int analysisFrameCount = 0;   ///< of the prepared motion
  double analysisFrameTimeS = 0.0;

  int lastFileFrame() const { return firstFileFrame + loadedFrameCount - 1; }
  bool holdsFileFrame(int fileFrame) const {
    return fileFrame >= firstFileFrame && fileFrame <= lastFileFrame();
  }
  /// The analysis frame nearest the file frame's time (half away from zero), clamped to the
  /// prepared motion.
  int toAnalysis(int fileFrame) const;
  /// The file frame nearest the analysis frame's time.
  int toFile(int analysisFrame) const;
  /// The file frames whose analysis frame lies in [first, last]: what a contact of analysis
  /// frames is in file frames, such that every file frame of the range maps back inside it
  /// (a resampled 30 fps take has two analysis frames per file frame). first > last when no
  /// file frame maps inside.
  void toFileRange(int first, int last, int& fileFirst, int& fileLast) const;
};

}  // namespace stepgraph
