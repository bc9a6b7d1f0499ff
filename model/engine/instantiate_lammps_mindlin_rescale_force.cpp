// Stepper instantiations for the tangential model `lammps_mindlin_rescale_force`.
#include "run_with_model.h"

namespace demv {
DEMV_INSTANTIATE_MODEL(LammpsMindlinRescaleForceTangential)
}
