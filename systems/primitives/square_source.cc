#include "systems/primitives/square_source.h"

namespace braver {

template class SquareSource<1>;
template class SquareSource<2>;
template class SquareSource<3>;
template class SquareSource<6>;
template class SquareSource<12>;

}  // namespace braver
