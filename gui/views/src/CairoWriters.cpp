// PNG and PDF through cairo (a dependency of Debian's VTK already; libcairo2-dev for headers).
#include <cairo-pdf.h>
#include <cairo-ps.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <type_traits>

#include "CairoText.h"
#include "FigureWriters.h"

namespace stepgraph::views::figure {

namespace {

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using SurfacePtr = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using ContextPtr = std::unique_ptr<cairo_t, ContextDeleter>;

void setColour(cairo_t* cr, const Rgb& c) {
  cairo_set_source_rgb(cr, c.r, c.g, c.b);
}

void applyStroke(cairo_t* cr, const Stroke& s) {
  setColour(cr, s.colour);
  cairo_set_line_width(cr, s.widthPt);
  switch (s.dash) {
    case Dash::Solid:
      cairo_set_dash(cr, nullptr, 0, 0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      break;
    case Dash::Dashed: {
      const double d[2] = {3.2 * s.widthPt + 1.0, 1.8 * s.widthPt + 0.8};
      cairo_set_dash(cr, d, 2, 0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_BUTT);
      break;
    }
    case Dash::Dotted: {
      // Round dots: zero-length dashes with round caps, one width apart.
      const double d[2] = {0.0, 2.0 * s.widthPt};
      cairo_set_dash(cr, d, 2, 0);
      cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
      break;
    }
  }
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
}

void fillAndStroke(cairo_t* cr, const std::optional<Rgb>& fill,
                   const std::optional<Stroke>& stroke) {
  if (fill) {
    setColour(cr, *fill);
    if (stroke) {
      cairo_fill_preserve(cr);
    } else {
      cairo_fill(cr);
    }
  }
  if (stroke) {
    applyStroke(cr, *stroke);
    cairo_stroke(cr);
  }
  cairo_new_path(cr);
}

void draw(cairo_t* cr, const Shape& shape) {
  std::visit(
      [cr](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, RectShape>) {
          cairo_rectangle(cr, s.x, s.y, s.w, s.h);
          fillAndStroke(cr, s.fill, s.stroke);
        } else if constexpr (std::is_same_v<T, PathShape>) {
          if (s.points.empty()) return;
          cairo_move_to(cr, s.points[0].x, s.points[0].y);
          for (size_t i = 1; i < s.points.size(); ++i)
            cairo_line_to(cr, s.points[i].x, s.points[i].y);
          if (s.closed) cairo_close_path(cr);
          fillAndStroke(cr, s.fill, s.stroke);
        } else if constexpr (std::is_same_v<T, MarkerShape>) {
          const double r = s.sizePt / 2;
          const double x = s.centre.x, y = s.centre.y;
          switch (s.marker) {
            case Marker::Circle:
              cairo_arc(cr, x, y, r, 0, 2 * M_PI);
              cairo_close_path(cr);
              break;
            case Marker::Diamond:
              cairo_move_to(cr, x, y - r * 1.15);
              cairo_line_to(cr, x + r * 1.15, y);
              cairo_line_to(cr, x, y + r * 1.15);
              cairo_line_to(cr, x - r * 1.15, y);
              cairo_close_path(cr);
              break;
            case Marker::Square:
              cairo_rectangle(cr, x - r, y - r, 2 * r, 2 * r);
              break;
          }
          fillAndStroke(cr, s.fill, s.stroke);
        } else if constexpr (std::is_same_v<T, TextShape>) {
          cairo_save(cr);
          if (s.rotated) {
            cairo_translate(cr, s.anchorX, s.anchorY);
            cairo_rotate(cr, -M_PI / 2);
            cairo_translate(cr, -s.anchorX, -s.anchorY);
          }
          selectFont(cr, s.family, s.sizePt, s.bold);
          setColour(cr, s.colour);
          cairo_move_to(cr, s.baselineX, s.baselineY);
          cairo_show_text(cr, s.text.c_str());
          cairo_new_path(cr);
          cairo_restore(cr);
        } else if constexpr (std::is_same_v<T, ClipPush>) {
          cairo_save(cr);
          cairo_rectangle(cr, s.x, s.y, s.w, s.h);
          cairo_clip(cr);
        } else {
          cairo_restore(cr);
        }
      },
      shape);
}

void drawCanvas(cairo_t* cr, const Canvas& canvas) {
  setColour(cr, canvas.background());
  cairo_rectangle(cr, 0, 0, canvas.widthPt(), canvas.heightPt());
  cairo_fill(cr);
  for (const Shape& s : canvas.shapes()) draw(cr, s);
}

void check(cairo_surface_t* surface, const char* what) {
  if (cairo_surface_status(surface) != CAIRO_STATUS_SUCCESS) {
    throw std::runtime_error(std::string(what) + ": " +
                             cairo_status_to_string(cairo_surface_status(surface)));
  }
}

cairo_status_t appendBytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

std::uint32_t crc32(const std::string& bytes) {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xedb88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t c = 0xffffffffu;
  for (unsigned char b : bytes) c = table[(c ^ b) & 0xff] ^ (c >> 8);
  return c ^ 0xffffffffu;
}

void putU32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<char>((v >> shift) & 0xff));
}

}  // namespace

