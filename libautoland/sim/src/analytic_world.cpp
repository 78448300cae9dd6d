#include <autoland/core/pose.hpp>
#include <autoland/sim/analytic_world.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace autoland::sim {

void AnalyticWorld::push(Primitive p) {
  p.instance = next_instance_++;
  primitives_.push_back(std::move(p));
}

void AnalyticWorld::addGround(double z_m, SemanticClass cls) {
  Primitive p;
  p.kind = Primitive::Kind::kGround;
  p.planes = {{Eigen::Vector3d::UnitZ(), z_m}};
  p.height = z_m;
  p.class_id = static_cast<std::uint8_t>(cls);
  push(std::move(p));
}

namespace {

Primitive polytopeFromCorners(const std::vector<Plane>& planes, const std::vector<Eigen::Vector3d>& corners,
                              SemanticClass cls) {
  Primitive p;
  p.kind = Primitive::Kind::kPolytope;
  p.planes = planes;
  p.class_id = static_cast<std::uint8_t>(cls);
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (const auto& x : corners) c += x;
  c /= static_cast<double>(corners.size());
  double r = 0.0;
  for (const auto& x : corners) r = std::max(r, (x - c).norm());
  p.bound_center = c;
  p.bound_radius = r * (1.0 + 1e-9) + 1e-9;
  return p;
}

}  // namespace

void AnalyticWorld::addBox(const Eigen::Vector3d& min_W, const Eigen::Vector3d& max_W,
                           SemanticClass cls) {
  addOrientedBox(0.5 * (min_W + max_W), max_W - min_W, Eigen::Matrix3d::Identity(), cls);
}

void AnalyticWorld::addOrientedBox(const Eigen::Vector3d& center_W, const Eigen::Vector3d& size_m,
                                   const Eigen::Matrix3d& R_W_B, SemanticClass cls) {
  std::vector<Plane> planes;
  std::vector<Eigen::Vector3d> corners;
  for (int axis = 0; axis < 3; ++axis) {
    const Eigen::Vector3d n = R_W_B.col(axis);
    const double h = 0.5 * size_m[axis];
    planes.push_back({n, n.dot(center_W) + h});
    planes.push_back({-n, -n.dot(center_W) + h});
  }
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3d s((i & 1) ? 0.5 : -0.5, (i & 2) ? 0.5 : -0.5, (i & 4) ? 0.5 : -0.5);
    corners.push_back(center_W + R_W_B * s.cwiseProduct(size_m));
  }
  push(polytopeFromCorners(planes, corners, cls));
}

void AnalyticWorld::addRamp(double x0_m, double y0_m, double length_m, double width_m,
                            double base_z_m, double angle_rad, SemanticClass cls) {
  const double s = std::sin(angle_rad), c = std::cos(angle_rad);
  // Top plane through (x0, *, base_z) rising along +x: normal (-sin, 0, cos).
  const Eigen::Vector3d n_top(-s, 0.0, c);
  std::vector<Plane> planes = {
      {n_top, n_top.dot(Eigen::Vector3d(x0_m, 0.0, base_z_m))},
      {-Eigen::Vector3d::UnitZ(), -(base_z_m - 1.0)},  // bottom, 1 m below the base (buried)
      {-Eigen::Vector3d::UnitX(), -x0_m},
      {Eigen::Vector3d::UnitX(), x0_m + length_m},
      {-Eigen::Vector3d::UnitY(), -y0_m},
      {Eigen::Vector3d::UnitY(), y0_m + width_m},
  };
  const double top = base_z_m + length_m * std::tan(angle_rad);
  std::vector<Eigen::Vector3d> corners;
  for (double x : {x0_m, x0_m + length_m}) {
    for (double y : {y0_m, y0_m + width_m}) {
      corners.emplace_back(x, y, base_z_m - 1.0);
      corners.emplace_back(x, y, x == x0_m ? base_z_m : top);
    }
  }
  push(polytopeFromCorners(planes, corners, cls));
}

