// The scene presets: a collapsed city block, a rubble field, the paper's comparison sites (an open area, a road beside
// rubble, a pancaked slab beside a street, a partly collapsed house over a yard), and the analytic test worlds.
#include <autoland/base/rng.hpp>
#include <autoland/core/pose.hpp>
#include <autoland/scenes/scene.hpp>

#include "shapes.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace autoland::scenes {

namespace {

using Eigen::Isometry3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using gen::DrawOrder;
using gen::Range;
using gen::Rng;
using gen::draw2;
using gen::draw3;
using gen::foliage;
using gen::pose;
using gen::rockChunk;
using gen::rockSize;
using gen::seedFrom;

// Gentle relief: two long sine waves with random phases; 0 when relief is 0.
struct Terrain {
  double relief = 0.0, p1 = 0.0, p2 = 0.0, p3 = 0.0;
  double height(double x, double y) const {
    if (relief <= 0.0) return 0.0;
    const double a = std::sin(2 * M_PI * x / 97.0 + p1) * std::sin(2 * M_PI * y / 83.0 + p2);
    const double b = std::sin(2 * M_PI * (x + 0.6 * y) / 131.0 + p3);
    return 0.25 * relief * (1.2 * a + 0.8 * b);
  }
  // Grass where a third, shorter wave is high: patches of tens of metres.
  bool grass(double x, double y) const {
    return std::sin(2 * M_PI * x / 37.0 + p2) + std::sin(2 * M_PI * y / 29.0 + p3) > 0.6;
  }
};

class CityBuilder {
 public:
  CityBuilder(const SceneParams& p, Scene& scene) : p_(p), scene_(scene), rng_(p.seed * 0x9E3779B97F4A7C15ull + 17) {
    terrain_.relief = p.terrain_relief_m;
    terrain_.p1 = rng_.uniform(0, 2 * M_PI);
    terrain_.p2 = rng_.uniform(0, 2 * M_PI);
    terrain_.p3 = rng_.uniform(0, 2 * M_PI);
    half_ = 0.5 * p.size_m;
  }

  double ground(double x, double y) const { return terrain_.height(x, y); }

  void addGround() {
    const int n = static_cast<int>(std::ceil(p_.size_m / p_.terrain_cell_m));
    const double cell = p_.size_m / n;
    const TriMesh grid = makeHeightField(-half_, -half_, n, n, cell, [&](double x, double y) { return ground(x, y); });
    TriMesh soil, grass;
    soil.vertices = grass.vertices = grid.vertices;
    for (const auto& t : grid.triangles) {
      const Vector3d c = (grid.vertices[t[0]] + grid.vertices[t[1]] + grid.vertices[t[2]]) / 3.0;
      (terrain_.grass(c.x(), c.y()) ? grass : soil).triangles.push_back(t);
    }
    compact(soil);
    compact(grass);
    scene_.add(SemanticClass::kTerrain, "soil", soil, false);
    scene_.add(SemanticClass::kTerrain, "grass", grass, false);
  }

  // Roads along x (and along y unless along_x_only) at the given offsets: asphalt with potholes and cracks, sidewalks
  // both sides.
  void addRoads(const std::vector<double>& offsets, double width, bool along_x_only = false) {
    for (int axis = 0; axis < (along_x_only ? 1 : 2); ++axis) {
      for (double off : offsets) {
        const int nx = static_cast<int>(std::ceil(p_.size_m)), ny = static_cast<int>(std::ceil(width));
        std::vector<Vector3d> holes;  // potholes: (x, y, radius) along the road
        const int n_holes = 2 + static_cast<int>(rng_.next() % 5);
        for (int i = 0; i < n_holes; ++i) {
          holes.push_back(draw3(rng_, {-half_, half_}, {-0.4 * width, 0.4 * width}, {0.4, 1.1}));
        }
        const double crack_at = rng_.uniform(-0.3 * width, 0.3 * width);
        const double crack_phase = rng_.uniform(0, 2 * M_PI);
        auto road_height = [&](double s, double t) {
          double dz = 0.05;
          for (const auto& h : holes) {
            const double r = std::hypot(s - h.x(), t - h.y());
            if (r < h.z()) dz -= 0.15 * (1.0 - r / h.z());
          }
          if (std::fabs(t - crack_at - 0.8 * std::sin(s / 7.0 + crack_phase)) < 0.25) dz -= 0.04;
          return dz;
        };
        const double cell_s = p_.size_m / nx, cell_t = width / ny;
        TriMesh road = makeHeightField(-half_, -0.5 * width, nx, ny, 1.0, [](double, double) { return 0.0; });
        for (auto& v : road.vertices) {
          const double s = -half_ + (v.x() + half_) * cell_s, t = -0.5 * width + (v.y() + 0.5 * width) * cell_t;
          const Vector2d xy = axis == 0 ? Vector2d(s, off + t) : Vector2d(off + t, s);
          v = Vector3d(xy.x(), xy.y(), ground(xy.x(), xy.y()) + road_height(s, t));
        }
        if (axis == 1) flip(road);  // x and y swapped: keep the surface facing up
        scene_.add(SemanticClass::kRoads, "road", road, false);
        for (double side : {-1.0, 1.0}) {
          TriMesh walk = makeHeightField(-half_, 0.0, nx, 2, 1.0, [](double, double) { return 0.0; });
          for (auto& v : walk.vertices) {
            const double s = -half_ + (v.x() + half_) * cell_s;
            const double t = side * (0.5 * width + v.y());
            const Vector2d xy = axis == 0 ? Vector2d(s, off + t) : Vector2d(off + t, s);
            v = Vector3d(xy.x(), xy.y(), ground(xy.x(), xy.y()) + 0.15);
          }
          if ((axis == 1) != (side < 0)) flip(walk);
          scene_.add(SemanticClass::kRoads, "sidewalk", walk, false);
        }
        road_lines_.push_back({axis, off});
      }
    }
    road_width_ = width;
  }

