#include "stepgraph/views/Export.h"

#include <vtkNew.h>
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

#include "Canvas.h"
#include "FigureWriters.h"
#include "stepgraph/io/AtomicFile.h"
#include "stepgraph/views/ChartView.h"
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
  if (options.widthIn < 0.0 || options.widthIn > 60.0 || options.heightIn < 0.0 ||
      options.heightIn > 60.0) {
    throw std::invalid_argument("figure size " + std::to_string(options.widthIn) + " x " +
                                std::to_string(options.heightIn) +
                                " in: expected 0 < width, height <= 60 in");
  }
  if (options.dpi < 0.0 || options.dpi > 2400.0) {
    throw std::invalid_argument("dpi " + std::to_string(options.dpi) +
                                ": expected a density in (0, 2400]");
  }
  if (!(options.fontScale > 0.0) || options.fontScale > 8.0) {
    throw std::invalid_argument("font scale " + std::to_string(options.fontScale) +
                                ": expected a factor in (0, 8]");
  }
  if (options.widthIn <= 0.0 && (options.size.widthPx < 16 || options.size.heightPx < 16)) {
    throw std::invalid_argument("export size " + std::to_string(options.size.widthPx) + "x" +
                                std::to_string(options.size.heightPx) +
                                ": expected at least 16x16");
  }
}

void checkPixels(const PhysicalSize& size) {
  if (size.widthPx() < 16 || size.heightPx() < 16 || size.widthPx() > 16384 ||
      size.heightPx() > 16384) {
    throw std::invalid_argument("figure of " + std::to_string(size.widthPx()) + "x" +
                                std::to_string(size.heightPx()) +
                                " pixels: expected 16..16384 each (change the size, dpi or scale)");
  }
}

/// Sets a view's theme for the export (type scale) and restores it afterwards.
class ThemeOverride {
 public:
  ThemeOverride(View& view, double fontScale) : view_(view), saved_(view.theme()) {
    if (fontScale != 1.0) view_.setTheme(saved_.scaled(fontScale));
  }
  ~ThemeOverride() {
    if (view_.theme().scale != saved_.scale) view_.setTheme(saved_);
  }
  ThemeOverride(const ThemeOverride&) = delete;
  ThemeOverride& operator=(const ThemeOverride&) = delete;

 private:
  View& view_;
  Theme saved_;
};

ChartView& asChart(View& view) {
  auto* chart = dynamic_cast<ChartView*>(&view);
  if (chart == nullptr) throw std::logic_error("not a chart view");
  return *chart;
}

/// The chart's display list at its physical size (layout recorded at the raster density).
figure::Canvas composeChart(View& view, const ExportOptions& options, PhysicalSize& size) {
  ChartView& chart = asChart(view);
  ThemeOverride theme(view, options.fontScale);
  size = physicalSize(view, options);
  checkPixels(size);
  view.update();
  return chart.compose(size.widthIn * 72.0, size.heightIn * 72.0, size.dpi / 72.0);
}

vtkSmartPointer<vtkImageData> toImage(const figure::Raster& raster) {
  auto image = vtkSmartPointer<vtkImageData>::New();
  image->SetDimensions(raster.widthPx, raster.heightPx, 1);
  image->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* out = static_cast<unsigned char*>(image->GetScalarPointer());
  const size_t row = static_cast<size_t>(raster.widthPx) * 3;
  for (int y = 0; y < raster.heightPx; ++y) {  // VTK images start at the bottom row
    std::copy_n(raster.rgb.data() + static_cast<size_t>(y) * row, row,
                out + static_cast<size_t>(raster.heightPx - 1 - y) * row);
  }
  return image;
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

int PhysicalSize::widthPx() const {
  return static_cast<int>(std::lround(widthIn * dpi));
}
int PhysicalSize::heightPx() const {
  return static_cast<int>(std::lround(heightIn * dpi));
}

PhysicalSize physicalSize(const View& view, const ExportOptions& options) {
  PhysicalSize size;
  size.dpi = (options.dpi > 0.0 ? options.dpi : 96.0) * options.scale;
  if (options.widthIn > 0.0) {
    size.widthIn = options.widthIn;
    if (options.heightIn > 0.0) {
      size.heightIn = options.heightIn;
    } else if (const auto* chart = dynamic_cast<const ChartView*>(&view)) {
      size.heightIn = chart->preferredHeightIn(options.widthIn, options.fontScale);
    } else {
      size.heightIn = options.widthIn * 9.0 / 16.0;
    }
  } else {
    size.widthIn = options.size.widthPx / 96.0;
    size.heightIn = options.size.heightPx / 96.0;
  }
  return size;
}

const std::vector<FigurePreset>& figurePresets() {
  static const std::vector<FigurePreset> presets = {
      {"column", 3.5, 300.0, 1.0, 3.5 * 9.0 / 16.0},
      {"page", 7.0, 300.0, 1.0, 7.0 * 9.0 / 16.0},
      {"slide", 13.333, 150.0, 1.75, 7.5},
  };
  return presets;
}

std::optional<FigurePreset> findFigurePreset(std::string_view name) {
  for (const FigurePreset& p : figurePresets())
    if (p.name == name) return p;
  return std::nullopt;
}

ExportOptions presetOptions(const FigurePreset& preset) {
  ExportOptions options;
  options.widthIn = preset.widthIn;
  options.dpi = preset.dpi;
  options.fontScale = preset.fontScale;
  return options;
}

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
  if (ext == ".eps") return ExportFormat::Eps;
  if (ext == ".tif" || ext == ".tiff") return ExportFormat::Tiff;
  throw std::invalid_argument(path.string() + ": unsupported output format '" + ext +
                              "' (supported: .png, .svg, .pdf, .eps, .tif)");
}

