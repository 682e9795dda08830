#pragma once
// Figure export. Every function renders offscreen (into its own window, so a view shown in the
// studio can be exported without disturbing it: the view is re-attached afterwards), checks for
// a display first (DisplayUnavailableError), and writes atomically.
//
// Sizes are physical: a figure is W x H inches, its type in points at that size (Theme::chart),
// and a PNG has `dpi` pixels per inch. `size` in pixels is the older way to say the same at
// 96 px per inch (1100x620 px = 11.5 x 6.5 in); `scale` multiplies the pixel density only, so
// a figure at scale 3 is the same figure with three times the pixels. SVG and PDF are the same
// figure at the same physical size (no density): the same display list, fonts embedded in the
// PDF and named in the SVG. Presets (column, page, slide) give the usual widths.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

#include "stepgraph/views/View.h"

namespace stepgraph::views {

class SkeletonView;

struct ImageSize {
  int widthPx = 1200;
  int heightPx = 800;
};
/// "WxH" (e.g. "1280x720"), 16..16384 each; empty on anything else.
std::optional<ImageSize> parseImageSize(std::string_view text);

enum class ExportFormat { Png, Svg, Pdf, Eps, Tiff };
/// By extension (.png, .svg, .pdf, .eps, .tif/.tiff, case-insensitive); throws
/// std::invalid_argument naming the file and the supported extensions otherwise. EPS (fonts
/// embedded) and TIFF (RGB, uncompressed, with its density) are what some journals ask for.
ExportFormat exportFormatFor(const std::filesystem::path& path);

struct ExportOptions {
  ImageSize size;          ///< pixels at 96 px per inch (used when widthIn is 0)
  double scale = 1.0;      ///< multiplies the pixel density of raster output
  int multiSamples = 8;    ///< anti-aliasing of 3D PNG output (0: off, e.g. for exact tests)
  double widthIn = 0.0;    ///< > 0: the figure's physical width (overrides size)
  double heightIn = 0.0;   ///< > 0: its height; 0 with widthIn: the view's preferred height
  double dpi = 0.0;        ///< > 0: PNG pixels per inch at scale 1 (default 96)
  double fontScale = 1.0;  ///< multiplies the theme's type and line sizes (slides)
};

/// The size an export resolves to: inches, and the raster density (dpi times scale).
struct PhysicalSize {
  double widthIn = 0.0, heightIn = 0.0, dpi = 96.0;
  int widthPx() const;
  int heightPx() const;
};
/// Resolves options for a view (the view supplies a height when only the width is given).
PhysicalSize physicalSize(const View& view, const ExportOptions& options);

/// Print presets: a width, a density and a type scale. column 3.5 in and page 7 in at 300 dpi
/// (journal column and text widths), slide 13.33 in (a 16:9 slide) at 150 dpi with type 1.75x.
struct FigurePreset {
  std::string name;
  double widthIn = 0.0;
  double dpi = 0.0;
  double fontScale = 1.0;
  double heightIn = 0.0;  ///< for 3D views (charts choose their own height)
};
const std::vector<FigurePreset>& figurePresets();
/// By name; empty for an unknown one.
std::optional<FigurePreset> findFigurePreset(std::string_view name);
/// Options for a preset (scale 1).
ExportOptions presetOptions(const FigurePreset& preset);

/// Renders the view offscreen at size * scale pixels and returns the RGB image.
vtkSmartPointer<vtkImageData> renderImage(View& view, const ExportOptions& options);
/// PNG of any view.
void exportPng(View& view, const std::filesystem::path& path, const ExportOptions& options);
/// SVG, PDF or EPS of a chart view, by extension, at the figure's physical size (scale must be 1:
/// a vector has no pixel density). Text stays text; the PDF embeds its font.
void exportVector(View& view, const std::filesystem::path& path, const ExportOptions& options);
/// By extension: PNG for any view, TIFF, SVG, PDF and EPS for charts (std::invalid_argument naming
/// the supported extensions for a 3D view).
void exportFigure(View& view, const std::filesystem::path& path, const ExportOptions& options);

/// Writes an image as PNG, atomically.
void writePng(vtkImageData* image, const std::filesystem::path& path);

/// Frames first..last (inclusive; last < 0: the final frame) every `step` frames.
struct FrameRange {
  int first = 0;
  int last = -1;
  int step = 1;
};
/// "A:B:STEP", "A:B" or "A" (to the end); empty on anything else.
std::optional<FrameRange> parseFrameRange(std::string_view text);

/// Called after each frame; return false to stop early.
using FrameProgress = std::function<bool(int framesDone, int framesTotal)>;
/// Renders frames of a skeleton view into `folder` as frame_000123.png (the number is the
/// timeline frame), reusing one offscreen window. Returns the files written, in order.
/// Throws std::invalid_argument for an empty range.
std::vector<std::filesystem::path> exportFrameSequence(SkeletonView& view,
                                                       const std::filesystem::path& folder,
                                                       const FrameRange& range,
                                                       const ExportOptions& options,
                                                       const FrameProgress& progress = {});

}  // namespace stepgraph::views
