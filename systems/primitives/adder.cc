#include "systems/primitives/adder.h"

namespace braver {

template class Adder<1>;
template class Adder<2>;
template class Adder<3>;
template class Adder<6>;
template class Adder<12>;

}  // namespace braver
