// Stepper instantiations for the tangential model `none`.
#include "run_with_model.h"

namespace demv {
DEMV_INSTANTIATE_MODEL(NoTangential)
}
