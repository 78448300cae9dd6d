#include <autoland/datasets/renderer.hpp>
#include "embree_packets.hpp"
#include "procedural_texture.hpp"
#include "sun_shadow_map.hpp"
#include "texture_sampler.hpp"

#include <embree3/rtcore.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#if defined(__x86_64__)
#include <immintrin.h>
#endif

namespace autoland::datasets {

namespace {

std::uint32_t hash3(std::int32_t x, std::int32_t y, std::int32_t z, std::uint32_t seed) {
  std::uint32_t h = seed ^ 0x9E3779B9u;
  for (std::uint32_t v : {static_cast<std::uint32_t>(x), static_cast<std::uint32_t>(y), static_cast<std::uint32_t>(z)}) {
    h ^= v + 0x7F4A7C15u + (h << 6) + (h >> 2);
    h *= 0x85EBCA6Bu;
    h ^= h >> 13;
  }
  return h;
}

// Value noise in [0, 1] at scale `cell` metres: trilinear over a 64^3 lattice of hashed values
// (periodic every 64 cells), smoothstep weights. The lattice is a table so a pixel costs 8 look-ups.
class NoiseLattice {
 public:
  static constexpr int kN = 64;
  NoiseLattice() {
    for (int z = 0; z < kN; ++z) {
      for (int y = 0; y < kN; ++y) {
        for (int x = 0; x < kN; ++x) values_[(z * kN + y) * kN + x] = static_cast<float>(hash3(x, y, z, 1234u) & 0xFFFF) / 65535.0f;
      }
    }
  }
  float operator()(const Eigen::Vector3f& p, float cell, int offset) const {
    const Eigen::Vector3f q = p / cell;
    const float fx = std::floor(q.x()), fy = std::floor(q.y()), fz = std::floor(q.z());
    const int ix = static_cast<int>(fx) + offset, iy = static_cast<int>(fy) + 3 * offset, iz = static_cast<int>(fz);
    auto s = [](float t) { return t * t * (3.0f - 2.0f * t); };
    const float tx = s(q.x() - fx), ty = s(q.y() - fy), tz = s(q.z() - fz);
    auto at = [&](int x, int y, int z) { return values_[((z & (kN - 1)) * kN + (y & (kN - 1))) * kN + (x & (kN - 1))]; };
    const float c00 = at(ix, iy, iz) + tx * (at(ix + 1, iy, iz) - at(ix, iy, iz));
    const float c10 = at(ix, iy + 1, iz) + tx * (at(ix + 1, iy + 1, iz) - at(ix, iy + 1, iz));
    const float c01 = at(ix, iy, iz + 1) + tx * (at(ix + 1, iy, iz + 1) - at(ix, iy, iz + 1));
    const float c11 = at(ix, iy + 1, iz + 1) + tx * (at(ix + 1, iy + 1, iz + 1) - at(ix, iy + 1, iz + 1));
    const float c0 = c00 + ty * (c10 - c00), c1 = c01 + ty * (c11 - c01);
    return c0 + tz * (c1 - c0);
  }
  const float* values() const { return values_.data(); }

