#include "sweeps/manifest.h"

#include <fstream>
#include <stdexcept>

namespace braver {

std::optional<PointOutcome> Manifest::Recorded(const SweepPoint& p) const {
  auto o = PointOutcome::Read(RunDir(p) + "/outcome.json");
  if (!o || o->key != p.key) return std::nullopt;
  return o;
}

void Manifest::Write(const SweepPlan& plan) const {
  const std::string path = dir_ + "/manifest.tsv";
  std::ofstream f(path + ".tmp");
  f << "index\tid\tstatus\targuments\n";
  for (const auto& p : plan.points) {
    const auto o = Recorded(p);
    f << p.index << "\t" << p.id << "\t" << (o ? o->StatusName() : "pending") << "\t";
    for (size_t i = 0; i < p.args.size(); ++i) f << (i ? " " : "") << p.args[i];
    for (const auto& [k, v] : p.config) f << " config:" << k << "=" << v;
    f << "\n";
  }
  if (!f.flush()) throw std::runtime_error("cannot write " + path);
  f.close();
  std::rename((path + ".tmp").c_str(), path.c_str());
}

}  // namespace braver
