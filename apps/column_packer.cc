#include "apps/column_packer.h"

#include <zlib.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "apps/base64.h"

namespace braver {

bool ColumnPacker::FitsFloat(double x) {
  const double a = std::fabs(x);
  return !std::isfinite(x) || a == 0.0 ||
         (a <= std::numeric_limits<float>::max() && a >= std::numeric_limits<float>::min());
}

template <typename Word>
void ColumnPacker::AppendPlanes(const std::vector<Word>& bits) {
  const std::size_t n = bits.size(), at = payload_.size();
  payload_.resize(at + n * sizeof(Word));
  Word previous = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const Word d = static_cast<Word>(bits[i] - previous);  // unsigned: wraps mod 2^(8 w)
    previous = bits[i];
    for (std::size_t k = 0; k < sizeof(Word); ++k) payload_[at + k * n + i] = static_cast<std::uint8_t>(d >> (8 * k));
  }
}

ColumnPacker::Encoding ColumnPacker::Add(const std::vector<double>& v, bool as_double) {
  bool constant = !v.empty() && std::isfinite(v[0]) && !as_double;
  bool fits = true;
  for (const double x : v) {
    constant = constant && std::memcmp(&x, &v[0], sizeof x) == 0;
    fits = fits && FitsFloat(x);
  }
  if (constant) return Encoding::kConst;
  if (as_double || !fits) {
    std::vector<std::uint64_t> bits(v.size());
    std::memcpy(bits.data(), v.data(), v.size() * sizeof(double));
    AppendPlanes(bits);
    return Encoding::kFloat64;
  }
  std::vector<std::uint32_t> bits(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    const float f = static_cast<float>(v[i]);
    std::memcpy(&bits[i], &f, sizeof f);
  }
  AppendPlanes(bits);
  return Encoding::kFloat32;
}

std::string ColumnPacker::Base64Deflated() const {
  uLongf size = compressBound(payload_.size());
  std::vector<Bytef> out(size);
  const int rc = compress2(out.data(), &size, payload_.data(), payload_.size(), 6);
  if (rc != Z_OK) throw std::runtime_error("zlib compress2 failed (" + std::to_string(rc) + ") packing the replay page's log");
  return Base64(out.data(), size);
}

}  // namespace braver
