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

void MpsRigidMatrix(const MpsRigid *r, PetscInt dim, PetscReal R[9])
{
  if (dim == 3) MpsQuaternionMatrix(r->q, R);
  else {
    const PetscReal c = PetscCosReal(r->theta), s = PetscSinReal(r->theta), M2[9] = {c, -s, 0, s, c, 0, 0, 0, 1};
    for (int k = 0; k < 9; k++) R[k] = M2[k];
  }
}

static void Omega3(const MpsRigid *, const PetscReal R[9], PetscReal w[3]);

/* V + w x d: the velocity of the 3D group's point at offset d from G. */
static void Velocity3(const MpsRigid *r, const PetscReal w[3], const PetscReal d[3], PetscReal v[3])
{
  v[0] = r->V[0] + w[1] * d[2] - w[2] * d[1];
  v[1] = r->V[1] + w[2] * d[0] - w[0] * d[2];
  v[2] = r->V[2] + w[0] * d[1] - w[1] * d[0];
}

void MpsRigidPointVelocity(const MpsRigid *r, const PetscReal x[3], PetscReal v[3])
{
  if (r->dim == 3) {
    const PetscReal d[3] = {x[0] - r->G[0], x[1] - r->G[1], x[2] - r->G[2]};
    PetscReal       R[9], w[3];
    MpsQuaternionMatrix(r->q, R);
    Omega3(r, R, w);
    Velocity3(r, w, d, v);
    return;
  }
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
  for (int d = 0; d < 4; d++) v[19 + d] = r->q[d];
  for (int d = 0; d < 3; d++) {
    v[23 + d] = r->L[d];
    v[26 + d] = r->Mv[d];
    v[29 + d] = r->Mcv[d];
    v[32 + d] = r->euler[d];
  }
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
  for (int d = 0; d < 4; d++) r->q[d] = v[19 + d];
  for (int d = 0; d < 3; d++) {
    r->L[d]     = v[23 + d];
    r->Mv[d]    = v[26 + d];
    r->Mcv[d]   = v[29 + d];
    r->euler[d] = v[32 + d];
  }
}

void MpsQuaternionMatrix(const PetscReal q[4], PetscReal R[9])
{
  const PetscReal w = q[0], x = q[1], y = q[2], z = q[3];
  R[0] = 1 - 2 * (y * y + z * z), R[1] = 2 * (x * y - w * z), R[2] = 2 * (x * z + w * y);
  R[3] = 2 * (x * y + w * z), R[4] = 1 - 2 * (x * x + z * z), R[5] = 2 * (y * z - w * x);
  R[6] = 2 * (x * z - w * y), R[7] = 2 * (y * z + w * x), R[8] = 1 - 2 * (x * x + y * y);
}

static void MatVec(const PetscReal R[9], const PetscReal a[3], PetscReal b[3])
{
  for (int i = 0; i < 3; i++) b[i] = R[3 * i] * a[0] + R[3 * i + 1] * a[1] + R[3 * i + 2] * a[2];
}

static void MatTVec(const PetscReal R[9], const PetscReal a[3], PetscReal b[3])
{
  for (int i = 0; i < 3; i++) b[i] = R[i] * a[0] + R[3 + i] * a[1] + R[6 + i] * a[2];
}

/* World angular velocity of a 3D group. */
static void Omega3(const MpsRigid *r, const PetscReal R[9], PetscReal w[3])
{
  const PetscReal wb[3] = {r->L[0] / r->I3[0], r->L[1] / r->I3[1], r->L[2] / r->I3[2]};
  MatVec(R, wb, w);
}

/* Free rotation about body axis k for time h: L turns by -phi about e_k, q by +phi. */
static void RotateAbout(MpsRigid *r, int k, PetscReal h)
{
  const PetscReal phi = r->L[k] / r->I3[k] * h, c = PetscCosReal(phi), s = PetscSinReal(phi);
  const int       a = (k + 1) % 3, b = (k + 2) % 3;
  const PetscReal La = r->L[a], Lb = r->L[b];
  r->L[a] = c * La + s * Lb;
  r->L[b] = -s * La + c * Lb;
  const PetscReal ch = PetscCosReal(0.5 * phi), sh = PetscSinReal(0.5 * phi), e[3] = {k == 0, k == 1, k == 2};
  const PetscReal w = r->q[0], v[3] = {r->q[1], r->q[2], r->q[3]};
  /* q <- q (ch, sh e) */
  r->q[0] = w * ch - sh * (v[0] * e[0] + v[1] * e[1] + v[2] * e[2]);
  r->q[1] = w * sh * e[0] + ch * v[0] + sh * (v[1] * e[2] - v[2] * e[1]);
  r->q[2] = w * sh * e[1] + ch * v[1] + sh * (v[2] * e[0] - v[0] * e[2]);
  r->q[3] = w * sh * e[2] + ch * v[2] + sh * (v[0] * e[1] - v[1] * e[0]);
}

