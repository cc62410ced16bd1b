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

/* A wall, or a solid body, as the leak check and the clamp see it: its exact
 * outline in its own frame (a wall's initial pose, a body's upright frame:
 * that of MpsParticles.r0) and the map there from the world. */
typedef struct {
  MpsSolid        shape;
  const MpsRigid *r;    /* NULL: a fixed wall */
  PetscBool       body; /* the body frame; else the wall's initial frame */
  PetscReal       R[9]; /* body: its rotation to the world */
  PetscInt        layers;
  PetscInt        where; /* wall w, or nsolid + b for body b */
} Outline;

/* The walls, then the solid bodies (a shell's material is thin and holds
 * water on both faces and in its opening; not checked), into o; their count. */
static PetscInt Outlines(const MpsScene *sc, const MpsRigid *rigid, Outline *o)
{
  PetscInt n = 0;
  for (PetscInt w = 0; w < sc->nsolid; w++, n++) {
    const PetscInt g = MpsWallGroup(sc, w);
    o[n].shape       = sc->solid[w];
    o[n].r           = g >= 0 ? &rigid[g] : NULL;
    o[n].body        = PETSC_FALSE;
    o[n].layers      = sc->solid[w].wall_layers;
    o[n].where       = w;
  }
  for (PetscInt b = 0; b < sc->nbody; b++) {
    if (sc->body[b].shell) continue;
    o[n].shape  = MpsBodyOutline(&sc->body[b]);
    o[n].r      = &rigid[b];
    o[n].body   = PETSC_TRUE;
    o[n].layers = sc->body[b].wall_layers;
    o[n].where  = sc->nsolid + b;
    MpsRigidMatrix(&rigid[b], sc->dim, o[n].R);
    n++;
  }
  return n;
}

static void ToOutline(const Outline *o, const PetscReal x[3], PetscReal xl[3])
{
  if (!o->r) {
    for (int d = 0; d < 3; d++) xl[d] = x[d];
  } else if (!o->body) MpsRigidToInitialFrame(o->r, x, xl);
  else {
    const PetscReal *G = o->r->G, *G0 = o->r->G0, *R = o->R;
    for (int i = 0; i < 3; i++) xl[i] = G0[i] + R[i] * (x[0] - G[0]) + R[3 + i] * (x[1] - G[1]) + R[6 + i] * (x[2] - G[2]);
  }
}

static void DirectionToWorld(const Outline *o, const PetscReal nl[3], PetscReal n[3])
{
  if (!o->r) {
    for (int d = 0; d < 3; d++) n[d] = nl[d];
  } else if (!o->body) MpsRigidDirectionToWorld(o->r, nl, n);
  else
    for (int i = 0; i < 3; i++) n[i] = o->R[3 * i] * nl[0] + o->R[3 * i + 1] * nl[1] + o->R[3 * i + 2] * nl[2];
}

PetscErrorCode MpsWallLeaks(const MpsScene *sc, const MpsRigid *rigid, const MpsParticles *P, PetscInt *nleak, PetscInt64 *id, PetscInt *wall)
{
  Outline *o;

  PetscFunctionBegin;
  PetscCall(PetscMalloc1(sc->nsolid + sc->nbody, &o));
  const PetscInt no = Outlines(sc, rigid, o);
  *nleak = 0;
  *id    = -1;
  *wall  = -1;
  for (PetscInt i = 0; i < P->nown; i++) {
    if (P->kind[i] != MPS_FLUID) continue;
    for (PetscInt w = 0; w < no; w++) {
      PetscReal xl[3];
      ToOutline(&o[w], &P->x[3 * i], xl);
      if (!(MpsSolidSignedDepth(&o[w].shape, sc->dim, xl) > o[w].layers * sc->l0)) continue;
      if (!(*nleak)++) *id = P->id[i], *wall = o[w].where;
    }
  }
  PetscCall(PetscFree(o));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsWallClamp(const MpsScene *sc, const MpsRigid *rigid, MpsParticles *P, PetscReal e, PetscInt *nclamp)
{
  const PetscReal h = 1e-4 * sc->l0;
  Outline        *o;

  PetscFunctionBegin;
  PetscCall(PetscMalloc1(sc->nsolid + sc->nbody, &o));
  const PetscInt no = Outlines(sc, rigid, o);
  *nclamp = 0;
  for (PetscInt i = 0; i < P->nown; i++) {
    if (P->kind[i] != MPS_FLUID) continue;
    PetscReal *x = &P->x[3 * i], *v = &P->v[3 * i];
    for (PetscInt w = 0; w < no; w++) {
      PetscReal xl[3], nl[3], n[3], vw[3] = {0, 0, 0};
      ToOutline(&o[w], x, xl);
      const PetscReal depth = MpsSolidSignedDepth(&o[w].shape, sc->dim, xl);
      if (!(depth > 0) || !MpsSolidOutwardNormal(&o[w].shape, sc->dim, xl, h, nl)) continue;
      DirectionToWorld(&o[w], nl, n);
      if (o[w].r) MpsRigidPointVelocity(o[w].r, x, vw);
      const PetscReal un = (v[0] - vw[0]) * n[0] + (v[1] - vw[1]) * n[1] + (v[2] - vw[2]) * n[2];
      for (int d = 0; d < 3; d++) {
        x[d] += depth * n[d];
        if (un < 0) v[d] -= (1 + e) * un * n[d];
      }
      (*nclamp)++;
    }
  }
  PetscCall(PetscFree(o));
  PetscFunctionReturn(PETSC_SUCCESS);
}
