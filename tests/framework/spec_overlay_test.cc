// SpecOverlay: a spec that extends another by its differences resolves to the plain spec those
// differences describe, and every reference to something the base lacks is an error naming it.
#include "systems/framework/spec_overlay.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <unistd.h>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

using testing::HasSubstr;

class SpecOverlay : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) / ("spec_overlay_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    Write("base.yaml", R"(name: base
systems:
  - {name: src, type: Constant, size: 1, value: 1}
  - {name: gain, type: Gain, size: 1, k: 2}
  - name: inner
    diagram:
      systems:
        - {name: lpf, type: LowPassFilter, size: 1, period: 0.002, cutoff_hz: 5}
  - {name: log, type: LogSink, period: 0.002, channels: [{name: a, size: 1}, {name: b, size: 1}]}
connections:
  - src.y -> gain.u
  - gain.y -> log.a
  - src.y ->  log.b
)");
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  void Write(const std::string& name, const std::string& text) { std::ofstream(dir_ / name) << text; }
  YAML::Node Resolve(const std::string& text) {
    Write("overlay.yaml", text);
    return ResolveSpecFile((dir_ / "overlay.yaml").string());
  }
  std::string ErrorOf(const std::string& text) {
    try {
      Resolve(text);
    } catch (const InputError& e) {
      return e.what();
    }
    return "(no error)";
  }
  static std::vector<std::string> Names(const YAML::Node& list) {
    std::vector<std::string> v;
    for (const auto& n : list) v.push_back(n.IsMap() ? n["name"].Scalar() : n.Scalar());
    return v;
  }
  std::filesystem::path dir_;
};

TEST_F(SpecOverlay, ASpecWithoutExtendsIsUnchanged) {
  const YAML::Node n = Resolve("name: plain\nsystems: [{name: s, type: Constant}]\n");
  EXPECT_EQ(n["name"].Scalar(), "plain");
  EXPECT_FALSE(n["extends"]);
}

TEST_F(SpecOverlay, SetRemoveAddAndChannels) {
  const YAML::Node n = Resolve(R"(extends: base.yaml
name: variant
set:
  gain: {k: 3}
  inner/lpf: {cutoff_hz: 7}
remove_systems: [gain]
add_systems:
  - {name: gain2, type: Gain, size: 1, k: 4}
remove_connections: [src.y -> log.b]
add_connections: [src.y -> gain2.u, gain2.y -> log.a, gain2.y -> log.c, src.y -> log.z]
add_channels:
  - {system: log, after: a, channels: [{name: c, size: 1}]}
  - {system: log, before: a, channels: [{name: z, size: 1}]}
)");
  EXPECT_EQ(n["name"].Scalar(), "variant");
  EXPECT_EQ(Names(n["systems"]), (std::vector<std::string>{"src", "inner", "log", "gain2"}));
  // Removing gain took its two connections with it; the one named was removed too.
  EXPECT_EQ(Names(n["connections"]),
            (std::vector<std::string>{"src.y -> gain2.u", "gain2.y -> log.a", "gain2.y -> log.c", "src.y -> log.z"}));
  EXPECT_EQ(n["systems"][1]["diagram"]["systems"][0]["cutoff_hz"].as<double>(), 7.0);
  EXPECT_EQ(Names(n["systems"][2]["channels"]), (std::vector<std::string>{"z", "a", "c", "b"}));
}

TEST_F(SpecOverlay, AChainOfExtendsAppliesInOrder) {
  Write("mid.yaml", "extends: base.yaml\nset: {gain: {k: 5}}\n");
  const YAML::Node n = Resolve("extends: mid.yaml\nset: {gain: {k: 6}}\n");
  EXPECT_EQ(n["systems"][1]["k"].as<double>(), 6.0);
  EXPECT_EQ(n["name"].Scalar(), "base");
}

TEST_F(SpecOverlay, ReferencesToWhatTheBaseLacksAreErrors) {
  EXPECT_THAT(ErrorOf("extends: nosuch.yaml\n"), HasSubstr("cannot read the spec it extends"));
  EXPECT_THAT(ErrorOf("extends: /dev/zero\n"), HasSubstr("cannot read the spec it extends"));
  EXPECT_THAT(ErrorOf("extends: base.yaml\nset: {nosuch: {k: 1}}\n"), HasSubstr("the base spec has no system 'nosuch'"));
  EXPECT_THAT(ErrorOf("extends: base.yaml\nset: {gain/x: {k: 1}}\n"), HasSubstr("system 'gain' is not a nested diagram"));
  EXPECT_THAT(ErrorOf("extends: base.yaml\nset: {gain: {type: Adder}}\n"), HasSubstr("set cannot change a system's 'type'"));
  EXPECT_THAT(ErrorOf("extends: base.yaml\nremove_systems: [nosuch]\n"), HasSubstr("no system 'nosuch'"));
  EXPECT_THAT(ErrorOf("extends: base.yaml\nremove_connections: [gain.y -> log.b]\n"), HasSubstr("no connection 'gain.y -> log.b' to remove"));
  EXPECT_THAT(ErrorOf("extends: base.yaml\nadd_channels: [{system: log, after: q, channels: [{name: c}]}]\n"), HasSubstr("has no channel 'q'"));
  EXPECT_THAT(ErrorOf("extends: base.yaml\nsystems: []\n"), HasSubstr("unknown key 'systems' in a spec that extends another"));
  EXPECT_THAT(ErrorOf("extends: base.yaml\nadd_systems: {a: 1}\n"), HasSubstr("'systems' must be a list"));
  EXPECT_THAT(ErrorOf("extends: overlay.yaml\n"), HasSubstr("deeper than 8 specs"));
  EXPECT_THAT(ErrorOf("extends: [a, b]\n"), HasSubstr("'extends' is the path of a spec file"));
}

}  // namespace
}  // namespace braver
