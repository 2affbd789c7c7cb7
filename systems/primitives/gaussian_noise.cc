#include "systems/primitives/gaussian_noise.h"

namespace braver {

template class GaussianNoise<1>;
template class GaussianNoise<2>;
template class GaussianNoise<3>;
template class GaussianNoise<6>;
template class GaussianNoise<12>;

}  // namespace braver