 private:
  std::vector<float> values_ = std::vector<float>(kN * kN * kN);
};

const NoiseLattice& lattice() {
  static const NoiseLattice n;
  return n;
}

// A material's texture: value-noise octaves from coarse_cell down to fine_cell (each half the one
// before), their amplitude running geometrically from coarse_amp to fine_amp.
struct MaterialLook {
  Eigen::Vector3f albedo;  // linear RGB
  float fine_cell, fine_amp, coarse_cell, coarse_amp;
  int octaves = 1;         // derived once (lookTable): a log and a pow a pixel cost a third of the shading
  float amp_step = 1.0f;
  // Each octave's cell and amplitude as textureAt's loop steps to them (halving, times amp_step), for the
  // vector path, which evaluates up to kLanes octaves at once.
  static constexpr int kLanes = 8;
  float cells[kLanes] = {}, amps[kLanes] = {};
};

MaterialLook look(Material m) {
  switch (m) {
    case Material::kSoil: return {{0.28f, 0.20f, 0.13f}, 0.03f, 0.40f, 3.0f, 0.15f};  // grains and pebbles
    case Material::kGrass: return {{0.13f, 0.28f, 0.07f}, 0.03f, 0.40f, 2.0f, 0.20f};
    case Material::kAsphalt: return {{0.085f, 0.085f, 0.095f}, 0.03f, 0.01f, 3.0f, 0.03f};  // weak: its grain is below a pixel
    case Material::kConcrete: return {{0.46f, 0.44f, 0.41f}, 0.03f, 0.15f, 0.7f, 0.20f};
    case Material::kRock: return {{0.38f, 0.35f, 0.31f}, 0.03f, 0.35f, 0.8f, 0.15f};
    case Material::kFoliage: return {{0.06f, 0.19f, 0.05f}, 0.05f, 0.40f, 1.0f, 0.20f};
    case Material::kBark: return {{0.20f, 0.14f, 0.09f}, 0.03f, 0.30f, 0.5f, 0.10f};
    case Material::kMetal: return {{0.55f, 0.56f, 0.58f}, 0.10f, 0.02f, 2.0f, 0.05f};
    case Material::kPaint: return {{0.50f, 0.10f, 0.08f}, 0.10f, 0.02f, 2.0f, 0.04f};
    case Material::kRoof: return {{0.46f, 0.44f, 0.41f}, 0.03f, 0.008f, 3.0f, 0.03f};  // a smooth membrane
    case Material::kRubble: return {{0.44f, 0.41f, 0.37f}, 0.03f, 0.40f, 1.0f, 0.30f};  // broken concrete, brick
  }
  return {{0.3f, 0.3f, 0.3f}, 1.0f, 0.0f, 1.0f, 0.0f};
}

// The texture factor around 1 at x, band-limited to a pixel footprint of footprint_m: an octave fades out
// as its cell shrinks from one footprint to half of one (a cell's noise has its energy at about two
// cells' wavelength, the image's Nyquist limit at two pixels; finer octaves would alias).
// Every material's look with its octave count and amplitude step, computed once.
const MaterialLook& lookOf(Material m) {
  static const std::vector<MaterialLook> table = [] {
    std::vector<MaterialLook> t;
    for (int i = 0; i <= static_cast<int>(Material::kRubble); ++i) {
      MaterialLook lk = look(static_cast<Material>(i));
      lk.octaves = std::max(1, static_cast<int>(std::floor(std::log(lk.coarse_cell / lk.fine_cell) / std::log(2.0f))) + 1);
      lk.amp_step = lk.octaves > 1 ? std::pow(lk.fine_amp / lk.coarse_amp, 1.0f / (lk.octaves - 1)) : 1.0f;
      float cell = lk.coarse_cell, amp = lk.coarse_amp;
      for (int k = 0; k < MaterialLook::kLanes; ++k, cell /= 2.0f, amp *= lk.amp_step) {
        lk.cells[k] = k < lk.octaves ? cell : 1.0f;  // lanes past the octaves: any finite cell (their terms are masked)
        lk.amps[k] = k < lk.octaves ? amp : 0.0f;
      }
      t.push_back(lk);
    }
    return t;
  }();
  return table[static_cast<std::size_t>(m)];
}

// Octaves coarser than max_cell_m are left out (an image texture's texel holds them).
float textureAtScalar(const NoiseLattice& noise, const MaterialLook& lk, int offset, const Eigen::Vector3f& x, float footprint_m,
                      float max_cell_m) {
  float tex = 1.0f;
  float cell = lk.coarse_cell, amp = lk.coarse_amp;
  for (int k = 0; k < lk.octaves; ++k, cell /= 2.0f, amp *= lk.amp_step) {
    if (cell > max_cell_m) continue;
    const float w = std::min(1.0f, 2.0f * cell / footprint_m - 1.0f);
    if (w <= 0.0f) break;  // the finer octaves alias too
    tex += w * amp * (2.0f * noise(x, cell, offset + k) - 1.0f);
  }
  return tex;
}

#if defined(__x86_64__)
#define AUTOLAND_AVX2 __attribute__((target("avx2")))
AUTOLAND_AVX2 inline __m256 smoothAvx2(__m256 t) {
  return _mm256_mul_ps(_mm256_mul_ps(t, t), _mm256_sub_ps(_mm256_set1_ps(3.0f), _mm256_mul_ps(_mm256_set1_ps(2.0f), t)));
}
AUTOLAND_AVX2 inline __m256 lerpAvx2(__m256 a, __m256 b, __m256 t) { return _mm256_add_ps(a, _mm256_mul_ps(t, _mm256_sub_ps(b, a))); }
AUTOLAND_AVX2 inline __m256 gatherAvx2(const float* v, __m256i x, __m256i y, __m256i z) {
  return _mm256_i32gather_ps(v, _mm256_add_epi32(_mm256_add_epi32(z, y), x), 4);
}

// textureAtScalar's octaves side by side in AVX2's eight lanes, lane k octave k: the same operations per lane in
// the same order and no fused multiply-add (the function's target has none), then the terms summed in the loop's
// order, so that a pixel is bit-identical to the scalar one's.
AUTOLAND_AVX2 float textureAtAvx2(const NoiseLattice& noise, const MaterialLook& lk, int offset, const Eigen::Vector3f& x,
                                  float footprint_m, float max_cell_m) {
  const __m256 cell = _mm256_loadu_ps(lk.cells), amp = _mm256_loadu_ps(lk.amps);
  const __m256 one = _mm256_set1_ps(1.0f), two = _mm256_set1_ps(2.0f);
  // Octave k's cell is the first's over 2^k exactly, so a quotient by it is the first's quotient times 2^k, exactly
  // (a power of two commutes with rounding): one division each instead of eight.
  const __m256 pow2 = _mm256_setr_ps(1.0f, 2.0f, 4.0f, 8.0f, 16.0f, 32.0f, 64.0f, 128.0f);
  const __m256 halves = _mm256_setr_ps(1.0f, 0.5f, 0.25f, 0.125f, 0.0625f, 0.03125f, 0.015625f, 0.0078125f);
  const __m256 w = _mm256_min_ps(_mm256_sub_ps(_mm256_mul_ps(_mm256_set1_ps(2.0f * lk.cells[0] / footprint_m), halves), one), one);
  const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  const __m256 active = _mm256_and_ps(_mm256_cmp_ps(cell, _mm256_set1_ps(max_cell_m), _CMP_LE_OQ),
                                      _mm256_cmp_ps(w, _mm256_setzero_ps(), _CMP_GT_OQ));
  const int mask = _mm256_movemask_ps(active) & ((1 << lk.octaves) - 1);
  if (!mask) return 1.0f;
  const __m256i off = _mm256_add_epi32(_mm256_set1_epi32(offset), lane);
  const __m256 qx = _mm256_mul_ps(_mm256_set1_ps(x.x() / lk.cells[0]), pow2), qy = _mm256_mul_ps(_mm256_set1_ps(x.y() / lk.cells[0]), pow2),
               qz = _mm256_mul_ps(_mm256_set1_ps(x.z() / lk.cells[0]), pow2);
  const __m256 fx = _mm256_floor_ps(qx), fy = _mm256_floor_ps(qy), fz = _mm256_floor_ps(qz);
  const __m256i ix = _mm256_add_epi32(_mm256_cvttps_epi32(fx), off);
  const __m256i iy = _mm256_add_epi32(_mm256_cvttps_epi32(fy), _mm256_mullo_epi32(_mm256_set1_epi32(3), off));
  const __m256i iz = _mm256_cvttps_epi32(fz);
  const __m256 tx = smoothAvx2(_mm256_sub_ps(qx, fx)), ty = smoothAvx2(_mm256_sub_ps(qy, fy)), tz = smoothAvx2(_mm256_sub_ps(qz, fz));
  const __m256i m = _mm256_set1_epi32(NoiseLattice::kN - 1), inc = _mm256_set1_epi32(1);
  const __m256i x0 = _mm256_and_si256(ix, m), x1 = _mm256_and_si256(_mm256_add_epi32(ix, inc), m);
  const __m256i y0 = _mm256_slli_epi32(_mm256_and_si256(iy, m), 6), y1 = _mm256_slli_epi32(_mm256_and_si256(_mm256_add_epi32(iy, inc), m), 6);
  const __m256i z0 = _mm256_slli_epi32(_mm256_and_si256(iz, m), 12), z1 = _mm256_slli_epi32(_mm256_and_si256(_mm256_add_epi32(iz, inc), m), 12);
  static_assert(NoiseLattice::kN == 64, "the shifts are the lattice's side");
  const float* v = noise.values();
  const __m256 c00 = lerpAvx2(gatherAvx2(v, x0, y0, z0), gatherAvx2(v, x1, y0, z0), tx);
  const __m256 c10 = lerpAvx2(gatherAvx2(v, x0, y1, z0), gatherAvx2(v, x1, y1, z0), tx);
  const __m256 c01 = lerpAvx2(gatherAvx2(v, x0, y0, z1), gatherAvx2(v, x1, y0, z1), tx);
  const __m256 c11 = lerpAvx2(gatherAvx2(v, x0, y1, z1), gatherAvx2(v, x1, y1, z1), tx);
  const __m256 n = lerpAvx2(lerpAvx2(c00, c10, ty), lerpAvx2(c01, c11, ty), tz);
  alignas(32) float term[MaterialLook::kLanes];
  _mm256_store_ps(term, _mm256_mul_ps(_mm256_mul_ps(w, amp), _mm256_sub_ps(_mm256_mul_ps(two, n), one)));
  float tex = 1.0f;
  for (int k = 0; k < lk.octaves; ++k) {
    if (mask & (1 << k)) tex += term[k];
  }
  return tex;
}
#undef AUTOLAND_AVX2
#endif

bool hasAvx2() {
#if defined(__x86_64__)
  static const bool avx2 = __builtin_cpu_supports("avx2");
  return avx2;
#else
  return false;
#endif
}

float textureAt(const NoiseLattice& noise, const MaterialLook& lk, int offset, const Eigen::Vector3f& x, float footprint_m,
                float max_cell_m = std::numeric_limits<float>::infinity()) {
#if defined(__x86_64__)
  if (hasAvx2() && lk.octaves <= MaterialLook::kLanes) return textureAtAvx2(noise, lk, offset, x, footprint_m, max_cell_m);
#endif
  return textureAtScalar(noise, lk, offset, x, footprint_m, max_cell_m);
}

// Linear [0, 1] to an 8-bit sRGB value, through a table (the transfer curve costs a pow per channel).
class SrgbTable {
 public:
  static constexpr int kSize = 4096;
  SrgbTable() {
    for (int i = 0; i <= kSize; ++i) {
      const double c = static_cast<double>(i) / kSize;
      const double s = c <= 0.0031308 ? 12.92 * c : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055;
      table_[i] = static_cast<unsigned char>(std::lround(s * 255.0));
    }
  }
  unsigned char operator()(float linear) const {
    const float c = std::min(1.0f, std::max(0.0f, linear));
    return table_[static_cast<int>(c * kSize + 0.5f)];
  }

