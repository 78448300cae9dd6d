#include <autoland/core/costmaps.hpp>

#include <Eigen/Geometry>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

namespace autoland {

void depthAccuracyRaw(const cv::Mat& clean_m, const cv::Mat& valid, cv::Mat& J_DE_raw) {
  J_DE_raw.create(clean_m.size(), CV_32FC1);
  for (int v = 0; v < clean_m.rows; ++v) {
    const float* d = clean_m.ptr<float>(v);
    const unsigned char* m = valid.ptr<unsigned char>(v);
    float* o = J_DE_raw.ptr<float>(v);
    for (int u = 0; u < clean_m.cols; ++u) {
      const float x = d[u], r = -(x * x);  // loads and arithmetic unconditional: the loop vectorises
      o[u] = m[u] ? r : 0.0f;
    }
  }
}

namespace {

// Runs body(begin, end) over [0, n) in bands on OpenCV's worker threads, or inline as one band when OpenCV
// is set to one thread (the benchmarks' and the UAV's single-core setting, which allocates nothing).
template <class Body>
void forBands(int n, const Body& body) {
  const int threads = cv::getNumThreads();
  if (threads <= 1 || n < 32) {
    body(0, n);
    return;
  }
  cv::parallel_for_(cv::Range(0, n), [&body](const cv::Range& r) { body(r.start, r.end); }, threads);
}

// Per-thread scratch that grows to the largest frame seen and is then reused: no allocation in steady state.
template <class T>
T* scratch(std::vector<T>& buffer, std::size_t n) {
  if (buffer.size() < n) buffer.resize(n);
  return buffer.data();
}

struct EdgeWorkspace {
  std::vector<int> mag;            // (rows + 2) x (cols + 2), zero border
  std::vector<unsigned char> map;  // (rows + 2) x (cols + 2): 0 weak, 1 no edge, 2 edge
  std::vector<int> stack;
};

struct DistanceWorkspace {
  std::vector<int> g;  // per column, the distance to the nearest hazard in that column (kFar: none)
};

struct RowWorkspace {  // one per thread: the row pass of the distance transform
  std::vector<int> site;
  std::vector<long long> value, num, den;
};

struct NormalWorkspace {  // one per thread: the band of the normals
  std::vector<float> xbar, points, hsum, means, normals_row;
};

void magnitudeRow(const short* __restrict gx, const short* __restrict gy, int n, int* __restrict m) {
  // cv::Canny's L2 magnitude in 32-bit integers (it wraps only when both components are -32768).
  for (int u = 0; u < n; ++u) {
    m[u] = static_cast<int>(static_cast<unsigned>(gx[u] * gx[u]) + static_cast<unsigned>(gy[u] * gy[u]));
  }
}

void sqrtCappedRow(float* __restrict x, int n, float cap) {
  for (int u = 0; u < n; ++u) {
    const float d = std::sqrt(x[u]);
    x[u] = d < cap ? d : cap;
  }
}

// cv::saturate_cast<short>(float): clamped, then rounded to nearest with ties to even. The rounding adds and
// subtracts 1.5 * 2^23, exact for |x| <= 2^22, branch-free so that the loops vectorise.
inline short roundToShort(float x) {
  constexpr float kMagic = 12582912.0f;
  x = x < -32768.0f ? -32768.0f : (x > 32767.0f ? 32767.0f : x);
  return static_cast<short>((x + kMagic) - kMagic);
}

}  // namespace

void depthGradient(const cv::Mat& clean_m, cv::Mat& dx, cv::Mat& dy) {
  constexpr float kScale = 1000.0f / 4.0f;  // Sobel's response to a step of h is 4h; read it in millimetres
  const int rows = clean_m.rows, cols = clean_m.cols;
  dx.create(rows, cols, CV_16SC1);
  dy.create(rows, cols, CV_16SC1);
  forBands(rows, [&clean_m, &dx, &dy, rows, cols](int v0, int v1) {
    const auto at = [](const float* a, const float* b, const float* c, int l, int u, int r, short* gx, short* gy) {
      const float sx = (a[r] - a[l]) + 2.0f * (b[r] - b[l]) + (c[r] - c[l]);
      const float sy = (c[l] + 2.0f * c[u] + c[r]) - (a[l] + 2.0f * a[u] + a[r]);
      gx[u] = roundToShort(sx * kScale);
      gy[u] = roundToShort(sy * kScale);
    };
    for (int v = v0; v < v1; ++v) {
      const float* a = clean_m.ptr<float>(v > 0 ? v - 1 : 0);
      const float* b = clean_m.ptr<float>(v);
      const float* c = clean_m.ptr<float>(v + 1 < rows ? v + 1 : rows - 1);
      short* gx = dx.ptr<short>(v);
      short* gy = dy.ptr<short>(v);
      at(a, b, c, 0, 0, cols > 1 ? 1 : 0, gx, gy);  // replicated border
      for (int u = 1; u < cols - 1; ++u) at(a, b, c, u - 1, u, u + 1, gx, gy);
      if (cols > 1) at(a, b, c, cols - 2, cols - 1, cols - 1, gx, gy);
    }
  });
}

void depthEdges(const cv::Mat& clean_m, double canny_low_m, double canny_high_m, cv::Mat& edges) {
  thread_local cv::Mat dx, dy;  // reused: no allocation once the first frame has been seen
  depthGradient(clean_m, dx, dy);
  cannyFromGradient(dx, dy, canny_low_m * 1000.0, canny_high_m * 1000.0, edges);
}

void divideGradientByNoise(cv::Mat& dx, cv::Mat& dy, const cv::Mat& sigma_m, double per_sigma) {
  const float k = static_cast<float>(per_sigma);
  for (int v = 0; v < dx.rows; ++v) {
    short* gx = dx.ptr<short>(v);
    short* gy = dy.ptr<short>(v);
    const float* s = sigma_m.ptr<float>(v);
    for (int u = 0; u < dx.cols; ++u) {
      const float factor = k * s[u];
      if (factor > 1.0f) {
        gx[u] = static_cast<short>(std::lround(gx[u] / factor));
        gy[u] = static_cast<short>(std::lround(gy[u] / factor));
      }
    }
  }
}

void cannyFromGradient(const cv::Mat& dx_m, const cv::Mat& dy_m, double low_threshold, double high_threshold,
                       cv::Mat& edges) {
  const int rows = dx_m.rows, cols = dx_m.cols, stride = cols + 2;
  thread_local EdgeWorkspace ws;
  int* mag = scratch(ws.mag, static_cast<std::size_t>(rows + 2) * stride);
  unsigned char* map = scratch(ws.map, static_cast<std::size_t>(rows + 2) * stride);
  std::fill(mag, mag + stride, 0);
  std::fill(mag + static_cast<std::size_t>(rows + 1) * stride, mag + static_cast<std::size_t>(rows + 2) * stride, 0);
  std::fill(map, map + stride, 1);
  std::fill(map + static_cast<std::size_t>(rows + 1) * stride, map + static_cast<std::size_t>(rows + 2) * stride, 1);
  forBands(rows, [&dx_m, &dy_m, mag, stride, cols](int v0, int v1) {
    for (int v = v0; v < v1; ++v) {
      const short* gx = dx_m.ptr<short>(v);
      const short* gy = dy_m.ptr<short>(v);
      int* m = mag + static_cast<std::size_t>(v + 1) * stride + 1;
      m[-1] = m[cols] = 0;
      magnitudeRow(gx, gy, cols, m);
    }
  });

  double lo_t = low_threshold, hi_t = high_threshold;
  if (lo_t > hi_t) std::swap(lo_t, hi_t);
  lo_t = std::min(32767.0, lo_t);
  hi_t = std::min(32767.0, hi_t);
  const int low = static_cast<int>(std::floor(lo_t > 0 ? lo_t * lo_t : lo_t));
  const int high = static_cast<int>(std::floor(hi_t > 0 ? hi_t * hi_t : hi_t));
  constexpr int kShift = 15;
  constexpr int tg22 = static_cast<int>(0.4142135623730950488016887242097 * (1 << kShift) + 0.5);

  // Non-maximum suppression along the gradient's direction (quantised to 0, 45, 90 and 135 degrees).
  forBands(rows, [&dx_m, &dy_m, mag, map, stride, cols, low, high](int v0, int v1) {
    for (int v = v0; v < v1; ++v) {
      const int* mp = mag + static_cast<std::size_t>(v) * stride + 1;
      const int* ma = mp + stride;
      const int* mn = ma + stride;
      const short* gx = dx_m.ptr<short>(v);
      const short* gy = dy_m.ptr<short>(v);
      unsigned char* out = map + static_cast<std::size_t>(v + 1) * stride + 1;
      out[-1] = out[cols] = 1;
      for (int u = 0; u < cols; ++u) {
        const int m = ma[u];
        unsigned char label = 1;
        if (m > low) {
          const int xs = gx[u], ys = gy[u];
          const int x = std::abs(xs), y = std::abs(ys) << kShift;
          const int tg22x = x * tg22;
          bool peak;
          if (y < tg22x) {
            peak = m > ma[u - 1] && m >= ma[u + 1];
          } else {
            // cv::Canny's sum, in the same wrapping 32-bit arithmetic.
            const int tg67x = static_cast<int>(static_cast<unsigned>(tg22x) + (static_cast<unsigned>(x) << (kShift + 1)));
            if (y > tg67x) {
              peak = m > mp[u] && m >= mn[u];
            } else {
              const int s = (xs ^ ys) < 0 ? -1 : 1;
              peak = m > mp[u - s] && m > mn[u + s];
            }
          }
          if (peak) label = m > high ? 2 : 0;
        }
        out[u] = label;
      }
    }
  });

  // Hysteresis: every weak pixel 8-connected to a strong one becomes an edge.
  int* stack = scratch(ws.stack, static_cast<std::size_t>(rows) * cols);
  std::size_t top = 0;
  for (int v = 1; v <= rows; ++v) {
    const unsigned char* row = map + static_cast<std::size_t>(v) * stride;
    for (int u = 1; u <= cols; ++u) {
      if (row[u] == 2) stack[top++] = v * stride + u;
    }
  }
  const int offsets[8] = {-stride - 1, -stride, -stride + 1, -1, 1, stride - 1, stride, stride + 1};
  while (top > 0) {
    const int p = stack[--top];
    for (int o : offsets) {
      if (map[p + o] == 0) {
        map[p + o] = 2;
        stack[top++] = p + o;
      }
    }
  }
  edges.create(rows, cols, CV_8UC1);
  for (int v = 0; v < rows; ++v) {
    const unsigned char* row = map + static_cast<std::size_t>(v + 1) * stride + 1;
    unsigned char* e = edges.ptr<unsigned char>(v);
    for (int u = 0; u < cols; ++u) e[u] = row[u] == 2 ? 255 : 0;
  }
}

void flatnessRaw(const cv::Mat& edges, const cv::Mat& valid, bool border_is_edge,
                 cv::Mat& J_FL_px) {
  // Felzenszwalb and Huttenlocher's exact Euclidean distance transform ("Distance Transforms of Sampled
  // Functions", 2012), the algorithm behind cv::distanceTransform's DIST_MASK_PRECISE: a 1D distance down
  // each column, vectorised across the row, then per row the lower envelope of the parabolas
  // (u - q)^2 + g(q)^2, in integers so that every squared distance is exact.
  const int rows = edges.rows, cols = edges.cols;
  const float diagonal = std::hypot(static_cast<float>(cols), static_cast<float>(rows));
  constexpr int kFar = 1 << 20;  // no hazard in this column
  thread_local DistanceWorkspace ws;
  int* g = scratch(ws.g, static_cast<std::size_t>(rows) * cols);
  forBands(cols, [&edges, &valid, g, rows, cols, border_is_edge](int u0, int u1) {
    const int start = border_is_edge ? 1 : kFar;
    for (int v = 0; v < rows; ++v) {
      const unsigned char* e = edges.ptr<unsigned char>(v);
      const unsigned char* m = valid.ptr<unsigned char>(v);
      int* row = g + static_cast<std::size_t>(v) * cols;
      if (v == 0) {
        for (int u = u0; u < u1; ++u) row[u] = (m[u] & ~e[u]) ? start : 0;
        continue;
      }
      const int* above = row - cols;
      for (int u = u0; u < u1; ++u) {
        const int up = above[u] + 1;
        row[u] = (m[u] & ~e[u]) ? (up < kFar ? up : kFar) : 0;
      }
    }
    if (border_is_edge) {  // the row below the image is a hazard too
      int* last = g + static_cast<std::size_t>(rows - 1) * cols;
      for (int u = u0; u < u1; ++u) last[u] = std::min(last[u], 1);
    }
    for (int v = rows - 2; v >= 0; --v) {
      const int* below = g + static_cast<std::size_t>(v + 1) * cols;
      int* row = g + static_cast<std::size_t>(v) * cols;
      for (int u = u0; u < u1; ++u) row[u] = std::min(row[u], below[u] + 1);
    }
  });

  J_FL_px.create(rows, cols, CV_32FC1);
  forBands(rows, [&J_FL_px, g, cols, border_is_edge, diagonal](int v0, int v1) {
    thread_local RowWorkspace rw;
    const std::size_t n = static_cast<std::size_t>(cols) + 3;
    int* site = scratch(rw.site, n);
    long long* value = scratch(rw.value, n);  // g(q)^2 + q^2 of each parabola of the envelope
    // The envelope's k-th parabola is lowest from num[k] / den[k] on (den > 0): rationals, compared by
    // cross-multiplication, so that no division and no rounding enters the envelope.
    long long* num = scratch(rw.num, n);
    long long* den = scratch(rw.den, n);
    for (int v = v0; v < v1; ++v) {
      const int* gr = g + static_cast<std::size_t>(v) * cols;
      int k = -1;
      const auto push = [&](int q, long long fq) {
        long long sn = 0, sd = 1;
        while (k >= 0) {
          sn = fq - value[k];
          sd = 2LL * (q - site[k]);
          if (k > 0 && sn * den[k] <= num[k] * sd) {
            --k;  // the new parabola is lower from before where the top one starts: the top one never wins
          } else {
            break;
          }
        }
        ++k;
        site[k] = q;
        value[k] = fq;
        num[k] = sn;
        den[k] = sd;
      };
      if (border_is_edge) push(-1, 1);
      for (int q = 0; q < cols; ++q) {
        const long long d = gr[q];
        if (d < kFar) push(q, d * d + static_cast<long long>(q) * q);
      }
      if (border_is_edge) push(cols, static_cast<long long>(cols) * cols);
      float* out = J_FL_px.ptr<float>(v);
      if (k < 0) {  // no hazard in reach of this row
        for (int u = 0; u < cols; ++u) out[u] = diagonal;
        continue;
      }
      int j = 0;
      for (int u = 0; u < cols; ++u) {  // squared distances first, exact in integers and in float (< 2^24)
        while (j < k && num[j + 1] < u * den[j + 1]) ++j;
        const long long du = u - site[j];
        out[u] = static_cast<float>(value[j] - static_cast<long long>(site[j]) * site[j] + du * du);
      }
      sqrtCappedRow(out, cols, diagonal);  // then the roots, vectorised
    }
  });
}

namespace {

// The rows of surfaceNormalsWorld, as functions of plain restrict pointers so that every loop vectorises.
struct Rotation {
  float r00, r01, r02, r10, r11, r12, r20, r21, r22;
};

void rotatedPointsRow(const float* __restrict d, const unsigned char* __restrict m, const float* __restrict xbar,
                      float yb, Rotation R, int n, float* __restrict px, float* __restrict py, float* __restrict pz,
                      float* __restrict pw) {
  for (int u = 0; u < n; ++u) {
    const bool ok = m[u] != 0;
    const float depth = d[u];
    const float z = ok ? depth : 0.0f, x = xbar[u] * z, y = yb * z;
    px[u] = R.r00 * x + R.r01 * y + R.r02 * z;
    py[u] = R.r10 * x + R.r11 * y + R.r12 * z;
    pz[u] = R.r20 * x + R.r21 * y + R.r22 * z;
    pw[u] = ok ? 1.0f : 0.0f;
  }
}

// out[u] = p[u] + ... + p[u + window - 1]: direct sums, so no error accumulates along the row.
void windowSumRow(const float* __restrict p, int n, int window, float* __restrict out) {
  for (int u = 0; u < n; ++u) out[u] = p[u];
  for (int k = 1; k < window; ++k) {
    const float* __restrict pk = p + k;
    for (int u = 0; u < n; ++u) out[u] += pk[u];
  }
}

void sumRows(const float* __restrict a, const float* __restrict b, int n, float* __restrict out) {
  for (int u = 0; u < n; ++u) out[u] = a[u] + b[u];
}

void addRow(const float* __restrict in, int n, float* __restrict out) {
  for (int u = 0; u < n; ++u) out[u] += in[u];
}

// Masked means: NaN where the window holds no valid point, so that every normal that uses such a mean comes
// out NaN and is rejected by one comparison.
void meansRow(const float* __restrict sw, int n, float* __restrict sx, float* __restrict sy, float* __restrict sz) {
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int u = 0; u < n; ++u) {
    const float w = sw[u], reciprocal = 1.0f / w;
    const float inv = w > 0.5f ? reciprocal : nan;
    sx[u] *= inv;
    sy[u] *= inv;
    sz[u] *= inv;
  }
}

// Normals of the interior pixels 1 .. n - 2 of a row from the planar means of the rows above, at and below:
// first planar (nx, ny, nz, and 1 or 0 for a usable normal) into scratch, which vectorises, then interleaved
// into the output with the pixel's validity.
void normalsRow(const float* __restrict up, const float* __restrict mid, const float* __restrict dn,
                const unsigned char* __restrict valid_row, int n, float* __restrict scratch4,
                float* __restrict normals, unsigned char* __restrict nv) {
  const float *ux = up, *uy = up + n, *uz = up + 2 * n, *dx = dn, *dy = dn + n, *dz = dn + 2 * n;
  const float *mx = mid, *my = mid + n, *mz = mid + 2 * n;
  float* __restrict ox = scratch4;
  float* __restrict oy = scratch4 + n;
  float* __restrict oz = scratch4 + 2 * n;
  float* __restrict ok = scratch4 + 3 * n;
  for (int u = 1; u < n - 1; ++u) {
    // Image x is to the right and image y down, so (down - up) x (right - left) faces the camera.
    const float ax = dx[u] - ux[u], ay = dy[u] - uy[u], az = dz[u] - uz[u];
    const float bx = mx[u + 1] - mx[u - 1], by = my[u + 1] - my[u - 1], bz = mz[u + 1] - mz[u - 1];
    const float nx = ay * bz - az * by, ny = az * bx - ax * bz, nz = ax * by - ay * bx;
    const float len2 = nx * nx + ny * ny + nz * nz;
    const bool good = len2 > 1e-30f;  // false for NaN as well
    const float inv = 1.0f / std::sqrt(len2);
    ox[u] = good ? nx * inv : 0.0f;
    oy[u] = good ? ny * inv : 0.0f;
    oz[u] = good ? nz * inv : 0.0f;
    ok[u] = good ? 1.0f : 0.0f;
  }
  for (int u = 1; u < n - 1; ++u) {
    const bool use = valid_row[u] != 0 && ok[u] != 0.0f;
    normals[3 * u] = use ? ox[u] : 0.0f;
    normals[3 * u + 1] = use ? oy[u] : 0.0f;
    normals[3 * u + 2] = use ? oz[u] : 0.0f;
    nv[u] = use ? 255 : 0;
  }
  normals[0] = normals[1] = normals[2] = 0.0f;
  normals[3 * (n - 1)] = normals[3 * (n - 1) + 1] = normals[3 * (n - 1) + 2] = 0.0f;
  nv[0] = nv[n - 1] = 0;
}

}  // namespace

