#include "systems/primitives/pulse_source.h"

namespace braver {

template class PulseSource<1>;
template class PulseSource<2>;
template class PulseSource<3>;
template class PulseSource<6>;
template class PulseSource<12>;

}  // namespace braver
