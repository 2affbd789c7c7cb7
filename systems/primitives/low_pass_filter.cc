#include "systems/primitives/low_pass_filter.h"

namespace braver {

template class LowPassFilter<1>;
template class LowPassFilter<2>;
template class LowPassFilter<3>;
template class LowPassFilter<6>;
template class LowPassFilter<12>;

}  // namespace braver