/* Roll (x), pitch (y), yaw (z) of q (z-y-x Tait-Bryan), each kept within pi of its last value. */
static void EulerContinuous(MpsRigid *r)
{
  const PetscReal w = r->q[0], x = r->q[1], y = r->q[2], z = r->q[3];
  const PetscReal sp = PetscMax(-1, PetscMin(1, 2 * (w * y - z * x)));
  PetscReal       e[3] = {PetscAtan2Real(2 * (w * x + y * z), 1 - 2 * (x * x + y * y)), PetscAsinReal(sp), PetscAtan2Real(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))};
  for (int d = 0; d < 3; d++) {
    e[d] += 2 * PETSC_PI * PetscFloorReal((r->euler[d] - e[d]) / (2 * PETSC_PI) + 0.5);
    r->euler[d] = e[d];
  }
}

void MpsRigidInit3(MpsRigid *r, PetscReal heel)
{
  r->dim  = 3;
  r->q[0] = PetscCosReal(0.5 * heel);
  r->q[1] = PetscSinReal(0.5 * heel);
  r->q[2] = r->q[3] = 0;
  r->L[0] = r->L[1] = r->L[2] = 0;
  r->euler[0] = heel;
  r->euler[1] = r->euler[2] = 0;
}

/* Is a degree of freedom marked fixed still held in the step from t? */
static inline PetscBool Held(const MpsRigid *r, PetscBool fixed, PetscReal t)
{
  return (PetscBool)(fixed && (r->release <= 0 || t < r->release));
}

/* Symplectic Euler of the first n coordinates of the centre of gravity under
 * fluid and contact force, gravity and the mooring (horizontal: all but the
 * last coordinate), with the artificial added mass. */
static void Translate(MpsRigid *r, int n, const PetscReal g[3], PetscReal t, PetscReal dt)
{
  const PetscReal ma = r->added_mass;
  for (int d = 0; d < n; d++) {
    const PetscReal moor = d < n - 1 ? -r->mooring * (r->G[d] - r->G0[d]) : 0;
    const PetscReal a    = Held(r, r->fix[d], t) ? 0 : (r->F[d] + r->Fc[d] + r->mass * g[d] + moor + ma * r->A[d]) / (r->mass + ma);
    r->A[d] = a;
    r->V[d] += dt * a;
    r->G[d] += dt * r->V[d];
  }
}

static void Advance3(MpsRigid *r, const PetscReal g[3], PetscReal t, PetscReal dt)
{
  PetscReal R[9], Mb[3];
  Translate(r, 3, g, t, dt);
  if (Held(r, r->fix_rotation, t)) return;
  const PetscReal M[3] = {r->Mv[0] + r->Mcv[0], r->Mv[1] + r->Mcv[1], r->Mv[2] + r->Mcv[2]};
  MpsQuaternionMatrix(r->q, R);
  MatTVec(R, M, Mb);
  for (int d = 0; d < 3; d++) r->L[d] += dt * Mb[d]; /* kick, then the free rotation */
  RotateAbout(r, 0, 0.5 * dt);
  RotateAbout(r, 1, 0.5 * dt);
  RotateAbout(r, 2, dt);
  RotateAbout(r, 1, 0.5 * dt);
  RotateAbout(r, 0, 0.5 * dt);
  const PetscReal n = PetscSqrtReal(r->q[0] * r->q[0] + r->q[1] * r->q[1] + r->q[2] * r->q[2] + r->q[3] * r->q[3]);
  for (int d = 0; d < 4; d++) r->q[d] /= n;
  EulerContinuous(r);
}

