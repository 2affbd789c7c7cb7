#include "diagrams/estimate_error.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace braver {

double Rmse(const std::vector<double>& t, const std::vector<double>& a, const std::vector<double>& b, double t0) {
  double sum = 0.0;
  long n = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t0 - 1e-9) continue;
    sum += (a[k] - b[k]) * (a[k] - b[k]);
    ++n;
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

double LogRmse(const LogSink& log, const Context& ctx, const std::string& estimate, const std::string& reference,
               double t0) {
  return Rmse(log.Series(ctx, "t"), log.Series(ctx, estimate), log.Series(ctx, reference), t0);
}

double LogRmseToMovingAverage(const LogSink& log, const Context& ctx, const std::string& estimate,
                              const std::string& reference, int window, double t0) {
  if (window < 1) throw std::invalid_argument("LogRmseToMovingAverage: window must be >= 1 sample");
  const auto b = log.Series(ctx, reference);
  std::vector<double> avg(b.size());
  double sum = 0.0;
  for (size_t k = 0; k < b.size(); ++k) {
    sum += b[k];
    if (k >= static_cast<size_t>(window)) sum -= b[k - window];
    avg[k] = sum / static_cast<double>(std::min<size_t>(k + 1, window));
  }
  return Rmse(log.Series(ctx, "t"), log.Series(ctx, estimate), avg, t0);
}

double LogMean(const LogSink& log, const Context& ctx, const std::string& column, double t0) {
  const auto t = log.Series(ctx, "t"), a = log.Series(ctx, column);
  double sum = 0.0;
  long n = 0;
  for (size_t k = 0; k < t.size(); ++k)
    if (t[k] >= t0 - 1e-9) sum += a[k], ++n;
  return n ? sum / static_cast<double>(n) : 0.0;
}

double LogRms(const LogSink& log, const Context& ctx, const std::string& column, double about, double t0) {
  const auto a = log.Series(ctx, column);
  return Rmse(log.Series(ctx, "t"), a, std::vector<double>(a.size(), about), t0);
}

}  // namespace braver