  bool onRoad(double x, double y, double margin) const {
    for (const auto& [axis, off] : road_lines_) {
      const double d = axis == 0 ? std::fabs(y - off) : std::fabs(x - off);
      if (d < 0.5 * road_width_ + 2.0 + margin) return true;
    }
    return false;
  }

  // A scattered chunk or a whole field of them.
  void addRockField(const Vector2d& c, double radius, int count, double lo, double hi, const std::string& kind) {
    TriMesh rocks;
    for (int i = 0; i < count; ++i) {
      const double r = radius * std::sqrt(rng_.uniform(0, 1)), a = rng_.uniform(0, 2 * M_PI);
      const double x = c.x() + r * std::cos(a), y = c.y() + r * std::sin(a);
      if (std::fabs(x) > half_ - 1 || std::fabs(y) > half_ - 1) continue;
      const double s = rockSize(rng_, lo, hi);
      const TriMesh chunk = rockChunk(rng_, s);
      const Vector3d ypr = draw3(rng_, {0, 2 * M_PI}, {-0.4, 0.4}, {-0.4, 0.4});
      rocks.append(chunk.transformed(pose({x, y, ground(x, y) + 0.15 * s}, ypr.x(), ypr.y(), ypr.z())));
    }
    scene_.add(SemanticClass::kRocks, kind, rocks, true);
  }

