#include "mps_particles.h"

PetscErrorCode MpsParticlesCreate(MpsParticles *P)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(P, sizeof(*P)));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Grows every array to at least cap slots, keeping the contents. */
PetscErrorCode MpsParticlesReserve(MpsParticles *P, PetscInt cap)
{
  PetscFunctionBegin;
  if (cap <= P->cap) PetscFunctionReturn(PETSC_SUCCESS);
  cap = PetscMax(cap, P->cap + P->cap / 2 + 16);
  PetscCall(PetscRealloc(sizeof(PetscReal) * 3 * cap, &P->x));
  PetscCall(PetscRealloc(sizeof(PetscReal) * 3 * cap, &P->v));
  PetscCall(PetscRealloc(sizeof(PetscReal) * cap, &P->p));
  PetscCall(PetscRealloc(sizeof(PetscReal) * cap, &P->n));
  PetscCall(PetscRealloc(sizeof(PetscInt) * cap, &P->kind));
  PetscCall(PetscRealloc(sizeof(PetscInt) * cap, &P->flag));
  PetscCall(PetscRealloc(sizeof(PetscInt) * cap, &P->gidx));
  PetscCall(PetscRealloc(sizeof(PetscInt64) * cap, &P->id));
  if (P->rigid) {
    PetscCall(PetscRealloc(sizeof(PetscInt) * cap, &P->group));
    PetscCall(PetscRealloc(sizeof(PetscReal) * 3 * cap, &P->r0));
    PetscCall(PetscRealloc(sizeof(PetscReal) * 3 * cap, &P->nrm));
  }
  P->cap = cap;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsParticlesAppend(MpsParticles *P, const PetscReal x[3], const PetscReal v[3], PetscInt kind, PetscInt64 id)
{
  PetscFunctionBegin;
  PetscCheck(P->nghost == 0, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONGSTATE, "append owned particles before ghosts are built");
  PetscCall(MpsParticlesReserve(P, P->nown + 1));
  const PetscInt i = P->nown++;
  for (int d = 0; d < 3; d++) {
    P->x[3 * i + d] = x[d];
    P->v[3 * i + d] = v[d];
  }
  P->p[i]    = 0;
  P->n[i]    = 0;
  P->kind[i] = kind;
  P->flag[i] = MPS_INNER;
  P->gidx[i] = -1;
  P->id[i]   = id;
  if (P->rigid) {
    const PetscReal z[3] = {0, 0, 0};
    MpsParticlesSetRigid(P, i, -1, z, z);
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

void MpsParticlesSetRigid(MpsParticles *P, PetscInt i, PetscInt group, const PetscReal r0[3], const PetscReal nrm[3])
{
  P->group[i] = group;
  for (int d = 0; d < 3; d++) {
    P->r0[3 * i + d]  = r0[d];
    P->nrm[3 * i + d] = nrm[d];
  }
}

PetscErrorCode MpsParticlesDestroy(MpsParticles *P)
{
  PetscFunctionBegin;
  PetscCall(PetscFree(P->x));
  PetscCall(PetscFree(P->v));
  PetscCall(PetscFree(P->p));
  PetscCall(PetscFree(P->n));
  PetscCall(PetscFree(P->kind));
  PetscCall(PetscFree(P->flag));
  PetscCall(PetscFree(P->gidx));
  PetscCall(PetscFree(P->id));
  PetscCall(PetscFree(P->group));
  PetscCall(PetscFree(P->r0));
  PetscCall(PetscFree(P->nrm));
  PetscCall(MpsParticlesCreate(P));
  PetscFunctionReturn(PETSC_SUCCESS);
}

