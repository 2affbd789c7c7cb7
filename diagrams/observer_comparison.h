#pragma once
// The paper's observer comparison (Sec. IV-C, Fig. 7, Table I) as a function: the same walk
// repeated `runs` times with different sensor-noise seeds, every observer side by side in each
// run, the gyro noised as in eq. 32 (omega = omega_real + N(0, gyro_noise^2) rad/s). Per run and
// observer, on the disturbance's own channel after t0 (eq. 33):
//   MSE = (1/n) sum_k (y_hat_k - y_k)^2            (N^2 or (N m)^2)
// and over the runs: mse_mean = mean of the MSEs, mse_var = (1/runs) sum (MSE_r - mse_mean)^2
// (the variance of the MSE over the rounds, the paper's "Var").
// The channel follows the disturbance: force:y:... -> f_ext_<name>_y against f_ext_true_y;
// torque:x:... -> tau_ext_<name>_x against tau_ext_true_x.
#include <string>
#include <vector>

#include "plants/plant_config.h"

namespace braver {

struct ObserverComparisonOptions {
  std::string disturbance = "torque:x:sine:amp=2.5:period=2";  // one disturbance spec
  std::vector<std::string> observers = {"proposed", "lowlag", "gm:200", "gm:100", "gm:50", "gm:15", "gm:5"};  // Table I + lowlag
  int runs = 10;
  double gyro_noise = 1.0;   // rad/s, eq. 32
  double duration_s = 12.0;  // s, each walk
  double t0_s = 2.0;         // s, the MSE is taken after this
  double speed = 0.05;       // m/s, commanded forward speed
  unsigned long first_seed = 1;  // run r uses seed first_seed + r
  PlantEngine engine = PlantEngine::kSimbody;
};

struct ObserverScore {
  std::string name;         // log name: proposed, gm200, ...
  std::vector<double> mse;  // per run
  double mse_mean = 0.0, mse_var = 0.0;
};

struct ObserverComparison {
  std::string estimate_pattern;  // e.g. "tau_ext_%s_x"
  std::string truth_column;      // e.g. "tau_ext_true_x"
  std::string unit;              // "N" or "N m"
  std::vector<ObserverScore> scores;
  int falls = 0;                 // runs in which the robot fell (their samples still count)
};

// A log column from a pattern with "%s" for the observer's log name:
// ObserverColumn("tau_ext_%s_x", "gm10") = "tau_ext_gm10_x".
std::string ObserverColumn(const std::string& pattern, const std::string& name);

// InputError for a bad disturbance or observer name, or runs < 1.
ObserverComparison CompareObservers(const ObserverComparisonOptions& options);
// The comparison's channel and observers with no runs yet (what CompareObservers starts from;
// runs done elsewhere, e.g. as processes, append to each score's mse and call FinishScores).
ObserverComparison EmptyComparison(const ObserverComparisonOptions& options);
// mse_mean and mse_var of every score from its per-run mse.
void FinishScores(ObserverComparison* comparison);

}  // namespace braver
