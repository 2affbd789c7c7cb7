#include "systems/controllers/swing_trajectory.h"

#include <algorithm>
#include <cmath>

namespace braver {
namespace {
// Quintic blend and its first two derivatives with respect to s.
void Blend(double s, double* b, double* db, double* ddb) {
  s = std::clamp(s, 0.0, 1.0);
  const double s2 = s * s, s3 = s2 * s;
  *b = s3 * (10.0 - 15.0 * s + 6.0 * s2);
  *db = 30.0 * s2 * (1.0 - s) * (1.0 - s);
  *ddb = 60.0 * s * (1.0 - s) * (1.0 - 2.0 * s);
}
}  // namespace

SwingTrajectory::SwingTrajectory(std::string name, double h, double period_s, const SwingLeadConfig& lead)
    : System(std::move(name)), h_(h), lead_(lead) {
  if (!(h >= 0.0 && h < 0.3)) throw InputError("swing trajectory: lift height must be in [0, 0.3) m, got " + std::to_string(h));
  if (!(lead.lead_min > 0.0 && lead.lead_min <= 1.0)) {
    throw InputError("swing trajectory: lead_min must be in (0, 1] (1: no lead), got " + std::to_string(lead.lead_min));
  }
  if (!(lead.lead_from >= 0.0 && lead.lead_to > lead.lead_from && std::isfinite(lead.lead_to))) {
    throw InputError("swing trajectory: need 0 <= lead_from < lead_to (m), got " + std::to_string(lead.lead_from) + ", " +
                     std::to_string(lead.lead_to));
  }
  DeclarePeriod(period_s);
  gait_ = DeclareInput<GaitState>("gait");
  targets_ = DeclareInput<FootTargets>("targets");
  reference_ = DeclareOutput<SwingReference>("reference", "m", &SwingTrajectory::CalcReference,
                                             {gait_.index, targets_.index});
}

double SwingTrajectory::Lead(const SwingLeadConfig& c, double distance_m) {
  const double u = std::clamp((distance_m - c.lead_from) / (c.lead_to - c.lead_from), 0.0, 1.0);
  return 1.0 - (1.0 - c.lead_min) * u;
}

void SwingTrajectory::Evaluate(const Eigen::Vector3d& p0, const Eigen::Vector3d& p1, double h, double s, double T,
                               Eigen::Vector3d* p, Eigen::Vector3d* v, Eigen::Vector3d* a, double lead) {
  double b, db, ddb;
  Blend(s / lead, &b, &db, &ddb);  // clamped at 1: past s = lead the horizontal position is p1
  const double rh = 1.0 / (lead * T), r = 1.0 / T;
  p->head<2>() = p0.head<2>() + (p1 - p0).head<2>() * b;
  v->head<2>() = (p1 - p0).head<2>() * db * rh;
  a->head<2>() = (p1 - p0).head<2>() * ddb * rh * rh;
  const double za = std::max(p0.z(), p1.z()) + h;
  const bool up = s < 0.5;
  const double from = up ? p0.z() : za, to = up ? za : p1.z();
  Blend(up ? 2.0 * s : 2.0 * s - 1.0, &b, &db, &ddb);
  (*p)(2) = from + (to - from) * b;
  (*v)(2) = (to - from) * db * 2.0 * r;
  (*a)(2) = (to - from) * ddb * 4.0 * r * r;
}

void SwingTrajectory::CalcReference(const Context& ctx, SwingReference* out) const {
  const GaitState& g = ctx.input(gait_);
  const FootTargets& t = ctx.input(targets_);
  for (int i = 0; i < kNumLegs; ++i) {
    if (g.stance[i]) {
      out->p[i] = t.touchdown[i];
      out->v[i].setZero();
      out->a[i].setZero();
    } else {
      const double lead = Lead(lead_, (t.touchdown[i] - t.liftoff[i]).head<2>().norm());
      Evaluate(t.liftoff[i], t.touchdown[i], h_, g.swing_progress[i], g.swing_duration, &out->p[i], &out->v[i], &out->a[i], lead);
    }
  }
}

}  // namespace braver