  // A debris pile: chunks stacked into a mound, with slabs sticking out and a few lying nearly flat.
  void addRubblePile(const Vector2d& c, double radius, double height, int chunks, int slabs, int flat_slabs) {
    TriMesh pile;
    const double z0 = ground(c.x(), c.y());
    // The mound's core: the hull of a ragged ring on the ground and a few points near the top.
    std::vector<Vector3d> core;
    for (int k = 0; k < 24; ++k) {
      const double a = 2 * M_PI * k / 24 + rng_.uniform(-0.1, 0.1), r = radius * rng_.uniform(0.75, 0.95);
      core.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a), z0 - 0.2);
    }
    for (int k = 0; k < 8; ++k) {
      const double a = rng_.uniform(0, 2 * M_PI), r = radius * rng_.uniform(0.0, 0.35);
      core.emplace_back(c.x() + r * std::cos(a), c.y() + r * std::sin(a), z0 + height * rng_.uniform(0.75, 0.9) * (1.0 - r / radius));
    }
    pile.append(convexHull(core));
    // Chunks on and in its surface, many small and a few large.
    for (int i = 0; i < chunks; ++i) {
      const double r = radius * std::sqrt(rng_.uniform(0, 1)), a = rng_.uniform(0, 2 * M_PI);
      const double s = rockSize(rng_, 0.2, 2.0);
      const double surface = z0 + 0.85 * height * std::max(0.0, 1.0 - r / radius);
      const double z = surface + rng_.uniform(-0.4, 0.1) * s;
      const TriMesh chunk = rockChunk(rng_, s);
      const Vector3d ypr = draw3(rng_, {0, 2 * M_PI}, {-0.6, 0.6}, {-0.6, 0.6});
      pile.append(chunk.transformed(pose({c.x() + r * std::cos(a), c.y() + r * std::sin(a), z}, ypr.x(), ypr.y(), ypr.z())));
    }
    scene_.add(SemanticClass::kRocks, "rubble_pile", pile, true);
    TriMesh slab_mesh;
    for (int i = 0; i < slabs + flat_slabs; ++i) {
      const bool flat = i >= slabs;
      const double r = radius * (flat ? rng_.uniform(0.0, 0.45) : rng_.uniform(0.2, 0.8));
      const double a = rng_.uniform(0, 2 * M_PI);
      const Vector3d size = draw3(rng_, {1.5, 3.5}, {1.2, 2.5}, {0.2, 0.35});
      const double z = z0 + 0.85 * height * (1.0 - r / radius) + (flat ? 0.35 : 0.0);
      const double tilt = flat ? rng_.uniform(0.0, degToRad(6.0)) : rng_.uniform(degToRad(25.0), degToRad(65.0));
      slab_mesh.append(makeBox(size).transformed(
          pose({c.x() + r * std::cos(a), c.y() + r * std::sin(a), z}, rng_.uniform(0, 2 * M_PI), tilt, 0.0)));
    }
    scene_.add(SemanticClass::kHouses, "slab", slab_mesh, true);
  }

  enum class Collapse { kPartial, kPancake, kPile };

  // One building on a lot; intact (flat or pitched roof) or collapsed in one of three modes, drawn.
  void addBuilding(const Vector2d& c, double lx, double ly, int floors, double yaw, bool damaged) {
    if (!damaged) {
      addIntactBuilding(c, lx, ly, floors, yaw);
      return;
    }
    const double mode = rng_.uniform(0, 3);
    addCollapsedBuilding(c, lx, ly, floors, yaw, mode < 1.0 ? Collapse::kPartial : mode < 2.0 ? Collapse::kPancake : Collapse::kPile);
  }

  void addIntactBuilding(const Vector2d& c, double lx, double ly, int floors, double yaw) {
    const double h = 3.0 * floors;
    const double z0 = ground(c.x(), c.y()) - 0.3;  // sunk a little so that no gap shows on a slope
    const Isometry3d T = pose({c.x(), c.y(), z0}, yaw);
    TriMesh body = makeBoxMinMax({-lx / 2, -ly / 2, 0}, {lx / 2, ly / 2, h + 0.3});
    if (rng_.uniform(0, 1) < 0.5) {
      scene_.add(SemanticClass::kHouses, "house_flat", body.transformed(T), true);
    } else {
      body.append(makeGableRoof(lx + 0.4, ly + 0.4, rng_.uniform(1.5, 3.5)).transformed(pose({0, 0, h + 0.3})));
      scene_.add(SemanticClass::kHouses, "house_pitched", body.transformed(T), true);
    }
  }

  void addCollapsedBuilding(const Vector2d& c, double lx, double ly, int floors, double yaw, Collapse mode) {
    const double h = 3.0 * floors;
    const double z0 = ground(c.x(), c.y()) - 0.3;
    const Isometry3d T = pose({c.x(), c.y(), z0}, yaw);
    if (mode == Collapse::kPartial) {
      // Partial collapse: a hollow shell with a corner gone, broken walls and holes in the roof.
      TriMesh shell;
      const TriMesh outer = makeBoxMinMax({-lx / 2, -ly / 2, 0}, {lx / 2, ly / 2, h + 0.3});
      const TriMesh inner = makeBoxMinMax({-lx / 2 + 0.3, -ly / 2 + 0.3, 0.3}, {lx / 2 - 0.3, ly / 2 - 0.3, h});
      if (!booleanDifference(outer, inner, shell)) shell = outer;
      const double cx = rng_.uniform(0.3, 0.5) * lx, cy = rng_.uniform(0.3, 0.5) * ly;
      const double sx = rng_.uniform(0, 1) < 0.5 ? 1.0 : -1.0, sy = rng_.uniform(0, 1) < 0.5 ? 1.0 : -1.0;
      std::vector<TriMesh> cuts;
      cuts.push_back(makeBoxMinMax({sx * lx / 2 - cx - 0.01 * sx, sy * ly / 2 - cy, h * rng_.uniform(0.2, 0.6)},
                                   {sx * lx / 2 + cx, sy * ly / 2 + cy, h + 1.0}));
      for (int i = 0; i < 3; ++i) {  // wall breaks
        const double w = rng_.uniform(1.0, 2.5), wh = rng_.uniform(1.0, 2.5);
        const bool along_x = rng_.uniform(0, 1) < 0.5;
        const double s = rng_.uniform(-0.3, 0.3) * (along_x ? lx : ly);
        const double zc = rng_.uniform(1.0, h - 1.0);
        const Vector3d cc = along_x ? Vector3d(s, (rng_.uniform(0, 1) < 0.5 ? -1 : 1) * ly / 2, zc)
                                    : Vector3d((rng_.uniform(0, 1) < 0.5 ? -1 : 1) * lx / 2, s, zc);
        const Vector3d size = along_x ? Vector3d(w, 1.0, wh) : Vector3d(1.0, w, wh);
        cuts.push_back(makeBox(size).transformed(pose(cc + Vector3d(0.013 * i, 0.017 * i, 0.011 * i))));
      }
      const double rx = rng_.uniform(-0.2, 0.2) * lx, ry = rng_.uniform(-0.2, 0.2) * ly;
      cuts.push_back(makeBox({rng_.uniform(1.5, 3.0), rng_.uniform(1.5, 3.0), 2.0}).transformed(pose({rx, ry, h + 0.15})));
      for (const TriMesh& cut : cuts) {
        TriMesh next;
        if (booleanDifference(shell, cut, next) && !next.empty()) shell = next;
      }
      scene_.add(SemanticClass::kHouses, "house_partial_collapse", shell.transformed(T), true);
      addRockField(c + Vector2d(sx * lx / 2, sy * ly / 2), 0.35 * std::min(lx, ly), static_cast<int>(120 * p_.rubble_density),
                   0.1, 1.2, "debris");
    } else if (mode == Collapse::kPancake) {
      // Pancake collapse: the floor slabs stacked on each other, tilted and shifted.
      TriMesh slabs;
      double z = 0.0;
      for (int f = 0; f < floors + 1; ++f) {
        const double t = 0.35;
        const TriMesh slab = makeBox({lx * rng_.uniform(0.9, 1.05), ly * rng_.uniform(0.9, 1.05), t});
        const Vector3d ypr = draw3(rng_, {-0.08, 0.08}, {-0.2, 0.2}, {-0.2, 0.2});
        const Vector2d shift = draw2(rng_, {-0.6, 0.6}, {-0.6, 0.6}, DrawOrder::kInOrder);
        slabs.append(slab.transformed(pose({shift.x(), shift.y(), z + t / 2 + 0.3}, ypr.x(), ypr.y(), ypr.z())));
        z += rng_.uniform(0.45, 0.9);
      }
      scene_.add(SemanticClass::kHouses, "house_pancake_collapse", slabs.transformed(T), true);
      addRockField(c, 0.6 * std::max(lx, ly), static_cast<int>(200 * p_.rubble_density), 0.1, 1.5, "debris");
    } else {
      // Total collapse into a debris pile with slabs sticking out.
      addRubblePile(c, 0.6 * std::max(lx, ly), 0.4 * h + 1.5, static_cast<int>(1200 * p_.rubble_density), 5, 2);
    }
  }

  void addCar(const Vector2d& c, double yaw, int mode) {
    TriMesh car;
    if (mode == 2) {
      car = makeBoxMinMax({-6.0, -1.25, 0.3}, {6.0, 1.25, 3.2});
      scene_.add(SemanticClass::kCars, "bus", car.transformed(pose({c.x(), c.y(), ground(c.x(), c.y())}, yaw)), true);
      return;
    }
    car = makeBoxMinMax({-2.1, -0.9, 0.25}, {2.1, 0.9, 1.0});
    car.append(makeBoxMinMax({-1.1, -0.8, 1.0}, {1.0, 0.8, 1.5}));
    const double z = ground(c.x(), c.y());
    if (mode == 0) {
      scene_.add(SemanticClass::kCars, "car_upright", car.transformed(pose({c.x(), c.y(), z}, yaw)), true);
    } else {
      const bool on_side = rng_.uniform(0, 1) < 0.4;
      const Isometry3d T = on_side ? pose({c.x(), c.y(), z + 0.9}, yaw, M_PI / 2) : pose({c.x(), c.y(), z + 1.5}, yaw, M_PI);
      scene_.add(SemanticClass::kCars, "car_overturned", car.transformed(T * pose({0, 0, -0.75})), true);
    }
  }

  void addTree(const Vector2d& c, bool fallen) {
    const double trunk_h = rng_.uniform(3.0, 6.0), r = rng_.uniform(0.15, 0.3), crown = rng_.uniform(1.8, 3.2);
    TriMesh tree = makeCylinder(r, trunk_h + 0.3, 8);
    std::vector<Vector3d> pts;
    for (int i = 0; i < 24; ++i) {
      Vector3d d = draw3(rng_, {-1, 1}, {-1, 1}, {-0.8, 1});
      if (d.norm() < 1e-3) d = Vector3d::UnitZ();
      pts.push_back(Vector3d(0, 0, trunk_h + 0.8 * crown) + crown * rng_.uniform(0.8, 1.0) * d.normalized());
    }
    const TriMesh hull = convexHull(pts);
    tree.append(hull);
    tree.append(foliage(hull, seedFrom({c.x(), c.y(), trunk_h, crown}), gen::kLeafSpacingM));
    const double z = ground(c.x(), c.y());
    if (!fallen) {
      scene_.add(SemanticClass::kTrees, "tree_standing", tree.transformed(pose({c.x(), c.y(), z - 0.3})), true);
    } else {
      tree.append(makeCylinder(1.1, 0.35, 10).transformed(pose({0, 0, -0.35})));  // root plate
      scene_.add(SemanticClass::kTrees, "tree_uprooted",
                 tree.transformed(pose({c.x(), c.y(), z + 0.5}, rng_.uniform(0, 2 * M_PI), 0.0, M_PI / 2 - 0.08)), true);
    }
  }

  void addFlora(const Vector2d& c, bool bush) {
    const double z = ground(c.x(), c.y());
    if (bush) {
      TriMesh b = rockChunk(rng_, rng_.uniform(0.6, 1.8), 16);
      b.append(foliage(b, seedFrom({c.x(), c.y(), 1.0}), gen::kLeafSpacingM));
      scene_.add(SemanticClass::kFlora, "bush", b.transformed(pose({c.x(), c.y(), z + 0.2})), true);
    } else {
      TriMesh g;
      for (int i = 0; i < 5; ++i) {
        g.append(makeCone(0.12, rng_.uniform(0.25, 0.5), 5)
                     .transformed(pose({c.x() + rng_.uniform(-0.3, 0.3), c.y() + rng_.uniform(-0.3, 0.3), z - 0.02})));
      }
      scene_.add(SemanticClass::kFlora, "grass_clump", g, true);
    }
  }

  void addOther(const Vector2d& c, int kind, double yaw) {
    const double z = ground(c.x(), c.y());
    if (kind == 0) {
      const double tilt = rng_.uniform(0, 1) < 0.3 ? rng_.uniform(0.2, 0.9) : 0.0;
      scene_.add(SemanticClass::kOther, "pole", makeCylinder(0.12, rng_.uniform(6.0, 9.0), 10)
                                                     .transformed(pose({c.x(), c.y(), z - 0.2}, yaw, tilt)), true);
    } else if (kind == 1) {
      scene_.add(SemanticClass::kOther, "barrier",
                 makeBoxMinMax({-1.0, -0.2, 0}, {1.0, 0.2, 1.0}).transformed(pose({c.x(), c.y(), z - 0.05}, yaw)), true);
    } else {
      scene_.add(SemanticClass::kOther, "container",
                 makeBoxMinMax({-3.0, -1.2, 0}, {3.0, 1.2, 2.6}).transformed(pose({c.x(), c.y(), z - 0.05}, yaw)), true);
    }
  }

  Rng& rng() { return rng_; }
  double half() const { return half_; }
  const SceneParams& params() const { return p_; }

 private:
  static void flip(TriMesh& m) {
    for (auto& t : m.triangles) std::swap(t[1], t[2]);
  }
  static void compact(TriMesh& m) {
    std::vector<int> remap(m.vertices.size(), -1);
    std::vector<Vector3d> kept;
    for (auto& t : m.triangles) {
      for (int& i : t) {
        if (remap[i] < 0) {
          remap[i] = static_cast<int>(kept.size());
          kept.push_back(m.vertices[i]);
        }
        i = remap[i];
      }
    }
    m.vertices = std::move(kept);
  }

  const SceneParams& p_;
  Scene& scene_;
  Rng rng_;
  Terrain terrain_;
  double half_ = 0.0;
  std::vector<std::pair<int, double>> road_lines_;
  double road_width_ = 8.0;
};

