// report.html (eval/report.hpp): one self-contained page (inline CSS, inline SVG figures, pictures as data URIs, no network).
#include <autoland/eval/report.hpp>

#include <autoland/base/files.hpp>
#include <autoland/base/revision.hpp>
#include <autoland/config.hpp>
#include <autoland/eval/page.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <ostream>
#include <set>
#include <sstream>
#include <tuple>

namespace autoland::eval {

namespace {

std::string esc(const std::string& s) { return htmlEscape(s); }
std::string dataUri(const std::vector<unsigned char>& jpeg) { return jpegDataUri(jpeg); }
std::string fmt(double v, int digits = 3) { return formatFixed(v, digits); }

std::string cell(const Interval& i) {
  if (i.n == 0 || !std::isfinite(i.value)) return "<td>&ndash;</td>";
  return "<td>" + fmt(i.value) + " <span class=ci>[" + fmt(i.lo) + ", " + fmt(i.hi) + "]</span><br><span class=n>n=" +
         std::to_string(i.n) + "</span></td>";
}


// A plot frame: width x height, axes with ticks; maps data to pixels.
struct Axes {
  double w = 560, h = 300, left = 55, right = 15, top = 30, bottom = 45;
  double x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  double px(double x) const { return left + (x - x0) / (x1 - x0) * (w - left - right); }
  double py(double y) const { return h - bottom - (y - y0) / (y1 - y0) * (h - top - bottom); }
};

std::string svgOpen(const Axes& a, const std::string& id, const std::string& title) {
  std::ostringstream s;
  s << "<svg id=\"" << id << "\" xmlns=\"http://www.w3.org/2000/svg\" width=\"" << a.w << "\" height=\"" << a.h
    << "\" viewBox=\"0 0 " << a.w << " " << a.h << "\" role=\"img\"><title>" << esc(title) << "</title>"
    << "<text x=\"" << a.w / 2 << "\" y=\"18\" text-anchor=\"middle\" class=t>" << esc(title) << "</text>";
  return s.str();
}

std::string yAxis(const Axes& a, const std::string& label, int ticks = 5) {
  std::ostringstream s;
  for (int i = 0; i <= ticks; ++i) {
    const double y = a.y0 + (a.y1 - a.y0) * i / ticks;
    s << "<line x1=\"" << a.left << "\" x2=\"" << a.w - a.right << "\" y1=\"" << a.py(y) << "\" y2=\"" << a.py(y)
      << "\" class=grid /><text x=\"" << a.left - 6 << "\" y=\"" << a.py(y) + 4 << "\" text-anchor=\"end\">"
      << fmt(y, a.y1 - a.y0 >= 5 ? 0 : 1) << "</text>";
  }
  s << "<text transform=\"translate(14," << (a.top + a.h - a.bottom) / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
    << esc(label) << "</text>";
  return s.str();
}

std::string legend(const Axes& a, const std::vector<std::string>& names, const std::vector<std::string>& colours) {
  std::ostringstream s;
  double x = a.left;
  for (std::size_t i = 0; i < names.size(); ++i) {
    s << "<rect x=\"" << x << "\" y=\"" << a.h - 14 << "\" width=\"10\" height=\"10\" fill=\"" << colours[i] << "\"/>"
      << "<text x=\"" << x + 14 << "\" y=\"" << a.h - 5 << "\">" << esc(names[i]) << "</text>";
    x += 24 + 7.0 * static_cast<double>(names[i].size());
  }
  return s.str();
}

std::string whisker(const Axes& a, double x, const Interval& i) {
  if (!std::isfinite(i.lo) || !std::isfinite(i.hi)) return "";
  std::ostringstream s;
  s << "<line x1=\"" << x << "\" x2=\"" << x << "\" y1=\"" << a.py(i.lo) << "\" y2=\"" << a.py(i.hi)
    << "\" class=wh /><line x1=\"" << x - 4 << "\" x2=\"" << x + 4 << "\" y1=\"" << a.py(i.lo) << "\" y2=\"" << a.py(i.lo)
    << "\" class=wh /><line x1=\"" << x - 4 << "\" x2=\"" << x + 4 << "\" y1=\"" << a.py(i.hi) << "\" y2=\"" << a.py(i.hi)
    << "\" class=wh />";
  return s.str();
}

// Entries on the sensor (ENTRY@CONDITION) are drawn lighter (bars) or dashed (lines) than the same
// method on the truth; an entry under a preset is outlined.
std::string sensorStyle(const std::string& label, bool bar) {
  std::string style;
  if (label.find('@') != std::string::npos) style += bar ? " fill-opacity=\"0.45\"" : " stroke-dasharray=\"5 3\"";
  if (bar && label.find(':') != std::string::npos) style += " stroke=\"#222\" stroke-width=\"1\"";
  return style;
}

// Safe rates per method: one group per metric, one bar per method, with interval whiskers.
std::string safeRateBars(const std::vector<MethodSummary>& ss) {
  Axes a;
  a.w = 720;
  const std::vector<std::pair<std::string, Interval MethodSummary::*>> metrics = {
      {"top-1 (frames)", &MethodSummary::top1}, {"top-5 (frames)", &MethodSummary::top5},
      {"top-10 (frames)", &MethodSummary::top10}, {"top-1 cluster", &MethodSummary::seq_top1},
      {"top-1 on debris", &MethodSummary::debris}};
  std::ostringstream s;
  s << svgOpen(a, "fig-safe-rate", "Safe rate per method (95 % bootstrap intervals)") << yAxis(a, "share safe");
  const double gw = (a.w - a.left - a.right) / static_cast<double>(metrics.size());
  const double bw = (gw - 16) / static_cast<double>(std::max<std::size_t>(1, ss.size()));
  std::vector<std::string> names, colours;
  for (std::size_t g = 0; g < metrics.size(); ++g) {
    const double gx = a.left + gw * static_cast<double>(g) + 8;
    s << "<text x=\"" << gx + (gw - 16) / 2 << "\" y=\"" << a.h - a.bottom + 16 << "\" text-anchor=\"middle\">"
      << esc(metrics[g].first) << "</text>";
    for (std::size_t m = 0; m < ss.size(); ++m) {
      const Interval& i = ss[m].*(metrics[g].second);
      const double x = gx + bw * static_cast<double>(m);
      if (std::isfinite(i.value)) {
        s << "<rect x=\"" << x + 1 << "\" y=\"" << a.py(i.value) << "\" width=\"" << bw - 2 << "\" height=\""
          << a.py(0) - a.py(i.value) << "\" fill=\"" << methodColourHex(ss[m].method) << "\"" << sensorStyle(ss[m].method, true) << "><title>" << esc(ss[m].method) << " "
          << esc(metrics[g].first) << ": " << fmt(i.value) << "</title></rect>" << whisker(a, x + bw / 2, i);
      }
    }
  }
  for (const auto& m : ss) {
    names.push_back(m.method);
    colours.push_back(methodColourHex(m.method));
  }
  s << legend(a, names, colours) << "</svg>";
  return s.str();
}

// One line per method of top-1 safe rate against a key (tilt or height), with whiskers.
std::string safeRateLines(const std::vector<MethodSummary>& ss, bool tilt) {
  Axes a;
  std::set<double> keys;
  for (const auto& m : ss) {
    for (const auto& [k, v] : tilt ? m.by_tilt : m.by_height) keys.insert(k);
  }
  if (keys.empty()) keys = {0.0, 1.0};
  a.x0 = *keys.begin();
  a.x1 = *keys.rbegin();
  const double pad = std::max(1.0, (a.x1 - a.x0) * 0.08);
  a.x0 -= pad;
  a.x1 += pad;
  std::ostringstream s;
  const std::string id = tilt ? "fig-safe-vs-tilt" : "fig-safe-vs-height";
  s << svgOpen(a, id, tilt ? "Top-1 safe rate against camera tilt" : "Top-1 safe rate against flight height")
    << yAxis(a, "top-1 safe rate");
  for (double k : keys) {
    s << "<text x=\"" << a.px(k) << "\" y=\"" << a.h - a.bottom + 16 << "\" text-anchor=\"middle\">" << fmt(k, 0)
      << "</text>";
  }
  s << "<text x=\"" << (a.left + a.w - a.right) / 2 << "\" y=\"" << a.h - a.bottom + 30 << "\" text-anchor=\"middle\">"
    << (tilt ? "tilt (deg)" : "height (m)") << "</text>";
  std::vector<std::string> names, colours;
  for (std::size_t mi = 0; mi < ss.size(); ++mi) {
    const auto& m = ss[mi];
    const auto& by = tilt ? m.by_tilt : m.by_height;
    const double dx = (static_cast<double>(mi) - (static_cast<double>(ss.size()) - 1) / 2) * 4;  // keep whiskers apart
    std::ostringstream pts;
    for (const auto& [k, v] : by) {
      if (std::isfinite(v.value)) pts << a.px(k) + dx << "," << a.py(v.value) << " ";
    }
    s << "<polyline fill=\"none\" stroke-width=\"2\" stroke=\"" << methodColourHex(m.method) << "\"" << sensorStyle(m.method, false)
      << " points=\"" << pts.str() << "\"/>";
    for (const auto& [k, v] : by) {
      if (!std::isfinite(v.value)) continue;
      s << "<circle cx=\"" << a.px(k) + dx << "\" cy=\"" << a.py(v.value) << "\" r=\"3.5\" fill=\"" << methodColourHex(m.method)
        << "\"><title>" << esc(m.method) << ": " << fmt(v.value) << " (n=" << v.n << ")</title></circle>"
        << whisker(a, a.px(k) + dx, v);
    }
    names.push_back(m.method);
    colours.push_back(methodColourHex(m.method));
  }
  s << legend(a, names, colours) << "</svg>";
  return s.str();
}

std::string prFigure(const std::vector<MethodSummary>& ss) {
  Axes a;
  a.w = 420;
  a.h = 340;
  std::ostringstream s;
  s << svgOpen(a, "fig-pr", "Precision-recall of the decision maps") << yAxis(a, "precision");
  for (int i = 0; i <= 5; ++i) {
    s << "<text x=\"" << a.px(i / 5.0) << "\" y=\"" << a.h - a.bottom + 16 << "\" text-anchor=\"middle\">" << fmt(i / 5.0, 1)
      << "</text>";
  }
  s << "<text x=\"" << (a.left + a.w - a.right) / 2 << "\" y=\"" << a.h - a.bottom + 30
    << "\" text-anchor=\"middle\">recall</text>";
  std::vector<std::string> names, colours;
  for (const auto& m : ss) {
    if (m.pr.empty()) continue;
    std::ostringstream pts;
    pts << a.px(0) << "," << a.py(m.pr.front().precision) << " ";
    for (const PrPoint& p : m.pr) pts << a.px(p.recall) << "," << a.py(p.precision) << " ";
    s << "<polyline fill=\"none\" stroke-width=\"2\" stroke=\"" << methodColourHex(m.method) << "\" points=\"" << pts.str()
      << "\"><title>" << esc(m.method) << " AP " << fmt(m.ap.value) << "</title></polyline>";
    names.push_back(esc(m.method) + " (AP " + fmt(m.ap.value, 2) + ")");  // already HTML
    colours.push_back(methodColourHex(m.method));
  }
  if (names.empty()) s << "<text x=\"" << a.w / 2 << "\" y=\"" << a.h / 2 << "\" text-anchor=\"middle\">no method gave a decision map</text>";
  for (std::size_t i = 0; i < names.size(); ++i) {  // a column in the plot's lower left, where curves rarely go
    const double y = a.py(0) - 16.0 * static_cast<double>(names.size() - i);
    s << "<rect x=\"" << a.left + 10 << "\" y=\"" << y << "\" width=\"10\" height=\"10\" fill=\"" << colours[i] << "\"/><text x=\""
      << a.left + 24 << "\" y=\"" << y + 9 << "\">" << names[i] << "</text>";
  }
  s << "</svg>";
  return s.str();
}

// Median run time per frame, stacked by stage where the method has stages.
std::string runtimeFigure(const std::vector<MethodSummary>& ss) {
  Axes a;
  a.w = 720;
  a.h = 60 + 34 * static_cast<double>(ss.size()) + 40;
  a.left = 90;
  double longest = 1.0;
  for (const auto& m : ss) longest = std::max(longest, std::isfinite(m.ms_median) ? m.ms_median : 0.0);
  a.x0 = 0;
  a.x1 = longest * 1.1;
  static const char* shades[] = {"#4e79a7", "#f28e2b", "#76b7b2", "#59a14f", "#edc948", "#b07aa1", "#ff9da7", "#9c755f"};
  std::ostringstream s;
  s << svgOpen(a, "fig-runtime", "Median run time per frame by stage (ms)");
  for (int i = 0; i <= 5; ++i) {
    const double x = a.x1 * i / 5;
    s << "<line x1=\"" << a.px(x) << "\" x2=\"" << a.px(x) << "\" y1=\"30\" y2=\"" << a.h - 40 << "\" class=grid /><text x=\""
      << a.px(x) << "\" y=\"" << a.h - 26 << "\" text-anchor=\"middle\">" << fmt(x, 1) << "</text>";
  }
  for (std::size_t mi = 0; mi < ss.size(); ++mi) {
    const auto& m = ss[mi];
    const double y = 40 + 34 * static_cast<double>(mi);
    s << "<text x=\"" << a.left - 6 << "\" y=\"" << y + 16 << "\" text-anchor=\"end\">" << esc(m.method) << "</text>";
    double x = 0;
    if (m.stages.empty()) {
      s << "<rect x=\"" << a.px(0) << "\" y=\"" << y << "\" width=\"" << a.px(m.ms_median) - a.px(0) << "\" height=\"24\" fill=\""
        << methodColourHex(m.method) << "\"><title>" << esc(m.method) << " total " << fmt(m.ms_median, 2) << " ms</title></rect>";
      continue;
    }
    for (std::size_t k = 0; k < m.stages.size(); ++k) {
      const double t = m.stages[k].second.first;
      if (!std::isfinite(t)) continue;
      s << "<rect x=\"" << a.px(x) << "\" y=\"" << y << "\" width=\"" << std::max(0.5, a.px(x + t) - a.px(x))
        << "\" height=\"24\" fill=\"" << shades[k % 8] << "\" stroke=\"" << methodColourHex(m.method) << "\"><title>" << esc(m.method)
        << " " << esc(m.stages[k].first) << ": " << fmt(t, 2) << " ms</title></rect>";
      x += t;
    }
  }
  s << "</svg>";
  return s.str();
}

// Top-1 safe rate per entry (method, or method under a preset), one bar per condition (truth depth,
// stereo depth, ...): what the sensor costs each method.
std::string conditionBars(const std::vector<MethodSummary>& ss) {
  std::vector<std::string> groups, conditions;
  auto groupOf = [](const MethodSummary& m) { return m.method.substr(0, m.method.find('@')); };
  auto condOf = [](const MethodSummary& m) { return "depth " + m.depth + ", pose " + m.pose; };
  for (const auto& m : ss) {
    if (std::find(groups.begin(), groups.end(), groupOf(m)) == groups.end()) groups.push_back(groupOf(m));
    if (std::find(conditions.begin(), conditions.end(), condOf(m)) == conditions.end()) conditions.push_back(condOf(m));
  }
  Axes a;
  a.w = std::max(560.0, 110.0 * static_cast<double>(groups.size()) + 80);
  std::ostringstream s;
  s << svgOpen(a, "fig-conditions", "Top-1 safe rate per method and preset, by what the detector sees") << yAxis(a, "top-1 safe rate");
  const double gw = (a.w - a.left - a.right) / static_cast<double>(std::max<std::size_t>(1, groups.size()));
  const double bw = (gw - 16) / static_cast<double>(std::max<std::size_t>(1, conditions.size()));
  static const double opacity[] = {1.0, 0.5, 0.75, 0.3};
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const double gx = a.left + gw * static_cast<double>(g) + 8;
    s << "<text x=\"" << gx + (gw - 16) / 2 << "\" y=\"" << a.h - a.bottom + 16 << "\" text-anchor=\"middle\">" << esc(groups[g])
      << "</text>";
    for (const auto& m : ss) {
      if (groupOf(m) != groups[g]) continue;
      const std::size_t c = static_cast<std::size_t>(std::find(conditions.begin(), conditions.end(), condOf(m)) - conditions.begin());
      const double x = gx + bw * static_cast<double>(c);
      if (!std::isfinite(m.top1.value)) continue;
      s << "<rect x=\"" << x + 1 << "\" y=\"" << a.py(m.top1.value) << "\" width=\"" << bw - 2 << "\" height=\""
        << a.py(0) - a.py(m.top1.value) << "\" fill=\"" << methodColourHex(m.method) << "\" fill-opacity=\"" << opacity[c % 4]
        << "\" stroke=\"#222\" stroke-width=\"0.5\"><title>" << esc(m.method) << " (" << esc(condOf(m)) << "): " << fmt(m.top1.value)
        << "</title></rect>" << whisker(a, x + bw / 2, m.top1);
    }
  }
  double x = a.left;
  for (std::size_t c = 0; c < conditions.size(); ++c) {
    s << "<rect x=\"" << x << "\" y=\"" << a.h - 14 << "\" width=\"10\" height=\"10\" fill=\"#555\" fill-opacity=\""
      << opacity[c % 4] << "\"/><text x=\"" << x + 14 << "\" y=\"" << a.h - 5 << "\">" << esc(conditions[c]) << "</text>";
    x += 34 + 7.5 * static_cast<double>(conditions[c].size());
  }
  s << "</svg>";
  return s.str();
}

// Stereo depth error against range: median and p90 of |z_stereo - z_true| per range bin, and the theory
// z^2 sigma_d / (f b) with the sigma_d measured over the same pixels.
std::string depthErrorFigure(const EvalResult& r) {
  const sensor::StereoErrorStats& st = r.stereo_error;
  const double sigma = st.dd_all.robustSigma();
  Axes a;
  a.w = 560;
  a.x0 = 0;
  double xmax = 10, ymax = 0.5;
  std::vector<std::tuple<double, double, double>> pts;  // mid, median, p90
  for (const sensor::RangeBin& b : st.bins) {
    if (b.measured < 100) continue;
    const double mid = std::isfinite(b.hi_m) ? 0.5 * (b.lo_m + b.hi_m) : b.lo_m + 10;
    pts.emplace_back(mid, b.abs_dz.quantile(0.5), b.abs_dz.quantile(0.9));
    xmax = std::max(xmax, mid);
    ymax = std::max(ymax, b.abs_dz.quantile(0.9));
  }
  a.x1 = std::ceil(xmax * 1.05 / 10.0) * 10.0;  // round axes: ticks at whole numbers
  a.y1 = ymax * 1.1 > 5 ? std::ceil(ymax * 1.1 / 5.0) * 5.0 : std::ceil(ymax * 11.0) / 10.0;
  std::ostringstream s;
  char title[200];
  std::snprintf(title, sizeof title, "Stereo depth error against range (f b = %.1f px m, measured sigma_d = %.3f px)", r.rig.fb(r.camera), sigma);
  s << svgOpen(a, "fig-depth-error", title) << yAxis(a, "|z_stereo - z_true| (m)");
  for (int i = 0; i <= 5; ++i) {
    const double x = a.x1 * i / 5;
    s << "<text x=\"" << a.px(x) << "\" y=\"" << a.h - a.bottom + 16 << "\" text-anchor=\"middle\">" << fmt(x, 0) << "</text>";
  }
  s << "<text x=\"" << (a.left + a.w - a.right) / 2 << "\" y=\"" << a.h - a.bottom + 30 << "\" text-anchor=\"middle\">range z (m)</text>";
  if (std::isfinite(sigma) && r.rig.baseline_m > 0) {
    std::ostringstream th;
    for (int i = 1; i <= 60; ++i) {
      const double z = a.x1 * i / 60;
      const double e = std::min(a.y1, r.rig.depthSigmaM(z, sigma, r.camera));
      th << a.px(z) << "," << a.py(e) << " ";
    }
    s << "<polyline fill=\"none\" stroke=\"#888\" stroke-width=\"2\" stroke-dasharray=\"6 4\" points=\"" << th.str() << "\"/>";
  }
  std::ostringstream med, p90;
  for (const auto& [z, m, p] : pts) {
    med << a.px(z) << "," << a.py(m) << " ";
    p90 << a.px(z) << "," << a.py(p) << " ";
  }
  s << "<polyline fill=\"none\" stroke=\"#1f77b4\" stroke-width=\"2\" points=\"" << med.str() << "\"/>"
    << "<polyline fill=\"none\" stroke=\"#d62728\" stroke-width=\"2\" points=\"" << p90.str() << "\"/>";
  for (const auto& [z, m, p] : pts) {
    s << "<circle cx=\"" << a.px(z) << "\" cy=\"" << a.py(m) << "\" r=\"3\" fill=\"#1f77b4\"><title>median " << fmt(m) << " m at "
      << fmt(z, 1) << " m</title></circle><circle cx=\"" << a.px(z) << "\" cy=\"" << a.py(p) << "\" r=\"3\" fill=\"#d62728\"><title>p90 "
      << fmt(p) << " m at " << fmt(z, 1) << " m</title></circle>";
  }
  s << legend(a, {"median", "p90", "theory z^2 sigma_d / (f b)"}, {"#1f77b4", "#d62728", "#888"}) << "</svg>";
  return s.str();
}

// The title, the dataset and methods, and what "safe" means under the job's truth parameters.
void writeHead(std::ostream& h, const EvalResult& r, const EvalJob& job) {
  int frames = 0;
  for (const auto& s : r.summaries) frames = std::max(frames, s.frames);
  h << "<!DOCTYPE html><html lang=en><head><meta charset=utf-8><title>autoland evaluation</title><style>" << pageStyle()
    << "</style><script>" << pageSelfCheckScript() << "</script></head><body data-status=loading>";
  h << "<h1>autoland evaluation: landing sites against the scenes' exact geometry</h1>";
  h << "<p>Dataset <code>" << esc(std::filesystem::absolute(job.dataset).lexically_normal().string()) << "</code>, " << frames
    << " frames per method over " << r.scenes.size() << " scene(s): ";
  for (std::size_t i = 0; i < r.scenes.size(); ++i) {
    h << (i ? ", " : "") << "<b>" << esc(r.scenes[i]) << "</b>";
    const std::string& p = r.scene_presets.at(r.scenes[i]);
    if (!p.empty()) h << " (" << esc(p) << ")";
  }
  h << ". autoland " << AUTOLAND_VERSION_STRING << " (" << esc(autoland::gitRevision()) << ").</p>";
  h << "<p>Methods: ";
  for (const auto& m : r.methods) h << "<span class=sw style=\"background:" << methodColourHex(m) << "\"></span>" << esc(m) << " &nbsp; ";
  const TruthParams& t = job.truth;
  h << "</p><p>A site is <b>safe</b> when it lies on the top surface (within " << fmt(job.surface_tolerance_m, 2)
    << " m) of a ground-truth landable cell: over a footprint of radius " << fmt(t.uav_radius_m + t.margin_m, 2)
    << " m the plane is at most " << fmt(t.max_slope_deg, 1) << "&deg; steep, nothing deviates from it by more than "
    << fmt(t.roughness_m, 2) << " m, nothing is missing, no tree, flora or sky, and nothing in a " << fmt(t.ring_m, 2)
    << " m ring rises more than " << fmt(t.clearance_m, 2) << " m (grid " << fmt(t.cell_m, 2)
    << " m). Top-k safe rate: the share of a method's first k sites (best first) that are safe, averaged over frames "
       "(per-frame candidates) or over sequences (clusters of the global site list). Intervals: "
    << fmt(job.level * 100, 0) << " % percentile bootstrap over frames (" << job.resamples << " resamples, seed " << job.seed
    << ").</p>";
}

// One row per method: its condition, frames and sequences, safe rates, AP, operating point, debris and z error.
void writeSafeRateTable(std::ostream& h, const EvalResult& r) {
  h << "<h2>Safe rates</h2><table><tr><th>method</th><th>condition</th><th>frames (without a site)</th><th>top-1</th><th>top-5</th><th>top-10</th>"
       "<th>sequences (without a site)</th><th>top-1 cluster</th><th>top-5 clusters</th><th>top-10 clusters</th>"
       "<th>decision-map AP</th>"
       "<th>precision / recall at the method's threshold</th>"
       "<th>top-1 on debris</th><th>top-1 safe on debris</th><th>|z error| median / p95 (m)</th></tr>";
  for (const auto& s : r.summaries) {
    h << "<tr><td><span class=sw style=\"background:" << methodColourHex(s.method) << "\"></span>" << esc(s.method) << "</td><td>depth " << esc(s.depth)
      << ", pose " << esc(s.pose) << (s.preset.empty() ? std::string() : "<br><span class=n>preset " + esc(s.preset) + "</span>")
      << "</td><td>" << s.frames << " (" << s.frames_without_sites << ")</td>" << cell(s.top1) << cell(s.top5) << cell(s.top10)
      << "<td>" << s.seq_top1.n + s.sequences_without_sites << " (" << s.sequences_without_sites << ")</td>"
      << cell(s.seq_top1) << cell(s.seq_top5)
      << cell(s.seq_top10) << cell(s.ap) << "<td>" << fmt(s.precision_at_threshold) << " / " << fmt(s.recall_at_threshold)
      << "<br><span class=n>at " << fmt(s.threshold, 2) << "</span></td>" << cell(s.debris) << cell(s.safe_debris) << "<td>" << fmt(s.z_error_median_m)
      << " / " << fmt(s.z_error_p95_m) << "</td></tr>";
  }
  h << "</table>";
}

// Closer sites under a preset (the paper's claim (b) for the emergency weights): the mean distance from
// the UAV to the best site under the preset, over that under the method's defaults, on the frames where
// both have a site. Nothing when no entry runs under a preset.
void writePresetDistanceTable(std::ostream& h, const EvalResult& r) {
  std::map<std::tuple<std::string, std::string, std::string>, double> dist;  // label, scene, frame -> distance
  for (const FrameMetrics& f : r.frames) {
    if (std::isfinite(f.top1_distance_m)) dist[{f.method, f.scene, f.frame_id}] = f.top1_distance_m;
  }
  std::ostringstream rows;
  for (const MethodSummary& p : r.summaries) {
    if (p.preset.empty()) continue;
    for (const MethodSummary& b : r.summaries) {
      if (b.detector != p.detector || !b.preset.empty() || b.depth != p.depth || b.pose != p.pose) continue;
      double sp = 0, sb = 0;
      int n = 0;
      for (const auto& [key, d] : dist) {
        if (std::get<0>(key) != p.method) continue;
        const auto it = dist.find({b.method, std::get<1>(key), std::get<2>(key)});
        if (it == dist.end()) continue;
        sp += d;
        sb += it->second;
        ++n;
      }
      rows << "<tr><td>" << esc(p.method) << "</td><td>" << esc(b.method) << "</td><td>" << n << "</td><td>" << fmt(n ? sp / n : kNaN, 2)
           << "</td><td>" << fmt(n ? sb / n : kNaN, 2) << "</td><td>" << fmt(n && sb > 0 ? sp / sb : kNaN, 3) << "</td></tr>";
    }
  }
  if (!rows.str().empty()) {
    h << "<table><tr><th>preset</th><th>against</th><th>frames with both</th><th>mean distance to the best site (m)</th>"
         "<th>with the defaults (m)</th><th>ratio</th></tr>" << rows.str() << "</table>";
  }
}

// Top-1 safe rate against tilt and height, and top-1 safe and on debris per scene preset.
void writeBreakdowns(std::ostream& h, const EvalResult& r) {
  h << "<h2>By camera tilt, flight height and scene preset</h2>";
  h << "<figure data-figure=safe-vs-tilt>" << safeRateLines(r.summaries, true) << "</figure>";
  h << "<figure data-figure=safe-vs-height>" << safeRateLines(r.summaries, false) << "</figure>";
  std::set<std::string> presets;
  for (const auto& s : r.summaries) {
    for (const auto& [k, v] : s.by_preset) presets.insert(k);
  }
  h << "<table><tr><th>by scene preset</th>";
  for (const auto& p : presets) h << "<th>top-1 safe, " << esc(p) << "</th>";
  for (const auto& p : presets) h << "<th>top-1 on debris, " << esc(p) << "</th>";
  h << "</tr>";
  for (const auto& s : r.summaries) {
    h << "<tr><td>" << esc(s.method) << "</td>";
    for (const auto* by : {&s.by_preset, &s.debris_by_preset}) {
      for (const auto& p : presets) {
        const auto it = by->find(p);
        h << (it == by->end() ? std::string("<td>&ndash;</td>") : cell(it->second));
      }
    }
    h << "</tr>";
  }
  h << "</table>";
}

// Each method's run time per frame and per stage, beside the paper's table, and the stacked chart.
void writeRuntimes(std::ostream& h, const EvalResult& r) {
  h << "<h2>Run time per frame</h2><p>Wall time of each method's <code>process()</code> on one thread, median and 95th "
       "percentile over the frames (ms), and the stages where a method reports them. The paper's table (i7-8750H, "
       "640&times;480): depth accuracy 5.1, flatness 91.7, steepness 25.1, energy 5.1, final map 5.1, candidates 11.0, "
       "site list 125.5 ms.</p><table><tr><th>method / stage</th><th>median ms</th><th>p95 ms</th></tr>";
  for (const auto& s : r.summaries) {
    h << "<tr><td><b>" << esc(s.method) << "</b> (whole frame)</td><td>" << fmt(s.ms_median, 2) << "</td><td>"
      << fmt(s.ms_p95, 2) << "</td></tr>";
    for (const auto& [name, q] : s.stages) {
      h << "<tr><td>&nbsp;&nbsp;" << esc(name) << "</td><td>" << fmt(q.first, 2) << "</td><td>" << fmt(q.second, 2)
        << "</td></tr>";
    }
  }
  h << "</table><figure data-figure=runtime>" << runtimeFigure(r.summaries) << "</figure>";
}

// The example frames: the best sites marked, the ground truth, and every map.
void writeExamples(std::ostream& h, const EvalResult& r) {
  // The marks' colours, each method's own (its registry entry).
  std::string legend;
  for (const std::string& m : r.methods) {
    legend += std::string(legend.empty() ? "" : ", ") + "<span style=\"color:" + methodColourHex(m) + "\">&#9679;</span> " + esc(m);
  }
  h << "<h2>Example frames</h2><p>Each method's best site of the frame, circled at the UAV's footprint (" << legend
    << "); the ground truth (green landable, red not landable, grey not judged); and the maps (blue low, red high).</p>";
  for (std::size_t e = 0; e < r.examples.size(); ++e) {
    const ExampleFrame& x = r.examples[e];
    h << "<h3>" << esc(x.scene) << " / " << esc(x.frame_id) << " (height " << fmt(x.height_m, 0) << " m, tilt "
      << fmt(x.tilt_deg, 0) << "&deg;)</h3><div class=ex>";
    h << "<figure data-figure=\"example-" << e << "-sites\"><img alt=\"best sites\" src=\"" << dataUri(x.marked)
      << "\"><figcaption>best site per method</figcaption></figure>";
    h << "<figure data-figure=\"example-" << e << "-truth\"><img alt=\"ground truth\" src=\"" << dataUri(x.truth)
      << "\"><figcaption>ground-truth landable</figcaption></figure>";
    for (std::size_t k = 0; k < x.maps.size(); ++k) {
      h << "<figure data-figure=\"example-" << e << "-map-" << k << "\"><img alt=\"" << esc(x.maps[k].first) << "\" src=\""
        << dataUri(x.maps[k].second) << "\"><figcaption>" << esc(x.maps[k].first) << "</figcaption></figure>";
    }
    h << "</div>";
  }
}

// The sequences' cluster rates, and the files beside the page.
void writeStates(std::ostream& h, const EvalResult& r, double level) {
  if (r.states.empty()) return;
  h << "<h2>Site states</h2><p>The terrain map's sites by the state it gives them: each site an entry listed or refused over a "
       "scene counts once, under its latest state, in the height group of the frame that gave it; safe in the truth as eval judges "
       "a site. Wilson intervals at "
    << fmt(100.0 * level, 0)
    << " %. A resolved-safe site that is not safe is the map's error; unresolved sites are proposals.</p>"
       "<table data-table=states><tr><th>method</th><th>height</th><th>state</th><th>sites</th><th>safe</th><th>safe share</th></tr>";
  for (const StateCount& s : r.states) {
    const Interval i = wilsonInterval(s.safe, s.n, level);
    h << "<tr><td>" << esc(s.method) << "</td><td>" << esc(s.group) << "</td><td>" << esc(s.state) << "</td><td>" << s.n << "</td><td>"
      << s.safe << "</td>" << cell(i) << "</tr>";
  }
  h << "</table>";
}

void writeSequences(std::ostream& h, const EvalResult& r) {
  h << "<h2>Sequences</h2><table><tr><th>scene</th><th>method</th><th>clusters</th><th>top-1</th><th>top-5</th>"
       "<th>top-10</th><th>top-1 on debris</th></tr>";
  for (const auto& q : r.sequences) {
    h << "<tr><td>" << esc(q.scene) << "</td><td>" << esc(q.method) << "</td><td>" << q.clusters << "</td><td>" << fmt(q.top1)
      << "</td><td>" << fmt(q.top5) << "</td><td>" << fmt(q.top10) << "</td><td>" << fmt(q.top1_debris, 0) << "</td></tr>";
  }
  h << "</table><p>Files beside this page: <code>metrics.json</code>, <code>metrics.csv</code>, <code>frames.csv</code>, "
       "<code>sites/&lt;method&gt;/&lt;scene&gt;/sites.json</code>, <code>truth/&lt;scene&gt;/</code>.</p></body></html>\n";
}

}  // namespace

void writeReport(const EvalResult& r, const EvalJob& job, const std::filesystem::path& path) {
  std::ostringstream h;
  writeHead(h, r, job);
  writeSafeRateTable(h, r);
  h << "<figure data-figure=safe-rate>" << safeRateBars(r.summaries) << "</figure>";
  h << "<figure data-figure=pr>" << prFigure(r.summaries) << "</figure>";
  h << "<h2>What the sensor costs</h2><p>Each method (and each preset evaluated beside it) on what the detector is given: exact "
       "depth and pose, the stereo camera's depth (<code>depth_stereo</code>), the state estimator's pose (<code>T_W_C_est</code>). "
       "Sites are judged against the exact mesh in the true frame, where their coordinates put them.</p>";
  h << "<figure data-figure=conditions>" << conditionBars(r.summaries) << "</figure>";
  if (r.has_stereo_error) h << "<figure data-figure=depth-error>" << depthErrorFigure(r) << "</figure>";
  writePresetDistanceTable(h, r);
  writeBreakdowns(h, r);
  writeRuntimes(h, r);
  writeExamples(h, r);
  writeStates(h, r, job.level);
  writeSequences(h, r);
  writeFileAtomic(path, h.str());
}

}  // namespace autoland::eval
