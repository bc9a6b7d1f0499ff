// Stepper instantiations for the tangential model `proposed`.
#include "run_with_model.h"

namespace demv {
DEMV_INSTANTIATE_MODEL(ProposedTangential)
}