 private:
  unsigned char table_[kSize + 1];
};

const SrgbTable& srgb() {
  static const SrgbTable t;
  return t;
}

}  // namespace

float proceduralTexture(Material m, const Eigen::Vector3f& x, float footprint_m, float max_cell_m, TexturePath path) {
  const MaterialLook& lk = lookOf(m);
  const int offset = static_cast<int>(m) * 7;
  if (path == TexturePath::kScalar) return textureAtScalar(lattice(), lk, offset, x, footprint_m, max_cell_m);
  return textureAt(lattice(), lk, offset, x, footprint_m, max_cell_m);
}

bool vectorTextureAvailable() { return hasAvx2(); }

struct EmbreeRenderer::Impl {
  RTCDevice device = nullptr;
  RTCScene scene = nullptr;
  RTCScene terrain = nullptr;
  std::vector<std::uint8_t> semantic;
  std::vector<std::int32_t> instance;
  std::vector<Material> materials;  // by instance
  std::vector<Eigen::Vector3f> outward;  // per triangle, from its counter-clockwise winding
  TextureSampler textures;  // imported sites' image textures
  float texture_gain = 1.0f;  // a texture's colour is what a sunlit horizontal surface shows
  Eigen::Vector3f sun_W;
  bool shadows = true;
  std::unique_ptr<SunShadowMap> shadow_map;  // shadows looked up instead of traced (LightSettings::shadow_map_cell_m)
  float top_z = 0.0f;