void buildCityBlock(const SceneParams& p, Scene& scene) {
  CityBuilder b(p, scene);
  Rng& rng = b.rng();
  const double half = b.half();
  b.addGround();
  // A street grid: roads every ~50 m.
  const int n_roads = std::max(1, static_cast<int>(std::round(p.size_m / 50.0)) - 1);
  std::vector<double> offsets;
  for (int i = 0; i < n_roads; ++i) offsets.push_back(-half + p.size_m * (i + 1) / (n_roads + 1));
  b.addRoads(offsets, 8.0);
  // Lots on a grid, skipping roads.
  int buildings = 0;
  const double lot = 14.0 / std::sqrt(std::max(0.25, p.building_density));
  for (double y = -half + lot / 2; y < half - lot / 2; y += lot) {
    for (double x = -half + lot / 2; x < half - lot / 2; x += lot) {
      if (b.onRoad(x, y, 0.4 * lot - 1.0)) continue;
      if (rng.uniform(0, 1) < 0.15) continue;  // an empty lot (yard)
      const double lx = rng.uniform(0.5, 0.8) * lot, ly = rng.uniform(0.5, 0.8) * lot;
      const int floors = 1 + static_cast<int>(rng.next() % 4);
      const bool damaged = rng.uniform(0, 1) < p.damage_ratio;
      const double yaw = rng.uniform(-0.15, 0.15);
      const Vector2d jitter = draw2(rng, {-1, 1}, {-1, 1}, DrawOrder::kInOrder);
      b.addBuilding({x + jitter.x(), y + jitter.y()}, lx, ly, floors, yaw, damaged);
      ++buildings;
    }
  }
  // Cars on the roads, one bus, debris on the asphalt, poles and barriers along it.
  const double road_length = 2.0 * offsets.size() * p.size_m;
  const int cars = static_cast<int>(road_length / 100.0 * 4.0 * p.car_density);
  bool bus = false;
  for (int i = 0; i < cars + 1; ++i) {
    const int axis = static_cast<int>(rng.next() % 2);
    const double off = offsets[rng.next() % offsets.size()] + rng.uniform(-2.5, 2.5);
    const double s = rng.uniform(-half + 5, half - 5);
    const Vector2d c = axis == 0 ? Vector2d(s, off) : Vector2d(off, s);
    const double yaw = (axis == 0 ? 0.0 : M_PI / 2) + rng.uniform(-0.3, 0.3);
    const int mode = !bus ? 2 : (rng.uniform(0, 1) < 0.35 ? 1 : 0);
    bus = true;
    b.addCar(c, yaw, mode);
  }
  for (std::size_t k = 0; k < offsets.size() * 2; ++k) {
    const double off = offsets[k / 2];
    const double s = rng.uniform(-half + 5, half - 5);
    const Vector2d c = (k % 2 == 0) ? Vector2d(s, off) : Vector2d(off, s);
    b.addRockField(c, 6.0, static_cast<int>(60 * p.rubble_density), 0.1, 0.8, "road_debris");
  }
  for (int i = 0; i < static_cast<int>(offsets.size() * 10); ++i) {
    const int axis = static_cast<int>(rng.next() % 2);
    const double off = offsets[rng.next() % offsets.size()] + (rng.uniform(0, 1) < 0.5 ? -5.0 : 5.0);
    const double s = rng.uniform(-half + 3, half - 3);
    const Vector2d c = axis == 0 ? Vector2d(s, off) : Vector2d(off, s);
    b.addOther(c, i % 3 == 0 ? 0 : (i % 3 == 1 ? 1 : 2), axis == 0 ? 0.0 : M_PI / 2);
  }
  // Vegetation in the yards; a share of the trees uprooted.
  const int trees = static_cast<int>(p.size_m * p.size_m / 250.0 * p.vegetation_density);
  for (int i = 0; i < trees; ++i) {
    const Vector2d c = draw2(rng, {-half + 3, half - 3}, {-half + 3, half - 3});
    if (b.onRoad(c.x(), c.y(), 1.0)) continue;
    b.addTree(c, rng.uniform(0, 1) < 0.3);
  }
  const int flora = static_cast<int>(p.size_m * p.size_m / 60.0 * p.vegetation_density);
  for (int i = 0; i < flora; ++i) {
    const Vector2d c = draw2(rng, {-half + 1, half - 1}, {-half + 1, half - 1});
    if (b.onRoad(c.x(), c.y(), 0.0)) continue;
    b.addFlora(c, rng.uniform(0, 1) < 0.4);
  }
  // Loose rubble fields between the lots.
  for (int i = 0; i < std::max(1, buildings / 4); ++i) {
    const Vector2d c = draw2(rng, {-half + 8, half - 8}, {-half + 8, half - 8});
    b.addRockField(c, rng.uniform(4.0, 9.0), static_cast<int>(400 * p.rubble_density), 0.1, 2.0, "rubble_field");
  }
}

