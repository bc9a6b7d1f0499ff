// Stepper instantiations for the tangential model `lammps_mindlin`.
#include "run_with_model.h"

namespace demv {
DEMV_INSTANTIATE_MODEL(LammpsMindlinTangential)
}
