// NamedRegistry: names are checked, order is kept, references stay valid as entries are added,
// unknown names list the known ones.
#include "systems/framework/named_registry.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace braver {
namespace {

struct Thing {
  std::string name, summary;
  int value = 0;
};

TEST(NamedRegistry, KeepsRegistrationOrderAndStableReferences) {
  NamedRegistry<Thing> r("thing");
  const Thing& first = r.Register({"zeta", "last letter", 1});
  for (int i = 0; i < 100; ++i) r.Register({"t" + std::to_string(i), "filler", i});
  EXPECT_EQ(&first, r.Find("zeta"));  // not moved by the later registrations
  EXPECT_EQ(first.value, 1);
  EXPECT_EQ(r.NameList().front(), "zeta");
  EXPECT_EQ(r.NameList().back(), "t99");
  EXPECT_EQ(r.Find("nosuch"), nullptr);
}

TEST(NamedRegistry, UnknownAndBadNamesAreClearErrors) {
  NamedRegistry<Thing> r("thing");
  r.Register({"a", "first"});
  r.Register({"b-2", "second"});
  EXPECT_EQ(r.Names(", "), "a, b-2");
  try {
    r.Get("c");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown thing 'c'; known: a, b-2");
  }
  for (const char* bad : {"", "A", "1a", "a b", "a.b", "a:b"}) EXPECT_THROW(r.Register({bad, "s"}), InputError) << bad;
  EXPECT_THROW(r.Register({"a", "again"}), InputError);
  EXPECT_THROW(r.Register({"c", ""}), InputError);
}

}  // namespace
}  // namespace braver