void buildRubbleField(const SceneParams& p, Scene& scene) {
  CityBuilder b(p, scene);
  Rng& rng = b.rng();
  const double half = b.half();
  b.addGround();
  const int piles = std::max(2, static_cast<int>(p.size_m * p.size_m / 600.0));
  for (int i = 0; i < piles; ++i) {
    const Vector2d c = draw2(rng, {-half + 10, half - 10}, {-half + 10, half - 10});
    const Vector2d rh = draw2(rng, {5.0, 9.0}, {2.0, 4.5});
    b.addRubblePile(c, rh.x(), rh.y(), static_cast<int>(1500 * p.rubble_density), 8, 4);
  }
  for (int i = 0; i < piles * 2; ++i) {
    const Vector2d c = draw2(rng, {-half + 5, half - 5}, {-half + 5, half - 5});
    const double r = rng.uniform(4.0, 10.0);
    b.addRockField(c, r, static_cast<int>(M_PI * r * r * 5.0 * p.rubble_density), 0.1, 2.0, "rubble_field");
  }
  // Pancaked and broken buildings among the piles.
  for (int i = 0; i < std::max(1, piles / 2); ++i) {
    const Vector2d c = draw2(rng, {-half + 8, half - 8}, {-half + 8, half - 8});
    const bool damaged = rng.uniform(0, 1) < p.damage_ratio;
    const double yaw = rng.uniform(-0.3, 0.3);
    const int floors = 2 + static_cast<int>(rng.next() % 3);
    const Vector2d size = draw2(rng, {8, 12}, {8, 12});
    b.addBuilding(c, size.x(), size.y(), floors, yaw, damaged);
  }
  const int trees = static_cast<int>(p.size_m * p.size_m / 400.0 * p.vegetation_density);
  for (int i = 0; i < trees; ++i) {
    const bool fallen = rng.uniform(0, 1) < 0.6;
    b.addTree(draw2(rng, {-half + 3, half - 3}, {-half + 3, half - 3}, DrawOrder::kInOrder), fallen);
  }
  for (int i = 0; i < trees * 3; ++i) {
    const bool bush = rng.uniform(0, 1) < 0.5;
    b.addFlora(draw2(rng, {-half + 1, half - 1}, {-half + 1, half - 1}, DrawOrder::kInOrder), bush);
  }
  for (int i = 0; i < 4; ++i) {
    const double yaw = rng.uniform(0, M_PI);
    b.addOther(draw2(rng, {-half + 4, half - 4}, {-half + 4, half - 4}, DrawOrder::kInOrder), i % 3, yaw);
  }
}

