// ColumnPacker against an independent decoder written here from the format in column_packer.h:
// base64 decode, zlib's uncompress, gather the byte planes, prefix-sum mod 2^(8 w); the values
// come back bit for bit (float32 of each value, or the double itself).
#include "apps/column_packer.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

namespace braver {
namespace {

std::vector<std::uint8_t> FromBase64(const std::string& s) {
  const std::string alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::vector<std::uint8_t> out;
  std::uint32_t acc = 0;
  int bits = 0;
  for (const char c : s) {
    if (c == '=') break;
    acc = (acc << 6) | static_cast<std::uint32_t>(alphabet.find(c));
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<std::uint8_t>(acc >> bits));
    }
  }
  return out;
}

std::vector<std::uint8_t> Inflate(const std::string& base64, std::size_t size) {
  const std::vector<std::uint8_t> z = FromBase64(base64);
  std::vector<std::uint8_t> out(size + 1);
  uLongf n = out.size();
  EXPECT_EQ(uncompress(out.data(), &n, z.data(), z.size()), Z_OK);
  out.resize(n);
  return out;
}

// The w-byte words of one column of n rows at `at`, delta-decoded.
template <typename Word>
std::vector<Word> Unpack(const std::vector<std::uint8_t>& p, std::size_t at, std::size_t n) {
  std::vector<Word> w(n);
  Word sum = 0;
  for (std::size_t i = 0; i < n; ++i) {
    Word d = 0;
    for (std::size_t k = 0; k < sizeof(Word); ++k) d |= static_cast<Word>(p[at + k * n + i]) << (8 * k);
    sum = static_cast<Word>(sum + d);
    w[i] = sum;
  }
  return w;
}

TEST(ColumnPacker, FloatAndDoubleColumnsComeBackBitForBit) {
  const std::size_t n = 1000;
  std::vector<double> time(n), smooth(n), rough(n), tiny(n);
  for (std::size_t i = 0; i < n; ++i) {
    time[i] = 0.002 * i;
    smooth[i] = -3.0 + std::sin(0.01 * i);  // crosses no sign: bits fall and rise (the delta wraps)
    rough[i] = (i % 7 == 0 ? -1.0 : 1.0) * std::exp(0.013 * i) * 1e-3;
    tiny[i] = i == 5 ? 1e-300 : 0.5;        // a float cannot hold 1e-300: stored as double
  }
  rough[3] = std::numeric_limits<double>::quiet_NaN();
  rough[4] = -std::numeric_limits<double>::infinity();
  ColumnPacker p;
  EXPECT_EQ(p.Add(time, true), ColumnPacker::Encoding::kFloat64);
  EXPECT_EQ(p.Add(smooth), ColumnPacker::Encoding::kFloat32);
  EXPECT_EQ(p.Add(rough), ColumnPacker::Encoding::kFloat32);
  EXPECT_EQ(p.Add(tiny), ColumnPacker::Encoding::kFloat64);
  const std::vector<std::uint8_t> payload = Inflate(p.Base64Deflated(), 3 * n * 8);
  ASSERT_EQ(payload.size(), n * (8 + 4 + 4 + 8));
  EXPECT_EQ(payload, p.payload());
  const auto t = Unpack<std::uint64_t>(payload, 0, n);
  const auto s = Unpack<std::uint32_t>(payload, 8 * n, n);
  const auto r = Unpack<std::uint32_t>(payload, 12 * n, n);
  const auto y = Unpack<std::uint64_t>(payload, 16 * n, n);
  for (std::size_t i = 0; i < n; ++i) {
    double td, yd;
    float sf, rf;
    std::memcpy(&td, &t[i], 8);
    std::memcpy(&yd, &y[i], 8);
    std::memcpy(&sf, &s[i], 4);
    std::memcpy(&rf, &r[i], 4);
    EXPECT_EQ(td, time[i]);
    EXPECT_EQ(yd, tiny[i]);
    EXPECT_EQ(sf, static_cast<float>(smooth[i]));
    if (std::isnan(rough[i])) EXPECT_TRUE(std::isnan(rf)) << i;
    else EXPECT_EQ(rf, static_cast<float>(rough[i])) << i;
  }
}

TEST(ColumnPacker, AConstantColumnAddsNoBytes) {
  ColumnPacker p;
  EXPECT_EQ(p.Add(std::vector<double>(500, 1.0)), ColumnPacker::Encoding::kConst);
  EXPECT_EQ(p.Add(std::vector<double>(500, std::nan(""))), ColumnPacker::Encoding::kFloat32) << "NaN is no constant";
  EXPECT_EQ(p.payload().size(), 500u * 4);
  EXPECT_EQ(p.Add(std::vector<double>(500, 2.0), true), ColumnPacker::Encoding::kFloat64) << "as_double wins";
}

// What the packing is for: a smooth 500 Hz signal packs to far less than its plain base64.
TEST(ColumnPacker, SmoothSignalsPackSmall) {
  const std::size_t n = 15000;
  std::vector<double> v(n);
  for (std::size_t i = 0; i < n; ++i) v[i] = 0.3 * std::sin(2 * M_PI * 1.7 * 0.002 * i) + 0.01 * std::sin(0.37 * i);
  ColumnPacker p;
  p.Add(v);
  const double plain = 4.0 / 3.0 * n * 4;
  EXPECT_LT(p.Base64Deflated().size(), 0.6 * plain);
}

TEST(ColumnPacker, FitsFloat) {
  EXPECT_TRUE(ColumnPacker::FitsFloat(0.0));
  EXPECT_TRUE(ColumnPacker::FitsFloat(1e-30));
  EXPECT_TRUE(ColumnPacker::FitsFloat(-3e38));
  EXPECT_TRUE(ColumnPacker::FitsFloat(std::numeric_limits<double>::infinity()));
  EXPECT_FALSE(ColumnPacker::FitsFloat(1e-300));
  EXPECT_FALSE(ColumnPacker::FitsFloat(-1e39));
}

}  // namespace
}  // namespace braver
