// Stepper instantiations for the tangential model `incremental_rescale`.
#include "run_with_model.h"

namespace demv {
DEMV_INSTANTIATE_MODEL(IncrementalRescaleTangential)
}
