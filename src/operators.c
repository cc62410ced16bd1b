#include "mps_operators.h"
#include "mps_kernel.h"

PetscErrorCode MpsLatticeConstants(PetscInt dim, PetscReal l0, PetscReal re, PetscReal *n0, PetscReal *lambda0, PetscInt *count)
{
  const PetscInt m  = (PetscInt)PetscCeilReal(re / l0) + 1, mz = dim > 2 ? m : 0;
  PetscReal      sw = 0, sr = 0;
  PetscInt       c  = 0;

  PetscFunctionBegin;
  for (PetscInt k = -mz; k <= mz; k++)
    for (PetscInt j = -m; j <= m; j++)
      for (PetscInt i = -m; i <= m; i++) {
        const PetscReal r = l0 * PetscSqrtReal((PetscReal)(i * i + j * j + k * k)), w = MpsKernelW(r, re);
        if (w <= 0) continue;
        sw += w;
        sr += r * r * w;
        c++;
      }
  if (n0) *n0 = sw;
  if (lambda0) *lambda0 = sr / sw;
  if (count) *count = c;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* sum over the lattice inside re of r^2 re/r^3 = re/r (the hl normalisation) */
static PetscReal LatticeSumHL(PetscInt dim, PetscReal l0, PetscReal re)
{
  const PetscInt m = (PetscInt)PetscCeilReal(re / l0) + 1, mz = dim > 2 ? m : 0;
  PetscReal      s = 0;
  for (PetscInt k = -mz; k <= mz; k++)
    for (PetscInt j = -m; j <= m; j++)
      for (PetscInt i = -m; i <= m; i++) {
        const PetscReal r = l0 * PetscSqrtReal((PetscReal)(i * i + j * j + k * k));
        if (r > 0 && r < re) s += re / r;
      }
  return s;
}

PetscErrorCode MpsOperatorConstantsSetUp(MpsOperatorConstants *k, PetscInt dim, PetscReal l0, PetscReal re_n, PetscReal re_lap, PetscBool hl)
{
  PetscFunctionBegin;
  k->dim    = dim;
  k->l0     = l0;
  k->re_n   = re_n;
  k->re_lap = re_lap;
  k->hl     = hl;
  PetscCall(MpsLatticeConstants(dim, l0, re_n, &k->n0, NULL, &k->count0));
  PetscCall(MpsLatticeConstants(dim, l0, re_lap, &k->n0_lap, &k->lambda0, NULL));
  /* both exact for phi = x^2 on the lattice: sum_j a_ij r_x^2 = 2 */
  k->c_lap = hl ? 2.0 * dim / LatticeSumHL(dim, l0, re_lap) : 2.0 * dim / (k->lambda0 * k->n0_lap);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static inline PetscBool HasPressure(PetscInt kind)
{
  return (PetscBool)(kind == MPS_FLUID || kind == MPS_WALL);
}

PetscErrorCode MpsNumberDensity(const MpsOperatorConstants *k, const MpsNeighbours *nb, MpsParticles *P, PetscInt count[], PetscReal *rmin)
{
  PetscReal r2min = PETSC_MAX_REAL;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < P->nown; i++) {
    PetscReal n = 0;
    PetscInt  c = 0;
    for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
      const PetscReal r2 = MpsDist2(&P->x[3 * i], &P->x[3 * nb->idx[q]]);
      const PetscReal w  = MpsKernelW(PetscSqrtReal(r2), k->re_n);
      if (P->kind[i] == MPS_FLUID && r2 < r2min) r2min = r2;
      n += w;
      c += w > 0;
    }
    P->n[i] = n;
    if (count) count[i] = c;
  }
  if (rmin) *rmin = PetscSqrtReal(r2min);
  PetscFunctionReturn(PETSC_SUCCESS);
}

static PetscReal NeighbourhoodMin(const MpsOperatorConstants *k, const MpsNeighbours *nb, const MpsParticles *P, const PetscReal phi[], PetscInt i)
{
  PetscReal ref = phi[i];
  for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
    const PetscInt j = nb->idx[q];
    if (HasPressure(P->kind[j]) && phi[j] < ref && MpsDist2(&P->x[3 * i], &P->x[3 * j]) < k->re_n * k->re_n) ref = phi[j];
  }
  return ref;
}

