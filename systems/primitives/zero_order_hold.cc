#include "systems/primitives/zero_order_hold.h"

namespace braver {

template class ZeroOrderHold<1>;
template class ZeroOrderHold<2>;
template class ZeroOrderHold<3>;
template class ZeroOrderHold<6>;
template class ZeroOrderHold<12>;

}  // namespace braver
