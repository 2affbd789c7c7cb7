#pragma once
// Base64 (RFC 4648, standard alphabet, '=' padding) of a byte buffer: 3 bytes -> 4 characters.
#include <cstddef>
#include <string>

namespace braver {
std::string Base64(const void* data, std::size_t bytes);
}
