#pragma once
#include "mps_compat.h"
/* MPS operators as loops over neighbour lists; they read ghosts and write
 * owned particles only. */
#include "mps_particles.h"
#include "mps_grid.h"
#include "mps_scene.h"

typedef struct {
  PetscInt  dim;
  PetscReal l0, re_n, re_lap; /* radii in metres */
  PetscReal n0, lambda0;      /* n0 at re_n; lambda0 at re_lap */
  PetscReal n0_lap;           /* n0 at re_lap (Laplacian normalisation) */
  PetscInt  count0;           /* neighbours of a full particle inside re_n */
  PetscBool hl;               /* higher-order Laplacian in the PPE */
  PetscReal c_lap;            /* PPE Laplacian: a_ij = c_lap w(r) (standard) or c_lap re/r^3 (hl) */
} MpsOperatorConstants;

PetscErrorCode MpsOperatorConstantsSetUp(MpsOperatorConstants *, PetscInt dim, PetscReal l0, PetscReal re_n, PetscReal re_lap, PetscBool hl);

/* Coefficient a_ij >= 0 of the PPE Laplacian for a pair at distance r:
 * -lap P_i = sum_j a_ij (P_i - P_j). Standard: 2d w(r)/(lambda0 n0). hl:
 * the kernel re/r^3 of Khayyer & Gotoh (2010), normalised so that, like
 * the standard one, it is exact for quadratic fields on the initial lattice. */
static inline PetscReal MpsLaplacianCoefficient(const MpsOperatorConstants *k, PetscReal r)
{
  if (!(r > 0 && r < k->re_lap)) return 0;
  return k->hl ? k->c_lap * k->re_lap / (r * r * r) : k->c_lap * (k->re_lap / r - 1.0);
}

/* n_i = sum_j w(r_ij) at re_n and the count of neighbours inside re_n;
 * rmin (optional): the smallest distance of a fluid particle to any other. */
PetscErrorCode MpsNumberDensity(const MpsOperatorConstants *, const MpsNeighbours *, MpsParticles *, PetscInt count[], PetscReal *rmin);
/* Gradient of a scalar at owned particle i (phi_hat = min over the
 * neighbourhood when use_min). Fluid and wall neighbours only. */
void MpsGradient(const MpsOperatorConstants *, const MpsNeighbours *, const MpsParticles *, const PetscReal phi[], PetscBool use_min, PetscInt i, PetscReal g[3]);
/* Laplacian of a 3-vector field at owned particle i. */
void MpsLaplacianVec(const MpsOperatorConstants *, const MpsNeighbours *, const MpsParticles *, const PetscReal f[], PetscInt i, PetscReal lap[3]);
/* Velocity divergence at owned particle i (MPS divergence model). */
PetscReal MpsDivergence(const MpsOperatorConstants *, const MpsNeighbours *, const MpsParticles *, PetscInt i);
/* Rate of change of the number density at owned particle i from the
 * relative velocities, Dn/Dt = -sum_j re (x_ij . u_ij) / r^3 over every
 * neighbour inside re_n (Khayyer & Gotoh 2009). */
PetscReal MpsNumberDensityRate(const MpsOperatorConstants *, const MpsNeighbours *, const MpsParticles *, PetscInt i);

/* Pressure roughness over owned inner fluid (flag MPS_INNER): sums of
 * (P_i - Pbar_i)^2 and their count, Pbar_i the w-weighted mean of the
 * neighbours with a pressure inside re_n. A smooth field makes P_i - Pbar_i
 * small against rho g l0 (zero for a linear field on a full stencil); the
 * relaxed source's noise, which grows like (l0/dt)^2, makes it large.
 * nzero: how many of them have P <= 0, which a smooth field that has lost
 * its pressure (negative, clamped) shows instead. */
