#include "systems/primitives/piecewise_linear_source.h"

namespace braver {

template class PiecewiseLinearSource<1>;
template class PiecewiseLinearSource<3>;

}  // namespace braver
