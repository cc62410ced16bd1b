#pragma once
#include "mps_compat.h"
/* Pure MPS kernel functions (no loops over particles, no MPI). Vectors have
 * three components; in 2D the third is zero. */
#include <petscsys.h>

/* w(r) = re/r - 1 for 0 < r < re (Koshizuka & Oka 1996). */
static inline PetscReal MpsKernelW(PetscReal r, PetscReal re)
{
  return (r > 0 && r < re) ? re / r - 1.0 : 0.0;
}

static inline PetscReal MpsDist2(const PetscReal *a, const PetscReal *b)
{
  const PetscReal dx = b[0] - a[0], dy = b[1] - a[1], dz = b[2] - a[2];
  return dx * dx + dy * dy + dz * dz;
}

/* Contribution of neighbour j to the MPS gradient at i (before the d/n0
 * factor): (phi_j - phi_hat) (r_j - r_i) w / r^2. */
static inline void MpsGradientPair(const PetscReal *xi, const PetscReal *xj, PetscReal dphi, PetscReal w, PetscReal r2, PetscReal g[3])
{
  const PetscReal s = dphi * w / r2;
  g[0] += s * (xj[0] - xi[0]);
  g[1] += s * (xj[1] - xi[1]);
  g[2] += s * (xj[2] - xi[2]);
}

/* Velocity change of particle i in an inelastic collision with j (K&O 1996):
 * only an approaching pair collides; mj_share is m_j/(m_i+m_j) (1 for a wall). */
static inline void MpsCollisionPair(const PetscReal *xi, const PetscReal *xj, const PetscReal *ui, const PetscReal *uj, PetscReal e, PetscReal mj_share, PetscReal du[3])
{
  const PetscReal d[3] = {xj[0] - xi[0], xj[1] - xi[1], xj[2] - xi[2]};
  const PetscReal r    = PetscSqrtReal(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  if (r <= 0) return;
  const PetscReal vn = ((ui[0] - uj[0]) * d[0] + (ui[1] - uj[1]) * d[1] + (ui[2] - uj[2]) * d[2]) / r;
  if (vn <= 0) return; /* separating */
  const PetscReal s = -(1.0 + e) * mj_share * vn / r;
  du[0] += s * d[0];
  du[1] += s * d[1];
  du[2] += s * d[2];
}

/* Lattice constants of a fully surrounded particle on a square (cubic)
 * lattice of spacing l0: n0 = sum w, lambda0 = sum r^2 w / sum w, count of
 * neighbours inside re. */
PetscErrorCode MpsLatticeConstants(PetscInt dim, PetscReal l0, PetscReal re, PetscReal *n0, PetscReal *lambda0, PetscInt *count);
