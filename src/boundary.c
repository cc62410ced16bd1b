#include "mps_boundary.h"

PetscErrorCode MpsFreeSurface(const MpsOperatorConstants *k, MpsParticles *P, const PetscInt count[], PetscReal beta, PetscReal ratio)
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscBool low = (PetscBool)(P->n[i] < beta * k->n0 && count[i] < ratio * k->count0);
    P->flag[i]          = (P->kind[i] != MPS_DUMMY && low) ? MPS_SURFACE : MPS_INNER;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}
