#include "systems/primitives/constant.h"

namespace braver {

template class Constant<1>;
template class Constant<2>;
template class Constant<3>;
template class Constant<6>;
template class Constant<12>;

}  // namespace braver
