#include <autoland/plan/min_snap.hpp>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <nlopt.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace autoland::plan {

namespace {

double falling(int i, int r) {  // i! / (i - r)!
  double f = 1.0;
  for (int k = 0; k < r; ++k) f *= (i - k);
  return f;
}

}  // namespace

Eigen::Matrix<double, kCoeffs, kCoeffs> snapCost(double T) {
  Eigen::Matrix<double, kCoeffs, kCoeffs> Q = Eigen::Matrix<double, kCoeffs, kCoeffs>::Zero();
  for (int i = 4; i < kCoeffs; ++i) {
    for (int j = 4; j < kCoeffs; ++j) {
      const int e = i + j - 7;
      Q(i, j) = falling(i, 4) * falling(j, 4) * std::pow(T, e) / e;
    }
  }
  return Q;
}

Eigen::Matrix<double, kCoeffs, kCoeffs> endpointMap(double T) {
  Eigen::Matrix<double, kCoeffs, kCoeffs> A = Eigen::Matrix<double, kCoeffs, kCoeffs>::Zero();
  for (int r = 0; r < 5; ++r) {
    for (int i = r; i < kCoeffs; ++i) {
      A(r, i) = i == r ? falling(i, r) : 0.0;  // tau = 0
      A(5 + r, i) = falling(i, r) * std::pow(T, i - r);
    }
  }
  return A;
}

double evalPoly(const Coeffs& c, double t, int r) {
  double acc = 0.0;
  for (int i = kCoeffs - 1; i >= r; --i) acc = acc * t + falling(i, r) * c[i];
  return acc;
}

std::vector<Coeffs> solveAxis(const std::vector<double>& pos, const std::vector<double>& times,
                              const Eigen::Vector4d& start, const Eigen::Vector4d& end, bool stop, double* cost) {
  const int N = static_cast<int>(times.size());
  if (N < 1 || static_cast<int>(pos.size()) != N + 1) throw std::invalid_argument("solveAxis: need N times and N+1 positions");
  for (double T : times) {
    if (!(T > 0 && std::isfinite(T))) throw std::invalid_argument("solveAxis: segment times must be positive");
  }
  // Solve in scaled time (mean T = 1) for conditioning; map back with c_i / s^i.
  double s = 0;
  for (double T : times) s += T;
  s /= N;
  const int nv = 5 * (N + 1);
  // Vertex derivatives, scaled: d^r/dtau^r = s^r d^r/dt^r.
  Eigen::VectorXd d = Eigen::VectorXd::Zero(nv);
  std::vector<bool> fixed(nv, false);
  for (int k = 0; k <= N; ++k) {
    d[5 * k] = pos[k];
    fixed[5 * k] = true;
    for (int r = 1; r < 5; ++r) {
      if (k == 0 || k == N || stop) {
        fixed[5 * k + r] = true;
        const double val = k == 0 ? start[r - 1] : (k == N ? end[r - 1] : 0.0);
        d[5 * k + r] = val * std::pow(s, r);
      }
    }
  }
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(nv, nv);
  std::vector<Eigen::Matrix<double, kCoeffs, kCoeffs>> Ainv(N);
  for (int k = 0; k < N; ++k) {
    const double Tk = times[k] / s;
    Ainv[k] = endpointMap(Tk).inverse();
    const Eigen::Matrix<double, kCoeffs, kCoeffs> H = Ainv[k].transpose() * snapCost(Tk) * Ainv[k];
    R.block(5 * k, 5 * k, 10, 10) += H;  // the segment's endpoints are vertices k and k+1, adjacent
  }
  std::vector<int> F, P;
  for (int i = 0; i < nv; ++i) (fixed[i] ? F : P).push_back(i);
  if (!P.empty()) {
    Eigen::MatrixXd Rpp(P.size(), P.size()), Rpf(P.size(), F.size());
    Eigen::VectorXd dF(F.size());
    for (std::size_t a = 0; a < P.size(); ++a) {
      for (std::size_t b = 0; b < P.size(); ++b) Rpp(a, b) = R(P[a], P[b]);
      for (std::size_t b = 0; b < F.size(); ++b) Rpf(a, b) = R(P[a], F[b]);
    }
    for (std::size_t b = 0; b < F.size(); ++b) dF[b] = d[F[b]];
    const Eigen::VectorXd dP = Rpp.ldlt().solve(-Rpf * dF);
    for (std::size_t a = 0; a < P.size(); ++a) d[P[a]] = dP[a];
  }
  std::vector<Coeffs> out(N);
  double J = 0;
  for (int k = 0; k < N; ++k) {
    const Coeffs ct = Ainv[k] * d.segment(5 * k, 10);
    J += ct.dot(snapCost(times[k] / s) * ct);
    for (int i = 0; i < kCoeffs; ++i) out[k][i] = ct[i] / std::pow(s, i);
  }
  if (cost) *cost = J / std::pow(s, 7);
  return out;
}