void surfaceNormalsWorld(const cv::Mat& clean_m, const cv::Mat& valid, const PinholeCamera& camera,
                         const Eigen::Matrix3d& R_W_C, int window_px, cv::Mat& normals_W,
                         cv::Mat& normal_valid) {
  // One pass over row bands, planar and cache-resident: each point row is rotated into W and summed along
  // the row, the window's rows are summed into masked means, and three rows of means give a row of normals.
  const int rows = clean_m.rows, cols = clean_m.cols, half = window_px / 2;
  const int padded = cols + 2 * half;
  const Eigen::Matrix3f Rf = R_W_C.cast<float>();
  const Rotation R{Rf(0, 0), Rf(0, 1), Rf(0, 2), Rf(1, 0), Rf(1, 1), Rf(1, 2), Rf(2, 0), Rf(2, 1), Rf(2, 2)};
  normals_W.create(rows, cols, CV_32FC3);
  normal_valid.create(rows, cols, CV_8UC1);
  // cv::Mat::setTo allocates on every call: the first and last rows are cleared by hand.
  const auto clearRow = [&](int v) {
    std::fill(normals_W.ptr<float>(v), normals_W.ptr<float>(v) + 3 * static_cast<std::size_t>(cols), 0.0f);
    std::fill(normal_valid.ptr<unsigned char>(v), normal_valid.ptr<unsigned char>(v) + cols, 0);
  };
  if (rows < 3 || cols < 3) {
    for (int v = 0; v < rows; ++v) clearRow(v);
    return;
  }
  clearRow(0);
  clearRow(rows - 1);

  forBands(rows - 2, [&, rows, cols, half, padded, window_px, R](int b0, int b1) {
    const int v0 = b0 + 1, v1 = b1 + 1;  // output rows [v0, v1) of the interior rows [1, rows - 1)
    thread_local NormalWorkspace nw;
    const std::size_t plane = static_cast<std::size_t>(padded), n = static_cast<std::size_t>(cols);
    // points: 4 planes of one padded row; hsum: window rows x 4 planes (a ring); means: 3 rows x 4 planes.
    float* points = scratch(nw.points, 4 * plane);
    float* hsum = scratch(nw.hsum, static_cast<std::size_t>(window_px) * 4 * n);
    float* means = scratch(nw.means, 3 * 4 * n);
    float* xbar = scratch(nw.xbar, n);
    float* row_scratch = scratch(nw.normals_row, 4 * n);
    for (int u = 0; u < cols; ++u) xbar[u] = static_cast<float>((u - camera.cx) / camera.fx);
    std::fill(points, points + 4 * plane, 0.0f);
    const auto hrow = [&](int r) { return hsum + static_cast<std::size_t>((r + window_px) % window_px) * 4 * n; };
    const auto mrow = [&](int r) { return means + static_cast<std::size_t>((r + 3) % 3) * 4 * n; };
    const auto horizontal = [&](int r) {  // row r's points summed along the row into hrow(r); 0 outside
      float* h = hrow(r);
      if (r < 0 || r >= rows) {
        std::fill(h, h + 4 * n, 0.0f);
        return;
      }
      const float yb = static_cast<float>((r - camera.cy) / camera.fy);
      rotatedPointsRow(clean_m.ptr<float>(r), valid.ptr<unsigned char>(r), xbar, yb, R, cols, points + half,
                       points + plane + half, points + 2 * plane + half, points + 3 * plane + half);
      for (int c = 0; c < 4; ++c) windowSumRow(points + c * plane, cols, window_px, h + c * n);
    };
    const auto vertical = [&](int r) {  // the masked means of row r from the window's rows
      float* m = mrow(r);
      if (half == 0) {
        std::copy(hrow(r), hrow(r) + 4 * n, m);
      } else {
        sumRows(hrow(r - half), hrow(r - half + 1), 4 * cols, m);
        for (int k = -half + 2; k <= half; ++k) addRow(hrow(r + k), 4 * cols, m);
      }
      meansRow(m + 3 * n, cols, m, m + n, m + 2 * n);
    };
    for (int r = v0 - 1 - half; r < v0 - 1 + half; ++r) horizontal(r);
    for (int r = v0 - 1; r <= v0; ++r) {
      horizontal(r + half);
      vertical(r);
    }
    for (int v = v0; v < v1; ++v) {
      horizontal(v + 1 + half);
      vertical(v + 1);
      normalsRow(mrow(v - 1), mrow(v), mrow(v + 1), valid.ptr<unsigned char>(v), cols, row_scratch,
                 normals_W.ptr<float>(v), normal_valid.ptr<unsigned char>(v));
    }
  });
}

