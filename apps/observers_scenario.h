#pragma once
// `braver run observers`: the paper's observer comparison (Sec. IV-C, Fig. 7, Table I): the
// walk repeated --runs times with seeded eq. 32 gyro noise, every observer side by side; writes
// DIR/table.csv (observer, mse_mean, mse_var, then the MSE of each run) and DIR/table.md, and
// prints the table. Exit 0, or 3 if the robot fell in any run (the table is still written).
#include <string>
#include <vector>

namespace braver {
int ObserversScenario(const std::vector<std::string>& args);
}