void MpsGradient(const MpsOperatorConstants *k, const MpsNeighbours *nb, const MpsParticles *P, const PetscReal phi[], PetscBool use_min, PetscInt i, PetscReal g[3])
{
  const PetscReal *xi  = &P->x[3 * i];
  const PetscReal  ref = use_min ? NeighbourhoodMin(k, nb, P, phi, i) : phi[i];
  g[0] = g[1] = g[2] = 0;
  for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
    const PetscInt  j  = nb->idx[q];
    const PetscReal r2 = MpsDist2(xi, &P->x[3 * j]);
    if (!HasPressure(P->kind[j])) continue;
    const PetscReal w = MpsKernelW(PetscSqrtReal(r2), k->re_n);
    if (w > 0) MpsGradientPair(xi, &P->x[3 * j], phi[j] - ref, w, r2, g);
  }
  for (int d = 0; d < 3; d++) g[d] *= k->dim / k->n0;
}

void MpsLaplacianVec(const MpsOperatorConstants *k, const MpsNeighbours *nb, const MpsParticles *P, const PetscReal f[], PetscInt i, PetscReal lap[3])
{
  const PetscReal c = 2.0 * k->dim / (k->lambda0 * k->n0_lap);
  lap[0] = lap[1] = lap[2] = 0;
  for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
    const PetscInt j = nb->idx[q];
    if (!HasPressure(P->kind[j])) continue;
    const PetscReal w = MpsKernelW(PetscSqrtReal(MpsDist2(&P->x[3 * i], &P->x[3 * j])), k->re_lap);
    for (int d = 0; d < 3; d++) lap[d] += w * (f[3 * j + d] - f[3 * i + d]);
  }
  for (int d = 0; d < 3; d++) lap[d] *= c;
}

PetscReal MpsDivergence(const MpsOperatorConstants *k, const MpsNeighbours *nb, const MpsParticles *P, PetscInt i)
{
  const PetscReal *xi = &P->x[3 * i], *ui = &P->v[3 * i];
  PetscReal        div = 0;
  for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
    const PetscInt  j  = nb->idx[q];
    const PetscReal r2 = MpsDist2(xi, &P->x[3 * j]);
    if (!HasPressure(P->kind[j])) continue;
    const PetscReal w = MpsKernelW(PetscSqrtReal(r2), k->re_n);
    const PetscReal *xj = &P->x[3 * j], *uj = &P->v[3 * j];
    div += w / r2 * ((uj[0] - ui[0]) * (xj[0] - xi[0]) + (uj[1] - ui[1]) * (xj[1] - xi[1]) + (uj[2] - ui[2]) * (xj[2] - xi[2]));
  }
  return div * k->dim / k->n0;
}

void MpsPressureRoughness(const MpsOperatorConstants *k, const MpsNeighbours *nb, const MpsParticles *P, PetscReal *sum2, PetscInt *count, PetscInt *nzero)
{
  const PetscReal re2 = k->re_n * k->re_n;
  PetscReal       s   = 0;
  PetscInt        c = 0, z = 0;
  for (PetscInt i = 0; i < P->nown; i++) {
    if (P->kind[i] != MPS_FLUID || P->flag[i] != MPS_INNER) continue;
    PetscReal sw = 0, swp = 0;
    for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
      const PetscInt  j  = nb->idx[q];
      const PetscReal r2 = MpsDist2(&P->x[3 * i], &P->x[3 * j]);
      if (r2 >= re2 || !HasPressure(P->kind[j])) continue; /* the list reaches re_lap: most pairs lie beyond re_n */
      const PetscReal w = MpsKernelW(PetscSqrtReal(r2), k->re_n);
      sw += w;
      swp += w * P->p[j];
    }
    if (!(sw > 0)) continue;
    const PetscReal d = P->p[i] - swp / sw;
    s += d * d;
    c++;
    z += P->p[i] <= 0;
  }
  *sum2  = s;
  *count = c;
  *nzero = z;
}

