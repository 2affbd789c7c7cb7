// DataPath: the data folder from BRAVER_DATA_DIR, else the build's source tree (a test binary is
// not under an install prefix); a BRAVER_DATA_DIR that is not a folder is an InputError naming it.
#include "systems/framework/data_path.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "systems/framework/input_error.h"

namespace braver {
namespace {

class DataPathTest : public ::testing::Test {
 protected:
  void TearDown() override { unsetenv("BRAVER_DATA_DIR"); }
};

TEST_F(DataPathTest, WithoutTheVariableTheSourceTreeHoldsTheData) {
  unsetenv("BRAVER_DATA_DIR");
  EXPECT_TRUE(std::filesystem::is_regular_file(DataPath("plants/models/braver.urdf")));
  EXPECT_TRUE(std::filesystem::is_regular_file(DataPath("diagrams/config/controller.yaml")));
  EXPECT_TRUE(std::filesystem::is_regular_file(DataPath("scripts/plot_log.py")));
}

TEST_F(DataPathTest, TheVariableWinsAndATrailingSlashIsDropped) {
  const std::string dir = testing::TempDir() + "/braver_data_dir";
  std::filesystem::create_directories(dir);
  setenv("BRAVER_DATA_DIR", (dir + "/").c_str(), 1);
  EXPECT_EQ(DataDir(), dir);
  EXPECT_EQ(DataPath("plants/models/x.urdf"), dir + "/plants/models/x.urdf");
  setenv("BRAVER_DATA_DIR", "", 1);  // empty: as if unset
  EXPECT_NE(DataDir(), dir);
}

TEST_F(DataPathTest, AVariableThatIsNotAFolderIsAnErrorNamingIt) {
  setenv("BRAVER_DATA_DIR", "/nonexistent/braver/data", 1);
  try {
    DataDir();
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), testing::HasSubstr("BRAVER_DATA_DIR='/nonexistent/braver/data' is not a folder"));
  }
}

}  // namespace
}  // namespace braver
