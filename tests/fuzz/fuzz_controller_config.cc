// libFuzzer harness: the controller configuration YAML (run walk --config FILE),
// diagrams/controller_config_file.h. A file that loads must give a configuration that passes its
// own checks (CheckControllerConfig).
#include "diagrams/controller_config_file.h"
#include "systems/controllers/controller_config_check.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace braver;
  const std::string text = fuzz::Text(data, size);
  fuzz::ExpectParsesOrInputError([&] {
    ControllerConfig c;
    LoadControllerConfigText(text, "fuzz.yaml", &c);
    try {
      CheckControllerConfig(c, kControllerBaseStepS);
    } catch (const InputError&) {
      fuzz::Check(false, "a loaded configuration fails its own checks");
    }
  });
  return 0;
}
