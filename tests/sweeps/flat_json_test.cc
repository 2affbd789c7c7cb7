// ReadFlatJson: fields in file order, nesting flattened, null empty, bad files give nothing.
#include "sweeps/flat_json.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

namespace braver {
namespace {

using Field = std::pair<std::string, std::string>;

TEST(FlatJson, FlattensInFileOrder) {
  const std::string path = testing::TempDir() + "/flat.json";
  std::ofstream(path) << "{\"z\": 1.5, \"a\": null, \"s\": \"x, \\\"y\\\"\", \"v\": [1, 2], \"m\": {\"k\": true}}";
  EXPECT_THAT(ReadFlatJson(path), testing::ElementsAre(Field{"z", "1.5"}, Field{"a", ""}, Field{"s", "x, \"y\""},
                                                       Field{"v_0", "1"}, Field{"v_1", "2"}, Field{"m.k", "true"}));
  std::ofstream(path) << "{\"z\": 1.5, \"a";
  EXPECT_TRUE(ReadFlatJson(path).empty());
  EXPECT_TRUE(ReadFlatJson("/nonexistent.json").empty());
}

}  // namespace
}  // namespace braver