namespace {

// J_N as a function of cos(theta) = n_z: exp(-acos(c)^2 / (2 theta_th^2)). Since acos(c)^2 is close
// to 2 (1 - c) near c = 1, this is smooth in c and a linearly interpolated table is exact to ~1e-6.
class SteepnessTable {
 public:
  static constexpr int kSize = 4096;
  explicit SteepnessTable(double theta_th_rad) : theta_th_rad_(theta_th_rad) {
    for (int i = 0; i <= kSize; ++i) {
      const double c = -1.0 + 2.0 * i / kSize;
      const double theta = std::acos(c);
      table_[i] = static_cast<float>(std::exp(-theta * theta / (2.0 * theta_th_rad * theta_th_rad)));
    }
  }
  double thetaTh() const { return theta_th_rad_; }
  float operator()(float c) const {
    float x = (c + 1.0f) * (0.5f * kSize);
    x = x < 0.0f ? 0.0f : (x > kSize ? static_cast<float>(kSize) : x);
    int i = static_cast<int>(x);
    if (i >= kSize) i = kSize - 1;
    const float f = x - static_cast<float>(i);
    return table_[i] + f * (table_[i + 1] - table_[i]);
  }

 private:
  double theta_th_rad_;
  std::array<float, kSize + 1> table_{};
};

}  // namespace

