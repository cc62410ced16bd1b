#pragma once
#include "mps_compat.h"
/* The pressure Poisson equation: a global MPIAIJ matrix (rows = owned
 * unknowns), solved with KSP under the options prefix ppe_ (default CG +
 * GAMG), warm started from the particles' previous pressure. */
#include <petscksp.h>
#include "mps_halo.h"
#include "mps_operators.h"
#include "mps_scene.h"

typedef struct {
  MPI_Comm           comm;
  KSP                ksp;
  Mat                A;
  Vec                b, p;
  PetscInt           nlocal, nglobal;
  PetscInt           its;
  PetscReal          rnorm;
  KSPConvergedReason reason;
} MpsPPE;

PetscErrorCode MpsPPECreate(MPI_Comm, MpsPPE *);
PetscErrorCode MpsPPEDestroy(MpsPPE *);
/* Numbers the unknowns (owned fluid and wall particles off the surface),
 * shares the numbers with ghosts, assembles A and b. */
PetscErrorCode MpsPPEAssemble(MpsPPE *, const MpsScene *, const MpsOperatorConstants *, const MpsNeighbours *, MpsParticles *, MpsHalo *, PetscReal dt);
/* Solves and scatters the pressure to the particles (ghosts refreshed). */
PetscErrorCode MpsPPESolve(MpsPPE *, const MpsScene *, MpsParticles *, MpsHalo *);
