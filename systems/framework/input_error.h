#pragma once
// InputError: the one exception type for bad input from a person (a file, a flag, a spec, a
// parameter out of range). Its message names the thing that is wrong and says how to fix it.
// The command-line program turns it into exit status 2; anything else is a bug (exit 1).
#include <stdexcept>
#include <string>

namespace braver {

class InputError : public std::runtime_error {
 public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace braver
