#include "systems/primitives/mux.h"

namespace braver {

template class Mux<1>;
template class Mux<2>;
template class Mux<3>;
template class Mux<6>;
template class Mux<12>;

}  // namespace braver
