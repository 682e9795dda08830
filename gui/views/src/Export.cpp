#include "stepgraph/views/Export.h"

#include <vtkGL2PSExporter.h>
#include <vtkNew.h>
#include <vtkPDFExporter.h>
#include <vtkPNGWriter.h>
#include <vtkRenderWindow.h>
#include <vtkUnsignedCharArray.h>
#include <vtkWindowToImageFilter.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "stepgraph/views/AtomicOutput.h"
#include "stepgraph/views/Display.h"
#include "stepgraph/views/SkeletonView.h"

namespace stepgraph::views {

namespace fs = std::filesystem;

namespace {

std::optional<int> parseInt(std::string_view text) {
  int value = 0;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (text.empty() || result.ec != std::errc() || result.ptr != end) return std::nullopt;
  return value;
}

void checkOptions(const ExportOptions& options) {
  if (!(options.scale > 0.0) || options.scale > 16.0) {
    throw std::invalid_argument("export scale " + std::to_string(options.scale) +
                                ": expected a factor in (0, 16]");
  }
  if (options.size.widthPx < 16 || options.size.heightPx < 16) {
    throw std::invalid_argument("export size " + std::to_string(options.size.widthPx) + "x" +
                                std::to_string(options.size.heightPx) +
                                ": expected at least 16x16");
  }
}

ImageSize scaledSize(const ExportOptions& options) {
  return {static_cast<int>(std::lround(options.size.widthPx * options.scale)),
          static_cast<int>(std::lround(options.size.heightPx * options.scale))};
}

/// Attaches a view to its own offscreen window with a scaled theme, and puts everything back
/// (theme, previous window) when it goes out of scope.
class OffscreenSession {
 public:
  OffscreenSession(View& view, ImageSize pixels, double themeScale, int multiSamples)
      : view_(view), previous_(view.window()), theme_(view.theme()) {
    window_->SetOffScreenRendering(1);
    window_->SetMultiSamples(std::max(0, multiSamples));
    window_->SetSize(pixels.widthPx, pixels.heightPx);
    window_->SetWindowName("stepgraph export");
    view_.setTheme(theme_.scaled(themeScale));
    view_.attach(window_);
  }
  ~OffscreenSession() {
    view_.detach();
    view_.setTheme(theme_);
    if (previous_ != nullptr) view_.attach(previous_);
  }
  OffscreenSession(const OffscreenSession&) = delete;
  OffscreenSession& operator=(const OffscreenSession&) = delete;

  vtkRenderWindow* window() const { return window_; }
  void render() {
    view_.update();
    window_->Render();
    // Charts lay out their axes from text sizes measured during the previous paint; after a
    // theme change (export scale) the first paint still uses the old sizes, so paint twice.
    if (view_.isChart()) window_->Render();
  }
  vtkSmartPointer<vtkImageData> capture() {
    render();
    vtkNew<vtkWindowToImageFilter> grab;
    grab->SetInput(window_);
    grab->SetInputBufferTypeToRGB();
    grab->ReadFrontBufferOff();
    grab->ShouldRerenderOff();
    grab->Update();
    vtkSmartPointer<vtkImageData> image = vtkSmartPointer<vtkImageData>::New();
    image->DeepCopy(grab->GetOutput());
    return image;
  }

 private:
  View& view_;
  vtkRenderWindow* previous_;
  Theme theme_;
  vtkNew<vtkRenderWindow> window_;
};

}  // namespace

std::optional<ImageSize> parseImageSize(std::string_view text) {
  const auto x = text.find_first_of("xX");
  if (x == std::string_view::npos) return std::nullopt;
  const auto w = parseInt(text.substr(0, x));
  const auto h = parseInt(text.substr(x + 1));
  if (!w || !h || *w < 16 || *h < 16 || *w > 16384 || *h > 16384) return std::nullopt;
  return ImageSize{*w, *h};
}

ExportFormat exportFormatFor(const fs::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".png") return ExportFormat::Png;
  if (ext == ".svg") return ExportFormat::Svg;
  if (ext == ".pdf") return ExportFormat::Pdf;
  throw std::invalid_argument(path.string() + ": unknown output format '" + ext +
                              "' (expected .png, .svg or .pdf)");
}

vtkSmartPointer<vtkImageData> renderImage(View& view, const ExportOptions& options) {
  requireDisplay("render an image");
  checkOptions(options);
  OffscreenSession session(view, scaledSize(options), options.scale, options.multiSamples);
  return session.capture();
}