  // Here, not in ~EmbreeRenderer, so that a constructor that throws after Embree's first allocation releases it too.
  ~Impl() {
    if (scene) rtcReleaseScene(scene);
    if (terrain) rtcReleaseScene(terrain);
    if (device) rtcReleaseDevice(device);
  }

  RTCScene build(const scenes::Scene& s, bool terrain_only) {
    RTCScene sc = rtcNewScene(device);
    rtcSetSceneBuildQuality(sc, RTC_BUILD_QUALITY_HIGH);
    std::vector<std::uint32_t> tri_ids;
    for (std::uint32_t t = 0; t < s.triangleCount(); ++t) {
      if (!terrain_only || s.semantic()[t] == static_cast<std::uint8_t>(SemanticClass::kTerrain)) tri_ids.push_back(t);
    }
    if (!tri_ids.empty()) {
      RTCGeometry g = rtcNewGeometry(device, RTC_GEOMETRY_TYPE_TRIANGLE);
      // Embree may read 16 bytes at the last vertex: one spare float3.
      auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                            3 * sizeof(float), s.vertices().size() + 1));
      for (std::size_t i = 0; i < s.vertices().size(); ++i) {
        v[3 * i] = s.vertices()[i].x();
        v[3 * i + 1] = s.vertices()[i].y();
        v[3 * i + 2] = s.vertices()[i].z();
      }
      v[3 * s.vertices().size()] = v[3 * s.vertices().size() + 1] = v[3 * s.vertices().size() + 2] = 0.0f;
      auto* idx = static_cast<std::uint32_t*>(
          rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3, 3 * sizeof(std::uint32_t), tri_ids.size()));
      for (std::size_t k = 0; k < tri_ids.size(); ++k) {
        for (int c = 0; c < 3; ++c) idx[3 * k + c] = s.triangles()[tri_ids[k]][c];
      }
      rtcCommitGeometry(g);
      rtcAttachGeometry(sc, g);
      rtcReleaseGeometry(g);
    }
    rtcCommitScene(sc);
    return sc;
  }
};

