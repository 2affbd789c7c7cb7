// CommandRegistry: one table for every command and sub-command; dispatch, groups, help and
// errors come from it, and a program adds its own command in one call (the toy below).
#include "apps/command_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>

#include "systems/framework/input_error.h"
#include "tests/apps/run_braver.h"

namespace braver {
namespace {

using testing::HasSubstr;

TEST(CommandRegistry, DispatchesTheLongestPathAndPassesTheRest) {
  CommandRegistry r;
  std::vector<std::string> got;
  r.Add({"sweep", "a group that runs", [&](const std::vector<std::string>& a) { got = a; return 7; }});
  r.Add({"sweep push-map", "a child", [&](const std::vector<std::string>& a) { got = a; return 8; }});
  EXPECT_EQ(r.Call({"sweep", "file.yaml", "--jobs", "2"}), 7);
  EXPECT_EQ(got, (std::vector<std::string>{"file.yaml", "--jobs", "2"}));
  EXPECT_EQ(r.Call({"sweep", "push-map", "--out", "d"}), 8);
  EXPECT_EQ(got, (std::vector<std::string>{"--out", "d"}));
  std::size_t used = 0;
  EXPECT_EQ(r.Match({"sweep", "push-map"}, &used)->path, "sweep push-map");
  EXPECT_EQ(used, 2u);
  EXPECT_EQ(r.Match({"nosuch"}, &used), nullptr);
}

TEST(CommandRegistry, AGroupWithoutItsOwnRunListsItsChildren) {
  CommandRegistry r;
  r.Add({.path = "run", .summary = "scenarios", .child_kind = "scenario"});
  r.Add({"run walk", "walking", [](const std::vector<std::string>&) { return 0; }});
  r.Add({"run drop", "dropping", [](const std::vector<std::string>&) { return 0; }});
  EXPECT_EQ(r.ChildNames("run"), "walk, drop");
  testing::internal::CaptureStdout();
  EXPECT_EQ(r.Call({"run"}), 2);
  EXPECT_EQ(testing::internal::GetCapturedStdout(),
            "usage: braver run SCENARIO [options]   (braver run SCENARIO --help for its options)\n\nscenarios:\n"
            "  walk\n      walking\n  drop\n      dropping\n");
  testing::internal::CaptureStdout();
  EXPECT_EQ(r.Call({"run", "--help"}), 0);
  testing::internal::GetCapturedStdout();
  try {
    r.Call({"run", "fly"});
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown scenario 'fly'; valid scenarios: walk, drop");
  }
}

TEST(CommandRegistry, BadEntriesAreRefused) {
  CommandRegistry r;
  auto f = [](const std::vector<std::string>&) { return 0; };
  EXPECT_THROW(r.Add({"Run", "s", f}), InputError);
  EXPECT_THROW(r.Add({"run  walk", "s", f}), InputError);
  EXPECT_THROW(r.Add({"", "s", f}), InputError);
  EXPECT_THROW(r.Add({"a", "", f}), InputError);
  EXPECT_THROW(r.Add({"a b", "child of nothing", f}), InputError);
  r.Add({"a", "s", f});
  EXPECT_THROW(r.Add({"a", "again", f}), InputError);
}

// The program's own table: the scenarios of `run` and the sweepable ones, as the README lists them.
TEST(CommandRegistry, TheProgramsCommands) {
  EXPECT_EQ(Commands().ChildNames(""),
            "demo, run, graph, view, blocks, model, sweep, reproduce, reproduce-part, rt-check, compare-logs, test, bench, fuzz");
  EXPECT_EQ(Commands().ChildNames("run"), "filter-demo, walk, drop, observers, drag, box, compare-engines");
  EXPECT_EQ(Commands().ChildNames("sweep"), "push-map");
  std::string sweepable;
  for (const CommandEntry* e : Commands().Children("run"))
    if (e->sweepable) sweepable += e->path + ";";
  EXPECT_EQ(sweepable, "run walk;run drop;run observers;");
}

// A toy command, added in one call, is run, listed by --help and named in errors like ours.
TEST(CommandRegistry, AToyCommandAddedInOneCall) {
  std::size_t used = 0;
  if (!Commands().Match({"toy-echo"}, &used)) {
    Commands().Add({"toy-echo", "prints its arguments (a test's toy)", [](const std::vector<std::string>& a) {
                      for (const auto& x : a) std::cout << x << "\n";
                      if (!a.empty() && a[0] == "--bad") throw InputError("--bad is not a flag of toy-echo");
                      return 0;
                    }});
  }
  testing::internal::CaptureStdout();
  EXPECT_EQ(app_testing::RunBraver({"toy-echo", "hello"}), 0);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "hello\n");
  testing::internal::CaptureStdout();
  EXPECT_EQ(app_testing::RunBraver({"--help"}), 0);
  EXPECT_THAT(testing::internal::GetCapturedStdout(), HasSubstr("toy-echo        prints its arguments (a test's toy)"));
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  EXPECT_EQ(app_testing::RunBraver({"toy-echo", "--bad"}), 2);
  testing::internal::GetCapturedStdout();
  EXPECT_THAT(testing::internal::GetCapturedStderr(), HasSubstr("braver toy-echo: --bad is not a flag of toy-echo"));
}

}  // namespace
}  // namespace braver
