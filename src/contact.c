#include "mps_contact.h"
#include "mps_geometry.h"
#include "mps_kernel.h"

typedef struct {
  PetscReal k, c, mu;
} Law;

/* Force on a particle at gap overlap delta > 0, normal n (towards the
 * particle), relative velocity u; zero when the dashpot would pull. */
static void ContactForce(const Law *law, PetscReal delta, const PetscReal n[3], const PetscReal u[3], PetscReal f[3])
{
  const PetscReal un = u[0] * n[0] + u[1] * n[1] + u[2] * n[2];
  const PetscReal fn = law->k * delta - law->c * un;
  PetscReal       ut[3], lt = 0;
  f[0] = f[1] = f[2] = 0;
  if (fn <= 0) return;
  for (int d = 0; d < 3; d++) {
    ut[d] = u[d] - un * n[d];
    lt += ut[d] * ut[d];
  }
  lt = PetscSqrtReal(lt);
  const PetscReal ft = lt > 0 ? PetscMin(law->mu * fn, law->c * lt) / lt : 0; /* Coulomb, viscous at small slip */
  for (int d = 0; d < 3; d++) f[d] = fn * n[d] - ft * ut[d];
}

PetscErrorCode MpsContactForces(const MpsScene *sc, const MpsNeighbours *nb, const MpsParticles *P, const MpsRigid *b, PetscReal *loc)
{
  const PetscInt  dim = sc->dim;
  const PetscReal l0 = sc->l0, reach = (0.5 + sc->contact_gap) * l0, h = 1e-4 * l0, wc = 0.5 / sc->dt_max, dpair = (1 + sc->contact_gap) * l0;
  PetscInt        wgroup[64];

  PetscFunctionBegin;
  if (!sc->nbody || !sc->contact) PetscFunctionReturn(PETSC_SUCCESS);
  for (PetscInt w = 0; w < sc->nsolid; w++) wgroup[w] = MpsWallGroup(sc, w);
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscInt g = P->group[i];
    if (g < 0 || g >= sc->nbody || P->kind[i] != MPS_WALL) continue;
    const MpsRigid  *r  = &b[g];
    const PetscReal  mp = r->mass / PetscMax(1, r->nsurf), k = sc->contact_stiffness * mp * wc * wc;
    const Law        law = {k, 2 * sc->contact_damping * PetscSqrtReal(k * mp), sc->contact_friction};
    const PetscReal *xi = &P->x[3 * i], *vi = &P->v[3 * i];
    PetscReal        f[3] = {0, 0, 0};
    PetscBool        touch = PETSC_FALSE;
    for (PetscInt w = 0; w < sc->nsolid; w++) {
      const MpsSolid *ws = &sc->solid[w];
      const MpsRigid *rw = wgroup[w] >= 0 ? &b[wgroup[w]] : NULL;
      PetscReal       xl[3], n[3], nl[3], u[3], fw[3];
      if (rw) MpsRigidToInitialFrame(rw, xi, xl);
      else PetscCall(PetscArraycpy(xl, xi, 3));
      const PetscReal delta = MpsSolidSignedDepth(ws, dim, xl) + reach; /* the body's surface lies l0/2 outside its particle */
      if (!(delta > 0) || !MpsSolidOutwardNormal(ws, dim, xl, h, nl)) continue;
      if (rw) { /* back to the world frame; the wall point moves with the group */
        PetscReal vw[3];
        MpsRigidDirectionToWorld(rw, nl, n);
        MpsRigidPointVelocity(rw, xi, vw);
        for (int d = 0; d < 3; d++) u[d] = vi[d] - vw[d];
      } else
        for (int d = 0; d < 3; d++) n[d] = nl[d], u[d] = vi[d];
      ContactForce(&law, delta, n, u, fw);
      for (int d = 0; d < 3; d++) f[d] += fw[d];
      touch = PETSC_TRUE;
    }
    for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) { /* other bodies, particle to particle */
      const PetscInt j = nb->idx[q];
      if (P->group[j] < 0 || P->group[j] >= sc->nbody || P->group[j] == g || P->kind[j] == MPS_FLUID) continue;
      const PetscReal r2 = MpsDist2(xi, &P->x[3 * j]);
      if (!(r2 < dpair * dpair && r2 > 0)) continue;
      const PetscReal rr = PetscSqrtReal(r2), *xj = &P->x[3 * j], *vj = &P->v[3 * j];
      const PetscReal n[3] = {(xi[0] - xj[0]) / rr, (xi[1] - xj[1]) / rr, (xi[2] - xj[2]) / rr}, u[3] = {vi[0] - vj[0], vi[1] - vj[1], vi[2] - vj[2]};
      PetscReal       fb[3];
      ContactForce(&law, dpair - rr, n, u, fb);
      for (int d = 0; d < 3; d++) f[d] += fb[d];
      touch = PETSC_TRUE;
    }
    if (!touch) continue;
    const PetscReal a[3] = {xi[0] - r->G[0], xi[1] - r->G[1], xi[2] - r->G[2]}; /* all zero along z in 2D */
    for (int d = 0; d < 3; d++) loc[6 * g + d] += f[d];
    loc[6 * g + 3] += a[1] * f[2] - a[2] * f[1];
    loc[6 * g + 4] += a[2] * f[0] - a[0] * f[2];
    loc[6 * g + 5] += a[0] * f[1] - a[1] * f[0];
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}
