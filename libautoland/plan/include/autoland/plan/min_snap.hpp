// Minimum-snap polynomial trajectories (docs/planning.md sections 1-2): degree-9 segments, the closed-form
// unconstrained solve (Richter et al.), segment times by NLopt, and feasibility by time scaling.
// Plain functions and value types; thread-safe.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>

namespace autoland::plan {

constexpr int kCoeffs = 10;  // degree 9
using Coeffs = Eigen::Matrix<double, kCoeffs, 1>;

// Q of int_0^T (p'''')^2 dt = c' Q c.
Eigen::Matrix<double, kCoeffs, kCoeffs> snapCost(double T);
// A with A c = [p(0), p'(0)..p''''(0), p(T), p'(T)..p''''(T)].
Eigen::Matrix<double, kCoeffs, kCoeffs> endpointMap(double T);
// d^r/dt^r of sum c_i t^i at t.
double evalPoly(const Coeffs& c, double t, int r);

// One axis: positions at the N+1 vertices, N segment times, the four higher derivatives fixed at the
// first and last vertex (rest-to-rest: zeros); stop_at_waypoints fixes them to zero at interior vertices
// too. Returns the coefficients of every segment; *cost = the summed snap cost.
std::vector<Coeffs> solveAxis(const std::vector<double>& positions, const std::vector<double>& times,
                              const Eigen::Vector4d& start_derivs, const Eigen::Vector4d& end_derivs,
                              bool stop_at_waypoints, double* cost);

struct Segment {
  double T = 1.0;
  std::array<Coeffs, 3> c;  // x, y, z
};

struct TrajectoryState {
  double t = 0.0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero(), a = Eigen::Vector3d::Zero(),
                  j = Eigen::Vector3d::Zero(), s = Eigen::Vector3d::Zero();
};

struct Trajectory {
  std::vector<Segment> segments;
  double snap_cost = 0.0;  // summed over axes
  double duration() const;
  TrajectoryState state(double t) const;  // clamped to [0, duration]
  // Largest |d^r p / dt^r| over the trajectory from the real roots of d/dt |p^(r)|^2 (companion matrix).
  double peak(int r) const;
  // Every segment's time multiplied by s (coefficients c_i / s^i): v / s, a / s^2, same path.
  void stretch(double s);
};

struct MinSnapOptions {
  Eigen::Vector3d start_velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d start_acceleration = Eigen::Vector3d::Zero();
  bool stop_at_waypoints = false;
};

Trajectory solveMinSnap(const std::vector<Eigen::Vector3d>& waypoints, const std::vector<double>& times,
                        const MinSnapOptions& options = MinSnapOptions());

// Trapezoid-profile initial times: L <= v^2/a: 2 sqrt(L/a), else L/v + v/a; at least 0.1 s.
std::vector<double> initialTimes(const std::vector<Eigen::Vector3d>& waypoints, double v_max, double a_max);

struct TimeOptions {
  double k_T = 500.0;              // time penalty weight: f = J* + k_T sum T
  double ftol_rel = 0.05;          // NLopt relative tolerance
  int max_evaluations = 3000;
  double min_segment_time = 0.1;
};

// Segment times minimising snap cost plus k_T times total time (NLopt LN_BOBYQA, times only).
std::vector<double> optimizeTimes(const std::vector<Eigen::Vector3d>& waypoints, std::vector<double> times,
                                  const TimeOptions& time_options, const MinSnapOptions& options = MinSnapOptions());

// Stretches until peak velocity <= v_max and peak acceleration <= a_max (within 1e-3); returns the last
// stretch factor applied in total. Rest-to-rest only (non-zero boundary derivatives need a re-solve).
double scaleToLimits(Trajectory& trajectory, double v_max, double a_max);

}  // namespace autoland::plan