EmbreeRenderer::EmbreeRenderer(const scenes::Scene& scene, std::vector<Material> materials, const LightSettings& light,
                               const std::string& isa)
    : impl_(std::make_unique<Impl>()) {
  if (scene.triangleCount() == 0) throw std::invalid_argument("EmbreeRenderer: the scene has no triangles");
  // "auto" pins the widest ISA that this CPU and this Embree build both have, and records it.
  std::vector<std::string> candidates = {isa};
  if (isa == "auto") {
    candidates.clear();
    if (__builtin_cpu_supports("avx512f")) candidates.push_back("avx512");
    if (__builtin_cpu_supports("avx2")) candidates.push_back("avx2");
    candidates.push_back("sse4.2");
  }
  std::string config;
  for (const std::string& c : candidates) {
    config = "isa=" + c + ",verbose=0";
    impl_->device = rtcNewDevice(config.c_str());
    if (impl_->device) {
      isa_ = c;
      break;
    }
  }
  if (!impl_->device) throw std::runtime_error("EmbreeRenderer: cannot create an Embree device with '" + config + "'");
  impl_->semantic = scene.semantic();
  impl_->outward.reserve(scene.triangleCount());
  for (const auto& t : scene.triangles()) {
    const Eigen::Vector3f& a = scene.vertices()[t[0]];
    impl_->outward.push_back((scene.vertices()[t[1]] - a).cross(scene.vertices()[t[2]] - a));
  }
  impl_->instance = scene.instance();
  impl_->materials = std::move(materials);
  if (impl_->materials.empty()) {
    impl_->materials.assign(scene.objects().size() + 1, Material::kSoil);
    for (const auto& o : scene.objects()) impl_->materials[o.instance] = materialFor(o.class_id, o.kind);
  }
  const double az = light.sun_azimuth_deg * M_PI / 180.0, el = light.sun_elevation_deg * M_PI / 180.0;
  impl_->sun_W = Eigen::Vector3f(static_cast<float>(std::cos(el) * std::cos(az)),
                                 static_cast<float>(std::cos(el) * std::sin(az)), static_cast<float>(std::sin(el)));
  impl_->shadows = light.shadows;
  impl_->textures = TextureSampler(scene);
  impl_->texture_gain = 1.0f / (1.9f * std::max(0.0f, impl_->sun_W.z()) + 0.40f);
  impl_->top_z = scene.bounds().max().z();
  impl_->scene = impl_->build(scene, false);
  impl_->terrain = impl_->build(scene, true);
  impl_->shadow_map = sunShadowMapFor(light, impl_->scene, scene.bounds(), impl_->sun_W);
  if (rtcGetDeviceError(impl_->device) != RTC_ERROR_NONE) throw std::runtime_error("EmbreeRenderer: Embree failed to build the scene");
}

EmbreeRenderer::~EmbreeRenderer() = default;

std::string EmbreeRenderer::embreeVersion() const {
  return std::to_string(rtcGetDeviceProperty(impl_->device, RTC_DEVICE_PROPERTY_VERSION_MAJOR)) + "." +
         std::to_string(rtcGetDeviceProperty(impl_->device, RTC_DEVICE_PROPERTY_VERSION_MINOR)) + "." +
         std::to_string(rtcGetDeviceProperty(impl_->device, RTC_DEVICE_PROPERTY_VERSION_PATCH));
}

namespace {
struct RayPacket {
  alignas(32) int valid[8];
  RTCRayHit8 rh;
};

void setupPrimary(RayPacket& p, const PinholeCamera& cam, const Eigen::Matrix3f& R, const Eigen::Vector3f& o, int u0,
                  int v) {
  for (int k = 0; k < 8; ++k) {
    const int u = u0 + k;
    p.valid[k] = u < cam.width ? -1 : 0;
    const Eigen::Vector3f d = R * Eigen::Vector3f(static_cast<float>((u - cam.cx) / cam.fx),
                                                  static_cast<float>((v - cam.cy) / cam.fy), 1.0f);
    aimHitLane(p.rh, k, o, d);
  }
}

// Lane k of an occlusion packet, well formed and inert: every lane must be, active or not, because
// Embree's narrower packet kernels (SSE4.2 splits 8 into 4 + 4) check lanes beyond the active mask.
void inertLane(RTCRay8& r, int k) {
  r.org_x[k] = r.org_y[k] = r.org_z[k] = 0.0f;
  r.dir_x[k] = r.dir_y[k] = 0.0f;
  r.dir_z[k] = 1.0f;
  r.tnear[k] = 0.0f;
  r.tfar[k] = 0.0f;
  r.time[k] = 0.0f;
  r.mask[k] = 0xFFFFFFFFu;
  r.id[k] = static_cast<unsigned>(k);
  r.flags[k] = 0;
}

// Lane k of an occlusion packet, active: from origin along dir, up to tfar.
void aimLane(RTCRay8& r, int k, const Eigen::Vector3f& origin, const Eigen::Vector3f& dir, float tfar) {
  inertLane(r, k);
  r.org_x[k] = origin.x();
  r.org_y[k] = origin.y();
  r.org_z[k] = origin.z();
  r.dir_x[k] = dir.x();
  r.dir_y[k] = dir.y();
  r.dir_z[k] = dir.z();
  r.tfar[k] = tfar;
}

}  // namespace

