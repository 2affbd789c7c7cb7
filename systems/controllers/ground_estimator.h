#pragma once
// GroundEstimator: the ground the stance feet stand on, from kinematics alone (no terrain
// knowledge is passed in): a plane fitted to the last `footholds` stance-foot positions p_i
// (sphere centres, world; one foothold per stance, taken at the first sample from `record_at`
// through the stance on at which the foot moves slower than `still_speed`, i.e. it is loaded and
// settled, not a foot that is late or slipping after a push; the two initial feet seed the buffer). With the footholds' centroid
// (x_m, y_m, z_m) and d_i = p_i - centroid, the gradient g = (b, c) solves the ridge problem
//   min_g  sum_i (d_z,i - g . d_xy,i)^2 + lambda |g|^2
//   (sum_i d_xy,i d_xy,i' + lambda I) g = sum_i d_xy,i d_z,i          (lambda = regularization, m^2)
// so a direction the footholds do not span (stepping in place: no spread along x) keeps a zero
// slope instead of a noisy one; |g| is clamped to max_gradient. The plane
// z = z_m + g . (xy - xy_m) is written as (a, b, c) and low-passed (first order, time constant
// tau s) so that its consumers see no jump when a foothold is added:
//   coeff_k = coeff_(k-1) + (coeff_fit - coeff_(k-1)) dt / (tau + dt).
// The trunk planner raises its CoM height reference and the foot placement its touch-down height
// by the plane's rise over the initial stance (ground_plane.h).
//
// Ports: inputs model ModelView, gait GaitState; output ground GroundPlane (from the state: the
// plane after the last update).
#include <string>

#include "systems/controllers/controller_types.h"
#include "systems/controllers/ground_plane.h"
#include "systems/controllers/robot_model_block.h"
#include "systems/framework/context.h"
#include "systems/framework/system.h"

namespace braver {

struct GroundEstimatorConfig {
  int footholds = 4;             // footholds in the fit (>= 2; 2 per leg by default: with 6 the plane tilted over a 1 cm step's edge and the est+mahony walk fell at 3.6 s)
  double regularization = 0.01;  // lambda, m^2 (footholds spread +-4 cm along an axis halve its slope)
  double max_gradient = 0.27;    // |dz/dxy| clamp (15 deg)
  double record_at = 0.25;       // stance progress from which a foothold is taken, (0, 1)
  double still_speed = 0.05;     // m/s, a foothold is taken only from a foot slower than this
  double tau = 0.1;              // s, low pass of the plane's coefficients
  // m, the plane's rise is applied beyond this only (ground_plane.h): on the flat ground the
  // footholds scatter by < 1 mm and the walk is the one without the plane; a 3 deg slope rises
  // 4 mm within 8 cm of walking.
  double deadband = 0.004;
};

class GroundEstimator final : public System {
 public:
  static constexpr int kMaxFootholds = 16;
  GroundEstimator(std::string name, const GroundEstimatorConfig& config, double period_s);
  std::string kind() const override { return "GroundEstimator"; }
  InputPort<ModelView> model() const { return model_; }
  InputPort<GaitState> gait() const { return gait_; }
  OutputPort<GroundPlane> ground() const { return ground_; }
  void Update(Context& ctx) const override;

  // The ridge plane fit of `n` footholds (see above), as (a, b, c) with z = a + b x + c y.
  static Eigen::Vector3d Fit(const Eigen::Vector3d* footholds, int n, double regularization, double max_gradient);

 private:
  struct Memory {
    Memory() {
      for (Eigen::Vector3d& p : footholds) p.setZero();
    }
    Eigen::Vector3d footholds[kMaxFootholds];  // m, world; the first count are valid
    int count = 0, next = 0;
    bool recorded[kNumLegs] = {true, true};  // this stance's foothold is taken
    bool initialized = false;
    GroundPlane plane;
  };
  void CalcGround(const Context& ctx, GroundPlane* out) const { *out = ctx.state(memory_).plane; }
  void Add(Memory* m, const Eigen::Vector3d& p) const;

  GroundEstimatorConfig config_;
  double period_;
  InputPort<ModelView> model_;
  InputPort<GaitState> gait_;
  OutputPort<GroundPlane> ground_;
  StateIndex<Memory> memory_;
};

}  // namespace braver
