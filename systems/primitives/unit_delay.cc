#include "systems/primitives/unit_delay.h"

namespace braver {

template class UnitDelay<1>;
template class UnitDelay<2>;
template class UnitDelay<3>;
template class UnitDelay<6>;
template class UnitDelay<12>;

}  // namespace braver