void MpsPressureRoughness(const MpsOperatorConstants *, const MpsNeighbours *, const MpsParticles *, PetscReal *sum2, PetscInt *count, PetscInt *nzero);
/* Explicit step of owned fluid: u* = u + dt (nu lap u + g); x* = x + dt u*. */
PetscErrorCode MpsExplicitStep(const MpsOperatorConstants *, const MpsNeighbours *, MpsParticles *, PetscReal nu, const PetscReal g[3], PetscReal dt);
/* Damping zones: u <- u / (1 + dt rate s^2), s rising 0 -> 1 from 'from' to 'to' along x. */
PetscErrorCode MpsDampingApply(MpsParticles *, PetscInt n, const MpsDamping *, PetscReal dt);
/* Collision model on owned fluid (K&O 1996): approaching pairs closer than
 * dist (two fluid particles) or dist_wall (fluid and wall or body) [m]. */
PetscErrorCode MpsCollision(const MpsOperatorConstants *, const MpsNeighbours *, MpsParticles *, PetscReal dist, PetscReal dist_wall, PetscReal e, PetscReal dt, PetscReal *scratch);
/* Corrected gradient of owned particle i: C_i^-1 sum_j (phi_j - phat_i) x_ij w / r^2
 * with the moment matrix C_i = sum_j x_ij x_ij^T w / r^2 over the same
 * neighbours (those with a pressure), phat_i the neighbourhood minimum. The
 * (d/n0) of the standard gradient becomes C_i^-1, which is (d/n0) I on a
 * full lattice and corrects the gradient where neighbours are missing (near
 * the free surface, at walls) or disordered: exact for a linear phi when the
 * minimum is phi_i's own. Where C_i is near singular (det below 0.2
 * (tr/d)^d: a line of neighbours, spray) the standard gradient is used. */
void MpsGradientCorrected(const MpsOperatorConstants *, const MpsNeighbours *, const MpsParticles *, const PetscReal phi[], PetscInt i, PetscReal g[3]);
/* u = u* - dt/rho grad P; x += dt (u - u*), owned fluid. The gradient is
 * the standard one (phat_i the neighbourhood minimum), the corrected one
 * (above) or, with symmetric, (d/n0) sum_j (P_i + P_j) x_ij w / r^2: pair
 * forces equal and opposite (momentum conserved), exact for linear P on a
 * full stencil, and always repulsive since P >= 0. (The corrected gradient
 * of Khayyer & Gotoh 2008, (P_i + P_j) - (phat_i + phat_j), cancels for a
 * linear P: the minima follow the field.) */
PetscErrorCode MpsPressureCorrection(const MpsOperatorConstants *, const MpsNeighbours *, MpsParticles *, MpsGradientType, PetscReal rho, PetscReal dt, PetscReal *scratch);
/* Pressure at the face point xs of owned wall particle i (the solid's
 * surface, l0/2 out of the particle along -n, n the world normal into the
 * solid), taken from i's fluid neighbours inside re_n on the wet side, each
 * moved hydrostatically: sum_f w (P_f - rho g.(x_f - xs)) / sum_f w, at
 * least 0 (as Adami et al. 2012 give SPH walls their pressure); 0 without
 * wet neighbours. The wall particle's own PPE pressure is lower than the
 * fluid's: it lies l0/2 inside the solid, and its number density is below
 * n0 where the fluid stands off (docs/bodies.md). */
PetscReal MpsWallPressureFromFluid(const MpsOperatorConstants *, const MpsNeighbours *, const MpsParticles *, PetscReal rho, const PetscReal g[3], const PetscReal n[3], const PetscReal xs[3], PetscInt i);
/* Particle shifting of owned inner fluid with no surface neighbour (Xu et
 * al. 2009): dr_i = C alpha sum_j (rbar_i / r_ij)^2 (x_i - x_j) / r_ij,
 * alpha = umax dt, rbar_i the mean neighbour distance; a shift is capped at
 * 0.2 l0. Moves positions only. */
PetscErrorCode MpsShift(const MpsOperatorConstants *, const MpsNeighbours *, MpsParticles *, PetscReal C, PetscReal alpha, PetscReal *scratch);
