// SweepFile: the expansion of axes (lists, ranges, seeds, zip groups, templates, config keys)
// into points, and the errors of bad files.
#include "sweeps/sweep_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

using testing::ElementsAre;
using testing::HasSubstr;

std::string ErrorOf(const std::string& text) {
  try {
    SweepFile::Parse(text, "t.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(SweepFile, ProductOfAxesInFileOrderLastFastest) {
  const SweepPlan p = SweepFile::Parse(
      "scenario: walk\nflags: {--duration: 1}\naxes:\n  - {flag: --speed, values: [0, 0.1]}\n  - {flag: --seed, seeds: 3}\n",
      "t.yaml");
  EXPECT_EQ(p.scenario, "walk");
  EXPECT_THAT(p.axis_names, ElementsAre("speed", "seed"));
  ASSERT_EQ(p.points.size(), 6u);
  EXPECT_THAT(p.points[0].args, ElementsAre("run", "walk", "--duration", "1", "--speed", "0", "--seed", "1"));
  EXPECT_THAT(p.points[2].args, ElementsAre("run", "walk", "--duration", "1", "--speed", "0", "--seed", "3"));
  EXPECT_THAT(p.points[3].args, ElementsAre("run", "walk", "--duration", "1", "--speed", "0.1", "--seed", "1"));
  std::set<std::string> ids;
  for (const auto& pt : p.points) ids.insert(pt.id);
  EXPECT_EQ(ids.size(), 6u);  // every point its own folder
  EXPECT_EQ(p.points[5].index, 5);
  EXPECT_EQ(p.points[4].Label(), "speed=0.1, seed=2");
}

TEST(SweepFile, RangesIncludeBothEndsAndSeedsCanStartAnywhere) {
  const SweepPlan p = SweepFile::Parse(
      "scenario: drop\naxes:\n  - {flag: --clearance, from: 0.0, to: 0.03, count: 4}\n  - {name: s, flag: --kp, seeds: {first: 10, count: 2}}\n",
      "t.yaml");
  ASSERT_EQ(p.points.size(), 8u);
  std::vector<std::string> clearance, kp;
  for (const auto& pt : p.points) {
    clearance.push_back(pt.axis_values[0].second);
    kp.push_back(pt.axis_values[1].second);
  }
  // 0.03 * k / 3 in floating point is 0.01, 0.02 only after rounding to 12 digits.
  EXPECT_THAT(clearance, ElementsAre("0", "0", "0.01", "0.01", "0.02", "0.02", "0.03", "0.03"));
  EXPECT_THAT(kp, ElementsAre("10", "11", "10", "11", "10", "11", "10", "11"));
  EXPECT_EQ(p.axis_names[1], "s");
}

TEST(SweepFile, ZipGroupsMoveTogetherAndTemplatesFillFlagValues) {
  const SweepPlan p = SweepFile::Parse(R"(
scenario: walk
flags:
  --disturbance: ["force:x:pulse:amp={amp}:start={start}:duration=0.1", "force:y:sine:amp=2:period=2"]
axes:
  - {name: amp, values: [20, 40, 60]}
  - {name: start, values: [3, 3.1, 3.2]}
  - {flag: --speed, values: [0, 0.1]}
zip: [[amp, start]]
)", "t.yaml");
  ASSERT_EQ(p.points.size(), 6u);  // 3 zipped x 2
  EXPECT_THAT(p.points[0].args, ElementsAre("run", "walk", "--disturbance", "force:x:pulse:amp=20:start=3:duration=0.1",
                                            "--disturbance", "force:y:sine:amp=2:period=2", "--speed", "0"));
  EXPECT_EQ(p.points[3].args[3], "force:x:pulse:amp=40:start=3.1:duration=0.1");
  EXPECT_EQ(p.points[5].args[3], "force:x:pulse:amp=60:start=3.2:duration=0.1");
  EXPECT_EQ(p.points[5].args.back(), "0.1");
}

TEST(SweepFile, ConfigAxesBecomePointConfigAndTakeTheFixedConfigAsBase) {
  const SweepPlan p = SweepFile::Parse(
      "scenario: walk\nflags: {--config: base.yaml, --plot: \"\"}\naxes:\n  - {config: foot_placement.k_v, values: [0.1, 0.12]}\n",
      "t.yaml");
  EXPECT_EQ(p.base_config, "base.yaml");
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_THAT(p.points[1].args, ElementsAre("run", "walk", "--plot"));  // --config is the sweep's now
  ASSERT_EQ(p.points[1].config.size(), 1u);
  EXPECT_EQ(p.points[1].config[0].first, "foot_placement.k_v");
  EXPECT_EQ(p.points[1].config[0].second, "0.12");
  EXPECT_NE(p.points[0].key, p.points[1].key);  // the config value is part of the key
  const SweepPlan v = SweepFile::Parse("scenario: walk\naxes:\n  - {config: trunk.kp_com, values: [[0, 0, 300], [0, 0, 400]]}\n", "t.yaml");
  ASSERT_EQ(v.points.size(), 2u);
  EXPECT_EQ(v.points[1].config[0].second, "[0, 0, 400]");  // a list value, written as YAML
}

// A cases axis: each named case adds its own flags (none for ""); `table` lists summary fields.
TEST(SweepFile, CasesAxesAddEachCasesFlagsAndTableNamesSummaryFields) {
  const SweepPlan p = SweepFile::Parse(
      "scenario: walk\naxes:\n  - name: fault\n    cases: {nominal: \"\", slip: \"--friction 0.5\", both: \"--friction 0.35 --slope up:3\"}\n"
      "  - {flag: --speed, values: [0.05, 0.3]}\ntable: [reason, drift_x_m]\n",
      "t.yaml");
  EXPECT_THAT(p.axis_names, ElementsAre("fault", "speed"));
  EXPECT_THAT(p.table_columns, ElementsAre("reason", "drift_x_m"));
  ASSERT_EQ(p.points.size(), 6u);
  EXPECT_THAT(p.points[0].args, ElementsAre("run", "walk", "--speed", "0.05"));
  EXPECT_THAT(p.points[3].args, ElementsAre("run", "walk", "--friction", "0.5", "--speed", "0.3"));
  EXPECT_THAT(p.points[5].args, ElementsAre("run", "walk", "--friction", "0.35", "--slope", "up:3", "--speed", "0.3"));
  EXPECT_EQ(p.points[4].axis_values[0].second, "both");
  EXPECT_THAT(ErrorOf("scenario: walk\naxes:\n  - {name: f, cases: {a: \"0.5\"}}\n"), HasSubstr("must start with a flag"));
  EXPECT_THAT(ErrorOf("scenario: walk\naxes:\n  - {name: f, cases: [a]}\n"), HasSubstr("cases must be a map"));
  EXPECT_THAT(ErrorOf("scenario: walk\naxes:\n  - {name: f, cases: {a: \"--out x\"}}\n"), HasSubstr("set by the sweep"));
  EXPECT_THAT(ErrorOf("scenario: walk\ntable: reason\n"), HasSubstr("table must be a list"));
}

TEST(SweepFile, StructuralErrorsNameTheFileLineAndEntry) {
  EXPECT_THAT(ErrorOf("scenario: walk\naxes:\n  - {flag: --speed, valuez: [1]}\n"),
              HasSubstr("sweep file t.yaml, line 3: axes[0]: unknown key 'valuez'"));
  EXPECT_THAT(ErrorOf("scenario: walk\nflags: {--disturbance: \"force:x:pulse:amp={amp}\"}\n"),
              HasSubstr("flag --disturbance: '{amp}' names no axis"));
  EXPECT_THAT(ErrorOf("scenario: walk\naxes:\n  - {name: amp, values: [1]}\n"), HasSubstr("axis 'amp' is used by no flag"));
  EXPECT_THAT(ErrorOf("scenario: walk\naxes:\n  - {flag: --speed, values: [1, 2]}\n  - {flag: --seed, seeds: 3}\nzip: [[speed, seed]]\n"),
              HasSubstr("zipped axes must have the same number of values"));
  EXPECT_THAT(ErrorOf("scenario: walk\nflags: {--out: x}\n"), HasSubstr("--out is set by the sweep itself"));
  EXPECT_THAT(ErrorOf("scenario: walk\naxes:\n  - {flag: speed, values: [1]}\n"), HasSubstr("must start with '--'"));
  EXPECT_THAT(ErrorOf("scenario: walk\naxes:\n  - {flag: --speed, from: 0, to: x, count: 3}\n"), HasSubstr("to must be a number"));
  EXPECT_THAT(ErrorOf("scenario: walk\naxes:\n  - {flag: --speed, values: []}\n"), HasSubstr("values must be a non-empty list"));
  EXPECT_THAT(ErrorOf("scenario: walk\naxes: [{flag: --a, values: [1]}, {flag: --a, values: [2]}]\n"), HasSubstr("two axes are named 'a'"));
  EXPECT_THAT(ErrorOf("scenario: [walk\n"), HasSubstr("not valid YAML"));
  EXPECT_THAT(ErrorOf("axes: []\n"), HasSubstr("needs 'scenario: walk'"));
  EXPECT_THAT(ErrorOf("scenario: walk\nbogus: 1\n"), HasSubstr("unknown key 'bogus'"));
  try {
    SweepFile::Load("/nonexistent/sweep.yaml");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot read the sweep file '/nonexistent/sweep.yaml'"));
  }
}

}  // namespace
}  // namespace braver
