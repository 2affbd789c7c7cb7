#pragma once
// ColumnPacker: a log's columns packed for the replay page, losslessly at the precision stored.
// Each column is stored as one of
//   - kConst: every row is one finite value (flags that never change): only that value;
//   - kFloat32: IEEE float (relative rounding <= 6e-8), for every column a float holds;
//   - kFloat64: IEEE double, for the time column and any column a float cannot hold
//     (|x| > 3.4e38 or 0 < |x| < 1.2e-38).
// The float columns' bits, in the order added, form one payload, deflated (zlib format, RFC 1950)
// and written as base64: per column of n rows and width w bytes (4 or 8), with b_i the bits of
// row i as an unsigned w-byte integer,
//   d_0 = b_0,  d_i = b_i - b_{i-1}  (mod 2^(8 w))     (smooth signals: small differences)
// stored as w planes of n bytes, plane k holding byte k (little-endian significance) of every
// d_i (the near-constant high bytes then compress well). The page inverts it: inflate, gather
// the planes, prefix-sum mod 2^(8 w). A 30 s walking log (15,000 rows, 83 columns): 5.4 MB as
// plain base64 floats, ~2.1 MB packed.
#include <cstdint>
#include <string>
#include <vector>

namespace braver {

class ColumnPacker {
 public:
  enum class Encoding { kConst, kFloat32, kFloat64 };

  // Adds a column; `as_double` stores it as kFloat64 whatever its values. Returns its encoding.
  Encoding Add(const std::vector<double>& values, bool as_double = false);
  // base64(deflate(payload)) of the float columns added so far.
  std::string Base64Deflated() const;
  // The payload before deflate (what the page recovers after inflating).
  const std::vector<std::uint8_t>& payload() const { return payload_; }

  // True when a float32 holds x's magnitude (0, inf and NaN included).
  static bool FitsFloat(double x);

 private:
  template <typename Word>
  void AppendPlanes(const std::vector<Word>& bits);
  std::vector<std::uint8_t> payload_;
};

}  // namespace braver