PetscReal MpsNumberDensityRate(const MpsOperatorConstants *k, const MpsNeighbours *nb, const MpsParticles *P, PetscInt i)
{
  const PetscReal *xi = &P->x[3 * i], *ui = &P->v[3 * i];
  PetscReal        rate = 0;
  for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
    const PetscInt   j  = nb->idx[q];
    const PetscReal *xj = &P->x[3 * j], *uj = &P->v[3 * j];
    const PetscReal  r2 = MpsDist2(xi, xj);
    if (!(r2 > 0 && r2 < k->re_n * k->re_n)) continue;
    rate -= k->re_n / (r2 * PetscSqrtReal(r2)) * ((uj[0] - ui[0]) * (xj[0] - xi[0]) + (uj[1] - ui[1]) * (xj[1] - xi[1]) + (uj[2] - ui[2]) * (xj[2] - xi[2]));
  }
  return rate;
}

PetscErrorCode MpsExplicitStep(const MpsOperatorConstants *k, const MpsNeighbours *nb, MpsParticles *P, PetscReal nu, const PetscReal g[3], PetscReal dt)
{
  PetscReal *acc = NULL;

  PetscFunctionBegin;
  if (nu > 0) { /* all Laplacians from the old velocities first */
    PetscCall(PetscMalloc1(3 * P->nown + 1, &acc));
    for (PetscInt i = 0; i < P->nown; i++)
      if (P->kind[i] == MPS_FLUID) MpsLaplacianVec(k, nb, P, P->v, i, &acc[3 * i]);
  }
  for (PetscInt i = 0; i < P->nown; i++) {
    if (P->kind[i] != MPS_FLUID) continue;
    for (int d = 0; d < 3; d++) {
      P->v[3 * i + d] += dt * (g[d] + (acc ? nu * acc[3 * i + d] : 0));
      P->x[3 * i + d] += dt * P->v[3 * i + d];
    }
  }
  PetscCall(PetscFree(acc));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsDampingApply(MpsParticles *P, PetscInt n, const MpsDamping *z, PetscReal dt)
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < P->nown; i++) {
    if (P->kind[i] != MPS_FLUID) continue;
    for (PetscInt q = 0; q < n; q++) {
      const PetscReal s = PetscMax(0, PetscMin(1, (P->x[3 * i] - z[q].from) / (z[q].to - z[q].from)));
      if (s <= 0) continue;
      const PetscReal f = 1 / (1 + dt * z[q].rate * s * s);
      for (int d = 0; d < 3; d++) P->v[3 * i + d] *= f;
    }
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsCollision(const MpsOperatorConstants *k, const MpsNeighbours *nb, MpsParticles *P, PetscReal dist, PetscReal dist_wall, PetscReal e, PetscReal dt, PetscReal *du)
{
  const PetscReal d2 = dist * dist, d2w = dist_wall * dist_wall;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < P->nown; i++) {
    PetscReal *dui = &du[3 * i];
    dui[0] = dui[1] = dui[2] = 0;
    if (P->kind[i] != MPS_FLUID) continue;
    for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
      const PetscInt  j     = nb->idx[q];
      const PetscBool fluid = (PetscBool)(P->kind[j] == MPS_FLUID);
      if (MpsDist2(&P->x[3 * i], &P->x[3 * j]) >= (fluid ? d2 : d2w)) continue;
      MpsCollisionPair(&P->x[3 * i], &P->x[3 * j], &P->v[3 * i], &P->v[3 * j], e, fluid ? 0.5 : 1.0, dui);
    }
  }
  for (PetscInt i = 0; i < P->nown; i++)
    for (int d = 0; d < 3; d++) {
      P->v[3 * i + d] += du[3 * i + d];
      P->x[3 * i + d] += dt * du[3 * i + d];
    }
  (void)k;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Symmetric gradient at owned i: pair forces equal and opposite. */
