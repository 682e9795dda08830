#include "CairoText.h"

#include "Canvas.h"

namespace stepgraph::views::figure {

void selectFont(cairo_t* cr, const std::string& family, double sizePt, bool bold) {
  cairo_select_font_face(cr, family.c_str(), CAIRO_FONT_SLANT_NORMAL,
                         bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
  cairo_set_font_size(cr, sizePt);
  // Hinted metrics snap advances to device pixels, so widths would change with the dpi and
  // differ between PNG and PDF; unhinted, text scales exactly with the figure.
  cairo_font_options_t* options = cairo_font_options_create();
  cairo_font_options_set_hint_metrics(options, CAIRO_HINT_METRICS_OFF);
  cairo_font_options_set_hint_style(options, CAIRO_HINT_STYLE_NONE);
  cairo_font_options_set_antialias(options, CAIRO_ANTIALIAS_GRAY);
  cairo_set_font_options(cr, options);
  cairo_font_options_destroy(options);
}

}  // namespace stepgraph::views::figure