void AnalyticWorld::addCylinder(const Eigen::Vector3d& foot_W, double radius_m, double height_m,
                                SemanticClass cls) {
  Primitive p;
  p.kind = Primitive::Kind::kCylinder;
  p.center = foot_W;
  p.radius = radius_m;
  p.height = height_m;
  p.class_id = static_cast<std::uint8_t>(cls);
  p.bound_center = foot_W + Eigen::Vector3d(0, 0, 0.5 * height_m);
  p.bound_radius = std::hypot(radius_m, 0.5 * height_m) * (1.0 + 1e-9);
  push(std::move(p));
}

void AnalyticWorld::addSphere(const Eigen::Vector3d& center_W, double radius_m, SemanticClass cls) {
  Primitive p;
  p.kind = Primitive::Kind::kSphere;
  p.center = center_W;
  p.radius = radius_m;
  p.class_id = static_cast<std::uint8_t>(cls);
  p.bound_center = center_W;
  p.bound_radius = radius_m * (1.0 + 1e-9);
  push(std::move(p));
}

namespace {

constexpr double kEps = 1e-9;

bool hitPolytope(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t,
                 Eigen::Vector3d* n) {
  double t0 = -std::numeric_limits<double>::infinity(), t1 = std::numeric_limits<double>::infinity();
  const Plane* entry = nullptr;
  for (const Plane& pl : p.planes) {
    const double denom = pl.n.dot(d);
    const double dist = pl.d - pl.n.dot(o);
    if (std::fabs(denom) < 1e-300) {
      if (dist < 0.0) return false;
      continue;
    }
    const double tp = dist / denom;
    if (denom < 0.0) {
      if (tp > t0) {
        t0 = tp;
        entry = &pl;
      }
    } else {
      t1 = std::min(t1, tp);
    }
    if (t0 > t1) return false;
  }
  if (!entry || t0 <= kEps) return false;  // no entering face, or the ray starts inside
  *t = t0;
  *n = entry->n;
  return true;
}

bool hitSphere(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t,
               Eigen::Vector3d* n) {
  const Eigen::Vector3d oc = o - p.center;
  const double a = d.squaredNorm(), b = oc.dot(d), c = oc.squaredNorm() - p.radius * p.radius;
  const double disc = b * b - a * c;
  if (disc < 0.0) return false;
  const double tt = (-b - std::sqrt(disc)) / a;
  if (tt <= kEps) return false;
  *t = tt;
  *n = (o + tt * d - p.center) / p.radius;
  return true;
}

bool hitCylinder(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t,
                 Eigen::Vector3d* n) {
  double best = std::numeric_limits<double>::infinity();
  Eigen::Vector3d best_n = Eigen::Vector3d::Zero();
  const double z0 = p.center.z(), z1 = p.center.z() + p.height;
  // Side.
  const Eigen::Vector2d oc(o.x() - p.center.x(), o.y() - p.center.y()), dd(d.x(), d.y());
  const double a = dd.squaredNorm();
  if (a > 0.0) {
    const double b = oc.dot(dd), c = oc.squaredNorm() - p.radius * p.radius;
    const double disc = b * b - a * c;
    if (disc >= 0.0) {
      const double tt = (-b - std::sqrt(disc)) / a;
      const double z = o.z() + tt * d.z();
      if (tt > kEps && z >= z0 && z <= z1) {
        best = tt;
        const Eigen::Vector2d q = oc + tt * dd;
        best_n = Eigen::Vector3d(q.x(), q.y(), 0.0) / p.radius;
      }
    }
  }
  // Caps.
  if (std::fabs(d.z()) > 0.0) {
    for (double zc : {z1, z0}) {
      const double tt = (zc - o.z()) / d.z();
      if (tt <= kEps || tt >= best) continue;
      const Eigen::Vector2d q = oc + tt * dd;
      if (q.squaredNorm() <= p.radius * p.radius) {
        best = tt;
        best_n = Eigen::Vector3d(0, 0, zc == z1 ? 1.0 : -1.0);
      }
    }
  }
  if (!std::isfinite(best)) return false;
  *t = best;
  *n = best_n;
  return true;
}

bool hitPrimitive(const Primitive& p, const Eigen::Vector3d& o, const Eigen::Vector3d& d, double* t,
                  Eigen::Vector3d* n) {
  switch (p.kind) {
    case Primitive::Kind::kGround:
    case Primitive::Kind::kPolytope:
      return hitPolytope(p, o, d, t, n);
    case Primitive::Kind::kSphere:
      return hitSphere(p, o, d, t, n);
    case Primitive::Kind::kCylinder:
      return hitCylinder(p, o, d, t, n);
  }
  return false;
}

}  // namespace

