#include "apps/app.h"

#include <iostream>

namespace braver {
int RunApp(int argc, char** argv) {
  std::cerr << "braver: not yet\n";
  return 1;
}
}  // namespace braver
