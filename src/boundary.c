#include "mps_boundary.h"
#include "mps_geometry.h"

PetscErrorCode MpsFreeSurface(const MpsOperatorConstants *k, MpsParticles *P, const PetscInt count[], PetscReal beta, PetscReal ratio)
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscBool low = (PetscBool)(P->n[i] < beta * k->n0 && count[i] < ratio * k->count0);
    P->flag[i]          = (P->kind[i] != MPS_DUMMY && low) ? MPS_SURFACE : MPS_INNER;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsWallLeaks(const MpsScene *sc, const MpsRigid *rigid, const MpsParticles *P, PetscInt *nleak, PetscInt64 *id, PetscInt *wall)
{
  PetscInt wgroup[64];

  PetscFunctionBegin;
  for (PetscInt w = 0; w < sc->nsolid; w++) wgroup[w] = MpsWallGroup(sc, w);
  *nleak = 0;
  *id    = -1;
  *wall  = -1;
  for (PetscInt i = 0; i < P->nown; i++) {
    if (P->kind[i] != MPS_FLUID) continue;
    for (PetscInt w = 0; w < sc->nsolid; w++) {
      const PetscInt g = wgroup[w];
      PetscReal      xl[3];
      if (g >= 0) MpsRigidToInitialFrame(&rigid[g], &P->x[3 * i], xl);
      else PetscCall(PetscArraycpy(xl, &P->x[3 * i], 3));
      if (!(MpsSolidSignedDepth(&sc->solid[w], sc->dim, xl) > sc->solid[w].wall_layers * sc->l0)) continue;
      if (!(*nleak)++) *id = P->id[i], *wall = w;
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}
