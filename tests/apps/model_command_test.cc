// `braver model`: JSON output (strictly valid, right sizes, M symmetric positive definite), seeds,
// the --state round trip of a --random output, and the input errors (exit status 2).
#include "apps/app.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <cctype>
#include <fstream>
#include <string>
#include <vector>

namespace braver {
namespace {

int Run(std::vector<std::string> args) {
  args.insert(args.begin(), "braver");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  return RunApp(static_cast<int>(argv.size()), argv.data());
}

struct Output {
  int status;
  std::string out, err;
};

Output RunCaptured(const std::vector<std::string>& args) {
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const int status = Run(args);
  Output o{status, testing::internal::GetCapturedStdout(), ""};
  o.err = testing::internal::GetCapturedStderr();
  return o;
}

std::string WriteFile(const std::string& name, const std::string& text) {
  const std::string path = testing::TempDir() + "/" + name;
  std::ofstream(path) << text;
  return path;
}

// A strict JSON (RFC 8259) syntax check: objects, arrays, strings, numbers, true/false/null.
class JsonChecker {
 public:
  explicit JsonChecker(const std::string& s) : s_(s) {}
  bool Valid() {
    Ws();
    if (!Value()) return false;
    Ws();
    return i_ == s_.size();
  }

 private:
  void Ws() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\n' || s_[i_] == '\t' || s_[i_] == '\r')) ++i_;
  }
  bool Lit(const char* w) {
    const std::string t(w);
    if (s_.compare(i_, t.size(), t) != 0) return false;
    i_ += t.size();
    return true;
  }
  bool Digits() {
    const size_t b = i_;
    while (i_ < s_.size() && std::isdigit(static_cast<unsigned char>(s_[i_]))) ++i_;
    return i_ > b;
  }
  bool Number() {
    if (i_ < s_.size() && s_[i_] == '-') ++i_;
    if (i_ < s_.size() && s_[i_] == '0') {
      ++i_;
    } else if (!Digits()) {
      return false;
    }
    if (i_ < s_.size() && s_[i_] == '.') {
      ++i_;
      if (!Digits()) return false;
    }
    if (i_ < s_.size() && (s_[i_] == 'e' || s_[i_] == 'E')) {
      ++i_;
      if (i_ < s_.size() && (s_[i_] == '+' || s_[i_] == '-')) ++i_;
      if (!Digits()) return false;
    }
    return true;
  }
  bool String() {
    if (s_[i_] != '"') return false;
    for (++i_; i_ < s_.size(); ++i_) {
      if (s_[i_] == '\\') {
        ++i_;
      } else if (s_[i_] == '"') {
        ++i_;
        return true;
      } else if (static_cast<unsigned char>(s_[i_]) < 0x20) {
        return false;
      }
    }
    return false;
  }
  template <class F>
  bool Items(char close, F item) {
    ++i_;
    Ws();
    if (i_ < s_.size() && s_[i_] == close) return ++i_, true;
    while (true) {
      Ws();
      if (!item()) return false;
      Ws();
      if (i_ >= s_.size()) return false;
      if (s_[i_] == close) return ++i_, true;
      if (s_[i_] != ',') return false;
      ++i_;
    }
  }
  bool Value() {
    if (i_ >= s_.size()) return false;
    const char c = s_[i_];
    if (c == '{') {
      return Items('}', [this] {
        if (i_ >= s_.size() || !String()) return false;
        Ws();
        if (i_ >= s_.size() || s_[i_] != ':') return false;
        ++i_;
        Ws();
        return Value();
      });
    }
    if (c == '[') return Items(']', [this] { return Value(); });
    if (c == '"') return String();
    if (c == 't') return Lit("true");
    if (c == 'f') return Lit("false");
    if (c == 'n') return Lit("null");
    return Number();
  }
  const std::string& s_;
  size_t i_ = 0;
};

Eigen::MatrixXd Matrix(const YAML::Node& n) {
  Eigen::MatrixXd m(n.size(), n[0].size());
  for (size_t r = 0; r < n.size(); ++r) {
    EXPECT_EQ(n[r].size(), n[0].size());
    for (size_t c = 0; c < n[r].size(); ++c) m(r, c) = n[r][c].as<double>();
  }
  return m;
}

TEST(ModelCommand, RandomStateIsValidJsonWithTheRightSizes) {
  const Output o = RunCaptured({"model", "--random", "42", "--json"});
  ASSERT_EQ(o.status, 0) << o.err;
  EXPECT_TRUE(JsonChecker(o.out).Valid()) << o.out;
  const YAML::Node j = YAML::Load(o.out);
  EXPECT_EQ(j["q"].size(), 13u);
  EXPECT_EQ(j["v"].size(), 12u);
  EXPECT_EQ(j["h"].size(), 12u);
  EXPECT_EQ(j["com"].size(), 3u);
  for (const char* k : {"p_left_foot", "p_right_foot", "Jdotv_left_foot", "Jdotv_right_foot"}) EXPECT_EQ(j[k].size(), 3u) << k;
  const Eigen::MatrixXd M = Matrix(j["M"]);
  ASSERT_EQ(M.rows(), 12);
  ASSERT_EQ(M.cols(), 12);
  for (const char* k : {"J_com", "J_left_foot", "J_right_foot"}) {
    const Eigen::MatrixXd J = Matrix(j[k]);
    EXPECT_EQ(J.rows(), 3) << k;
    EXPECT_EQ(J.cols(), 12) << k;
  }
  EXPECT_LE((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-14 * M.cwiseAbs().maxCoeff());
  EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success);  // positive definite
  EXPECT_NEAR(j["mass"].as<double>(), 8.6, 0.01);
  EXPECT_NEAR(M(3, 3), j["mass"].as<double>(), 1e-12);  // the linear block is m I
  const std::vector<std::string> names = j["joint_names"].as<std::vector<std::string>>();
  EXPECT_EQ(names, (std::vector<std::string>{"left_abad_joint", "left_hip_joint", "left_knee_joint", "right_abad_joint",
                                             "right_hip_joint", "right_knee_joint"}));
  // A unit quaternion, joints within the URDF limits, velocities in [-1, 1].
  double n2 = 0;
  for (int i = 3; i < 7; ++i) n2 += j["q"][i].as<double>() * j["q"][i].as<double>();
  EXPECT_NEAR(n2, 1.0, 1e-15);
  const double lo[6] = {-0.4, -1.3, 0.5, -0.4, -1.3, 0.5}, hi[6] = {0.4, 1.3, 2.3, 0.4, 1.3, 2.3};
  for (int i = 0; i < 6; ++i) {
    EXPECT_GE(j["q"][7 + i].as<double>(), lo[i]);
    EXPECT_LE(j["q"][7 + i].as<double>(), hi[i]);
  }
  for (int i = 0; i < 12; ++i) EXPECT_LE(std::abs(j["v"][i].as<double>()), 1.0);
}

TEST(ModelCommand, SameSeedSameOutputDifferentSeedDiffers) {
  const Output a = RunCaptured({"model", "--random", "7", "--json"});
  const Output b = RunCaptured({"model", "--random", "7"});
  const Output c = RunCaptured({"model", "--random", "8", "--json"});
  EXPECT_EQ(a.out, b.out);
  EXPECT_NE(a.out, c.out);
}

// The output of --random read back with --state gives the same output, byte for byte (the
// numbers are printed with 17 significant digits).
TEST(ModelCommand, StateRoundTripOfARandomOutput) {
  for (const char* seed : {"1", "2", "123456789"}) {
    const Output a = RunCaptured({"model", "--random", seed, "--json"});
    ASSERT_EQ(a.status, 0);
    const std::string path = WriteFile(std::string("model_") + seed + ".json", a.out);
    const Output b = RunCaptured({"model", "--state", path, "--json"});
    ASSERT_EQ(b.status, 0) << b.err;
    EXPECT_EQ(a.out, b.out) << seed;
  }
}

// At the nominal stance, level, at rest: the left foot is on +y, both feet below the torso, h is
// gravity only (its torso-force part is m g up... i.e. +m g along z) and J-dot v is zero.
TEST(ModelCommand, StanceStateHasTheExpectedGeometry) {
  const std::string path = WriteFile("stance.json",
                                     "{\"q\": [0, 0, 0.382, 1, 0, 0, 0, 0, -0.7, 1.3, 0, -0.7, 1.3],\n"
                                     " \"v\": [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}");
  const Output o = RunCaptured({"model", "--state", path, "--json"});
  ASSERT_EQ(o.status, 0) << o.err;
  const YAML::Node j = YAML::Load(o.out);
  EXPECT_GT(j["p_left_foot"][1].as<double>(), 0.1);
  EXPECT_LT(j["p_right_foot"][1].as<double>(), -0.1);
  EXPECT_NEAR(j["p_left_foot"][2].as<double>(), 0.022, 0.01);  // the foot centre one radius above z = 0
  EXPECT_NEAR(j["h"][5].as<double>(), j["mass"].as<double>() * 9.81, 1e-9);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(j["Jdotv_left_foot"][i].as<double>(), 0.0);
  EXPECT_EQ(j["foot_links"][0].as<std::string>(), "left_foot");
}

TEST(ModelCommand, WrongLengthNamesTheFieldAndTheExpectedLength) {
  const std::string path = WriteFile("short_q.json", "{\"q\": [0, 0, 0.4, 1, 0, 0, 0, 0, 0, 0, 0, 0], \"v\": [0,0,0,0,0,0,0,0,0,0,0,0]}");
  Output o = RunCaptured({"model", "--state", path, "--json"});
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.err, testing::HasSubstr("\"q\" has 12 entries; expected 13"));
  const std::string pv = WriteFile("long_v.json", "{\"q\": [0, 0, 0.4, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0], \"v\": [0,0,0,0,0,0,0,0,0,0,0,0,0]}");
  o = RunCaptured({"model", "--state", pv});
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.err, testing::HasSubstr("\"v\" has 13 entries; expected 12"));
}

