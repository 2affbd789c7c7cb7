#include "systems/primitives/step_source.h"

namespace braver {

template class StepSource<1>;
template class StepSource<2>;
template class StepSource<3>;
template class StepSource<6>;
template class StepSource<12>;

}  // namespace braver
