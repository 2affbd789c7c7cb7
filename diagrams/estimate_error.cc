#include "diagrams/estimate_error.h"

#include <cmath>

namespace braver {

double LogRmse(const LogSink& log, const Context& ctx, const std::string& estimate, const std::string& reference,
               double t0) {
  const auto t = log.Series(ctx, "t"), a = log.Series(ctx, estimate), b = log.Series(ctx, reference);
  double sum = 0.0;
  long n = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t0 - 1e-9) continue;
    sum += (a[k] - b[k]) * (a[k] - b[k]);
    ++n;
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

double LogRms(const LogSink& log, const Context& ctx, const std::string& column, double about, double t0) {
  const auto t = log.Series(ctx, "t"), a = log.Series(ctx, column);
  double sum = 0.0;
  long n = 0;
  for (size_t k = 0; k < t.size(); ++k) {
    if (t[k] < t0 - 1e-9) continue;
    sum += (a[k] - about) * (a[k] - about);
    ++n;
  }
  return n ? std::sqrt(sum / static_cast<double>(n)) : 0.0;
}

}  // namespace braver
