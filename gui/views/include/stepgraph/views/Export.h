#pragma once
// Figure export. Every function renders offscreen (into its own window, so a view shown in the
// studio can be exported without disturbing it: the view is re-attached afterwards), checks for
// a display first (DisplayUnavailableError), and writes atomically.
//
// Sizes: `size` is the figure's layout size; `scale` multiplies both the pixel count and every
// font, line and marker size of the theme. A 1200x800 figure at scale 3 is a 3600x2400 PNG
// that looks like the 1200x800 one, only sharper (print resolution). Vector outputs (SVG, PDF)
// use the layout size as their page size in points and keep text as text.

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

enum class ExportFormat { Png, Svg, Pdf };
/// By extension (.png, .svg, .pdf, case-insensitive); throws std::invalid_argument naming the
/// file and the accepted extensions otherwise.
ExportFormat exportFormatFor(const std::filesystem::path& path);

struct ExportOptions {
  ImageSize size;
  double scale = 1.0;    ///< > 0; PNG only (vector outputs ignore it)
  int multiSamples = 8;  ///< anti-aliasing of PNG output (0: off, e.g. for exact tests)
};

/// Renders the view offscreen at size * scale pixels and returns the RGB image.
vtkSmartPointer<vtkImageData> renderImage(View& view, const ExportOptions& options);
/// PNG of any view.
void exportPng(View& view, const std::filesystem::path& path, const ExportOptions& options);
/// SVG (GL2PS) or PDF (vtkPDFExporter) of a chart view, by extension; text stays text.
void exportVector(View& view, const std::filesystem::path& path, const ExportOptions& options);
/// By extension: PNG for any view, SVG and PDF for charts (std::invalid_argument for a 3D view).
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