TEST(ModelCommand, BadFilesAndArgumentsExitWith2) {
  Output o = RunCaptured({"model", "--state", "/nonexistent/state.json", "--json"});
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.err, testing::HasSubstr("cannot read the state file '/nonexistent/state.json'"));
  o = RunCaptured({"model", "--state", WriteFile("bad.json", "{\"q\": [1, 2,"), "--json"});
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.err, testing::HasSubstr("not valid JSON"));
  o = RunCaptured({"model", "--state", WriteFile("noq.json", "{\"v\": []}")});
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.err, testing::HasSubstr("missing field \"q\""));
  o = RunCaptured({"model", "--state", WriteFile("text.json", "{\"q\": [0, 0, 0, 1, 0, 0, 0, 0, 0, 0, \"x\", 0, 0], \"v\": [0,0,0,0,0,0,0,0,0,0,0,0]}")});
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.err, testing::HasSubstr("entry 10 of \"q\" is not a number"));
  o = RunCaptured({"model", "--state", WriteFile("quat.json", "{\"q\": [0, 0, 0, 2, 0, 0, 0, 0, 0, 0, 0, 0, 0], \"v\": [0,0,0,0,0,0,0,0,0,0,0,0]}")});
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.err, testing::HasSubstr("unit norm"));
  o = RunCaptured({"model", "--json"});
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.err, testing::HasSubstr("--random SEED or --state FILE"));
  EXPECT_EQ(RunCaptured({"model", "--random", "1", "--state", "x.json"}).status, 2);
  EXPECT_EQ(RunCaptured({"model", "--random", "abc"}).status, 2);
  o = RunCaptured({"model", "--random", "1", "--urdf", "/nonexistent/robot.urdf"});
  EXPECT_EQ(o.status, 2);
  EXPECT_THAT(o.err, testing::HasSubstr("/nonexistent/robot.urdf"));
}

TEST(ModelCommand, IsListedInTheHelp) {
  const Output o = RunCaptured({"--help"});
  EXPECT_THAT(o.out, testing::HasSubstr("model"));
}

}  // namespace
}  // namespace braver
