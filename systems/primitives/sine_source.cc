#include "systems/primitives/sine_source.h"

namespace braver {

template class SineSource<1>;
template class SineSource<2>;
template class SineSource<3>;
template class SineSource<6>;
template class SineSource<12>;

}  // namespace braver
