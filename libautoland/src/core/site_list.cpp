#include <autoland/core/site_list.hpp>

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <nanoflann.hpp>
#pragma GCC diagnostic pop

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
    const std::vector<Site>* sites = nullptr;
    std::size_t kdtree_get_point_count() const { return sites->size(); }
    double kdtree_get_pt(std::size_t i, std::size_t dim) const { return (*sites)[i].p_W[dim]; }
    template <class Box>
    bool kdtree_get_bbox(Box&) const {
      return false;
    }
  };
  using Tree = nanoflann::KDTreeSingleIndexDynamicAdaptor<nanoflann::L2_Simple_Adaptor<double, Cloud>,
                                                          Cloud, 3, std::size_t>;

  explicit Impl(const SiteListParams& p) : params(p) {
    params.validate();
    cloud.sites = &sites;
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
  Cloud cloud;
  std::unique_ptr<Tree> tree;
  std::vector<std::size_t> parent;
  std::vector<unsigned char> rank;
  std::size_t dropped = 0;
  std::vector<std::pair<std::size_t, double>> matches;  // scratch for radius searches
};

SiteList::SiteList(const SiteListParams& params) : impl_(std::make_unique<Impl>(params)) {}
SiteList::~SiteList() = default;
SiteList::SiteList(SiteList&&) noexcept = default;
SiteList& SiteList::operator=(SiteList&&) noexcept = default;

std::size_t SiteList::add(const std::vector<Candidate>& candidates, int frame_index) {
  Impl& s = *impl_;
  const double dedup2 = s.params.dedup_radius_m * s.params.dedup_radius_m;
  const double link2 = s.params.cluster_distance_m * s.params.cluster_distance_m;
  // nanoflann's radius test is strict; widen by a hair so that a link at exactly the threshold holds.
  const double search2 = std::max(dedup2, link2) * (1.0 + 1e-9) + 1e-12;
  std::size_t added = 0;
  for (const Candidate& c : candidates) {
    if (!c.p_W.allFinite()) continue;
    s.matches.clear();
    if (!s.sites.empty()) {
      nanoflann::RadiusResultSet<double, std::size_t> result(search2, s.matches);
      s.tree->findNeighbors(result, c.p_W.data(), nanoflann::SearchParams());
    }
    bool repeat = false;
    for (const auto& m : s.matches) {
      if (m.second < dedup2) {
        repeat = true;
        break;
      }
    }
    if (repeat) continue;
    if (s.sites.size() >= s.params.max_sites) {
      ++s.dropped;
      continue;
    }
    const std::size_t i = s.sites.size();
    s.sites.push_back(Site{c.p_W, c.score, frame_index, c.u, c.v});
    s.parent.push_back(i);
    s.rank.push_back(0);
    s.tree->addPoints(i, i);
    for (const auto& m : s.matches) {
      const Site& other = s.sites[m.first];
      if (m.second <= link2 * (1.0 + 1e-9) + 1e-12 &&
          std::fabs(other.p_W.z() - c.p_W.z()) <= s.params.cluster_dz_m + 1e-9) {
        s.unite(i, m.first);
      }
    }
    ++added;
  }
  return added;
}

const std::vector<Site>& SiteList::sites() const { return impl_->sites; }
std::size_t SiteList::size() const { return impl_->sites.size(); }
std::size_t SiteList::droppedCount() const { return impl_->dropped; }
const SiteListParams& SiteList::params() const { return impl_->params; }

std::vector<Cluster> SiteList::clusters() const {
  const Impl& s = *impl_;
  std::vector<std::size_t> cluster_of_root(s.sites.size(), static_cast<std::size_t>(-1));
  std::vector<Cluster> out;
  for (std::size_t i = 0; i < s.sites.size(); ++i) {
    const std::size_t root = s.findConst(i);
    if (cluster_of_root[root] == static_cast<std::size_t>(-1)) {
      cluster_of_root[root] = out.size();
      out.emplace_back();
    }
    Cluster& c = out[cluster_of_root[root]];
    c.members.push_back(i);
    c.p_W += s.sites[i].p_W;
    c.score += s.sites[i].score;
  }
  for (Cluster& c : out) {
    const double n = static_cast<double>(c.members.size());
    c.p_W /= n;
    c.score /= n;
  }
  std::sort(out.begin(), out.end(), [](const Cluster& a, const Cluster& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.members.size() != b.members.size()) return a.members.size() > b.members.size();
    return a.members.front() < b.members.front();
  });
  return out;
}

void SiteList::reset() {
  Impl& s = *impl_;
  s.sites.clear();
  s.parent.clear();
  s.rank.clear();
  s.dropped = 0;
  s.makeTree();
}

}  // namespace autoland
