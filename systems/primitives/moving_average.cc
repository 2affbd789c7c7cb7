#include "systems/primitives/moving_average.h"

namespace braver {

template class MovingAverage<1>;
template class MovingAverage<2>;
template class MovingAverage<3>;
template class MovingAverage<6>;
template class MovingAverage<12>;

}  // namespace braver