bool AnalyticWorld::castRay(const Eigen::Vector3d& o_W, const Eigen::Vector3d& d_W, double* t,
                            Eigen::Vector3d* n_W, const Primitive** hit) const {
  double best = std::numeric_limits<double>::infinity();
  for (const Primitive& p : primitives_) {
    double tt;
    Eigen::Vector3d nn;
    if (hitPrimitive(p, o_W, d_W, &tt, &nn) && tt < best) {
      best = tt;
      if (n_W) *n_W = nn;
      if (hit) *hit = &p;
    }
  }
  if (!std::isfinite(best)) return false;
  if (t) *t = best;
  return true;
}

FrameImages AnalyticWorld::render(const PinholeCamera& camera, const Eigen::Isometry3d& T_W_C) const {
  const int w = camera.width, h = camera.height;
  const Eigen::Matrix3d R = T_W_C.linear();
  const Eigen::Vector3d o = T_W_C.translation();
  std::vector<double> best_t(static_cast<std::size_t>(w) * h, std::numeric_limits<double>::infinity());
  std::vector<Eigen::Vector3d> best_n(best_t.size(), Eigen::Vector3d::Zero());
  std::vector<const Primitive*> best_p(best_t.size(), nullptr);

  auto ray = [&](int u, int v) {
    return Eigen::Vector3d((u - camera.cx) / camera.fx, (v - camera.cy) / camera.fy, 1.0);
  };
  for (const Primitive& p : primitives_) {
    // Screen rectangle of the bounding sphere; the whole image when it reaches behind the camera.
    int u0 = 0, u1 = w - 1, v0 = 0, v1 = h - 1;
    if (p.kind != Primitive::Kind::kGround) {
      const Eigen::Vector3d c_C = R.transpose() * (p.bound_center - o);
      bool behind = false;
      double umin = 1e30, umax = -1e30, vmin = 1e30, vmax = -1e30;
      for (int i = 0; i < 8 && !behind; ++i) {
        const Eigen::Vector3d q = c_C + p.bound_radius * Eigen::Vector3d((i & 1) ? 1 : -1,
                                                                         (i & 2) ? 1 : -1,
                                                                         (i & 4) ? 1 : -1);
        if (q.z() < 1e-3) {
          behind = true;
          break;
        }
        const Eigen::Vector2d px = camera.project(q);
        umin = std::min(umin, px.x());
        umax = std::max(umax, px.x());
        vmin = std::min(vmin, px.y());
        vmax = std::max(vmax, px.y());
      }
      if (!behind) {
        if (c_C.z() + p.bound_radius < 1e-3) continue;
        u0 = std::max(0, static_cast<int>(std::floor(umin)));
        u1 = std::min(w - 1, static_cast<int>(std::ceil(umax)));
        v0 = std::max(0, static_cast<int>(std::floor(vmin)));
        v1 = std::min(h - 1, static_cast<int>(std::ceil(vmax)));
        if (u0 > u1 || v0 > v1) continue;
      } else if (c_C.z() + p.bound_radius < 0.0) {
        continue;  // wholly behind the camera
      }
    }
    for (int v = v0; v <= v1; ++v) {
      for (int u = u0; u <= u1; ++u) {
        const Eigen::Vector3d d = R * ray(u, v);
        double t;
        Eigen::Vector3d n;
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        if (hitPrimitive(p, o, d, &t, &n) && t < best_t[i]) {
          best_t[i] = t;
          best_n[i] = n;
          best_p[i] = &p;
        }
      }
    }
  }

  FrameImages view;
  view.create(w, h, FrameImages::Colour::kWithout);
  for (int v = 0; v < h; ++v) {
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      if (!best_p[i]) {
        view.depth_m.at<float>(v, u) = 0.0f;
        view.normals_C.at<cv::Vec3f>(v, u) = cv::Vec3f(0, 0, 0);
        view.semantic.at<unsigned char>(v, u) = static_cast<unsigned char>(SemanticClass::kSky);
        view.instance.at<int>(v, u) = 0;
        continue;
      }
      // The ray direction has z_C = 1, so t is the planar depth.
      view.depth_m.at<float>(v, u) = static_cast<float>(best_t[i]);
      const Eigen::Vector3d n_C = R.transpose() * best_n[i];
      view.normals_C.at<cv::Vec3f>(v, u) = cv::Vec3f(static_cast<float>(n_C.x()),
                                                     static_cast<float>(n_C.y()),
                                                     static_cast<float>(n_C.z()));
      view.semantic.at<unsigned char>(v, u) = best_p[i]->class_id;
      view.instance.at<int>(v, u) = best_p[i]->instance;
    }
  }
  return view;
}

