#pragma once
// `braver run compare-engines --out DIR [run walk flags]`: the same walk on both physics engines
// (Simbody, MuJoCo), side by side. Runs `run walk FLAGS --engine E --out DIR/E` for E = simbody,
// mujoco, then writes
//   DIR/table.md    the summary fields of both runs and their difference, and the RMSE of each
//                   observer's estimate against the true external wrench after 2 s (N, N m)
//   DIR/compare.csv t, then pitch (rad), base_z (m) and the summed vertical contact force
//                   grf_z (N) of each engine: pitch_simbody, pitch_mujoco, ...
//   DIR/compare.png those three panels (when matplotlib is there)
// Exit status 3 when the robot fell on either engine; --engine and --graph are not accepted.
#include <string>
#include <vector>

namespace braver {
int CompareEnginesScenario(const std::vector<std::string>& args);
}
