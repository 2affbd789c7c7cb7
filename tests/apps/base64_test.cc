// Base64 against RFC 4648's test vectors (section 10).
#include "apps/base64.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <string>

namespace braver {
namespace {

TEST(Base64, Rfc4648Vectors) {
  const std::pair<std::string, std::string> v[] = {{"", ""},         {"f", "Zg=="},         {"fo", "Zm8="},
                                                   {"foo", "Zm9v"}, {"foob", "Zm9vYg=="}, {"fooba", "Zm9vYmE="},
                                                   {"foobar", "Zm9vYmFy"}};
  for (const auto& [in, out] : v) EXPECT_EQ(Base64(in.data(), in.size()), out) << in;
}

TEST(Base64, HighBytesAndAFloat) {
  const unsigned char bytes[] = {0xff, 0xfe, 0xfd};
  EXPECT_EQ(Base64(bytes, 3), "//79");
  const float one = 1.0f;  // 0x3f800000, little-endian bytes 00 00 80 3f
  EXPECT_EQ(Base64(&one, sizeof one), "AACAPw==");
}

}  // namespace
}  // namespace braver