namespace {

void addRubble(AnalyticWorld& world, SplitMix64& rng, const Eigen::Vector2d& center, double half_extent,
               double keep_out_half, int count) {
  int placed = 0;
  while (placed < count) {
    const double x = rng.uniform(-half_extent, half_extent);
    const double y = rng.uniform(-half_extent, half_extent);
    if (std::fabs(x) < keep_out_half && std::fabs(y) < keep_out_half) continue;
    const Eigen::Vector3d base(center.x() + x, center.y() + y, 0.0);
    if (rng.uniform(0.0, 1.0) < 0.6) {
      const double r = rng.uniform(0.2, 0.8);
      world.addSphere(base + Eigen::Vector3d(0, 0, r * rng.uniform(-0.3, 0.4)), r,
                      SemanticClass::kRocks);
    } else {
      // Each draw in its own statement, last coordinate first: C++ leaves the order of a call's arguments and
      // of an operator's operands unspecified, and the first builds (gcc's order) drew these so.
      const double sz = rng.uniform(0.2, 0.9), sy = rng.uniform(0.3, 1.4), sx = rng.uniform(0.3, 1.4);
      const Eigen::Vector3d size(sx, sy, sz);
      const double roll = rng.uniform(-0.6, 0.6), pitch = rng.uniform(0.3, 0.9), yaw = rng.uniform(0.0, 2.0 * kPi);
      const Eigen::Matrix3d R = (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitX()) *
                                 Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitY()))
                                    .toRotationMatrix();
      world.addOrientedBox(base + Eigen::Vector3d(0, 0, 0.2 * size.z()), size, R,
                           SemanticClass::kRocks);
    }
    ++placed;
  }
}

constexpr double kRampAngles[4] = {10.0, 14.0, 16.0, 25.0};

void addFlatRoof(AnalyticWorld& world, SplitMix64& rng, const Eigen::Vector2d& c) {
  world.addBox({c.x() - 5, c.y() - 5, -1.0}, {c.x() + 5, c.y() + 5, 6.0}, SemanticClass::kHouses);
  addRubble(world, rng, c, 16.0, 6.5, 900);
}

void addRamps(AnalyticWorld& world, const Eigen::Vector2d& c) {
  for (int i = 0; i < 4; ++i) {
    world.addRamp(c.x() - 4.0, c.y() - 17.0 + 9.0 * i, 8.0, 6.0, 0.0, degToRad(kRampAngles[i]),
                  SemanticClass::kHouses);
  }
}

void addPole(AnalyticWorld& world, const Eigen::Vector2d& c) {
  world.addCylinder({c.x(), c.y(), 0.0}, 0.1, 8.0, SemanticClass::kOther);
}

}  // namespace

std::vector<std::string> AnalyticWorld::names() { return {"ground", "flat-roof", "ramps", "pole", "mixed"}; }

