#pragma once
// Parameter checks shared by the primitive blocks. Each throws braver::InputError whose message
// names the block (its kind and name), the parameter, what was expected and what was given:
//   "LowPassFilter<3> 'lpf': parameter 'cutoff_hz' must be a finite number > 0 Hz, got -1"
#include <Eigen/Core>
#include <string>

#include "systems/framework/system.h"

namespace braver {

// Throws the InputError described above; `expected` completes "parameter 'key' must ...".
[[noreturn]] void ThrowParameterError(const System& block, const std::string& key,
                                      const std::string& expected, const std::string& got);

// "1.5", "nan", "[1, 2, nan]": a value as the messages show it.
std::string FormatValue(double v);
std::string FormatValue(const Eigen::Ref<const Eigen::VectorXd>& v);

void CheckFinite(const System& block, const std::string& key, double v,
                 const std::string& unit = "");
void CheckFinite(const System& block, const std::string& key,
                 const Eigen::Ref<const Eigen::VectorXd>& v, const std::string& unit = "");
void CheckPositive(const System& block, const std::string& key, double v,
                   const std::string& unit = "");
void CheckNonNegative(const System& block, const std::string& key, double v,
                      const std::string& unit = "");
void CheckNonNegative(const System& block, const std::string& key,
                      const Eigen::Ref<const Eigen::VectorXd>& v, const std::string& unit = "");
// A block's sample period: finite and >= 0 s (0: every base step), or > 0 s when `required`.
void CheckPeriod(const System& block, double period_s, bool required);

}  // namespace braver
