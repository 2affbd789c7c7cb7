#include "systems/primitives/saturation.h"

namespace braver {

template class Saturation<1>;
template class Saturation<2>;
template class Saturation<3>;
template class Saturation<6>;
template class Saturation<12>;

}  // namespace braver