// Vegetation scattered over the scene away from the roads: trees (a share uprooted), bushes and grass clumps.
void scatterVegetation(CityBuilder& b, double trees_per_m2, double fallen_share, double flora_per_tree) {
  Rng& rng = b.rng();
  const double half = b.half();
  const int trees = static_cast<int>(4.0 * half * half * trees_per_m2 * b.params().vegetation_density);
  for (int i = 0; i < trees; ++i) {
    const Vector2d c = draw2(rng, {-half + 3, half - 3}, {-half + 3, half - 3}, DrawOrder::kInOrder);
    const bool fallen = rng.uniform(0, 1) < fallen_share;
    if (!b.onRoad(c.x(), c.y(), 1.0)) b.addTree(c, fallen);
  }
  for (int i = 0; i < static_cast<int>(trees * flora_per_tree); ++i) {
    const Vector2d c = draw2(rng, {-half + 1, half - 1}, {-half + 1, half - 1}, DrawOrder::kInOrder);
    const bool bush = rng.uniform(0, 1) < 0.4;
    if (!b.onRoad(c.x(), c.y(), 0.0)) b.addFlora(c, bush);
  }
}

// The open area of the paper's comparison: a field with its gentle relief, grass, scattered trees and bushes, a
// few stones and a little debris blown in; no buildings. Most of it is landable.
void buildOpenArea(const SceneParams& p, Scene& scene) {
  CityBuilder b(p, scene);
  Rng& rng = b.rng();
  const double half = b.half();
  b.addGround();
  scatterVegetation(b, 1.0 / 500.0, 0.2, 6.0);
  for (int i = 0; i < 3; ++i) {
    const Vector2d c = draw2(rng, {-half + 6, half - 6}, {-half + 6, half - 6}, DrawOrder::kInOrder);
    const double r = rng.uniform(2.0, 5.0);
    b.addRockField(c, r, static_cast<int>(M_PI * r * r * 2.0 * p.rubble_density), 0.1, 0.8, "stones");
  }
  for (int i = 0; i < 3; ++i) {
    const double yaw = rng.uniform(0, M_PI);
    b.addOther(draw2(rng, {-half + 4, half - 4}, {-half + 4, half - 4}, DrawOrder::kInOrder), i, yaw);
  }
}

