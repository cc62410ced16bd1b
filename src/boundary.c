#include "mps_boundary.h"
#include "mps_geometry.h"
#include "mps_kernel.h"

PetscErrorCode MpsFreeSurface(const MpsOperatorConstants *k, MpsParticles *P, const PetscInt count[], PetscReal beta, PetscReal ratio)
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscBool low = (PetscBool)(P->n[i] < beta * k->n0 && count[i] < ratio * k->count0);
    P->flag[i]          = (P->kind[i] != MPS_DUMMY && low) ? MPS_SURFACE : MPS_INNER;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscReal MpsSurfacePressureHydrostatic(const MpsOperatorConstants *k, const MpsNeighbours *nb, const MpsParticles *P, PetscReal rho, const PetscReal g[3], PetscInt i)
{
  PetscReal s[3] = {0, 0, 0}, len, gn = 0;
  for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
    const PetscInt j = nb->idx[q];
    if (P->kind[j] == MPS_DUMMY) continue;
    const PetscReal w = MpsKernelW(PetscSqrtReal(MpsDist2(&P->x[3 * i], &P->x[3 * j])), k->re_n);
    for (int d = 0; d < 3; d++) s[d] += w * (P->x[3 * j + d] - P->x[3 * i + d]);
  }
  len = PetscSqrtReal(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
  if (!(len > 0)) return 0;
  for (int d = 0; d < 3; d++) gn += g[d] * s[d] / len;
  return 0.5 * rho * k->l0 * PetscMax(gn, 0);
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

PetscErrorCode MpsWallClamp(const MpsScene *sc, const MpsRigid *rigid, MpsParticles *P, PetscReal e, PetscInt *nclamp)
{
  const PetscReal h = 1e-4 * sc->l0;
  PetscInt        wgroup[64];

  PetscFunctionBegin;
  for (PetscInt w = 0; w < sc->nsolid; w++) wgroup[w] = MpsWallGroup(sc, w);
  *nclamp = 0;
  for (PetscInt i = 0; i < P->nown; i++) {
    if (P->kind[i] != MPS_FLUID) continue;
    PetscReal *x = &P->x[3 * i], *v = &P->v[3 * i];
    for (PetscInt w = 0; w < sc->nsolid; w++) {
      const MpsRigid *rw = wgroup[w] >= 0 ? &rigid[wgroup[w]] : NULL;
      PetscReal       xl[3], nl[3], n[3], vw[3] = {0, 0, 0};
      if (rw) MpsRigidToInitialFrame(rw, x, xl);
      else PetscCall(PetscArraycpy(xl, x, 3));
      const PetscReal depth = MpsSolidSignedDepth(&sc->solid[w], sc->dim, xl);
      if (!(depth > 0) || !MpsSolidOutwardNormal(&sc->solid[w], sc->dim, xl, h, nl)) continue;
      if (rw) {
        MpsRigidDirectionToWorld(rw, nl, n);
        MpsRigidPointVelocity(rw, x, vw);
      } else PetscCall(PetscArraycpy(n, nl, 3));
      const PetscReal un = (v[0] - vw[0]) * n[0] + (v[1] - vw[1]) * n[1] + (v[2] - vw[2]) * n[2];
      for (int d = 0; d < 3; d++) {
        x[d] += depth * n[d];
        if (un < 0) v[d] -= (1 + e) * un * n[d];
      }
      (*nclamp)++;
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}