void writePng(vtkImageData* image, const fs::path& path) {
  vtkNew<vtkPNGWriter> writer;
  writer->SetInputData(image);
  writer->WriteToMemoryOn();
  writer->Write();
  vtkUnsignedCharArray* bytes = writer->GetResult();
  if (bytes == nullptr || bytes->GetNumberOfTuples() == 0) {
    throw std::runtime_error(path.string() + ": PNG encoding failed");
  }
  writeBytesAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                          static_cast<size_t>(bytes->GetNumberOfTuples())));
}

void exportPng(View& view, const fs::path& path, const ExportOptions& options) {
  const auto image = renderImage(view, options);
  writePng(image, path);
}

void exportVector(View& view, const fs::path& path, const ExportOptions& options) {
  const ExportFormat format = exportFormatFor(path);
  if (format == ExportFormat::Png) {
    throw std::invalid_argument(path.string() + ": not a vector format (use .svg or .pdf)");
  }
  if (!view.isChart()) {
    throw std::invalid_argument(path.string() +
                                ": 3D views export PNG only (vector output is for charts)");
  }
  requireDisplay("export a vector figure");
  checkOptions(options);
  // Vector output: layout size = page size; no theme scaling (vectors scale themselves).
  OffscreenSession session(view, options.size, 1.0, 0);
  session.render();
  AtomicOutput out(path);
  if (format == ExportFormat::Svg) {
    vtkNew<vtkGL2PSExporter> exporter;
    exporter->SetRenderWindow(session.window());
    exporter->SetFileFormatToSVG();
    exporter->SetSortToOff();  // 2D: painter's order is the right order
    exporter->CompressOff();
    exporter->DrawBackgroundOn();
    exporter->TextAsPathOff();  // <text> elements: searchable, editable, crisp
    exporter->SilentOn();
    exporter->SetTitle(path.filename().string().c_str());
    // GL2PS appends the extension to the prefix itself.
    fs::path prefix = out.temporary();
    prefix.replace_extension();
    exporter->SetFilePrefix(prefix.string().c_str());
    exporter->Write();
  } else {
    vtkNew<vtkPDFExporter> exporter;
    exporter->SetRenderWindow(session.window());
    exporter->SetFileName(out.temporary().string().c_str());
    exporter->SetTitle(path.filename().string().c_str());
    exporter->Write();
  }
  out.commit();
}

void exportFigure(View& view, const fs::path& path, const ExportOptions& options) {
  if (exportFormatFor(path) == ExportFormat::Png) {
    exportPng(view, path, options);
  } else {
    exportVector(view, path, options);
  }
}

std::optional<FrameRange> parseFrameRange(std::string_view text) {
  FrameRange range;
  std::vector<std::string_view> parts;
  size_t start = 0;
  while (true) {
    const auto colon = text.find(':', start);
    parts.push_back(text.substr(start, colon == std::string_view::npos ? colon : colon - start));
    if (colon == std::string_view::npos) break;
    start = colon + 1;
  }
  if (parts.empty() || parts.size() > 3) return std::nullopt;
  const auto first = parseInt(parts[0]);
  if (!first || *first < 0) return std::nullopt;
  range.first = *first;
  if (parts.size() >= 2) {
    if (parts[1].empty()) {
      range.last = -1;
    } else {
      const auto last = parseInt(parts[1]);
      if (!last || *last < range.first) return std::nullopt;
      range.last = *last;
    }
  }
  if (parts.size() == 3) {
    const auto step = parseInt(parts[2]);
    if (!step || *step < 1) return std::nullopt;
    range.step = *step;
  }
  return range;
}

std::vector<fs::path> exportFrameSequence(SkeletonView& view, const fs::path& folder,
                                          const FrameRange& range, const ExportOptions& options,
                                          const FrameProgress& progress) {
  requireDisplay("render a frame sequence");
  checkOptions(options);
  view.update();
  const int count = view.frameCount();
  const int last = range.last < 0 ? count - 1 : std::min(range.last, count - 1);
  if (count == 0 || range.first > last || range.step < 1) {
    throw std::invalid_argument("frame range " + std::to_string(range.first) + ":" +
                                std::to_string(range.last) + ":" + std::to_string(range.step) +
                                " selects no frame of a " + std::to_string(count) +
                                "-frame timeline");
  }
  const int total = (last - range.first) / range.step + 1;
  std::vector<fs::path> written;
  written.reserve(static_cast<size_t>(total));
  const int previousFrame = view.frame();
  OffscreenSession session(view, scaledSize(options), options.scale, options.multiSamples);
  for (int frame = range.first; frame <= last; frame += range.step) {
    view.setFrame(frame);
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06d.png", frame);
    const fs::path file = folder / name;
    writePng(session.capture(), file);
    written.push_back(file);
    if (progress && !progress(static_cast<int>(written.size()), total)) break;
  }
  view.setFrame(previousFrame);
  return written;
}

}  // namespace stepgraph::views