double Trajectory::duration() const {
  double t = 0;
  for (const auto& s : segments) t += s.T;
  return t;
}

TrajectoryState Trajectory::state(double t) const {
  TrajectoryState st;
  st.t = t;
  if (segments.empty()) return st;
  t = std::clamp(t, 0.0, duration());
  std::size_t k = 0;
  while (k + 1 < segments.size() && t > segments[k].T) {
    t -= segments[k].T;
    ++k;
  }
  t = std::min(t, segments[k].T);
  for (int a = 0; a < 3; ++a) {
    const Coeffs& c = segments[k].c[a];
    st.p[a] = evalPoly(c, t, 0);
    st.v[a] = evalPoly(c, t, 1);
    st.a[a] = evalPoly(c, t, 2);
    st.j[a] = evalPoly(c, t, 3);
    st.s[a] = evalPoly(c, t, 4);
  }
  return st;
}

double Trajectory::peak(int r) const {
  double best = 0;
  for (const Segment& seg : segments) {
    // g(t) = sum_axes p^(r) p^(r+1): polynomial coefficients by convolution.
    Eigen::VectorXd g = Eigen::VectorXd::Zero(2 * kCoeffs);
    for (int a = 0; a < 3; ++a) {
      for (int i = r; i < kCoeffs; ++i) {
        for (int j = r + 1; j < kCoeffs; ++j) g[(i - r) + (j - r - 1)] += falling(i, r) * seg.c[a][i] * falling(j, r + 1) * seg.c[a][j];
      }
    }
    auto norm_at = [&](double t) {
      double n2 = 0;
      for (int a = 0; a < 3; ++a) n2 += std::pow(evalPoly(seg.c[a], t, r), 2);
      return std::sqrt(n2);
    };
    best = std::max({best, norm_at(0.0), norm_at(seg.T)});
    int deg = static_cast<int>(g.size()) - 1;
    double scale = g.cwiseAbs().maxCoeff();
    while (deg > 0 && std::fabs(g[deg]) <= 1e-14 * scale) --deg;
    if (deg < 1 || scale == 0) continue;
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(deg, deg);
    for (int i = 0; i < deg; ++i) C(0, i) = -g[deg - 1 - i] / g[deg];
    for (int i = 1; i < deg; ++i) C(i, i - 1) = 1.0;
    const Eigen::VectorXcd roots = Eigen::EigenSolver<Eigen::MatrixXd>(C, false).eigenvalues();
    for (int i = 0; i < roots.size(); ++i) {
      if (std::fabs(roots[i].imag()) > 1e-7 * std::max(1.0, std::abs(roots[i]))) continue;
      const double t = roots[i].real();
      if (t > 0 && t < seg.T) best = std::max(best, norm_at(t));
    }
  }
  return best;
}