void steepnessScore(const cv::Mat& normals_W, const cv::Mat& normal_valid, double theta_th_rad,
                    cv::Mat& J_N) {
  thread_local std::unique_ptr<SteepnessTable> table;
  if (!table || table->thetaTh() != theta_th_rad) table = std::make_unique<SteepnessTable>(theta_th_rad);
  J_N.create(normals_W.size(), CV_32FC1);
  for (int v = 0; v < normals_W.rows; ++v) {
    const cv::Vec3f* n = normals_W.ptr<cv::Vec3f>(v);
    const unsigned char* m = normal_valid.ptr<unsigned char>(v);
    float* o = J_N.ptr<float>(v);
    for (int u = 0; u < normals_W.cols; ++u) o[u] = m[u] ? (*table)(n[u][2]) : 0.0f;
  }
}

void energyRaw(const cv::Mat& clean_m, const cv::Mat& valid, const PinholeCamera& camera,
               cv::Mat& J_EC_raw) {
  const int rows = clean_m.rows, cols = clean_m.cols;
  thread_local std::vector<float> xx_buffer;
  float* xx = scratch(xx_buffer, static_cast<std::size_t>(cols));
  for (int u = 0; u < cols; ++u) {
    const double x = (u - camera.cx) / camera.fx;
    xx[u] = static_cast<float>(1.0 + x * x);
  }
  J_EC_raw.create(clean_m.size(), CV_32FC1);
  for (int v = 0; v < rows; ++v) {
    const double yb = (v - camera.cy) / camera.fy;
    const float yy = static_cast<float>(yb * yb);
    const float* d = clean_m.ptr<float>(v);
    const unsigned char* m = valid.ptr<unsigned char>(v);
    float* o = J_EC_raw.ptr<float>(v);
    for (int u = 0; u < cols; ++u) {
      const float e = d[u] * std::sqrt(xx[u] + yy);
      o[u] = m[u] ? e : 0.0f;
    }
  }
}