AnalyticWorld AnalyticWorld::named(const std::string& name, std::uint64_t seed) {
  AnalyticWorld world;
  SplitMix64 rng(seed);
  world.addGround(0.0, SemanticClass::kTerrain);
  if (name == "ground") {
  } else if (name == "flat-roof") {
    addFlatRoof(world, rng, {0.0, 0.0});
  } else if (name == "ramps") {
    addRamps(world, {0.0, 0.0});
  } else if (name == "pole") {
    addPole(world, {0.0, 0.0});
  } else if (name == "mixed") {
    addFlatRoof(world, rng, {-20.0, 0.0});
    addRamps(world, {14.0, 0.0});
    addPole(world, {30.0, 0.0});
  } else {
    std::string known;
    for (const auto& n : names()) known += (known.empty() ? "" : ", ") + n;
    throw std::invalid_argument("AnalyticWorld::named: unknown world '" + name + "' (known: " + known + ")");
  }
  return world;
}

std::vector<RampInfo> rampsOfRampsWorld() {
  std::vector<RampInfo> out;
  for (int i = 0; i < 4; ++i) {
    const double a = degToRad(kRampAngles[i]);
    out.push_back({kRampAngles[i], Eigen::Vector3d(0.0, -14.0 + 9.0 * i, 4.0 * std::tan(a))});
  }
  return out;
}

std::vector<ViewSpec> namedSequence(const std::string& world_name) {
  std::vector<ViewSpec> views;
  auto add = [&](double x, double y, double h, double tilt, double pan) {
    ViewSpec s;
    s.position = static_cast<int>(views.size());
    s.x_m = x;
    s.y_m = y;
    s.height_m = h;
    s.tilt_deg = tilt;
    s.pan_deg = pan;
    views.push_back(s);
  };
  if (world_name == "ground") {
    for (double tilt : {0.0, 30.0, 55.0}) add(0.0, 0.0, 10.0, tilt, 0.0);
  } else if (world_name == "flat-roof") {
    for (double h : {10.0, 15.0, 20.0, 30.0}) add(0.0, 0.0, h, 0.0, 0.0);
    add(-8.0, 0.0, 15.0, 30.0, 0.0);
  } else if (world_name == "ramps") {
    for (const RampInfo& r : rampsOfRampsWorld()) add(r.top_center_W.x(), r.top_center_W.y(), 15.0, 0.0, 0.0);
  } else if (world_name == "pole") {
    for (double h : {10.0, 15.0}) add(2.0, 0.0, h, 0.0, 0.0);
  } else if (world_name == "mixed") {
    for (double x = -30.0; x <= 40.0; x += 5.0) add(x, 0.0, 15.0, 0.0, 0.0);
    add(-35.0, 0.0, 15.0, 30.0, 0.0);
    add(14.0, -20.0, 15.0, 30.0, 90.0);
  } else {
    throw std::invalid_argument("namedSequence: unknown world '" + world_name + "'");
  }
  return views;
}

cv::Mat shadeView(const FrameImages& view, const Eigen::Matrix3d& R_W_C) {
  const Eigen::Vector3d sun_W = Eigen::Vector3d(0.4, 0.3, 0.87).normalized();
  const Eigen::Vector3d sun_C = R_W_C.transpose() * sun_W;
  cv::Mat rgb(view.depth_m.size(), CV_8UC3);
  const auto& sky = kClasses[static_cast<int>(SemanticClass::kSky)].color;
  for (int v = 0; v < rgb.rows; ++v) {
    for (int u = 0; u < rgb.cols; ++u) {
      const unsigned char cls = view.semantic.at<unsigned char>(v, u);
      if (view.depth_m.at<float>(v, u) <= 0.0f || cls >= kClasses.size()) {
        rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(sky[0], sky[1], sky[2]);
        continue;
      }
      const cv::Vec3f n = view.normals_C.at<cv::Vec3f>(v, u);
      const double lambert = std::max(0.0, n[0] * sun_C.x() + n[1] * sun_C.y() + n[2] * sun_C.z());
      const double shade = 0.35 + 0.65 * lambert;
      const auto& c = kClasses[cls].color;
      rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(cv::saturate_cast<unsigned char>(c[0] * shade),
                                          cv::saturate_cast<unsigned char>(c[1] * shade),
                                          cv::saturate_cast<unsigned char>(c[2] * shade));
    }
  }
  return rgb;
}

}  // namespace autoland::sim