void Trajectory::stretch(double s) {
  for (Segment& seg : segments) {
    seg.T *= s;
    for (auto& c : seg.c) {
      for (int i = 0; i < kCoeffs; ++i) c[i] /= std::pow(s, i);
    }
  }
  snap_cost /= std::pow(s, 7);
}

Trajectory solveMinSnap(const std::vector<Eigen::Vector3d>& wps, const std::vector<double>& times, const MinSnapOptions& o) {
  if (wps.size() < 2 || times.size() != wps.size() - 1) throw std::invalid_argument("solveMinSnap: need N+1 waypoints and N times");
  Trajectory tr;
  tr.segments.resize(times.size());
  for (std::size_t k = 0; k < times.size(); ++k) tr.segments[k].T = times[k];
  for (int a = 0; a < 3; ++a) {
    std::vector<double> pos;
    for (const auto& w : wps) pos.push_back(w[a]);
    double J = 0;
    const auto c = solveAxis(pos, times, Eigen::Vector4d(o.start_velocity[a], o.start_acceleration[a], 0, 0),
                             Eigen::Vector4d::Zero(), o.stop_at_waypoints, &J);
    for (std::size_t k = 0; k < times.size(); ++k) tr.segments[k].c[a] = c[k];
    tr.snap_cost += J;
  }
  return tr;
}

std::vector<double> initialTimes(const std::vector<Eigen::Vector3d>& wps, double v, double a) {
  if (!(v > 0 && a > 0)) throw std::invalid_argument("initialTimes: limits must be positive");
  std::vector<double> T;
  for (std::size_t k = 1; k < wps.size(); ++k) {
    const double L = (wps[k] - wps[k - 1]).norm();
    const double t = L <= v * v / a ? 2.0 * std::sqrt(L / a) : L / v + v / a;
    T.push_back(std::max(0.1, t));
  }
  return T;
}

std::vector<double> optimizeTimes(const std::vector<Eigen::Vector3d>& wps, std::vector<double> times, const TimeOptions& to,
                                  const MinSnapOptions& o) {
  const std::size_t n = times.size();
  struct Ctx {
    const std::vector<Eigen::Vector3d>* wps;
    const TimeOptions* to;
    const MinSnapOptions* o;
  } ctx{&wps, &to, &o};
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(n));
  opt.set_lower_bounds(std::vector<double>(n, to.min_segment_time));
  opt.set_ftol_rel(to.ftol_rel);
  opt.set_maxeval(to.max_evaluations);
  std::vector<double> step(n);
  for (std::size_t k = 0; k < n; ++k) step[k] = 0.1 * times[k];
  opt.set_initial_step(step);
  opt.set_min_objective(
      [](const std::vector<double>& T, std::vector<double>&, void* data) {
        const Ctx& c = *static_cast<Ctx*>(data);
        const Trajectory tr = solveMinSnap(*c.wps, T, *c.o);
        double total = 0;
        for (double t : T) total += t;
        return tr.snap_cost + c.to->k_T * total;
      },
      &ctx);
  double f = 0;
  try {
    opt.optimize(times, f);
  } catch (const std::exception&) {
    // NLopt signals some stops (round-off limited) by exceptions; the times reached are still usable.
  }
  return times;
}

double scaleToLimits(Trajectory& tr, double v_max, double a_max) {
  if (!(v_max > 0 && a_max > 0)) throw std::invalid_argument("scaleToLimits: limits must be positive");
  double total = 1.0;
  for (int it = 0; it < 20; ++it) {
    const double rv = tr.peak(1) / v_max, ra = tr.peak(2) / a_max;
    if (rv <= 1.0 + 1e-3 && ra <= 1.0 + 1e-3) break;
    const double s = std::max({1.0, rv, std::sqrt(ra)}) * (1.0 + 1e-4);
    tr.stretch(s);
    total *= s;
  }
  return total;
}

}  // namespace autoland::plan