bool minMaxNormalize(const cv::Mat& raw, const cv::Mat& valid, bool lower_is_better, cv::Mat& out) {
  // OpenCV's masked minimum and maximum (vectorised, no allocation).
  double lo_d = 0.0, hi_d = 0.0;
  const int count = cv::countNonZero(valid);
  if (count > 0) cv::minMaxLoc(raw, &lo_d, &hi_d, nullptr, nullptr, valid);
  const float lo = static_cast<float>(lo_d), hi = static_cast<float>(hi_d);
  const int cols = raw.cols;
  out.create(raw.size(), CV_32FC1);
  if (count == 0) {
    for (int v = 0; v < raw.rows; ++v) std::fill(out.ptr<float>(v), out.ptr<float>(v) + cols, 0.0f);
    return false;
  }
  const float span = hi - lo;
  // x -> a * x + b, with the constant case sending every valid pixel to 1.
  float a = 0.0f, b = 1.0f;
  if (span > 0.0f) {
    a = (lower_is_better ? -1.0f : 1.0f) / span;
    b = lower_is_better ? hi / span : -lo / span;
  }
  for (int v = 0; v < raw.rows; ++v) {
    const float* r = raw.ptr<float>(v);
    const unsigned char* m = valid.ptr<unsigned char>(v);
    float* o = out.ptr<float>(v);
    for (int u = 0; u < cols; ++u) {
      const float x = a * r[u] + b;
      const float c = x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x);
      o[u] = m[u] ? c : 0.0f;
    }
  }
  return true;
}

}  // namespace autoland
