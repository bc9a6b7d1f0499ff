// Stepper instantiations for the tangential model `lammps_linear_history`.
#include "run_with_model.h"

namespace demv {
DEMV_INSTANTIATE_MODEL(LammpsLinearHistoryTangential)
}