Raster rasterise(const Canvas& canvas, double pxPerPt) {
  Raster raster;
  raster.widthPx = std::max(1, static_cast<int>(std::lround(canvas.widthPt() * pxPerPt)));
  raster.heightPx = std::max(1, static_cast<int>(std::lround(canvas.heightPt() * pxPerPt)));
  SurfacePtr surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, raster.widthPx, raster.heightPx));
  check(surface.get(), "figure raster");
  ContextPtr cr(cairo_create(surface.get()));
  cairo_scale(cr.get(), static_cast<double>(raster.widthPx) / canvas.widthPt(),
              static_cast<double>(raster.heightPx) / canvas.heightPt());
  drawCanvas(cr.get(), canvas);
  cairo_surface_flush(surface.get());
  const unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  raster.rgb.resize(static_cast<size_t>(raster.widthPx) * raster.heightPx * 3);
  for (int y = 0; y < raster.heightPx; ++y) {
    const auto* row =
        reinterpret_cast<const std::uint32_t*>(data + static_cast<size_t>(y) * stride);
    std::uint8_t* out = raster.rgb.data() + static_cast<size_t>(y) * raster.widthPx * 3;
    for (int x = 0; x < raster.widthPx; ++x) {
      const std::uint32_t p = row[x];
      out[3 * x] = static_cast<std::uint8_t>((p >> 16) & 0xff);
      out[3 * x + 1] = static_cast<std::uint8_t>((p >> 8) & 0xff);
      out[3 * x + 2] = static_cast<std::uint8_t>(p & 0xff);
    }
  }
  return raster;
}

std::string encodePng(const Raster& raster, double dpi) {
  SurfacePtr surface(
      cairo_image_surface_create(CAIRO_FORMAT_RGB24, raster.widthPx, raster.heightPx));
  check(surface.get(), "PNG encoding");
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  for (int y = 0; y < raster.heightPx; ++y) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<size_t>(y) * stride);
    const std::uint8_t* in = raster.rgb.data() + static_cast<size_t>(y) * raster.widthPx * 3;
    for (int x = 0; x < raster.widthPx; ++x) {
      row[x] = 0xff000000u | (std::uint32_t(in[3 * x]) << 16) |
               (std::uint32_t(in[3 * x + 1]) << 8) | std::uint32_t(in[3 * x + 2]);
    }
  }
  cairo_surface_mark_dirty(surface.get());
  std::string png;
  if (cairo_surface_write_to_png_stream(surface.get(), appendBytes, &png) != CAIRO_STATUS_SUCCESS)
    throw std::runtime_error("PNG encoding failed");
  // Insert a pHYs chunk (pixels per metre) after IHDR (8-byte signature + 25-byte IHDR).
  if (dpi > 0.0 && png.size() > 33) {
    const auto ppm = static_cast<std::uint32_t>(std::lround(dpi / 0.0254));
    std::string body = "pHYs";
    putU32(body, ppm);
    putU32(body, ppm);
    body.push_back('\1');  // unit: metre
    std::string chunk;
    putU32(chunk, 9);
    chunk += body;
    putU32(chunk, crc32(body));
    png.insert(33, chunk);
  }
  return png;
}

