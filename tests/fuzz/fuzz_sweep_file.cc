// libFuzzer harness: the sweep file (braver sweep FILE), sweeps/sweep_file.h. A file that parses
// must give a plan whose every point is sealed (its id is the 16 hex digits of its key's hash),
// numbered in order, has one value per axis and starts with `run <scenario>`.
#include <cctype>

#include "sweeps/sweep_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace braver;
  const std::string text = fuzz::Text(data, size);
  fuzz::ExpectParsesOrInputError([&] {
    const SweepPlan plan = SweepFile::Parse(text, "fuzz.yaml");
    fuzz::Check(!plan.points.empty(), "a parsed sweep has no points");
    for (std::size_t i = 0; i < plan.points.size(); ++i) {
      const SweepPoint& p = plan.points[i];
      fuzz::Check(p.index == static_cast<int>(i), "the points are not numbered in order");
      fuzz::Check(p.axis_values.size() == plan.axis_names.size(), "a point lacks a value of some axis");
      fuzz::Check(p.args.size() >= 2 && p.args[0] == "run" && p.args[1] == plan.scenario,
                  "a point's arguments do not start with run <scenario>");
      fuzz::Check(p.id.size() == 16, "a point's id is not 16 hex digits");
      for (char ch : p.id) fuzz::Check(std::isxdigit(static_cast<unsigned char>(ch)) != 0, "a point's id is not hex");
      SweepPoint again = p;
      again.Seal();
      fuzz::Check(again.key == p.key && again.id == p.id, "a point's id is not the hash of its key");
    }
  });
  return 0;
}
