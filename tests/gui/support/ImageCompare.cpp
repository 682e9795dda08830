#include "ImageCompare.h"

#include <vtkImageDifference.h>
#include <vtkNew.h>
#include <vtkPNGReader.h>

#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "stepgraph/views/Export.h"

namespace stepgraph::test {

namespace fs = std::filesystem;

vtkSmartPointer<vtkImageData> readPng(const fs::path& path) {
  if (!fs::exists(path)) throw std::runtime_error(path.string() + ": no such image");
  vtkNew<vtkPNGReader> reader;
  if (!reader->CanReadFile(path.string().c_str())) {
    throw std::runtime_error(path.string() + ": not a PNG file");
  }
  reader->SetFileName(path.string().c_str());
  reader->Update();
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->DeepCopy(reader->GetOutput());
  return image;
}

ImageComparison compareImages(vtkImageData* candidate, vtkImageData* baseline) {
  ImageComparison result;
  int dc[3], db[3];
  candidate->GetDimensions(dc);
  baseline->GetDimensions(db);
  result.candidateWidth = dc[0], result.candidateHeight = dc[1];
  result.baselineWidth = db[0], result.baselineHeight = db[1];
  result.sameSize = dc[0] == db[0] && dc[1] == db[1];
  if (!result.sameSize) return result;
  vtkNew<vtkImageDifference> diff;
  diff->SetInputData(candidate);
  diff->SetImageData(baseline);
  diff->SetThreshold(16);  // per-channel difference below this is anti-aliasing noise
  diff->AllowShiftOn();
  diff->AveragingOn();
  diff->Update();
  const double pixels = static_cast<double>(dc[0]) * static_cast<double>(dc[1]);
  result.error = diff->GetThresholdedError() / pixels * 1e4;
  result.difference = vtkSmartPointer<vtkImageData>::New();
  result.difference->DeepCopy(diff->GetOutput());
  return result;
}

namespace {
bool acceptRequested() {
  const char* env = std::getenv("STEPGRAPH_ACCEPT_BASELINES");
  return env != nullptr && std::string(env) == "1";
}
}  // namespace

BaselineCheck checkAgainstBaseline(const fs::path& candidate, const fs::path& baseline,
                                   double threshold) {
  BaselineCheck check;
  std::ostringstream msg;
  if (!fs::exists(baseline) || acceptRequested()) {
    if (acceptRequested()) {
      fs::create_directories(baseline.parent_path());
      fs::copy_file(candidate, baseline, fs::copy_options::overwrite_existing);
      check.passed = true;
      msg << "accepted " << candidate.string() << " as the baseline " << baseline.string()
          << " (STEPGRAPH_ACCEPT_BASELINES=1): look at it before committing";
      check.message = msg.str();
      return check;
    }
    msg << "no baseline " << baseline.string() << "; the candidate is " << candidate.string()
        << ".\nLook at it, and if it is right accept it with\n  cp '" << candidate.string() << "' '"
        << baseline.string() << "'\nor rerun the test with STEPGRAPH_ACCEPT_BASELINES=1";
    check.message = msg.str();
    return check;
  }
  const auto result = compareImages(readPng(candidate), readPng(baseline));
  if (!result.sameSize) {
    msg << candidate.string() << " is " << result.candidateWidth << "x" << result.candidateHeight
        << " but the baseline " << baseline.string() << " is " << result.baselineWidth << "x"
        << result.baselineHeight;
    check.message = msg.str();
    return check;
  }
  char error[64];
  std::snprintf(error, sizeof error, "%.3f", result.error);
  if (result.error <= threshold) {
    check.passed = true;
    msg << "image error " << error << " <= threshold " << threshold << " against "
        << baseline.string();
    check.message = msg.str();
    return check;
  }
  fs::path diffPath = candidate;
  diffPath.replace_extension(".diff.png");
  views::writePng(result.difference, diffPath);
  msg << "image error " << error << " > threshold " << threshold << ": " << candidate.string()
      << " differs from " << baseline.string() << "; difference image: " << diffPath.string()
      << ".\nIf the change is intended, accept it with\n  cp '" << candidate.string() << "' '"
      << baseline.string() << "'\nor rerun with STEPGRAPH_ACCEPT_BASELINES=1";
  check.message = msg.str();
  return check;
}

}  // namespace stepgraph::test
