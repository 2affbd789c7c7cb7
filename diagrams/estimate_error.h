#pragma once
// RMS error of a logged estimate against a logged reference after a start time:
//   RMSE = sqrt(mean over rows with t >= t0 of (estimate - reference)^2).
// LogRmseToMovingAverage compares with the reference passed through the causal moving average
// of eq. 18 (y_k = mean of the last `window` samples, fewer at the start): the error an
// estimator adds beyond its moving average's own delay and gain.
#include <string>
#include <vector>

#include "systems/framework/context.h"
#include "systems/framework/log_sink.h"

namespace braver {

// RMSE of `estimate` against `reference` over the rows k with t[k] >= t0 (1e-9 s slack for the
// sampled time); 0 when no row is that late. The three series have one length.
double Rmse(const std::vector<double>& t, const std::vector<double>& estimate, const std::vector<double>& reference,
            double t0_s = 0.0);
// The same for columns of an in-memory log.
double LogRmse(const LogSink& log, const Context& ctx, const std::string& estimate, const std::string& reference,
               double t0_s = 0.0);
double LogRmseToMovingAverage(const LogSink& log, const Context& ctx, const std::string& estimate,
                              const std::string& reference, int window, double t0_s = 0.0);
// Mean of one column over the rows with t >= t0.
double LogMean(const LogSink& log, const Context& ctx, const std::string& column, double t0_s = 0.0);
// RMS of one column about a constant (e.g. a lateral CoM deviation from the start value).
double LogRms(const LogSink& log, const Context& ctx, const std::string& column, double about, double t0_s = 0.0);

}  // namespace braver
