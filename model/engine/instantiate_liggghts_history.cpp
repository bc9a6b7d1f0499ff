// Stepper instantiations for the tangential model `liggghts_history`.
#include "run_with_model.h"

namespace demv {
DEMV_INSTANTIATE_MODEL(LiggghtsHistoryTangential)
}
