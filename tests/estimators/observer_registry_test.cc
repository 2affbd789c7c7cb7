// ObserverRegistry: specs parse into entries and values with the log names the walk logs, bad
// specs are errors naming the spec, the parameter and the forms, and a builder that breaks the
// port contract is refused with the port it lacks.
#include "systems/estimators/observer_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "systems/estimators/wrench_mux.h"
#include "systems/framework/diagram_builder.h"
#include "systems/framework/input_error.h"

namespace braver {
namespace {

using testing::HasSubstr;

std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(ObserverRegistry, TheBuiltInsInTheOrderUsersSeeThem) {
  EXPECT_EQ(Observers().Names(","), "proposed,lowlag,gm");
  EXPECT_EQ(Observers().Forms(), "proposed | lowlag | gm[:cutoff_hz]");
  EXPECT_TRUE(Observers().Get("proposed").reads_imu);
  EXPECT_TRUE(Observers().Get("lowlag").reads_imu);
  EXPECT_FALSE(Observers().Get("gm").reads_imu);
  EXPECT_TRUE(Observers().Get("proposed").paper);
  EXPECT_FALSE(Observers().Get("lowlag").paper);
}

TEST(ObserverRegistry, SpecsParseToLogNames) {
  const ObserverRegistry& r = Observers();
  EXPECT_EQ(r.Parse("proposed").log_name, "proposed");
  EXPECT_EQ(r.Parse("gm:10").log_name, "gm10");
  EXPECT_EQ(r.Parse("gm").log_name, "gm10");  // the default cut-off
  EXPECT_EQ(r.Parse("gm:0.1").log_name, "gm0.1");
  EXPECT_EQ(r.Parse("gm:0.1").SystemName(), "gm0_1");
  EXPECT_EQ(r.Parse("gm:1e2").log_name, "gm100");
  EXPECT_DOUBLE_EQ(r.Parse("gm:15").values.at(0), 15.0);
}

TEST(ObserverRegistry, BadSpecsNameTheSpecAndTheForms) {
  const ObserverRegistry& r = Observers();
  EXPECT_THAT(ErrorOf([&] { r.Parse("kalman"); }), HasSubstr("unknown observer 'kalman'; use proposed, lowlag, gm[:cutoff_hz]"));
  EXPECT_THAT(ErrorOf([&] { r.Parse("gm:abc"); }), HasSubstr("observer 'gm:abc': parameter 'cutoff_hz' must be a number in Hz, got 'abc'"));
  EXPECT_THAT(ErrorOf([&] { r.Parse("gm:-1"); }), HasSubstr("parameter 'cutoff_hz' = -1 Hz is out of range (0, inf) Hz"));
  EXPECT_THAT(ErrorOf([&] { r.Parse("gm:0"); }), HasSubstr("out of range (0, inf) Hz"));
  EXPECT_THAT(ErrorOf([&] { r.Parse("gm:nan"); }), HasSubstr("cutoff_hz"));
  EXPECT_THAT(ErrorOf([&] { r.Parse("gm:10:3"); }), HasSubstr("gm takes 1 parameter(s), got 2"));
  EXPECT_THAT(ErrorOf([&] { r.Parse("proposed:1"); }), HasSubstr("proposed takes 0 parameter(s), got 1"));
  EXPECT_THAT(ErrorOf([&] { r.Parse(""); }), HasSubstr("unknown observer ''"));
  EXPECT_THAT(ErrorOf([&] { r.Parse("gm:"); }), HasSubstr("must be a number"));
}

TEST(ObserverRegistry, EntriesAreCheckedWhenAdded) {
  ObserverRegistry r;
  auto ok = [](const ObserverSetup&, const std::vector<double>&, const std::string&) { return std::unique_ptr<Diagram>(); };
  EXPECT_THAT(ErrorOf([&] { r.Add({.name = "x", .summary = "s"}); }), HasSubstr("observer 'x' has no builder"));
  EXPECT_THAT(ErrorOf([&] { r.Add({.name = "X", .summary = "s", .build = ok}); }), HasSubstr("name 'X' is malformed"));
  EXPECT_THAT(ErrorOf([&] { r.Add({.name = "x", .summary = "", .build = ok}); }), HasSubstr("needs a one-line summary"));
  EXPECT_THAT(ErrorOf([&] { r.Add({.name = "x", .summary = "s", .params = {{.name = "k", .default_value = 2.0, .min = 0.0, .max = 1.0, .doc = "d"}}, .build = ok}); }),
              HasSubstr("parameter 'k' = 2 is out of range [0, 1]"));
  r.Add({.name = "x", .summary = "s", .build = ok});
  EXPECT_THAT(ErrorOf([&] { r.Add({.name = "x", .summary = "s", .build = ok}); }), HasSubstr("observer 'x' is registered twice"));
  EXPECT_THAT(ErrorOf([&] { r.Build(r.Parse("x"), {}); }), HasSubstr("its builder returned no diagram"));
}

// A diagram that has every contract port but `wrench`: the registry names the missing port.
TEST(ObserverRegistry, ABuilderBreakingThePortContractIsRefused) {
  ObserverRegistry r;
  r.Add({.name = "half",
         .summary = "a force and torque without the wrench",
         .build = [](const ObserverSetup& s, const std::vector<double>&, const std::string& name) {
           DiagramBuilder b(name);
           auto& mux = b.Add<WrenchMux>("mux", s.period_s);
           b.ExportInput(mux.force(), "f");
           b.ExportInput(mux.torque(), "t");
           b.ExportOutput(mux.wrench(), "w");
           return b.Build();
         }});
  EXPECT_THAT(ErrorOf([&] { r.Build(r.Parse("half"), {}); }),
              testing::AllOf(HasSubstr("observer 'half' breaks the observer port contract"), HasSubstr("model")));
}

}  // namespace
}  // namespace braver