vtkSmartPointer<vtkImageData> renderImage(View& view, const ExportOptions& options) {
  requireDisplay("render an image");
  checkOptions(options);
  if (view.isChart()) {
    PhysicalSize size;
    const figure::Canvas canvas = composeChart(view, options, size);
    return toImage(figure::rasterise(canvas, size.dpi / 72.0));
  }
  const PhysicalSize size = physicalSize(view, options);
  checkPixels(size);
  // 3D views: labels are sized in pixels at 96 dpi, so a denser image scales them with it.
  OffscreenSession session(view, {size.widthPx(), size.heightPx()},
                           size.dpi / 96.0 * options.fontScale, options.multiSamples);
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
  io::writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(bytes->GetPointer(0)),
                                             static_cast<size_t>(bytes->GetNumberOfTuples())));
}

void exportPng(View& view, const fs::path& path, const ExportOptions& options) {
  if (view.isChart() && exportFormatFor(path) == ExportFormat::Tiff) {
    requireDisplay("render an image");
    checkOptions(options);
    PhysicalSize size;
    const figure::Canvas canvas = composeChart(view, options, size);
    io::writeFileAtomic(path,
                        figure::encodeTiff(figure::rasterise(canvas, size.dpi / 72.0), size.dpi));
    return;
  }
  if (view.isChart()) {
    requireDisplay("render an image");
    checkOptions(options);
    PhysicalSize size;
    const figure::Canvas canvas = composeChart(view, options, size);
    io::writeFileAtomic(path,
                        figure::encodePng(figure::rasterise(canvas, size.dpi / 72.0), size.dpi));
    return;
  }
  const auto image = renderImage(view, options);
  writePng(image, path);
}

void exportVector(View& view, const fs::path& path, const ExportOptions& options) {
  const ExportFormat format = exportFormatFor(path);
  if (format == ExportFormat::Png || format == ExportFormat::Tiff) {
    throw std::invalid_argument(path.string() +
                                ": not a vector format (supported: .svg, .pdf, .eps)");
  }
  if (!view.isChart()) {
    throw std::invalid_argument(path.string() +
                                ": 3D views are written as PNG only (supported: .png)");
  }
  requireDisplay("export a vector figure");
  checkOptions(options);
  if (options.scale != 1.0) {
    throw std::invalid_argument(path.string() +
                                ": a scale sets the pixel density of a PNG; an SVG or PDF has "
                                "none (set its size in inches instead)");
  }
  PhysicalSize size;
  ExportOptions vector = options;
  vector.dpi = 72.0;  // layout only: vectors have no pixels
  const figure::Canvas canvas = composeChart(view, vector, size);
  const std::string title = path.filename().string();
  io::writeFileAtomic(path, format == ExportFormat::Svg   ? figure::writeSvg(canvas, title)
                            : format == ExportFormat::Eps ? figure::writeEps(canvas, title)
                                                          : figure::writePdf(canvas, title));
}

void exportFigure(View& view, const fs::path& path, const ExportOptions& options) {
  const ExportFormat format = exportFormatFor(path);
  if (format == ExportFormat::Png || format == ExportFormat::Tiff) {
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
  const PhysicalSize size = physicalSize(view, options);
  checkPixels(size);
  OffscreenSession session(view, {size.widthPx(), size.heightPx()},
                           size.dpi / 96.0 * options.fontScale, options.multiSamples);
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
