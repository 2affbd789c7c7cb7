#include "sweeps/sweep_point.h"

#include <cstdint>
#include <cstdio>

namespace braver {

void SweepPoint::Seal() {
  key.clear();
  for (const auto& a : args) key += a + '\x1f';
  for (const auto& [k, v] : config) key += "config:" + k + '=' + v + '\x1f';
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a 64
  for (unsigned char c : key) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  id = buf;
}

std::string SweepPoint::Label() const {
  std::string s;
  for (const auto& [n, v] : axis_values) s += (s.empty() ? "" : ", ") + n + "=" + v;
  return s.empty() ? "(no axes)" : s;
}

std::string AxisNumber(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.12g", x);
  std::string s = buf;
  return s == "-0" ? "0" : s;
}

}  // namespace braver
