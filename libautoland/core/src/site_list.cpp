#include <autoland/core/site_list.hpp>

#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
#include <nanoflann.hpp>
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>
#include <utility>

namespace autoland {

const ParamTable<SiteListParams>& SiteListParams::table() {
  using P = SiteListParams;
  static const ParamTable<P> t = {
      {"dedup_radius_m", "m", 0, 100, "a candidate closer than this to a site is a repeat",
       [](P& p) -> ParamRef { return &p.dedup_radius_m; }},
      {"cluster_distance_m", "m", 0, 1000, "single-linkage Euclidean threshold",
       [](P& p) -> ParamRef { return &p.cluster_distance_m; }},
      {"cluster_dz_m", "m", 0, 1000, "single-linkage z-difference threshold", [](P& p) -> ParamRef { return &p.cluster_dz_m; }},
      {"max_sites", "", 1, 1e9, "hard bound on the list's memory (about 100 bytes a site)",
       [](P& p) -> ParamRef { return &p.max_sites; }},
  };
  return t;
}

void SiteListParams::validate() const { checkParams(*this, table(), "SiteListParams::validate"); }

struct SiteList::Impl {
  // nanoflann's dataset adaptor over the site vector.
  struct Cloud {
    const std::vector<Eigen::Vector3d>* anchors = nullptr;  // where each site was first seen
    std::size_t kdtree_get_point_count() const { return anchors->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*anchors)[i][dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                          Cloud, 3, std::size_t>;

  explicit Impl(const SiteListParams& p) : params(p) {
    params.validate();
    cloud.anchors = &anchors;
    makeTree();
  }
  void makeTree() {
    tree = std::make_unique<Tree>(3, cloud, nanoflann::KDTreeSingleIndexAdaptorParams(16),
                                  std::max<std::size_t>(params.max_sites, 2));
  }
  std::size_t find(std::size_t i) {
    while (parent[i] != i) {
      parent[i] = parent[parent[i]];  // path halving
      i = parent[i];
    }
    return i;
  }
  std::size_t findConst(std::size_t i) const {
    while (parent[i] != i) i = parent[i];
    return i;
  }
  void unite(std::size_t a, std::size_t b) {
    a = find(a);
    b = find(b);
    if (a == b) return;
    if (rank[a] < rank[b]) std::swap(a, b);
    parent[b] = a;
    if (rank[a] == rank[b]) ++rank[a];
  }

  SiteListParams params;
  std::vector<Site> sites;
  std::vector<Eigen::Vector3d> anchors;
  double max_sigma_height = 0.0;  // over the sites: bounds the radius a noisy candidate searches
  Cloud cloud;
  std::unique_ptr<Tree> tree;
  std::vector<std::size_t> parent;
  std::vector<unsigned char> rank;
  std::size_t dropped = 0;
  std::vector<std::pair<std::size_t, double>> matches;  // scratch for radius searches
  static constexpr std::size_t kNoSite = static_cast<std::size_t>(-1);
  // The site a candidate repeats (the nearest within dedup_radius_m, z discounted by the sigmas), kNoSite if none;
  // leaves every site within reach in matches.
  std::size_t repeatOf(const Candidate& c, double sigma, double reach);
  // A terrain map's verdict (c, with state `state`) replaces what site i held: the map has fused the looks already.
  void takeVerdict(std::size_t i, const Candidate& c, SiteState state);
  // Scratch of clustersInto.
  mutable std::vector<std::size_t> cluster_of_root, cluster_of_site, cluster_count, cluster_offset, cluster_fill,
      flat_members;
  mutable std::vector<Eigen::Vector3d> cluster_centroid;
  mutable std::vector<double> cluster_score;
  // The order's keys side by side (the sort compared through three arrays before: a third of a streamed frame's
  // time with 4,000 sites).
  struct OrderKey {
    double score;
    std::size_t count, first, cluster;
  };
  mutable std::vector<OrderKey> cluster_keys;
};

SiteList::SiteList(const SiteListParams& params) : impl_(std::make_unique<Impl>(params)) {}
SiteList::~SiteList() = default;
SiteList::SiteList(SiteList&&) noexcept = default;
SiteList& SiteList::operator=(SiteList&&) noexcept = default;

namespace {

// The two sites' separation with the z difference discounted by 2 sigma of their heights (0 sigmas: the plain
// distance); squared, and the discounted dz.
struct Separation {
  double d2;
  double dz;
};
Separation separation(const Eigen::Vector3d& a, double sigma_a, const Eigen::Vector3d& b, double sigma_b) {
  const Eigen::Vector3d d = a - b;
  double dz = std::fabs(d.z());
  if (sigma_a > 0.0 && sigma_b > 0.0) dz = std::max(0.0, dz - 2.0 * std::sqrt(sigma_a * sigma_a + sigma_b * sigma_b));
  return {d.x() * d.x() + d.y() * d.y() + dz * dz, dz};
}

// Inverse-variance weighted mean of a (weight wa) and b (wb).
double fuse(double a, double wa, double b, double wb) { return (wa * a + wb * b) / (wa + wb); }

void fuseInto(Site& site, const Candidate& c) {
  ++site.observations;
  if (!(site.sigma_height_m > 0.0) || !(c.sigma_height_m > 0.0)) return;  // unknown noise: the paper's (kept)
  const double wa = 1.0 / (site.sigma_height_m * site.sigma_height_m);
  const double wb = 1.0 / (c.sigma_height_m * c.sigma_height_m);
  for (int k = 0; k < 3; ++k) site.p_W[k] = fuse(site.p_W[k], wa, c.p_W[k], wb);
  site.score = fuse(site.score, wa, c.score, wb);
  site.sigma_height_m = 1.0 / std::sqrt(wa + wb);
  if (site.sigma_flatness_m > 0.0 && c.sigma_flatness_m > 0.0) {
    site.sigma_flatness_m = 1.0 / std::sqrt(1.0 / (site.sigma_flatness_m * site.sigma_flatness_m) +
                                            1.0 / (c.sigma_flatness_m * c.sigma_flatness_m));
  }
  site.resolved = site.resolved || c.resolved;
}

// A candidate's sigmas as a site keeps them: 0 (unknown) unless positive and finite.
double knownSigma(double sigma) { return sigma > 0.0 && std::isfinite(sigma) ? sigma : 0.0; }

}  // namespace

std::size_t SiteList::Impl::repeatOf(const Candidate& c, double sigma, double reach) {
  // Every site within reach once its z difference is discounted; nanoflann's radius test is strict, so it is widened
  // by a hair for a link at exactly the threshold.
  const double radius = sigma > 0.0 ? reach + 2.0 * std::sqrt(sigma * sigma + max_sigma_height * max_sigma_height) : reach;
  const double dedup2 = params.dedup_radius_m * params.dedup_radius_m;
  matches.clear();
  if (!sites.empty()) {
    nanoflann::RadiusResultSet<double, std::size_t> result(radius * radius * (1.0 + 1e-9) + 1e-12, matches);
    tree->findNeighbors(result, c.p_W.data(), nanoflann::SearchParams());
  }
  std::size_t repeat_of = kNoSite;
  double repeat_d2 = dedup2;
  for (const auto& m : matches) {
    const Separation sep = separation(c.p_W, sigma, anchors[m.first], sites[m.first].sigma_height_m);
    if (sep.d2 < repeat_d2 || (sep.d2 == repeat_d2 && sep.d2 < dedup2 && m.first < repeat_of)) {
      repeat_d2 = sep.d2;
      repeat_of = m.first;
    }
  }
  return repeat_of;
}

void SiteList::Impl::takeVerdict(std::size_t i, const Candidate& c, SiteState state) {
  Site& site = sites[i];
  ++site.observations;
  site.p_W = c.p_W;
  site.score = c.score;
  site.sigma_height_m = knownSigma(c.sigma_height_m);
  site.sigma_flatness_m = knownSigma(c.sigma_flatness_m);
  site.resolved = c.resolved;
  site.state = state;
  max_sigma_height = std::max(max_sigma_height, site.sigma_height_m);
}

std::size_t SiteList::add(const std::vector<Candidate>& candidates, int frame_index) {
  Impl& s = *impl_;
  const double link2 = s.params.cluster_distance_m * s.params.cluster_distance_m;
  const double reach = std::max(s.params.dedup_radius_m, s.params.cluster_distance_m);
  std::size_t added = 0;
  for (const Candidate& c : candidates) {
    if (!c.p_W.allFinite()) continue;
    const double sigma = knownSigma(c.sigma_height_m);
    const std::size_t repeat_of = s.repeatOf(c, sigma, reach);
    if (repeat_of != Impl::kNoSite) {
      if (c.state != SiteState::kFrame) {
        s.takeVerdict(repeat_of, c, c.state);
      } else {
        fuseInto(s.sites[repeat_of], c);
      }
      continue;
    }
    if (s.sites.size() >= s.params.max_sites) {
      ++s.dropped;
      continue;
    }
    const std::size_t i = s.sites.size();
    Site site{c.p_W, c.score, frame_index, c.u, c.v};
    site.sigma_height_m = sigma;
    site.sigma_flatness_m = knownSigma(c.sigma_flatness_m);
    site.resolved = c.resolved;
    site.state = c.state;
    s.sites.push_back(site);
    s.anchors.push_back(c.p_W);
    s.max_sigma_height = std::max(s.max_sigma_height, sigma);
    s.parent.push_back(i);
    s.rank.push_back(0);
    s.tree->addPoints(i, i);
    for (const auto& m : s.matches) {
      const Separation sep = separation(c.p_W, sigma, s.anchors[m.first], s.sites[m.first].sigma_height_m);
      if (sep.d2 <= link2 * (1.0 + 1e-9) + 1e-12 && sep.dz <= s.params.cluster_dz_m + 1e-9) s.unite(i, m.first);
    }
    ++added;
  }
  return added;
}

std::size_t SiteList::refuse(const std::vector<Candidate>& refused) {
  Impl& s = *impl_;
  std::size_t marked = 0;
  for (const Candidate& c : refused) {
    if (!c.p_W.allFinite()) continue;
    const std::size_t i = s.repeatOf(c, knownSigma(c.sigma_height_m), s.params.dedup_radius_m);
    if (i == Impl::kNoSite) continue;
    s.takeVerdict(i, c, SiteState::kResolvedUnsafe);
    ++marked;
  }
  return marked;
}

const std::vector<Site>& SiteList::sites() const { return impl_->sites; }
std::size_t SiteList::size() const { return impl_->sites.size(); }
std::size_t SiteList::droppedCount() const { return impl_->dropped; }
const SiteListParams& SiteList::params() const { return impl_->params; }

std::vector<Cluster> SiteList::clusters() const {
  std::vector<Cluster> out;
  out.resize(clustersInto(out));
  return out;
}

std::size_t SiteList::clustersInto(std::vector<Cluster>& out) const {
  const Impl& s = *impl_;
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  const std::size_t n_sites = s.sites.size();
  // Clusters by first appearance, their members as one flat array (CSR), then the order; members are
  // copied into the output's slots in that order, so that in steady state each slot keeps receiving the same
  // cluster and its vector never grows again.
  auto& id = s.cluster_of_root;
  id.assign(n_sites, kNone);
  auto& count = s.cluster_count;
  count.clear();
  auto& cluster_of_site = s.cluster_of_site;  // each site's root found once
  cluster_of_site.resize(n_sites);
  std::size_t listed = 0;  // the sites in a cluster: all but the resolved-unsafe ones
  for (std::size_t i = 0; i < n_sites; ++i) {
    if (s.sites[i].state == SiteState::kResolvedUnsafe) {
      cluster_of_site[i] = kNone;
      continue;
    }
    ++listed;
    const std::size_t root = s.findConst(i);
    if (id[root] == kNone) {
      id[root] = count.size();
      count.push_back(0);
    }
    cluster_of_site[i] = id[root];
    ++count[id[root]];
  }
  const std::size_t n = count.size();
  auto& offset = s.cluster_offset;
  offset.assign(n + 1, 0);
  for (std::size_t c = 0; c < n; ++c) offset[c + 1] = offset[c] + count[c];
  auto& flat = s.flat_members;
  flat.resize(listed);
  auto& fill = s.cluster_fill;
  fill.assign(offset.begin(), offset.end() - 1);
  auto& centroid = s.cluster_centroid;
  auto& score = s.cluster_score;
  centroid.assign(n, Eigen::Vector3d::Zero());
  score.assign(n, 0.0);
  for (std::size_t i = 0; i < n_sites; ++i) {
    const std::size_t c = cluster_of_site[i];
    if (c == kNone) continue;
    flat[fill[c]++] = i;
    centroid[c] += s.sites[i].p_W;
    score[c] += s.sites[i].score;
  }
  for (std::size_t c = 0; c < n; ++c) {
    centroid[c] /= static_cast<double>(count[c]);
    score[c] /= static_cast<double>(count[c]);
  }
  auto& keys = s.cluster_keys;
  keys.resize(n);
  for (std::size_t c = 0; c < n; ++c) keys[c] = {score[c], count[c], flat[offset[c]], c};
  std::sort(keys.begin(), keys.end(), [](const Impl::OrderKey& a, const Impl::OrderKey& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.count != b.count) return a.count > b.count;
    return a.first < b.first;
  });
  if (out.size() < n) out.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t c = keys[k].cluster;
    Cluster& dst = out[k];
    dst.p_W = centroid[c];
    dst.score = score[c];
    dst.members.assign(flat.begin() + static_cast<std::ptrdiff_t>(offset[c]),
                       flat.begin() + static_cast<std::ptrdiff_t>(offset[c + 1]));
    double variance = 0.0;
    dst.sigma_flatness_m = 0.0;
    dst.resolved = true;
    for (const std::size_t i : dst.members) {
      const Site& site = s.sites[i];
      variance += site.sigma_height_m * site.sigma_height_m;
      dst.sigma_flatness_m = std::max(dst.sigma_flatness_m, site.sigma_flatness_m);
      dst.resolved = dst.resolved && site.resolved;
    }
    dst.sigma_height_m = std::sqrt(variance) / static_cast<double>(dst.members.size());
  }
  return n;
}

void SiteList::reserve(std::size_t n) {
  Impl& s = *impl_;
  s.sites.reserve(n);
  s.anchors.reserve(n);
  s.parent.reserve(n);
  s.rank.reserve(n);
  for (auto* v : {&s.cluster_of_root, &s.cluster_of_site, &s.cluster_count, &s.cluster_offset, &s.cluster_fill, &s.flat_members}) {
    v->reserve(n + 1);
  }
  s.cluster_centroid.reserve(n);
  s.cluster_score.reserve(n);
  s.cluster_keys.reserve(n);
}

double SiteList::compact(double cell_m, std::size_t keep_at_most) {
  Impl& s = *impl_;
  if (!(cell_m > 0.0) || !std::isfinite(cell_m)) {
    throw std::invalid_argument("SiteList::compact: cell_m = " + std::to_string(cell_m) + " (must be positive)");
  }
  keep_at_most = std::max<std::size_t>(keep_at_most, 1);
  std::vector<std::size_t> keep;
  for (;;) {
    // The best site of each cell: sort indices by cell, then best score, then age.
    struct Key {
      long long x, y, z;
      std::size_t i;
    };
    std::vector<Key> keys;
    keys.reserve(s.sites.size());
    for (std::size_t i = 0; i < s.sites.size(); ++i) {
      const Eigen::Vector3d c = (s.sites[i].p_W / cell_m).array().floor();
      keys.push_back({static_cast<long long>(c.x()), static_cast<long long>(c.y()), static_cast<long long>(c.z()), i});
    }
    std::sort(keys.begin(), keys.end(), [&](const Key& a, const Key& b) {
      if (a.x != b.x) return a.x < b.x;
      if (a.y != b.y) return a.y < b.y;
      if (a.z != b.z) return a.z < b.z;
      const double sa = s.sites[a.i].score, sb = s.sites[b.i].score;
      return sa != sb ? sa > sb : a.i < b.i;
    });
    keep.clear();
    for (std::size_t k = 0; k < keys.size(); ++k) {
      if (k == 0 || keys[k].x != keys[k - 1].x || keys[k].y != keys[k - 1].y || keys[k].z != keys[k - 1].z) {
        keep.push_back(keys[k].i);
      }
    }
    if (keep.size() <= keep_at_most) break;
    cell_m *= 2.0;
  }
  std::sort(keep.begin(), keep.end());
  std::vector<Site> kept;
  kept.reserve(keep.size());
  for (std::size_t i : keep) kept.push_back(s.sites[i]);
  const std::size_t dropped = s.dropped;
  const std::size_t capacity = s.sites.capacity();
  reset();
  s.dropped = dropped;
  reserve(capacity);
  std::vector<Candidate> one(1);
  for (const Site& site : kept) {
    one[0].p_W = site.p_W;
    one[0].score = site.score;
    one[0].u = site.u;
    one[0].v = site.v;
    one[0].sigma_height_m = site.sigma_height_m;
    one[0].sigma_flatness_m = site.sigma_flatness_m;
    one[0].resolved = site.resolved;
    one[0].state = site.state;
    if (add(one, site.frame_index) == 1) s.sites.back().observations = site.observations;
  }
  return cell_m;
}

void SiteList::reset() {
  Impl& s = *impl_;
  s.sites.clear();
  s.anchors.clear();
  s.max_sigma_height = 0.0;
  s.parent.clear();
  s.rank.clear();
  s.dropped = 0;
  s.makeTree();
}

}  // namespace autoland
