// libFuzzer harness: the disturbance grammar (--disturbance KIND:AXIS:SHAPE[:key=value...]) and
// the load grammar (--load cart...|box...), plants/disturbance_spec.h. A parsed disturbance must
// be finite at every time and read back from its canonical text to the same values.
#include <cmath>

#include "plants/disturbance_spec.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace braver;
  const std::string text = fuzz::Text(data, size);
  fuzz::ExpectParsesOrInputError([&] {
    const DisturbanceSpec d = DisturbanceSpec::Parse(text);
    const DisturbanceSpec again = DisturbanceSpec::Parse(d.ToString());
    for (double t : {0.0, 0.002, 0.5, 1.0, 3.7, 12.0, 600.0}) {
      const DisturbanceSpec::Vector6 w = d.Wrench(t);
      fuzz::Check(w.allFinite(), "a parsed disturbance is not finite");
      fuzz::Check(again.Wrench(t) == w, "ToString() does not read back to the same disturbance");
    }
  });
  fuzz::ExpectParsesOrInputError([&] {
    PlantConfig c;
    ApplyLoadSpec(text, &c);
  });
  return 0;
}
