#include "page.hpp"

#include "world.hpp"

#include <autoland/base/files.hpp>
#include <autoland/base/revision.hpp>
#include <autoland/config.hpp>
#include <autoland/core/classes.hpp>
#include <autoland/eval/page.hpp>
#include <autoland/io/pictures.hpp>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace autoland::mission {

namespace {

const cv::Scalar kStrategyBgr[3] = {cv::Scalar(60, 60, 230), cv::Scalar(230, 160, 30), cv::Scalar(40, 170, 40)};  // nbv red, lawn-mower blue, frontier green
const char* kStrategyHex[3] = {"#d03c3c", "#1e90e6", "#28aa28"};

int strategyIndex(const std::string& s) { return s == "nbv" ? 0 : s == "frontier" ? 2 : 1; }

// A time or a share: a dash where there is none (negative).
std::string fmt(double v, int digits = 2) { return v < 0 ? "&ndash;" : eval::formatFixed(v, digits); }

std::string jpegUri(const cv::Mat& bgr) {
  std::vector<unsigned char> buf;
  cv::imencode(".jpg", bgr, buf, {cv::IMWRITE_JPEG_QUALITY, 88});
  return eval::jpegDataUri(buf);
}

}  // namespace

TopView topView(const World& w) {
  TopView v;
  v.px_per_m = 4.0;
  v.x0 = w.box.min().x();
  v.y0 = w.box.min().y();
  const int W = static_cast<int>(w.box.sizes().x() * v.px_per_m), H = static_cast<int>(w.box.sizes().y() * v.px_per_m);
  v.bgr = cv::Mat(H, W, CV_8UC3, cv::Scalar(40, 40, 40));
  tbb::parallel_for(0, H, [&](int r) {
    for (int c = 0; c < W; ++c) {
      double z = 0;
      Eigen::Vector3d n;
      std::uint8_t cls = 255;
      const double x = v.x0 + (c + 0.5) / v.px_per_m, y = v.y0 + (H - 1 - r + 0.5) / v.px_per_m;
      if (!w.renderer->surfaceBelow(x, y, &z, &n, &cls) || cls >= kClasses.size()) continue;
      const auto& col = kClasses[cls].color;
      const double shade = 0.55 + 0.45 * std::clamp(n.z(), 0.0, 1.0);
      v.bgr.at<cv::Vec3b>(r, c) = cv::Vec3b(static_cast<uchar>(col[2] * shade), static_cast<uchar>(col[1] * shade),
                                            static_cast<uchar>(col[0] * shade));
    }
  });
  return v;
}

cv::Mat pathPicture(const TopView& view, const FlownStrategy& s) {
  cv::Mat img = view.bgr.clone();
  const cv::Scalar col = kStrategyBgr[strategyIndex(s.result.strategy)];
  const std::size_t flown = s.path.size() - std::min(s.path.size(), s.landing_states);
  for (std::size_t i = 1; i < s.path.size(); ++i) {
    const bool landing = i >= flown;
    cv::line(img, view.pixel(s.path[i - 1]), view.pixel(s.path[i]), landing ? cv::Scalar(255, 255, 255) : col, 2, cv::LINE_AA);
  }
  for (std::size_t i = 0; i < s.clusters.size(); ++i) {
    cv::circle(img, view.pixel(s.clusters[i]), 5, s.cluster_safe[i] ? cv::Scalar(80, 220, 80) : cv::Scalar(40, 40, 230), 2, cv::LINE_AA);
  }
  if (!s.path.empty()) cv::drawMarker(img, view.pixel(s.path.front()), cv::Scalar(255, 255, 255), cv::MARKER_SQUARE, 14, 2);
  if (s.result.landed) {
    cv::drawMarker(img, view.pixel(s.result.touchdown), s.result.safe ? cv::Scalar(80, 255, 80) : cv::Scalar(0, 0, 255),
                   cv::MARKER_TILTED_CROSS, 20, 3);
  }
  cv::putText(img, s.result.strategy, cv::Point(8, 22), cv::FONT_HERSHEY_SIMPLEX, 0.7, cv::Scalar(255, 255, 255), 2, cv::LINE_AA);
  return img;
}

