#include "reports/signal_metrics.h"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

namespace braver {

SineFit FitSine(const std::vector<double>& t, const std::vector<double>& y, double period_s, double t0_s) {
  if (!(period_s > 0.0)) throw std::invalid_argument("FitSine: period must be > 0 s");
  if (t.size() != y.size()) throw std::invalid_argument("FitSine: t and y differ in length");
  const double w = 2.0 * M_PI / period_s;
  Eigen::Matrix3d ata = Eigen::Matrix3d::Zero();
  Eigen::Vector3d aty = Eigen::Vector3d::Zero();
  long n = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t0_s - 1e-9) continue;
    const Eigen::Vector3d row(std::sin(w * t[k]), std::cos(w * t[k]), 1.0);
    ata += row * row.transpose();
    aty += row * y[k];
    ++n;
  }
  SineFit fit;
  if (n < 3) return fit;
  const Eigen::Vector3d p = ata.ldlt().solve(aty);
  fit.amplitude = std::hypot(p(0), p(1));
  fit.offset = p(2);
  double sum = 0.0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t0_s - 1e-9) continue;
    const double r = y[k] - (p(0) * std::sin(w * t[k]) + p(1) * std::cos(w * t[k]) + p(2));
    sum += r * r;
  }
  fit.residual_rms = std::sqrt(sum / static_cast<double>(n));
  return fit;
}

Lag BestLag(const std::vector<double>& t, const std::vector<double>& x, const std::vector<double>& y, double t0_s,
            double max_lag_s) {
  if (t.size() != x.size() || t.size() != y.size()) throw std::invalid_argument("BestLag: series differ in length");
  Lag best{0.0, -2.0};
  if (t.size() < 3) return {0.0, 0.0};
  const double dt = (t.back() - t.front()) / static_cast<double>(t.size() - 1);
  const long max_shift = dt > 0 ? static_cast<long>(std::floor(max_lag_s / dt + 1e-9)) : 0;
  for (long s = 0; s <= max_shift; ++s) {
    double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
    long n = 0;
    for (size_t k = static_cast<size_t>(s); k < t.size(); ++k) {
      if (t[k] < t0_s - 1e-9) continue;
      const double a = x[k - s], b = y[k];
      sx += a, sy += b, sxx += a * a, syy += b * b, sxy += a * b, ++n;
    }
    if (n < 3) break;
    const double cov = sxy - sx * sy / n, vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
    const double c = (vx > 0 && vy > 0) ? cov / std::sqrt(vx * vy) : 0.0;
    if (c > best.correlation) best = {s * dt, c};
  }
  if (best.correlation < -1.0) best.correlation = 0.0;
  return best;
}

}  // namespace braver