PetscErrorCode MpsRigidForces(MPI_Comm comm, PetscInt ng, MpsRigid *b, const MpsParticles *P, const PetscReal *p, PetscInt dim, PetscReal l0, const PetscReal *contact)
{
  const PetscReal dS = dim == 2 ? l0 : l0 * l0;
  PetscReal      *loc, *sum, *R;

  PetscFunctionBegin;
  if (!ng) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscCalloc3(12 * ng, &loc, 12 * ng, &sum, 9 * ng, &R));
  if (contact) PetscCall(PetscArraycpy(&loc[6 * ng], contact, 6 * ng));
  for (PetscInt g = 0; g < ng; g++) MpsRigidMatrix(&b[g], dim, &R[9 * g]);
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscInt g = P->group[i];
    if (g < 0 || P->kind[i] != MPS_WALL || p[i] == 0) continue;
    PetscReal       n[3], f[3], *l = &loc[6 * g];
    const PetscReal r[3] = {P->x[3 * i] - b[g].G[0], P->x[3 * i + 1] - b[g].G[1], P->x[3 * i + 2] - b[g].G[2]};
    MatVec(&R[9 * g], &P->nrm[3 * i], n);
    for (int d = 0; d < 3; d++) f[d] = p[i] * dS * n[d];
    for (int d = 0; d < 3; d++) l[d] += f[d];
    l[3] += r[1] * f[2] - r[2] * f[1];
    l[4] += r[2] * f[0] - r[0] * f[2];
    l[5] += r[0] * f[1] - r[1] * f[0];
  }
  PetscCallMPI(MPI_Reduce(loc, sum, 12 * ng, MPIU_REAL, MPI_SUM, 0, comm));
  for (PetscInt g = 0; g < ng; g++) {
    const PetscReal *f = &sum[6 * g], *c = &sum[6 * (ng + g)];
    for (int d = 0; d < 3; d++) {
      b[g].F[d]   = f[d];
      b[g].Fc[d]  = c[d];
      b[g].Mv[d]  = f[3 + d];
      b[g].Mcv[d] = c[3 + d];
    }
    b[g].M  = f[5]; /* 2D: about the out-of-plane axis */
    b[g].Mc = c[5];
  }
  PetscCall(PetscFree3(loc, sum, R));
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
      if (r->type == MPS_RIGID_FREE && r->dim == 3) Advance3(r, g, t, dt);
      else if (r->type == MPS_RIGID_FREE) {
        Translate(r, 2, g, t, dt);
        r->A[2] = Held(r, r->fix[2], t) ? 0 : (r->M + r->Mc) / r->inertia; /* the added mass acts on translation only */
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
  PetscReal *R, *W;

  PetscFunctionBegin;
  if (!ng) PetscFunctionReturn(PETSC_SUCCESS);
  PetscCall(PetscCalloc2(9 * ng, &R, 3 * ng, &W));
  for (PetscInt g = 0; g < ng; g++)
    if (b[g].dim == 3) {
      MpsQuaternionMatrix(b[g].q, &R[9 * g]);
      Omega3(&b[g], &R[9 * g], &W[3 * g]);
    }
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscInt g = P->group[i];
    if (g < 0) continue;
    const MpsRigid  *r = &b[g];
    const PetscReal *o = &P->r0[3 * i];
    if (r->dim == 3) {
      PetscReal d[3];
      const PetscReal *w = &W[3 * g];
      MatVec(&R[9 * g], o, d);
      for (int k = 0; k < 3; k++) P->x[3 * i + k] = r->G[k] + d[k];
      Velocity3(r, w, d, &P->v[3 * i]);
      continue;
    }
    const PetscReal c = PetscCosReal(r->theta), s = PetscSinReal(r->theta);
    const PetscReal dx = c * o[0] - s * o[1], dy = s * o[0] + c * o[1];
    P->x[3 * i]     = r->G[0] + dx;
    P->x[3 * i + 1] = r->G[1] + dy;
    P->x[3 * i + 2] = r->G[2] + o[2];
    P->v[3 * i]     = r->V[0] - r->omega * dy;
    P->v[3 * i + 1] = r->V[1] + r->omega * dx;
    P->v[3 * i + 2] = r->V[2];
  }
  PetscCall(PetscFree2(R, W));
  PetscFunctionReturn(PETSC_SUCCESS);
}