std::string writePdf(const Canvas& canvas, const std::string& title) {
  std::string pdf;
  SurfacePtr surface(
      cairo_pdf_surface_create_for_stream(appendBytes, &pdf, canvas.widthPt(), canvas.heightPt()));
  check(surface.get(), "PDF output");
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_TITLE, title.c_str());
  cairo_pdf_surface_set_metadata(surface.get(), CAIRO_PDF_METADATA_CREATOR, "stepgraph");
  {
    ContextPtr cr(cairo_create(surface.get()));
    drawCanvas(cr.get(), canvas);
    cairo_show_page(cr.get());
  }
  cairo_surface_finish(surface.get());
  check(surface.get(), "PDF output");
  return pdf;
}

std::string writeEps(const Canvas& canvas, const std::string& title) {
  std::string eps;
  SurfacePtr surface(
      cairo_ps_surface_create_for_stream(appendBytes, &eps, canvas.widthPt(), canvas.heightPt()));
  check(surface.get(), "EPS output");
  cairo_ps_surface_set_eps(surface.get(), 1);
  cairo_ps_surface_restrict_to_level(surface.get(), CAIRO_PS_LEVEL_3);
  const std::string dsc = "%%Title: " + title;
  cairo_ps_surface_dsc_comment(surface.get(), dsc.c_str());
  {
    ContextPtr cr(cairo_create(surface.get()));
    drawCanvas(cr.get(), canvas);
    cairo_show_page(cr.get());
  }
  cairo_surface_finish(surface.get());
  check(surface.get(), "EPS output");
  return eps;
}

std::string encodeTiff(const Raster& raster, double dpi) {
  // Little-endian baseline TIFF: header, the pixels in one strip, then the directory and the
  // values that do not fit in an entry (bits per sample, the two resolutions).
  std::string out;
  const auto u16 = [&out](std::uint32_t v) {
    out.push_back(static_cast<char>(v & 0xff));
    out.push_back(static_cast<char>((v >> 8) & 0xff));
  };
  const auto u32 = [&](std::uint32_t v) {
    u16(v & 0xffff);
    u16(v >> 16);
  };
  const std::uint32_t pixels = static_cast<std::uint32_t>(raster.rgb.size());
  const std::uint32_t dirOffset = 8 + pixels + (pixels % 2);
  out += "II";
  u16(42);
  u32(dirOffset);
  out.append(reinterpret_cast<const char*>(raster.rgb.data()), raster.rgb.size());
  if (pixels % 2) out.push_back('\0');
  constexpr int kEntries = 12;
  const std::uint32_t extra = dirOffset + 2 + kEntries * 12 + 4;
  const std::uint32_t bitsAt = extra, xResAt = extra + 6, yResAt = extra + 14;
  u16(kEntries);
  const auto entry = [&](std::uint32_t tag, std::uint32_t type, std::uint32_t count,
                         std::uint32_t value) {
    u16(tag);
    u16(type);
    u32(count);
    if (type == 3 && count == 1) {
      u16(value);
      u16(0);
    } else {
      u32(value);
    }
  };
  entry(256, 4, 1, static_cast<std::uint32_t>(raster.widthPx));   // ImageWidth
  entry(257, 4, 1, static_cast<std::uint32_t>(raster.heightPx));  // ImageLength
  entry(258, 3, 3, bitsAt);                                       // BitsPerSample 8,8,8
  entry(259, 3, 1, 1);                                            // Compression: none
  entry(262, 3, 1, 2);                                            // Photometric: RGB
  entry(273, 4, 1, 8);                                            // StripOffsets
  entry(277, 3, 1, 3);                                            // SamplesPerPixel
  entry(278, 4, 1, static_cast<std::uint32_t>(raster.heightPx));  // RowsPerStrip
  entry(279, 4, 1, pixels);                                       // StripByteCounts
  entry(282, 5, 1, xResAt);                                       // XResolution
  entry(283, 5, 1, yResAt);                                       // YResolution
  entry(296, 3, 1, 2);                                            // ResolutionUnit: inch
  u32(0);                                                         // no next directory
  u16(8);
  u16(8);
  u16(8);
  const auto density = static_cast<std::uint32_t>(std::lround(std::max(1.0, dpi) * 100.0));
  u32(density);
  u32(100);
  u32(density);
  u32(100);
  return out;
}

}  // namespace stepgraph::views::figure
