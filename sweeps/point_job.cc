#include "sweeps/point_job.h"

#include <yaml-cpp/yaml.h>

#include <fstream>
#include <stdexcept>

#include "sweeps/point_outcome.h"
#include "systems/framework/input_error.h"

namespace braver {

void PointJob::Write() const {
  std::string s = "{\n  \"id\": " + JsonString(id) + ",\n  \"key\": " + JsonString(key) + ",\n  \"argv\": [";
  for (size_t i = 0; i < argv.size(); ++i) s += (i ? ", " : "") + JsonString(argv[i]);
  s += "]\n}\n";
  std::ofstream f(run_dir + "/point.json");
  f << s;
  if (!f.flush()) throw std::runtime_error("cannot write " + run_dir + "/point.json");
}

PointJob PointJob::Read(const std::string& run_dir) {
  const std::string path = run_dir + "/point.json";
  std::ifstream f(path);
  if (!f) throw InputError("cannot read '" + path + "': --exec-point takes a run folder of a sweep (DIR/runs/<id>)");
  try {
    const YAML::Node n = YAML::Load(f);
    PointJob j;
    j.id = n["id"].as<std::string>();
    j.key = n["key"].as<std::string>();
    j.argv = n["argv"].as<std::vector<std::string>>();
    j.run_dir = run_dir;
    if (j.argv.empty()) throw InputError(path + ": argv is empty");
    return j;
  } catch (const YAML::Exception& e) {
    throw InputError(path + " is not a point file written by `braver sweep`: " + e.msg);
  }
}

}  // namespace braver
