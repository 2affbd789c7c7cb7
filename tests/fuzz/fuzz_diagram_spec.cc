// libFuzzer harness: diagram specs (braver graph SPEC.yaml, diagrams/specs/*.yaml) built against
// the whole block library, systems/framework/diagram_spec.h. A spec that builds must make a
// diagram whose context can be created.
#include "diagrams/block_library.h"
#include "systems/framework/diagram_context.h"
#include "systems/framework/diagram_spec.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace braver;
  static const BlockRegistry library = MakeBlockLibrary();
  const std::string text = fuzz::Text(data, size);
  fuzz::ExpectParsesOrInputError([&] {
    const std::unique_ptr<Diagram> d = BuildDiagramFromSpecText(text, "fuzz.yaml", library);
    fuzz::Check(d != nullptr, "a spec built a null diagram");
    DiagramContext ctx(*d);
  });
  return 0;
}
