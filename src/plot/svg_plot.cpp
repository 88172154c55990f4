#include "eom/plot/svg_plot.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "xml_escape.hpp"

namespace eom {
namespace {

const char* const kColors[] = {"#1f77b4", "#d62728", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};

using detail::xml_escape;

// "Nice" tick positions covering [lo, hi] (Heckbert's rule of 1, 2, 5).
std::vector<double> ticks(double lo, double hi, int target = 5) {
  const double range = hi - lo;
  const double rough = range / target;
  const double magnitude = std::pow(10.0, std::floor(std::log10(rough)));
  double step = magnitude;
  for (double m : {1.0, 2.0, 5.0, 10.0}) {
    step = m * magnitude;
    if (step >= rough) break;
  }
  std::vector<double> out;
  for (double t = std::ceil(lo / step - 1e-9) * step; t <= hi + 1e-9 * range; t += step) out.push_back(std::abs(t) < 1e-12 * step ? 0.0 : t);
  return out;
}

std::string tick_label(double v) {
  std::string s = fmt::format("{:.4g}", v);
  return s == "-0" ? "0" : s;
}

}  // namespace

std::string svg_plot(const Plot& plot) {
  const double width = 900, left = 80, right = 170, top = 50, panel_height = 190, gap = 45, bottom = 50;
  const double height = top + plot.panels.size() * panel_height + (plot.panels.size() - 1) * gap + bottom;
  const double plot_width = width - left - right;
  const double shared_x0 = plot.x.empty() ? 0 : plot.x.front(), shared_x1 = plot.x.empty() ? 1 : plot.x.back();
  std::string out = fmt::format(
      "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"13\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
      width, height);
  out += fmt::format("<text x=\"{}\" y=\"28\" text-anchor=\"middle\" font-size=\"17\" font-weight=\"bold\">{}</text>\n",
                     left + plot_width / 2, xml_escape(plot.title));
  for (std::size_t p = 0; p < plot.panels.size(); ++p) {
    const PlotPanel& panel = plot.panels[p];
    // a panel of its own abscissae (a phase portrait), or the plot's
    bool own_x = false;
    double x0 = shared_x0, x1 = shared_x1;
    for (const PlotSeries& s : panel.series) {
      if (s.x.empty()) continue;
      if (!own_x) x0 = INFINITY, x1 = -INFINITY;
      own_x = true;
      for (double v : s.x) x0 = std::min(x0, v), x1 = std::max(x1, v);
    }
    if (!(x1 > x0)) x0 -= 1, x1 += 1;
    if (own_x) {
      const double pad = 0.05 * (x1 - x0);
      x0 -= pad;
      x1 += pad;
    }
    const auto sx = [&](double x) { return left + (x - x0) / (x1 - x0) * plot_width; };
    const double y_top = top + p * (panel_height + gap), y_bottom = y_top + panel_height;
    double lo = INFINITY, hi = -INFINITY;
    for (const PlotSeries& s : panel.series)
      for (double v : s.y) {
        if (!std::isfinite(v)) continue;
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    if (!(hi > lo)) {  // a constant: give it some room
      lo -= 1;
      hi += 1;
    }
    const double pad = 0.05 * (hi - lo);
    lo -= pad;
    hi += pad;
    const auto sy = [&](double y) { return y_bottom - (y - lo) / (hi - lo) * panel_height; };
    // frame, grid and ticks
    out += fmt::format("<rect x=\"{}\" y=\"{}\" width=\"{}\" height=\"{}\" fill=\"none\" stroke=\"#444\"/>\n", left, y_top, plot_width, panel_height);
    for (double t : ticks(lo, hi)) {
      out += fmt::format("<line x1=\"{0}\" x2=\"{1}\" y1=\"{2:.2f}\" y2=\"{2:.2f}\" stroke=\"#ddd\"/>\n", left, left + plot_width, sy(t));
      out += fmt::format("<text x=\"{}\" y=\"{:.2f}\" text-anchor=\"end\" dominant-baseline=\"middle\">{}</text>\n", left - 6, sy(t), tick_label(t));
    }
    for (double t : ticks(x0, x1)) {
      out += fmt::format("<line x1=\"{0:.2f}\" x2=\"{0:.2f}\" y1=\"{1}\" y2=\"{2}\" stroke=\"#ddd\"/>\n", sx(t), y_top, y_bottom);
      out += fmt::format("<text x=\"{:.2f}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", sx(t), y_bottom + 16, tick_label(t));
    }
    for (double m : own_x ? std::vector<double>{} : plot.markers) {
      out += fmt::format("<line x1=\"{0:.2f}\" x2=\"{0:.2f}\" y1=\"{1}\" y2=\"{2}\" stroke=\"#999\" stroke-dasharray=\"4 3\"/>\n", sx(m), y_top, y_bottom);
    }
    if (lo < 0 && hi > 0) {
      out += fmt::format("<line x1=\"{0}\" x2=\"{1}\" y1=\"{2:.2f}\" y2=\"{2:.2f}\" stroke=\"#888\"/>\n", left, left + plot_width, sy(0));
    }
    out += fmt::format("<text transform=\"translate({},{:.2f}) rotate(-90)\" text-anchor=\"middle\">{}</text>\n", 22, (y_top + y_bottom) / 2,
                       xml_escape(panel.y_label));
    // curves and legend
    for (std::size_t s = 0; s < panel.series.size(); ++s) {
      const PlotSeries& series = panel.series[s];
      const char* color = kColors[s % (sizeof kColors / sizeof *kColors)];
      // a value that is not finite (NaN: not defined there) is a gap in the curve
      std::string points;
      const std::vector<double>& xs = series.x.empty() ? plot.x : series.x;
      const auto flush = [&] {
        if (!points.empty()) out += fmt::format("<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"2\" points=\"{}\"/>\n", color, points);
        points.clear();
      };
      for (std::size_t i = 0; i < xs.size() && i < series.y.size(); ++i) {
        if (std::isfinite(xs[i]) && std::isfinite(series.y[i])) points += fmt::format("{:.2f},{:.2f} ", sx(xs[i]), sy(series.y[i]));
        else flush();
      }
      flush();
      const double ly = y_top + 14 + 18 * static_cast<double>(s);
      out += fmt::format("<line x1=\"{0}\" x2=\"{1}\" y1=\"{2}\" y2=\"{2}\" stroke=\"{3}\" stroke-width=\"3\"/>\n", left + plot_width + 12,
                         left + plot_width + 34, ly, color);
      out += fmt::format("<text x=\"{}\" y=\"{}\" dominant-baseline=\"middle\">{}</text>\n", left + plot_width + 40, ly, xml_escape(series.label));
    }
    // the x label under a panel of its own x, and under the last panel of the plot's x
    bool last_shared = !own_x;
    for (std::size_t q = p + 1; q < plot.panels.size() && last_shared; ++q) {
      for (const PlotSeries& s : plot.panels[q].series) last_shared = last_shared && !s.x.empty();
    }
    if (own_x || last_shared) {
      out += fmt::format("<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>\n", left + plot_width / 2, y_bottom + 33,
                         xml_escape(own_x ? panel.x_label : plot.x_label));
    }
  }
  out += "</svg>\n";
  return out;
}

}  // namespace eom