// A road beside rubble: one road along x through the middle (cars, a bus, debris on the asphalt), collapsed buildings
// and rubble piles on one side, rock fields spilling toward the road, yards on the other side.
void buildRoadRubble(const SceneParams& p, Scene& scene) {
  CityBuilder b(p, scene);
  Rng& rng = b.rng();
  const double half = b.half();
  b.addGround();
  b.addRoads({0.0}, 8.0, true);
  const double side = rng.uniform(0, 1) < 0.5 ? -1.0 : 1.0;  // the rubble's side of the road
  const int piles = std::max(2, static_cast<int>(p.size_m / 25.0));
  for (int i = 0; i < piles; ++i) {
    const double x = -half + p.size_m * (i + 0.5) / piles + rng.uniform(-3, 3);
    const Vector2d rh = draw2(rng, {4.0, 7.0}, {2.0, 4.0}, DrawOrder::kInOrder);
    const double y = side * (4.0 + 2.0 + rh.x() + rng.uniform(0.0, 0.3 * half));
    b.addRubblePile({x, y}, rh.x(), rh.y(), static_cast<int>(1200 * p.rubble_density), 6, 3);
  }
  for (int i = 0; i < piles; ++i) {
    const double x = rng.uniform(-half + 6, half - 6), y = side * rng.uniform(4.5, 10.0);
    b.addRockField({x, y}, rng.uniform(3.0, 6.0), static_cast<int>(250 * p.rubble_density), 0.1, 1.5, "rubble_field");
  }
  for (int i = 0; i < std::max(1, piles / 2); ++i) {
    const double x = rng.uniform(-half + 8, half - 8), y = side * rng.uniform(0.55, 0.8) * half;
    const Vector2d size = draw2(rng, {7, 11}, {7, 11}, DrawOrder::kInOrder);
    const int floors = 2 + static_cast<int>(rng.next() % 3);
    const double yaw = rng.uniform(-0.2, 0.2);
    b.addBuilding({x, y}, size.x(), size.y(), floors, yaw, true);
  }
  const int cars = std::max(1, static_cast<int>(p.size_m / 100.0 * 4.0 * p.car_density));
  for (int i = 0; i < cars + 1; ++i) {
    const Vector2d c = draw2(rng, {-half + 6, half - 6}, {-2.5, 2.5}, DrawOrder::kInOrder);
    const double yaw = rng.uniform(-0.3, 0.3);
    b.addCar(c, yaw, i == 0 ? 2 : (rng.uniform(0, 1) < 0.35 ? 1 : 0));
  }
  b.addRockField({rng.uniform(-half + 6, half - 6), side * 2.0}, 4.0, static_cast<int>(60 * p.rubble_density), 0.1, 0.8, "road_debris");
  for (int i = 0; i < 4; ++i) {
    const Vector2d c(rng.uniform(-half + 3, half - 3), (i % 2 == 0 ? -5.0 : 5.0));
    b.addOther(c, i % 2 == 0 ? 0 : 1, 0.0);
  }
  scatterVegetation(b, 1.0 / 600.0, 0.3, 3.0);
}

// A pancaked slab beside a street: a street along x, a building collapsed floor on floor beside it with its debris,
// an intact or partly collapsed neighbour, cars parked along the kerb.
void buildPancakeStreet(const SceneParams& p, Scene& scene) {
  CityBuilder b(p, scene);
  Rng& rng = b.rng();
  const double half = b.half();
  b.addGround();
  const double street_y = rng.uniform(-0.35, -0.2) * half;
  b.addRoads({street_y}, 8.0, true);
  const Vector2d size = draw2(rng, {12, 18}, {10, 14}, DrawOrder::kInOrder);
  const Vector2d at = draw2(rng, {-0.2 * half, 0.2 * half}, {1.0, 3.0}, DrawOrder::kInOrder);
  const Vector2d slab(at.x(), street_y + 4.0 + 2.0 + 0.5 * size.y() + at.y());
  const int floors = 3 + static_cast<int>(rng.next() % 3);
  const double yaw = rng.uniform(-0.1, 0.1);
  b.addCollapsedBuilding(slab, size.x(), size.y(), floors, yaw, CityBuilder::Collapse::kPancake);
  for (const double dx : {-1.0, 1.0}) {
    const Vector2d c(slab.x() + dx * (0.5 * size.x() + 9.0), slab.y() + rng.uniform(-2, 2));
    const bool damaged = rng.uniform(0, 1) < p.damage_ratio;
    const Vector2d lot = draw2(rng, {8, 11}, {8, 11}, DrawOrder::kInOrder);
    const int neighbour_floors = 1 + static_cast<int>(rng.next() % 3);
    const double neighbour_yaw = rng.uniform(-0.1, 0.1);
    b.addBuilding(c, lot.x(), lot.y(), neighbour_floors, neighbour_yaw, damaged);
  }
  const int cars = std::max(2, static_cast<int>(p.size_m / 100.0 * 6.0 * p.car_density));
  for (int i = 0; i < cars; ++i) {
    const double x = rng.uniform(-half + 6, half - 6);
    const double kerb = rng.uniform(0, 1) < 0.5 ? -2.8 : 2.8;
    const double yaw = rng.uniform(-0.1, 0.1);
    const int mode = rng.uniform(0, 1) < 0.2 ? 1 : 0;
    b.addCar({x, street_y + kerb}, yaw, mode);
  }
  b.addRockField({slab.x() + rng.uniform(-3, 3), street_y + 3.0}, 3.5, static_cast<int>(80 * p.rubble_density), 0.1, 0.9, "road_debris");
  for (int i = 0; i < 4; ++i) b.addOther({rng.uniform(-half + 3, half - 3), street_y - 5.0}, i % 2 == 0 ? 0 : 1, 0.0);
  scatterVegetation(b, 1.0 / 700.0, 0.2, 4.0);
}

