// driver.cpp — liggghts-demv: the LIGGGHTS 3.8.0 executable with `tangential
// proposed` registered (libdemv_liggghts, register.cpp). Same command line as
// `liggghts` (-in, -var, -log, -screen, ...: LIGGGHTS parses it), same MPI use.
#include <mpi.h>

#include "input.h"
#include "lammps.h"

extern "C" int demv_liggghts_proposed_id();

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  (void)demv_liggghts_proposed_id();  // the registration object is in that library
  auto* lmp = new LAMMPS_NS::LAMMPS(argc, argv, MPI_COMM_WORLD);
  lmp->input->file();
  delete lmp;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Finalize();
  return 0;
}
