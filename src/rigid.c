#include "mps_rigid.h"

static PetscReal Ramp(PetscReal t, PetscReal tr)
{
  if (tr <= 0 || t >= tr) return 1;
  return t <= 0 ? 0 : 0.5 * (1 - PetscCosReal(PETSC_PI * t / tr));
}

void MpsRigidPrescribed(const MpsRigid *b, PetscReal t, PetscReal *q, PetscReal *qdot)
{
  if (b->nseries) {
    const PetscReal *T = b->series_t, *Q = b->series_q;
    const PetscInt   n = b->nseries;
    PetscInt         lo = 0, hi = n - 1;
    if (t <= T[0] || t >= T[n - 1]) {
      *q    = t <= T[0] ? Q[0] : Q[n - 1];
      *qdot = 0;
      return;
    }
    while (hi - lo > 1) { /* bisection: T[lo] <= t < T[hi] */
      const PetscInt mid = (lo + hi) / 2;
      if (T[mid] <= t) lo = mid;
      else hi = mid;
    }
    *qdot = (Q[hi] - Q[lo]) / (T[hi] - T[lo]);
    *q    = Q[lo] + *qdot * (t - T[lo]);
    return;
  }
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

void MpsRigidToInitialFrame(const MpsRigid *r, const PetscReal x[3], PetscReal xl[3])
{
  const PetscReal th = -(r->theta - r->theta0), c = PetscCosReal(th), s = PetscSinReal(th);
  const PetscReal d[2] = {x[0] - r->G[0], x[1] - r->G[1]};
  xl[0] = r->G0[0] + c * d[0] - s * d[1];
  xl[1] = r->G0[1] + s * d[0] + c * d[1];
  xl[2] = x[2] - r->G[2] + r->G0[2];
}

void MpsRigidDirectionToWorld(const MpsRigid *r, const PetscReal nl[3], PetscReal n[3])
{
  const PetscReal th = r->theta - r->theta0, c = PetscCosReal(th), s = PetscSinReal(th);
  n[0] = c * nl[0] - s * nl[1];
  n[1] = s * nl[0] + c * nl[1];
  n[2] = nl[2];
}

void MpsRigidPointVelocity(const MpsRigid *r, const PetscReal x[3], PetscReal v[3])
{
  v[0] = r->V[0] - r->omega * (x[1] - r->G[1]);
  v[1] = r->V[1] + r->omega * (x[0] - r->G[0]);
  v[2] = r->V[2];
}

void MpsRigidPack(const MpsRigid *r, double v[MPS_RIGID_NSTATE])
{
  for (int d = 0; d < 3; d++) {
    v[d]      = r->G[d];
    v[3 + d]  = r->V[d];
    v[8 + d]  = r->F[d];
    v[12 + d] = r->Fc[d];
    v[16 + d] = r->A[d];
  }
  v[6]  = r->theta;
  v[7]  = r->omega;
  v[11] = r->M;
  v[15] = r->Mc;
}

void MpsRigidUnpack(const double v[MPS_RIGID_NSTATE], MpsRigid *r)
{
  for (int d = 0; d < 3; d++) {
    r->G[d]  = v[d];
    r->V[d]  = v[3 + d];
    r->F[d]  = v[8 + d];
    r->Fc[d] = v[12 + d];
    r->A[d]  = v[16 + d];
  }
  r->theta = v[6];
  r->omega = v[7];
  r->M     = v[11];
  r->Mc    = v[15];
}

PetscErrorCode MpsRigidForces(MPI_Comm comm, PetscInt ng, MpsRigid *b, const MpsParticles *P, PetscInt dim, PetscReal l0, const PetscReal *contact)
{
  const PetscReal dS = dim == 2 ? l0 : l0 * l0;
  PetscReal      *loc, *sum;

  PetscFunctionBegin;
  if (!ng) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscCalloc2(8 * ng, &loc, 8 * ng, &sum));
  if (contact) PetscCall(PetscArraycpy(&loc[4 * ng], contact, 4 * ng));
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
  PetscCallMPI(MPI_Reduce(loc, sum, 8 * ng, MPIU_REAL, MPI_SUM, 0, comm));
  for (PetscInt g = 0; g < ng; g++) {
    const PetscReal *c = &sum[4 * (ng + g)];
    for (int d = 0; d < 3; d++) {
      b[g].F[d]  = sum[4 * g + d];
      b[g].Fc[d] = c[d];
    }
    b[g].M  = sum[4 * g + 3];
    b[g].Mc = c[3];
  }
  PetscCall(PetscFree2(loc, sum));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsRigidAdvance(MPI_Comm comm, PetscInt ng, MpsRigid *b, const PetscReal g[3], PetscReal t, PetscReal dt)
{
  PetscMPIInt rank;
  double     *st;

  PetscFunctionBegin;
  if (!ng) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCallMPI(MPI_Comm_rank(comm, &rank));
  PetscCall(PetscMalloc1(MPS_RIGID_NSTATE * ng, &st));
  if (rank == 0)
    for (PetscInt k = 0; k < ng; k++) {
      MpsRigid *r = &b[k];
      if (r->type == MPS_RIGID_FREE) {
        const PetscReal ma = r->added_mass, Ia = r->inertia * ma / r->mass;
        for (int d = 0; d < 2; d++) {
          const PetscReal a = r->fix[d] ? 0 : (r->F[d] + r->Fc[d] + r->mass * g[d] + ma * r->A[d]) / (r->mass + ma);
          r->A[d] = a;
          r->V[d] += dt * a;
          r->G[d] += dt * r->V[d];
        }
        r->A[2] = r->fix[2] ? 0 : (r->M + r->Mc + Ia * r->A[2]) / (r->inertia + Ia);
        r->omega += dt * r->A[2];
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
      MpsRigidPack(r, &st[MPS_RIGID_NSTATE * k]);
    }
  PetscCallMPI(MPI_Bcast(st, MPS_RIGID_NSTATE * ng, MPI_DOUBLE, 0, comm));
  for (PetscInt k = 0; k < ng; k++) MpsRigidUnpack(&st[MPS_RIGID_NSTATE * k], &b[k]);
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
