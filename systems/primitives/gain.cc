#include "systems/primitives/gain.h"

namespace braver {

template class Gain<1>;
template class Gain<2>;
template class Gain<3>;
template class Gain<6>;
template class Gain<12>;

}  // namespace braver
