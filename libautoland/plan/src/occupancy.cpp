#include <autoland/plan/occupancy.hpp>

#include <octomap/OcTree.h>

#include <cmath>
#include <limits>

namespace autoland::plan {

struct OccupancyMap::Impl {
  explicit Impl(double res) : tree(res) {}
  octomap::OcTree tree;
};

OccupancyMap::OccupancyMap(double res) : impl_(std::make_unique<Impl>(res)) {}
OccupancyMap::~OccupancyMap() = default;
OccupancyMap::OccupancyMap(OccupancyMap&&) noexcept = default;
OccupancyMap& OccupancyMap::operator=(OccupancyMap&&) noexcept = default;

void OccupancyMap::integrate(const cv::Mat& depth, const PinholeCamera& cam, const Eigen::Isometry3d& T, double max_range,
                             int stride) {
  octomap::Pointcloud cloud;
  for (int v = 0; v < depth.rows; v += stride) {
    for (int u = 0; u < depth.cols; u += stride) {
      const float z = depth.at<float>(v, u);
      if (!std::isfinite(z) || z <= 0) continue;
      const Eigen::Vector3d p = T * cam.backProject(u, v, z);
      cloud.push_back(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z()));
    }
  }
  const Eigen::Vector3d o = T.translation();
  impl_->tree.insertPointCloud(cloud, octomap::point3d(static_cast<float>(o.x()), static_cast<float>(o.y()), static_cast<float>(o.z())),
                               max_range, false, true);
}

void OccupancyMap::setOccupied(const Eigen::Vector3d& p) {
  impl_->tree.updateNode(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())), true);
}
void OccupancyMap::setFree(const Eigen::Vector3d& p) {
  impl_->tree.updateNode(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())), false);
}

void OccupancyMap::clearSphere(const Eigen::Vector3d& c, double radius) {
  if (!(radius > 0) || !representable(c)) return;
  auto& tree = impl_->tree;
  const double res = tree.getResolution();
  const int k = static_cast<int>(std::ceil(radius / res)) + 1;
  const octomap::OcTreeKey key = tree.coordToKey(octomap::point3d(static_cast<float>(c.x()), static_cast<float>(c.y()), static_cast<float>(c.z())));
  const float free_log = tree.getClampingThresMinLog();
  for (int dx = -k; dx <= k; ++dx) {
    for (int dy = -k; dy <= k; ++dy) {
      for (int dz = -k; dz <= k; ++dz) {
        const octomap::OcTreeKey q(static_cast<octomap::key_type>(key[0] + dx), static_cast<octomap::key_type>(key[1] + dy),
                                   static_cast<octomap::key_type>(key[2] + dz));
        const octomap::point3d p = tree.keyToCoord(q);
        if ((Eigen::Vector3d(p.x(), p.y(), p.z()) - c).norm() > radius) continue;
        tree.setNodeValue(q, free_log);
      }
    }
  }
}

void OccupancyMap::trackChanges(bool on) {
  impl_->tree.enableChangeDetection(on);
  impl_->tree.resetChangeDetection();
}

std::vector<std::pair<Eigen::Vector3d, OccupancyMap::Cell>> OccupancyMap::takeChanges() {
  auto& tree = impl_->tree;
  std::vector<std::pair<Eigen::Vector3d, Cell>> out;
  out.reserve(tree.numChangesDetected());
  for (auto it = tree.changedKeysBegin(); it != tree.changedKeysEnd(); ++it) {
    const octomap::point3d p = tree.keyToCoord(it->first);
    const octomap::OcTreeNode* n = tree.search(it->first);
    const Cell c = !n ? Cell::kUnknown : tree.isNodeOccupied(n) ? Cell::kOccupied : Cell::kFree;
    out.emplace_back(Eigen::Vector3d(p.x(), p.y(), p.z()), c);
  }
  tree.resetChangeDetection();
  return out;
}

double OccupancyMap::resolution() const { return impl_->tree.getResolution(); }
bool OccupancyMap::empty() const { return impl_->tree.size() == 0; }

bool OccupancyMap::representable(const Eigen::Vector3d& p) const {
  if (!p.allFinite()) return false;
  octomap::OcTreeKey key;
  return impl_->tree.coordToKeyChecked(p.x(), p.y(), p.z(), key);
}

