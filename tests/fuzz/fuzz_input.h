#pragma once
// The contract every fuzz harness checks: a parser fed any bytes either returns a valid result or
// throws braver::InputError (exit status 2 with a message). Anything else (another exception, a
// crash, a sanitizer report, a hang, a leak, a non-finite number in a parsed result) is a bug:
// the harness aborts and libFuzzer keeps the input.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "systems/framework/input_error.h"

namespace braver::fuzz {

inline std::string Text(const std::uint8_t* data, std::size_t size) { return std::string(reinterpret_cast<const char*>(data), size); }

// Runs `parse`; an InputError is a fine answer, any other exception aborts with its message.
template <class F>
void ExpectParsesOrInputError(F parse) {
  try {
    parse();
  } catch (const InputError&) {
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz: an exception other than InputError escaped: %s\n", e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "fuzz: a non-std exception escaped\n");
    std::abort();
  }
}

// Aborts with `what` unless `ok` (a claim about a successfully parsed result).
inline void Check(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "fuzz: %s\n", what);
  std::abort();
}

}  // namespace braver::fuzz