void EmbreeRenderer::render(const PinholeCamera& cam, const Eigen::Isometry3d& T_W_C, FrameImages& out) const {
  const int w = cam.width, h = cam.height;
  out.create(w, h);
  const Eigen::Matrix3f R = T_W_C.linear().cast<float>();
  const Eigen::Matrix3f Rt = R.transpose();
  const Eigen::Vector3f o = T_W_C.translation().cast<float>();
  const Eigen::Vector3f sun = impl_->sun_W;
  const Impl& im = *impl_;
  const SrgbTable& to8 = srgb();
  const NoiseLattice& noise = lattice();
  for (int v = 0; v < h; ++v) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;  // neighbouring primary rays of one row
    for (int u0 = 0; u0 < w; u0 += 8) {
      RayPacket p;
      setupPrimary(p, cam, R, o, u0, v);
      rtcIntersect8(p.valid, im.scene, &ctx, &p.rh);
      // Shadow rays from the lit side of every hit.
      alignas(32) int svalid[8];
      RTCRay8 shadow;
      Eigen::Vector3f n_face[8];
      bool map_lit[8] = {};
      for (int k = 0; k < 8; ++k) {
        svalid[k] = 0;
        inertLane(shadow, k);
        if (!p.valid[k] || p.rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
        Eigen::Vector3f n(p.rh.hit.Ng_x[k], p.rh.hit.Ng_y[k], p.rh.hit.Ng_z[k]);
        const Eigen::Vector3f d(p.rh.ray.dir_x[k], p.rh.ray.dir_y[k], p.rh.ray.dir_z[k]);
        n.normalize();
        if (n.dot(d) > 0.0f) n = -n;
        n_face[k] = n;
        if (!im.shadows || n.dot(sun) <= 0.0f) continue;
        const float t = p.rh.ray.tfar[k];
        if (im.shadow_map) {  // looked up, not traced
          map_lit[k] = im.shadow_map->lit(o + t * d, n.dot(sun));
          continue;
        }
        const Eigen::Vector3f x = o + t * d + n * (1e-3f + 1e-4f * t);
        svalid[k] = -1;
        aimLane(shadow, k, x, sun, std::numeric_limits<float>::infinity());
      }
      bool any_shadow = false;
      for (int k = 0; k < 8; ++k) any_shadow |= svalid[k] != 0;
      if (any_shadow) rtcOccluded8(svalid, im.scene, &ctx, &shadow);
      for (int k = 0; k < 8; ++k) {
        const int u = u0 + k;
        if (u >= w) break;
        const Eigen::Vector3f d(p.rh.ray.dir_x[k], p.rh.ray.dir_y[k], p.rh.ray.dir_z[k]);
        if (p.rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) {
          out.depth_m.at<float>(v, u) = 0.0f;
          out.normals_C.at<cv::Vec3f>(v, u) = cv::Vec3f(0, 0, 0);
          out.semantic.at<unsigned char>(v, u) = static_cast<unsigned char>(SemanticClass::kSky);
          out.instance.at<int>(v, u) = 0;
          const float up = std::max(0.0f, d.normalized().z());
          const Eigen::Vector3f sky = Eigen::Vector3f(0.72f, 0.82f, 0.95f) * (1 - up) + Eigen::Vector3f(0.30f, 0.50f, 0.88f) * up;
          out.rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(to8(sky.x()), to8(sky.y()), to8(sky.z()));
          continue;
        }
        const unsigned prim = p.rh.hit.primID[k];
        const float t = p.rh.ray.tfar[k];
        out.depth_m.at<float>(v, u) = t;  // the ray's z_C component is 1: t is the planar depth
        const Eigen::Vector3f n = n_face[k];
        const Eigen::Vector3f n_C = Rt * n;
        out.normals_C.at<cv::Vec3f>(v, u) = cv::Vec3f(n_C.x(), n_C.y(), n_C.z());
        out.semantic.at<unsigned char>(v, u) = im.semantic[prim];
        const std::int32_t inst = im.instance[prim];
        out.instance.at<int>(v, u) = inst;
        // Shading: sun (with its shadow) and sky light on a textured albedo.
        const Material mat = inst >= 0 && static_cast<std::size_t>(inst) < im.materials.size() ? im.materials[inst] : Material::kSoil;
        const MaterialLook& lk = lookOf(mat);
        const Eigen::Vector3f x = o + t * d;
        const int offset = static_cast<int>(mat) * 7;
        // The pixel's footprint on the surface: the ray's length over f, stretched by the incidence.
        const float len = d.norm();
        const float incidence = std::max(0.25f, std::fabs(n.dot(d)) / len);
        const float footprint = t * len / static_cast<float>(cam.fx) / incidence;
        Eigen::Vector3f albedo;
        if (im.textures.textureOf(prim) >= 0) {
          albedo = im.texture_gain * im.textures.linearRgb(prim, p.rh.hit.u[k], p.rh.hit.v[k], footprint);
          if (im.textures.detail(prim)) albedo *= textureAt(noise, lk, offset, x, footprint, 0.5f * im.textures.texelM(prim));
        } else {
          albedo = lk.albedo * textureAt(noise, lk, offset, x, footprint);
        }
        if (im.textures.textureOf(prim) < 0 && (mat == Material::kPaint || mat == Material::kRock || mat == Material::kRubble)) {
          // Per-object colour: cars get a paint colour, rocks a tint.
          const std::uint32_t hh = hash3(inst, 0, 0, 99);
          const Eigen::Vector3f tint(0.6f + 0.8f * ((hh & 255) / 255.0f), 0.6f + 0.8f * (((hh >> 8) & 255) / 255.0f),
                                     0.6f + 0.8f * (((hh >> 16) & 255) / 255.0f));
          albedo = albedo.cwiseProduct(mat == Material::kPaint ? tint : Eigen::Vector3f::Constant(0.85f) + 0.15f * (tint - Eigen::Vector3f::Constant(1.0f)));
        }
        const float cos_sun = std::max(0.0f, n.dot(sun));
        const bool lit = cos_sun > 0.0f && (!im.shadows || map_lit[k] || (svalid[k] && shadow.tfar[k] >= 0.0f));
        const float irradiance = (lit ? 1.9f * cos_sun : 0.0f) + 0.40f * (0.6f + 0.4f * n.z());
        const Eigen::Vector3f c = albedo * irradiance;
        out.rgb.at<cv::Vec3b>(v, u) = cv::Vec3b(to8(c.x()), to8(c.y()), to8(c.z()));
      }
    }
  }
}

