#pragma once
// The writers of a figure's display list: raster (PNG, the on-screen view), PDF (cairo: fonts
// embedded as subsets) and SVG (written here: <text> elements that name the font, so text
// stays searchable and editable). All three draw the same shapes in the same order.

#include <cstdint>
#include <string>
#include <vector>

#include "Canvas.h"

namespace stepgraph::views::figure {

/// RGB pixels, rows from the top.
struct Raster {
  int widthPx = 0, heightPx = 0;
  std::vector<std::uint8_t> rgb;
};

/// Rasterises at `pxPerPt` (dpi / 72); the pixel size is the canvas size times that, rounded.
Raster rasterise(const Canvas& canvas, double pxPerPt);
/// PNG bytes of a raster, with its density (pHYs) so print software sizes it right.
std::string encodePng(const Raster& raster, double dpi);
/// Baseline TIFF bytes (RGB, 8 bits, uncompressed, one strip) with its density in dpi.
std::string encodeTiff(const Raster& raster, double dpi);
/// Encapsulated PostScript (level 3) of the canvas, fonts embedded.
std::string writeEps(const Canvas& canvas, const std::string& title);
/// A one-page PDF of the canvas's size in points, fonts embedded.
std::string writePdf(const Canvas& canvas, const std::string& title);
/// An SVG document of the canvas's physical size (width/height in inches, user unit = 1 pt).
std::string writeSvg(const Canvas& canvas, const std::string& title);

}  // namespace stepgraph::views::figure