static void GradientSymmetric(const MpsOperatorConstants *k, const MpsNeighbours *nb, const MpsParticles *P, PetscInt i, PetscReal g[3])
{
  const PetscReal *xi = &P->x[3 * i];
  g[0] = g[1] = g[2] = 0;
  for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
    const PetscInt j = nb->idx[q];
    if (!HasPressure(P->kind[j])) continue;
    const PetscReal r2 = MpsDist2(xi, &P->x[3 * j]), w = MpsKernelW(PetscSqrtReal(r2), k->re_n);
    if (w > 0) MpsGradientPair(xi, &P->x[3 * j], P->p[i] + P->p[j], w, r2, g);
  }
  for (int d = 0; d < 3; d++) g[d] *= k->dim / k->n0;
}

/* x = C^-1 b for a symmetric d x d C (d = 2, 3); false where C is near singular. */
static PetscBool SolveMoment(PetscInt dim, const PetscReal C[3][3], const PetscReal b[3], PetscReal x[3])
{
  const PetscReal tr = (C[0][0] + C[1][1] + (dim == 3 ? C[2][2] : 0)) / dim;
  if (dim == 2) {
    const PetscReal det = C[0][0] * C[1][1] - C[0][1] * C[1][0];
    if (!(det > 0.2 * tr * tr)) return PETSC_FALSE;
    x[0] = (C[1][1] * b[0] - C[0][1] * b[1]) / det;
    x[1] = (C[0][0] * b[1] - C[1][0] * b[0]) / det;
    x[2] = 0;
    return PETSC_TRUE;
  }
  const PetscReal m00 = C[1][1] * C[2][2] - C[1][2] * C[2][1], m01 = C[1][2] * C[2][0] - C[1][0] * C[2][2], m02 = C[1][0] * C[2][1] - C[1][1] * C[2][0];
  const PetscReal det = C[0][0] * m00 + C[0][1] * m01 + C[0][2] * m02;
  if (!(det > 0.2 * tr * tr * tr)) return PETSC_FALSE;
  const PetscReal inv[3][3] = {
    {m00, C[0][2] * C[2][1] - C[0][1] * C[2][2], C[0][1] * C[1][2] - C[0][2] * C[1][1]},
    {m01, C[0][0] * C[2][2] - C[0][2] * C[2][0], C[0][2] * C[1][0] - C[0][0] * C[1][2]},
    {m02, C[0][1] * C[2][0] - C[0][0] * C[2][1], C[0][0] * C[1][1] - C[0][1] * C[1][0]},
  };
  for (int a = 0; a < 3; a++) x[a] = (inv[a][0] * b[0] + inv[a][1] * b[1] + inv[a][2] * b[2]) / det;
  return PETSC_TRUE;
}

void MpsGradientCorrected(const MpsOperatorConstants *k, const MpsNeighbours *nb, const MpsParticles *P, const PetscReal phi[], PetscInt i, PetscReal g[3])
{
  const PetscReal *xi  = &P->x[3 * i];
  const PetscReal  ref = NeighbourhoodMin(k, nb, P, phi, i);
  PetscReal        C[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}}, b[3] = {0, 0, 0};
  for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
    const PetscInt j = nb->idx[q];
    if (!HasPressure(P->kind[j])) continue;
    const PetscReal r2 = MpsDist2(xi, &P->x[3 * j]), w = MpsKernelW(PetscSqrtReal(r2), k->re_n);
    if (!(w > 0)) continue;
    const PetscReal d[3] = {P->x[3 * j] - xi[0], P->x[3 * j + 1] - xi[1], P->x[3 * j + 2] - xi[2]}, s = w / r2;
    for (int a = 0; a < 3; a++) {
      b[a] += s * (phi[j] - ref) * d[a];
      for (int c = 0; c < 3; c++) C[a][c] += s * d[a] * d[c];
    }
  }
  if (SolveMoment(k->dim, C, b, g)) return;
  for (int a = 0; a < 3; a++) g[a] = b[a] * k->dim / k->n0;
}