cv::Mat explorationPlot(const std::vector<FlownStrategy>& flown) {
  const int W = 640, H = 360, L = 60, R = 20, T = 20, B = 45;
  cv::Mat img(H, W, CV_8UC3, cv::Scalar(255, 255, 255));
  double t_end = 1;
  for (const auto& f : flown) {
    if (!f.result.series.empty()) t_end = std::max(t_end, f.result.series.back().t_s);
  }
  auto px = [&](double t, double u) {
    return cv::Point(static_cast<int>(L + t / t_end * (W - L - R)), static_cast<int>(H - B - u * (H - T - B)));
  };
  for (int k = 0; k <= 10; ++k) {
    cv::line(img, px(0, k / 10.0), px(t_end, k / 10.0), cv::Scalar(228, 228, 228), 1);
    char b[16];
    std::snprintf(b, sizeof b, "%.1f", k / 10.0);
    if (k % 2 == 0) cv::putText(img, b, px(0, k / 10.0) + cv::Point(-38, 4), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  }
  for (int k = 0; k <= 5; ++k) {
    char b[16];
    std::snprintf(b, sizeof b, "%.0f", t_end * k / 5);
    cv::putText(img, b, px(t_end * k / 5, 0) + cv::Point(-8, 18), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(60, 60, 60), 1, cv::LINE_AA);
  }
  cv::putText(img, "simulated time (s)", cv::Point(W / 2 - 60, H - 8), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  cv::putText(img, "unmapped / start", cv::Point(6, 14), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(40, 40, 40), 1, cv::LINE_AA);
  int legend = 0;
  for (const auto& f : flown) {
    const cv::Scalar col = kStrategyBgr[strategyIndex(f.result.strategy)];
    for (std::size_t i = 1; i < f.result.series.size(); ++i) {
      cv::line(img, px(f.result.series[i - 1].t_s, f.result.series[i - 1].u), px(f.result.series[i].t_s, f.result.series[i].u), col, 2, cv::LINE_AA);
    }
    cv::putText(img, f.result.strategy, cv::Point(W - 130, 40 + 20 * legend++), cv::FONT_HERSHEY_SIMPLEX, 0.55, col, 2, cv::LINE_AA);
  }
  return img;
}

namespace {

// The unmapped share of each strategy as SVG, against simulated time or against the distance flown (the paper's
// exploration figure, and per metre).
std::string unmappedSvg(const std::vector<FlownStrategy>& flown, bool by_distance) {
  std::ostringstream h;
  const auto x_of = [&](const SeriesPoint& s) { return by_distance ? s.path_m : s.t_s; };
  const double Wd = 640, Hd = 320, L = 55, R = 15, T = 25, B = 40;
  double t_end = 1;
  for (const auto& f : flown) {
    if (!f.result.series.empty()) t_end = std::max(t_end, x_of(f.result.series.back()));
  }
  auto X = [&](double t) { return L + t / t_end * (Wd - L - R); };
  auto Y = [&](double u) { return Hd - B - u * (Hd - T - B); };
  const char* id = by_distance ? "exploration-distance" : "exploration";
  h << "<figure data-figure=\"" << id << "\"><svg id=\"fig-" << id << "\" width=" << Wd << " height=" << Hd << ">";
  h << "<text class=t x=" << L << " y=16>unmapped volume / at the start, against " << (by_distance ? "the distance flown" : "simulated time")
    << "</text>";
  for (int k = 0; k <= 10; k += 2) {
    h << "<line class=grid x1=" << L << " x2=" << Wd - R << " y1=" << Y(k / 10.0) << " y2=" << Y(k / 10.0) << " />";
    h << "<text x=" << L - 30 << " y=" << Y(k / 10.0) + 4 << ">" << fmt(k / 10.0, 1) << "</text>";
  }
  for (int k = 0; k <= 5; ++k) h << "<text x=" << X(t_end * k / 5) - 8 << " y=" << Hd - B + 16 << ">" << fmt(t_end * k / 5, 0) << "</text>";
  h << "<text x=" << Wd / 2 - 50 << " y=" << Hd - 8 << ">" << (by_distance ? "distance flown (m)" : "simulated time (s)") << "</text>";
  int legend = 0;
  for (const auto& f : flown) {
    const int si = strategyIndex(f.result.strategy);
    h << "<polyline fill=none stroke=\"" << kStrategyHex[si] << "\" stroke-width=2 points=\"";
    for (const auto& s : f.result.series) h << fmt(X(x_of(s)), 1) << "," << fmt(Y(s.u), 1) << " ";
    h << "\"><title>" << eval::htmlEscape(f.result.strategy) << "</title></polyline>";
    h << "<text x=" << Wd - 120 << " y=" << 45 + 16 * legend++ << " fill=\"" << kStrategyHex[si] << "\">" << eval::htmlEscape(f.result.strategy) << "</text>";
  }
  h << "</svg><figcaption>" << (by_distance ? "The unmapped share of each strategy against the distance it flew."
                                            : "The paper's exploration figure: the unmapped share u(t) of each strategy.")
    << "</figcaption></figure>";
  return h.str();
}

}  // namespace

void writeMissionPage(const std::vector<FlownStrategy>& flown, const TopView& view, const Eigen::AlignedBox3d& box,
                      const MissionJob& job, const std::string& scene_id, const std::filesystem::path& path) {
  std::ostringstream h;
  h << "<!DOCTYPE html><html lang=en><head><meta charset=utf-8><title>autoland mission</title><style>" << eval::pageStyle()
    << "</style><script>" << eval::pageSelfCheckScript() << "</script></head><body data-status=loading>";
  h << "<h1>autoland mission: exploration, mapping, detection on the way, and the landing</h1>";
  h << "<p>Scene <b>" << eval::htmlEscape(scene_id) << "</b>, box x " << fmt(box.min().x(), 1) << "&ndash;" << fmt(box.max().x(), 1) << " m, y "
    << fmt(box.min().y(), 1) << "&ndash;" << fmt(box.max().y(), 1) << " m, z up to " << fmt(box.max().z(), 1) << " m; budget "
    << fmt(job.duration_s, 0) << " s simulated, depth " << eval::htmlEscape(job.depth) << ", situation " << eval::htmlEscape(job.situation) << ", objective " << eval::htmlEscape(job.objective)
    << ", seed " << job.seed << ". autoland " << AUTOLAND_VERSION_STRING << " (" << eval::htmlEscape(autoland::gitRevision()) << ").</p>";
  h << "<p>u(t): the unmapped share of the air between the scene's top surface and the flight altitude inside the box (OctoMap cells at 0.5 m that are still "
       "unknown, over those at the start). t<sub>50</sub>, t<sub>10</sub>: the first time u falls to 0.5 and 0.1. The touchdown is "
       "judged by the evaluation's ground-truth landability on the scene's exact mesh. First safe site: the first time the landing method "
       "held a site it resolves safe (a terrain map's resolved-safe site, a per-frame detector's cluster of resolved sites), during the "
       "exploration or a confirmation of the landing; safe touchdown: the flight's time when it touched down safely. Mesh: a TSDF at 0.1 m; accuracy is the share of "
       "its vertices within d of the exact mesh, completeness the share of the surface the flight saw within d of the mesh.</p>";
  h << "<h2>Results</h2><table><tr><th>strategy</th><th>frames</th><th>flight (s)</th><th>path (m)</th><th>u at the end</th>"
       "<th>t<sub>50</sub> (s)</th><th>t<sub>10</sub> (s)</th><th>first safe site (s)</th><th>safe touchdown (s)</th><th>landing</th><th>judged</th><th>accuracy 0.1 / 0.2 m</th>"
       "<th>completeness 0.1 / 0.2 m</th><th>sim s / wall s</th></tr>";
  for (const auto& f : flown) {
    const StrategyResult& r = f.result;
    const int si = strategyIndex(r.strategy);
    h << "<tr><td><span class=sw style=\"background:" << kStrategyHex[si] << "\"></span>" << eval::htmlEscape(r.strategy) << "</td><td>" << r.frames
      << "</td><td>" << fmt(r.flight_s, 1) << "</td><td>" << fmt(r.path_m, 1) << "</td><td>"
      << fmt(r.series.empty() ? 1.0 : r.series.back().u, 3) << "</td><td>" << (r.t50_s >= 0 ? fmt(r.t50_s, 1) : "not reached")
      << "</td><td>" << (r.t10_s >= 0 ? fmt(r.t10_s, 1) : "not reached") << "</td><td>"
      << (r.t_first_safe_s >= 0 ? fmt(r.t_first_safe_s, 1) + (r.first_safe_in_truth ? "" : " (unsafe in truth)") : "none") << "</td><td>"
      << (r.landed && r.safe ? fmt(r.flight_s, 1) : "&ndash;") << "</td><td>" << eval::htmlEscape(r.landed ? r.landing_note : "did not land: " + r.landing_note)
      << "</td><td>" << (r.landed ? (r.safe ? "<b>safe</b>" : "<b>unsafe</b>") : "&ndash;") << "</td><td>" << fmt(r.accuracy_10, 3) << " / "
      << fmt(r.accuracy_20, 3) << "</td><td>" << fmt(r.completeness_10, 3) << " / " << fmt(r.completeness_20, 3) << "</td><td>"
      << fmt(r.wall_s > 0 ? r.flight_s / r.wall_s : 0.0, 2) << "</td></tr>";
  }
  h << "</table>";
  h << "<h2>Exploration</h2>" << unmappedSvg(flown, false) << unmappedSvg(flown, true);
  h << "<h2>Paths</h2><div class=ex>";
  for (const auto& f : flown) {
    cv::Mat pic = pathPicture(view, f);
    if (pic.cols > 700) cv::resize(pic, pic, cv::Size(700, pic.rows * 700 / pic.cols), 0, 0, cv::INTER_AREA);
    h << "<figure data-figure=\"path-" << eval::htmlEscape(f.result.strategy) << "\"><img alt=\"path\" src=\"" << jpegUri(pic)
      << "\"><figcaption>" << eval::htmlEscape(f.result.strategy)
      << " over the class map: the flight (colour), the landing (white), clusters (green: safe in truth, red: not), the touchdown "
         "(cross).</figcaption></figure>";
  }
  h << "</div></body></html>\n";
  writeFileAtomic(path, h.str());
}

}  // namespace autoland::mission
