#pragma once
// Image regression comparison (after VTK's vtkTesting and F3D's image tests): a candidate image
// is compared with a committed baseline through vtkImageDifference, which tolerates
// anti-aliasing differences by comparing each pixel with the neighbourhood of its twin. The
// error is vtkImageDifference's thresholded error divided by the pixel count, scaled by 1e4 so
// that a threshold of 1 means "an average of 1e-4 per pixel" (a few dozen stray pixels at
// 800x500); 0 means identical.

#include <filesystem>
#include <string>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

namespace stepgraph::test {

vtkSmartPointer<vtkImageData> readPng(const std::filesystem::path& path);

struct ImageComparison {
  bool sameSize = false;
  int candidateWidth = 0, candidateHeight = 0, baselineWidth = 0, baselineHeight = 0;
  double error = 0.0;                        ///< see the header comment
  vtkSmartPointer<vtkImageData> difference;  ///< per-pixel difference image
};

ImageComparison compareImages(vtkImageData* candidate, vtkImageData* baseline);

/// Outcome of checking a candidate file against a baseline file.
struct BaselineCheck {
  bool passed = false;
  std::string message;  ///< what happened, with the fix (accept command, diff path)
};

/// Compares `candidate` with `baseline`. A missing baseline fails with a message saying how to
/// accept the candidate; with STEPGRAPH_ACCEPT_BASELINES=1 in the environment it is copied to
/// the baseline instead (and the check passes). A failed comparison writes the difference
/// image next to the candidate (<name>.diff.png).
BaselineCheck checkAgainstBaseline(const std::filesystem::path& candidate,
                                   const std::filesystem::path& baseline, double threshold);

}  // namespace stepgraph::test