PetscErrorCode MpsPressureCorrection(const MpsOperatorConstants *k, const MpsNeighbours *nb, MpsParticles *P, MpsGradientType type, PetscReal rho, PetscReal dt, PetscReal *du)
{
  PetscFunctionBegin;
  for (PetscInt i = 0; i < P->nown; i++) {
    PetscReal g[3] = {0, 0, 0};
    if (P->kind[i] == MPS_FLUID) {
      if (type == MPS_GRADIENT_SYMMETRIC) GradientSymmetric(k, nb, P, i, g);
      else if (type == MPS_GRADIENT_CORRECTED) MpsGradientCorrected(k, nb, P, P->p, i, g);
      else MpsGradient(k, nb, P, P->p, PETSC_TRUE, i, g);
    }
    for (int d = 0; d < 3; d++) du[3 * i + d] = -dt / rho * g[d];
  }
  for (PetscInt i = 0; i < P->nown; i++)
    for (int d = 0; d < 3; d++) {
      P->v[3 * i + d] += du[3 * i + d];
      P->x[3 * i + d] += dt * du[3 * i + d];
    }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscReal MpsWallPressureFromFluid(const MpsOperatorConstants *k, const MpsNeighbours *nb, const MpsParticles *P, PetscReal rho, const PetscReal g[3], const PetscReal n[3], const PetscReal xs[3], PetscInt i)
{
  PetscReal sw = 0, sp = 0;
  for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
    const PetscInt j = nb->idx[q];
    if (P->kind[j] != MPS_FLUID) continue;
    const PetscReal d[3] = {P->x[3 * j] - P->x[3 * i], P->x[3 * j + 1] - P->x[3 * i + 1], P->x[3 * j + 2] - P->x[3 * i + 2]};
    if (d[0] * n[0] + d[1] * n[1] + d[2] * n[2] >= 0) continue; /* across the solid: another face's water */
    const PetscReal w = MpsKernelW(PetscSqrtReal(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]), k->re_n);
    sw += w;
    sp += w * (P->p[j] - rho * (g[0] * (P->x[3 * j] - xs[0]) + g[1] * (P->x[3 * j + 1] - xs[1]) + g[2] * (P->x[3 * j + 2] - xs[2])));
  }
  return sw > 0 ? PetscMax(sp / sw, 0) : 0;
}

PetscErrorCode MpsShift(const MpsOperatorConstants *k, const MpsNeighbours *nb, MpsParticles *P, PetscReal C, PetscReal alpha, PetscReal *dr)
{
  const PetscReal re2 = k->re_n * k->re_n, cap = 0.2 * k->l0;

  PetscFunctionBegin;
  for (PetscInt i = 0; i < P->nown; i++) {
    PetscReal *d = &dr[3 * i], rsum = 0, s[3] = {0, 0, 0};
    PetscInt   m = 0;
    PetscBool  inner = (PetscBool)(P->kind[i] == MPS_FLUID && P->flag[i] == MPS_INNER);
    d[0] = d[1] = d[2] = 0;
    for (PetscInt q = nb->off[i]; q < nb->off[i + 1] && inner; q++) {
      const PetscInt   j  = nb->idx[q];
      const PetscReal *xi = &P->x[3 * i], *xj = &P->x[3 * j], r2 = MpsDist2(xi, xj);
      if (!(r2 > 0 && r2 < re2)) continue;
      if (P->flag[j] == MPS_SURFACE) inner = PETSC_FALSE; /* near the surface shifting would push particles out */
      const PetscReal r = PetscSqrtReal(r2);
      rsum += r;
      m++;
      for (int c = 0; c < 3; c++) s[c] += (xi[c] - xj[c]) / (r2 * r);
    }
    if (!inner || !m) continue;
    const PetscReal rbar = rsum / m;
    PetscReal       len  = 0;
    for (int c = 0; c < 3; c++) {
      d[c] = C * alpha * rbar * rbar * s[c];
      len += d[c] * d[c];
    }
    len = PetscSqrtReal(len);
    if (len > cap)
      for (int c = 0; c < 3; c++) d[c] *= cap / len;
  }
  for (PetscInt i = 0; i < P->nown; i++)
    for (int c = 0; c < 3; c++) P->x[3 * i + c] += dr[3 * i + c];
  PetscFunctionReturn(PETSC_SUCCESS);
}