// A partly collapsed house over a yard: a house with a corner fallen in and its debris spilling onto the yard in front;
// the yard's lawn, a few trees and bushes, a fence of barriers, a shed.
void buildPartialHouse(const SceneParams& p, Scene& scene) {
  CityBuilder b(p, scene);
  Rng& rng = b.rng();
  const double half = b.half();
  b.addGround();
  const Vector2d size = draw2(rng, {10, 14}, {8, 12}, DrawOrder::kInOrder);
  const Vector2d house = draw2(rng, {-0.15 * half, 0.15 * half}, {0.15 * half, 0.3 * half}, DrawOrder::kInOrder);
  const int floors = 2 + static_cast<int>(rng.next() % 2);
  const double yaw = rng.uniform(-0.15, 0.15);
  b.addCollapsedBuilding(house, size.x(), size.y(), floors, yaw, CityBuilder::Collapse::kPartial);
  b.addRockField({house.x() + rng.uniform(-3, 3), house.y() - 0.5 * size.y() - 2.0}, 4.0, static_cast<int>(150 * p.rubble_density),
                 0.1, 1.2, "debris");
  const Vector2d shed = draw2(rng, {0.4 * half, 0.6 * half}, {0.3 * half, 0.5 * half}, DrawOrder::kInOrder);
  b.addIntactBuilding({house.x() + shed.x(), house.y() - shed.y()}, 3.0, 2.5, 1, 0.0);
  const double fence_y = house.y() - rng.uniform(0.55, 0.7) * half;
  for (double x = -0.8 * half; x < 0.8 * half; x += 2.4) b.addOther({x, fence_y}, 1, 0.0);
  scatterVegetation(b, 1.0 / 300.0, 0.25, 5.0);
}

TriMesh flatGround(const SceneParams& p) {
  const int n = static_cast<int>(std::ceil(p.size_m / p.terrain_cell_m));
  return makeHeightField(-0.5 * p.size_m, -0.5 * p.size_m, n, n, p.size_m / n, [](double, double) { return 0.0; });
}

}  // namespace

Scene generateScene(const SceneParams& params) {
  params.validate();
  Scene scene;
  scene.params = params;
  if (params.preset == "city-block") {
    buildCityBlock(params, scene);
  } else if (params.preset == "rubble-field") {
    buildRubbleField(params, scene);
  } else if (params.preset == "open-area") {
    buildOpenArea(params, scene);
  } else if (params.preset == "road-rubble") {
    buildRoadRubble(params, scene);
  } else if (params.preset == "pancake-street") {
    buildPancakeStreet(params, scene);
  } else if (params.preset == "partial-house") {
    buildPartialHouse(params, scene);
  } else if (params.preset == "test-flat") {
    scene.add(SemanticClass::kTerrain, "ground", flatGround(params), false);
    const double s = 0.5 * params.flat_size_m;
    scene.add(SemanticClass::kHouses, "roof_flat", makeBoxMinMax({-s, -s, -0.5}, {s, s, params.flat_height_m}), true);
  } else if (params.preset == "test-ramps") {
    scene.add(SemanticClass::kTerrain, "ground", flatGround(params), false);
    const std::size_t n = params.ramp_angles_deg.size();
    for (std::size_t i = 0; i < n; ++i) {
      const double y = (static_cast<double>(i) - 0.5 * (n - 1)) * 9.0;
      scene.add(SemanticClass::kHouses, "ramp",
                makeRamp(8.0, 6.0, degToRad(params.ramp_angles_deg[i])).transformed(pose({-4.0, y, 0.0})), true);
    }
  } else if (params.preset == "test-pole") {
    scene.add(SemanticClass::kTerrain, "ground", flatGround(params), false);
    scene.add(SemanticClass::kOther, "pole", makeCylinder(params.pole_radius_m, params.pole_height_m, 32), true);
  }
  return scene;
}

}  // namespace autoland::scenes
