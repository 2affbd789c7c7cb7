#include "systems/primitives/demux.h"

namespace braver {

template class Demux<1>;
template class Demux<2>;
template class Demux<3>;
template class Demux<6>;
template class Demux<12>;

}  // namespace braver