namespace {

// A ray straight down from above the scene: the hit's height and geometric normal.
bool castDown(RTCScene scene, float top_z, double x, double y, double* z, Eigen::Vector3d* n, unsigned* prim = nullptr) {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  RTCRayHit rh{};
  rh.ray.org_x = static_cast<float>(x);
  rh.ray.org_y = static_cast<float>(y);
  rh.ray.org_z = top_z + 10.0f;
  rh.ray.dir_z = -1.0f;
  rh.ray.tfar = std::numeric_limits<float>::infinity();
  rh.ray.mask = 0xFFFFFFFFu;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(scene, &ctx, &rh);
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return false;
  if (z) *z = static_cast<double>(rh.ray.org_z) - rh.ray.tfar;
  if (prim) *prim = rh.hit.primID;
  if (n) {
    *n = Eigen::Vector3d(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z).normalized();
    if (n->z() < 0) *n = -*n;
  }
  return true;
}

}  // namespace

double EmbreeRenderer::terrainHeight(double x, double y) const {
  double z = 0;
  return castDown(impl_->terrain, impl_->top_z, x, y, &z, nullptr) ? z : std::numeric_limits<double>::quiet_NaN();
}

bool EmbreeRenderer::surfaceBelow(double x, double y, double* z_m, Eigen::Vector3d* normal_W, std::uint8_t* class_id,
                                  std::int32_t* instance) const {
  unsigned prim = 0;
  if (!castDown(impl_->scene, impl_->top_z, x, y, z_m, normal_W, &prim)) return false;
  if (class_id) *class_id = impl_->semantic[prim];
  if (instance) *instance = impl_->instance[prim];
  return true;
}

cv::Mat EmbreeRenderer::visibleFrom(const PinholeCamera& cam, const Eigen::Isometry3d& T_W_C, const cv::Mat& depth,
                                    const Eigen::Vector3d& centre_W) const {
  CV_Assert(depth.type() == CV_32FC1 && depth.cols == cam.width && depth.rows == cam.height);
  cv::Mat vis(depth.size(), CV_8UC1, cv::Scalar(0));
  const Eigen::Matrix3f R = T_W_C.linear().cast<float>();
  const Eigen::Vector3f o = T_W_C.translation().cast<float>();
  const Eigen::Vector3f c = centre_W.cast<float>();
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  for (int v = 0; v < cam.height; ++v) {
    const float* z = depth.ptr<float>(v);
    for (int u0 = 0; u0 < cam.width; u0 += 8) {
      alignas(32) int valid[8];
      RTCRay8 r;
      for (int k = 0; k < 8; ++k) {
        const int u = u0 + k;
        inertLane(r, k);
        valid[k] = 0;
        if (u >= cam.width || !(z[u] > 0.0f)) continue;
        const Eigen::Vector3f x = o + R * Eigen::Vector3f(static_cast<float>((u - cam.cx) / cam.fx) * z[u],
                                                          static_cast<float>((v - cam.cy) / cam.fy) * z[u], z[u]);
        const Eigen::Vector3f to = c - x;
        const float len = to.norm();
        if (!(len > 0.0f)) continue;
        // From the camera's side of the surface point toward the right camera, stopping short of both ends.
        const Eigen::Vector3f dir = to / len;
        const float eps = 2e-3f + 2e-4f * z[u];
        const Eigen::Vector3f start = x + dir * eps;
        valid[k] = -1;
        aimLane(r, k, start, dir, std::max(0.0f, len - 2.0f * eps));
      }
      rtcOccluded8(valid, impl_->scene, &ctx, &r);
      for (int k = 0; k < 8 && u0 + k < cam.width; ++k) {
        if (valid[k] && r.tfar[k] >= 0.0f) vis.at<unsigned char>(v, u0 + k) = 255;
      }
    }
  }
  return vis;
}

