#include "plants/disturbance_source.h"

namespace braver {

DisturbanceSource::DisturbanceSource(std::string name, std::vector<DisturbanceSpec> specs, double period_s)
    : System(std::move(name)), specs_(std::move(specs)) {
  DeclarePeriod(period_s);
  wrench_ = DeclareOutput<Eigen::Matrix<double, 6, 1>>("wrench", "N, N m", &DisturbanceSource::CalcWrench, {});
}

}  // namespace braver