Eigen::AlignedBox3d OccupancyMap::bounds() const {
  Eigen::AlignedBox3d b;
  if (empty()) return b;
  double x0, y0, z0, x1, y1, z1;
  impl_->tree.getMetricMin(x0, y0, z0);
  impl_->tree.getMetricMax(x1, y1, z1);
  b.extend(Eigen::Vector3d(x0, y0, z0));
  b.extend(Eigen::Vector3d(x1, y1, z1));
  return b;
}

namespace {

// The node at p; null where unknown or not representable (OctoMap's own search would print an error line there).
const octomap::OcTreeNode* nodeAt(const OccupancyMap& map, const octomap::OcTree& tree, const Eigen::Vector3d& p) {
  if (!map.representable(p)) return nullptr;
  return tree.search(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
}

}  // namespace

OccupancyMap::Cell OccupancyMap::cell(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* n = nodeAt(*this, impl_->tree, p);
  if (!n) return Cell::kUnknown;
  return impl_->tree.isNodeOccupied(n) ? Cell::kOccupied : Cell::kFree;
}

double OccupancyMap::occupancy(const Eigen::Vector3d& p) const {
  const octomap::OcTreeNode* n = nodeAt(*this, impl_->tree, p);
  return n ? n->getOccupancy() : std::numeric_limits<double>::quiet_NaN();
}

bool OccupancyMap::pointValid(const Eigen::Vector3d& p, double rho, bool unknown_blocked) const {
  const double res = resolution();
  const double reach = rho + res * std::sqrt(3.0) / 2.0;
  const int k = static_cast<int>(std::ceil(reach / res));
  const octomap::OcTreeKey key = impl_->tree.coordToKey(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  for (int dx = -k; dx <= k; ++dx) {
    for (int dy = -k; dy <= k; ++dy) {
      for (int dz = -k; dz <= k; ++dz) {
        const octomap::OcTreeKey q(static_cast<octomap::key_type>(key[0] + dx), static_cast<octomap::key_type>(key[1] + dy),
                                   static_cast<octomap::key_type>(key[2] + dz));
        const octomap::point3d c = impl_->tree.keyToCoord(q);
        const double d = (Eigen::Vector3d(c.x(), c.y(), c.z()) - p).norm();
        if (d > reach) continue;
        const octomap::OcTreeNode* n = impl_->tree.search(q);
        if (n ? impl_->tree.isNodeOccupied(n) : unknown_blocked) return false;
      }
    }
  }
  return true;
}

bool OccupancyMap::segmentValid(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double rho, bool unknown_blocked) const {
  const double len = (b - a).norm();
  const int steps = std::max(1, static_cast<int>(std::ceil(len / (0.5 * resolution()))));
  for (int i = 0; i <= steps; ++i) {
    if (!pointValid(a + (b - a) * (static_cast<double>(i) / steps), rho, unknown_blocked)) return false;
  }
  return true;
}

std::vector<Eigen::Vector3d> OccupancyMap::occupiedCentres() const {
  std::vector<Eigen::Vector3d> out;
  for (auto it = impl_->tree.begin_leafs(); it != impl_->tree.end_leafs(); ++it) {
    if (impl_->tree.isNodeOccupied(*it)) out.emplace_back(it.getX(), it.getY(), it.getZ());
  }
  return out;
}

double OccupancyMap::distanceToOccupied(const Eigen::Vector3d& p, double search) const {
  const double res = resolution();
  const int k = static_cast<int>(std::ceil(search / res));
  const octomap::OcTreeKey key = impl_->tree.coordToKey(octomap::point3d(static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())));
  double best = std::numeric_limits<double>::infinity();
  for (int dx = -k; dx <= k; ++dx) {
    for (int dy = -k; dy <= k; ++dy) {
      for (int dz = -k; dz <= k; ++dz) {
        const octomap::OcTreeKey q(static_cast<octomap::key_type>(key[0] + dx), static_cast<octomap::key_type>(key[1] + dy),
                                   static_cast<octomap::key_type>(key[2] + dz));
        const octomap::OcTreeNode* n = impl_->tree.search(q);
        if (!n || !impl_->tree.isNodeOccupied(n)) continue;
        const octomap::point3d c = impl_->tree.keyToCoord(q);
        best = std::min(best, (Eigen::Vector3d(c.x(), c.y(), c.z()) - p).norm());
      }
    }
  }
  return best;
}

}  // namespace autoland::plan