bool EmbreeRenderer::clearOfGeometry(const Eigen::Vector3d& p, double radius) const {
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  // Inside a closed object the first surface straight up is seen from its back.
  RTCRayHit up{};
  up.ray.org_x = static_cast<float>(p.x());
  up.ray.org_y = static_cast<float>(p.y());
  up.ray.org_z = static_cast<float>(p.z());
  up.ray.dir_z = 1.0f;
  up.ray.tfar = std::numeric_limits<float>::infinity();
  up.ray.mask = 0xFFFFFFFFu;
  up.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(impl_->scene, &ctx, &up);
  if (up.hit.geomID != RTC_INVALID_GEOMETRY_ID && impl_->outward[up.hit.primID].z() > 0.0f) return false;
  for (int dx = -1; dx <= 1; ++dx) {
    for (int dy = -1; dy <= 1; ++dy) {
      for (int dz = -1; dz <= 1; ++dz) {
        if (!dx && !dy && !dz) continue;
        const Eigen::Vector3f d = Eigen::Vector3f(static_cast<float>(dx), static_cast<float>(dy), static_cast<float>(dz)).normalized();
        RTCRay r{};
        r.org_x = static_cast<float>(p.x());
        r.org_y = static_cast<float>(p.y());
        r.org_z = static_cast<float>(p.z());
        r.dir_x = d.x();
        r.dir_y = d.y();
        r.dir_z = d.z();
        r.tnear = 0.0f;
        r.tfar = static_cast<float>(radius);
        r.mask = 0xFFFFFFFFu;
        rtcOccluded1(impl_->scene, &ctx, &r);
        if (r.tfar < 0.0f) return false;
      }
    }
  }
  return true;
}

std::size_t EmbreeRenderer::castPrimaryPackets(const PinholeCamera& cam, const Eigen::Isometry3d& T_W_C, cv::Mat& depth) const {
  renderDepth(cam, T_W_C, depth);
  return static_cast<std::size_t>(cam.width) * cam.height;
}

void EmbreeRenderer::renderDepth(const PinholeCamera& cam, const Eigen::Isometry3d& T_W_C, cv::Mat& depth) const {
  depth.create(cam.height, cam.width, CV_32FC1);
  const Eigen::Matrix3f R = T_W_C.linear().cast<float>();
  const Eigen::Vector3f o = T_W_C.translation().cast<float>();
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  for (int v = 0; v < cam.height; ++v) {
    for (int u0 = 0; u0 < cam.width; u0 += 8) {
      RayPacket p;
      setupPrimary(p, cam, R, o, u0, v);
      rtcIntersect8(p.valid, impl_->scene, &ctx, &p.rh);
      for (int k = 0; k < 8 && u0 + k < cam.width; ++k) {
        depth.at<float>(v, u0 + k) = p.rh.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID ? 0.0f : p.rh.ray.tfar[k];
      }
    }
  }
}

std::size_t EmbreeRenderer::castPrimarySingle(const PinholeCamera& cam, const Eigen::Isometry3d& T_W_C, cv::Mat& depth) const {
  depth.create(cam.height, cam.width, CV_32FC1);
  const Eigen::Matrix3f R = T_W_C.linear().cast<float>();
  const Eigen::Vector3f o = T_W_C.translation().cast<float>();
  RTCIntersectContext ctx;
  rtcInitIntersectContext(&ctx);
  for (int v = 0; v < cam.height; ++v) {
    for (int u = 0; u < cam.width; ++u) {
      const Eigen::Vector3f d = R * Eigen::Vector3f(static_cast<float>((u - cam.cx) / cam.fx),
                                                    static_cast<float>((v - cam.cy) / cam.fy), 1.0f);
      RTCRayHit rh{};
      rh.ray.org_x = o.x();
      rh.ray.org_y = o.y();
      rh.ray.org_z = o.z();
      rh.ray.dir_x = d.x();
      rh.ray.dir_y = d.y();
      rh.ray.dir_z = d.z();
      rh.ray.tnear = 0.0f;
      rh.ray.tfar = std::numeric_limits<float>::infinity();
      rh.ray.mask = 0xFFFFFFFFu;
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(impl_->scene, &ctx, &rh);
      depth.at<float>(v, u) = rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? 0.0f : rh.ray.tfar;
    }
  }
  return static_cast<std::size_t>(cam.width) * cam.height;
}

}  // namespace autoland::datasets
