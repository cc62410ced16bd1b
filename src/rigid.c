#include "mps_rigid.h"

static PetscReal Ramp(PetscReal t, PetscReal tr)
{
  if (tr <= 0 || t >= tr) return 1;
  return t <= 0 ? 0 : 0.5 * (1 - PetscCosReal(PETSC_PI * t / tr));
}

void MpsRigidPrescribed(const MpsRigid *b, PetscReal t, PetscReal *q, PetscReal *qdot)
{
  const PetscReal w = 2 * PETSC_PI / b->period, r = Ramp(t, b->ramp_time);
  const PetscReal dr = (b->ramp_time > 0 && t > 0 && t < b->ramp_time) ? 0.5 * PETSC_PI / b->ramp_time * PetscSinReal(PETSC_PI * t / b->ramp_time) : 0;
  *q    = b->amp * r * PetscSinReal(w * t);
  *qdot = b->amp * (r * w * PetscCosReal(w * t) + dr * PetscSinReal(w * t));
}

PetscReal MpsPistonStroke(PetscReal H, PetscReal T, PetscReal h, PetscReal g, PetscReal *kh_out)
{
  const PetscReal w = 2 * PETSC_PI / T;
  PetscReal       k = w * w / g; /* deep-water guess, then Newton on w^2 = g k tanh kh */
  for (int it = 0; it < 50; it++) {
    const PetscReal th = PetscTanhReal(k * h), f = g * k * th - w * w;
    const PetscReal df = g * th + g * k * h * (1 - th * th);
    k -= f / df;
  }
  const PetscReal kh = k * h;
  if (kh_out) *kh_out = kh;
  return H * (PetscSinhReal(2 * kh) + 2 * kh) / (2 * (PetscCoshReal(2 * kh) - 1));
}

PetscErrorCode MpsRigidForces(MPI_Comm comm, PetscInt ng, MpsRigid *b, const MpsParticles *P, PetscInt dim, PetscReal l0)
{
  const PetscReal dS = dim == 2 ? l0 : l0 * l0;
  PetscReal      *loc, *sum;

  PetscFunctionBegin;
  if (!ng) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscCalloc2(4 * ng, &loc, 4 * ng, &sum));
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscInt g = P->group[i];
    if (g < 0 || P->kind[i] != MPS_WALL || P->p[i] == 0) continue;
    const PetscReal *n = &P->nrm[3 * i], c = PetscCosReal(b[g].theta), s = PetscSinReal(b[g].theta);
    const PetscReal  f[2] = {P->p[i] * dS * (c * n[0] - s * n[1]), P->p[i] * dS * (s * n[0] + c * n[1])};
    const PetscReal  rx = P->x[3 * i] - b[g].G[0], ry = P->x[3 * i + 1] - b[g].G[1];
    loc[4 * g] += f[0];
    loc[4 * g + 1] += f[1];
    loc[4 * g + 3] += rx * f[1] - ry * f[0];
  }
  PetscCallMPI(MPI_Reduce(loc, sum, 4 * ng, MPIU_REAL, MPI_SUM, 0, comm));
  for (PetscInt g = 0; g < ng; g++) {
    b[g].F[0] = sum[4 * g];
    b[g].F[1] = sum[4 * g + 1];
    b[g].F[2] = sum[4 * g + 2];
    b[g].M    = sum[4 * g + 3];
  }
  PetscCall(PetscFree2(loc, sum));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsRigidAdvance(MPI_Comm comm, PetscInt ng, MpsRigid *b, const PetscReal g[3], PetscReal t, PetscReal dt)
{
  PetscMPIInt rank;
  PetscReal  *st;

  PetscFunctionBegin;
  if (!ng) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(PetscMalloc1(12 * ng, &st));
  if (rank == 0)
    for (PetscInt k = 0; k < ng; k++) {
      MpsRigid *r = &b[k];
      if (r->type == MPS_RIGID_FREE) {
        for (int d = 0; d < 2; d++) {
          const PetscReal a = r->fix[d] ? 0 : r->F[d] / r->mass + g[d];
          r->V[d] += dt * a;
          r->G[d] += dt * r->V[d];
        }
        r->omega += r->fix[2] ? 0 : dt * r->M / r->inertia;
        r->theta += dt * r->omega;
      } else {
        PetscReal q, qd;
        MpsRigidPrescribed(r, t + dt, &q, &qd);
        for (int d = 0; d < 3; d++) {
          r->G[d] = r->G0[d];
          r->V[d] = 0;
        }
        r->theta = r->theta0;
        r->omega = 0;
        if (r->mode == MPS_MOTION_ROLL) {
          r->theta = r->theta0 + q;
          r->omega = qd;
        } else {
          const int d = r->mode == MPS_MOTION_SWAY ? 0 : 1;
          r->G[d] += q;
          r->V[d] = qd;
        }
      }
      PetscCall(PetscArraycpy(&st[12 * k], r->G, 3));
      PetscCall(PetscArraycpy(&st[12 * k + 3], r->V, 3));
      st[12 * k + 6] = r->theta;
      st[12 * k + 7] = r->omega;
      PetscCall(PetscArraycpy(&st[12 * k + 8], r->F, 3));
      st[12 * k + 11] = r->M;
    }
  PetscCallMPI(MPI_Bcast(st, 12 * ng, MPIU_REAL, 0, comm));
  for (PetscInt k = 0; k < ng; k++) {
    MpsRigid *r = &b[k];
    PetscCall(PetscArraycpy(r->G, &st[12 * k], 3));
    PetscCall(PetscArraycpy(r->V, &st[12 * k + 3], 3));
    r->theta = st[12 * k + 6];
    r->omega = st[12 * k + 7];
    PetscCall(PetscArraycpy(r->F, &st[12 * k + 8], 3));
    r->M = st[12 * k + 11];
  }
  PetscCall(PetscFree(st));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsRigidPlace(PetscInt ng, const MpsRigid *b, MpsParticles *P)
{
  PetscFunctionBegin;
  if (!ng) PetscFunctionReturn(PETSC_SUCCESS);
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscInt g = P->group[i];
    if (g < 0) continue;
    const MpsRigid  *r = &b[g];
    const PetscReal  c = PetscCosReal(r->theta), s = PetscSinReal(r->theta), *o = &P->r0[3 * i];
    const PetscReal  dx = c * o[0] - s * o[1], dy = s * o[0] + c * o[1];
    P->x[3 * i]     = r->G[0] + dx;
    P->x[3 * i + 1] = r->G[1] + dy;
    P->x[3 * i + 2] = r->G[2] + o[2];
    P->v[3 * i]     = r->V[0] - r->omega * dy;
    P->v[3 * i + 1] = r->V[1] + r->omega * dx;
    P->v[3 * i + 2] = r->V[2];
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}
