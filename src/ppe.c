#include "mps_ppe.h"
#include "mps_kernel.h"

/* A fresh KSP for every step: the unknowns change each step and GAMG in
 * PETSc 3.18 cannot be reset to other sizes. */
static PetscErrorCode NewKSP(MpsPPE *e)
{
  PC pc;

  PetscFunctionBegin;
  PetscCall(KSPDestroy(&e->ksp));
  PetscCall(KSPCreate(e->comm, &e->ksp));
  PetscCall(KSPSetOptionsPrefix(e->ksp, "ppe_"));
  PetscCall(KSPSetType(e->ksp, KSPCG));
  PetscCall(KSPGetPC(e->ksp, &pc));
  PetscCall(PCSetType(pc, PCGAMG));
  PetscCall(KSPSetNormType(e->ksp, KSP_NORM_UNPRECONDITIONED)); /* a residual users can read */
  PetscCall(KSPSetTolerances(e->ksp, 1e-8, 1e-50, PETSC_DEFAULT, 500));
  PetscCall(KSPSetInitialGuessNonzero(e->ksp, PETSC_TRUE)); /* warm start */
  PetscCall(KSPSetFromOptions(e->ksp));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsPPECreate(MPI_Comm comm, MpsPPE *e)
{
  PetscFunctionBegin;
  PetscCall(PetscMemzero(e, sizeof(*e)));
  e->comm = comm;
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsPPEDestroy(MpsPPE *e)
{
  PetscFunctionBegin;
  PetscCall(KSPDestroy(&e->ksp));
  PetscCall(MatDestroy(&e->A));
  PetscCall(VecDestroy(&e->b));
  PetscCall(VecDestroy(&e->p));
  PetscFunctionReturn(PETSC_SUCCESS);
}

static inline PetscBool Unknown(const MpsParticles *P, PetscInt i)
{
  return (PetscBool)((P->kind[i] == MPS_FLUID || P->kind[i] == MPS_WALL) && P->flag[i] == MPS_INNER);
}

/* Right-hand side of -lap P = b at unknown i (the sign flipped, so that the
 * matrix is positive definite). */
static PetscReal Source(const MpsScene *sc, const MpsOperatorConstants *k, const MpsNeighbours *nb, const MpsParticles *P, PetscInt i, PetscReal dt)
{
  const PetscReal rdt2 = sc->rho / (dt * dt), dn = (P->n[i] - k->n0) / k->n0;
  switch (sc->source) {
  case MPS_SOURCE_STANDARD: return sc->relaxation * rdt2 * (P->n[i] - k->n0) / k->n0; /* this order: results bit for bit as before */
  case MPS_SOURCE_MIXED: return sc->mixed_gamma * rdt2 * dn - (1 - sc->mixed_gamma) * sc->rho / dt * MpsDivergence(k, nb, P, i);
  case MPS_SOURCE_HS: return sc->rho / (k->n0 * dt) * MpsNumberDensityRate(k, nb, P, i);
  case MPS_SOURCE_ECS: { /* error compensation with dynamic coefficients, at the predicted state */
    const PetscReal rate = MpsNumberDensityRate(k, nb, P, i), beta = PetscAbsReal(dt * rate / k->n0);
    return (1 + PetscAbsReal(dn)) * sc->rho / (k->n0 * dt) * rate + beta * rdt2 * dn;
  }
  }
  return 0;
}

PetscErrorCode MpsPPEAssemble(MpsPPE *e, const MpsScene *sc, const MpsOperatorConstants *k, const MpsNeighbours *nb, MpsParticles *P, MpsHalo *halo, PetscReal dt)
{
  PetscInt    start = 0, *dnz, *onz, *cols, maxrow = 1;
  PetscReal  *vals, *bb, *pp;
  const PetscReal rdt2 = sc->rho / (dt * dt);

  PetscFunctionBegin;
  e->nlocal = 0;
  for (PetscInt i = 0; i < P->nown; i++) e->nlocal += Unknown(P, i);
  PetscCallMPI(MPI_Exscan(&e->nlocal, &start, 1, MPIU_INT, MPI_SUM, e->comm));
  {
    PetscMPIInt rank;
    PetscCallMPI(MPI_Comm_rank(e->comm, &rank));
    if (rank == 0) start = 0;
  }
  PetscCall(MPIU_Allreduce(&e->nlocal, &e->nglobal, 1, MPIU_INT, MPI_SUM, e->comm));
  for (PetscInt i = 0, g = start; i < P->nown; i++) P->gidx[i] = Unknown(P, i) ? g++ : -1;
  PetscCall(MpsHaloRefreshInt(halo, P->gidx));

  PetscCall(PetscCalloc2(e->nlocal + 1, &dnz, e->nlocal + 1, &onz));
  for (PetscInt i = 0, r = 0; i < P->nown; i++) {
    if (P->gidx[i] < 0) continue;
    dnz[r] = 1;
    for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
      const PetscInt j = nb->idx[q];
      if (P->gidx[j] < 0 || MpsDist2(&P->x[3 * i], &P->x[3 * j]) >= k->re_lap * k->re_lap) continue;
      if (j < P->nown) dnz[r]++;
      else onz[r]++;
    }
    maxrow = PetscMax(maxrow, dnz[r] + onz[r]);
    r++;
  }
  PetscCall(KSPDestroy(&e->ksp)); /* first: it holds the last matrix and its GAMG hierarchy (the memory peak) */
  PetscCall(MatDestroy(&e->A));
  PetscCall(VecDestroy(&e->b));
  PetscCall(VecDestroy(&e->p));
  PetscCall(MatCreate(e->comm, &e->A));
  PetscCall(MatSetSizes(e->A, e->nlocal, e->nlocal, e->nglobal, e->nglobal));
  PetscCall(MatSetType(e->A, MATAIJ));
  PetscCall(MatSeqAIJSetPreallocation(e->A, 0, dnz));
  PetscCall(MatMPIAIJSetPreallocation(e->A, 0, dnz, 0, onz));
  PetscCall(MatSetOption(e->A, MAT_SYMMETRIC, PETSC_TRUE));
  PetscCall(MatSetOption(e->A, MAT_SPD, PETSC_TRUE));
  PetscCall(PetscFree2(dnz, onz));
  PetscCall(MatCreateVecs(e->A, &e->p, &e->b));
  PetscCall(VecGetArray(e->b, &bb));
  PetscCall(VecGetArray(e->p, &pp));
  PetscCall(PetscMalloc2(maxrow, &cols, maxrow, &vals));
  for (PetscInt i = 0, r = 0; i < P->nown; i++) {
    PetscInt  nc   = 1;
    PetscReal diag = sc->compressibility * rdt2;
    if (P->gidx[i] < 0) continue;
    for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
      const PetscInt j = nb->idx[q];
      if (P->kind[j] != MPS_FLUID && P->kind[j] != MPS_WALL) continue;
      const PetscReal a = MpsLaplacianCoefficient(k, PetscSqrtReal(MpsDist2(&P->x[3 * i], &P->x[3 * j])));
      if (a <= 0) continue;
      diag += a;
      if (P->gidx[j] >= 0) {
        cols[nc]   = P->gidx[j];
        vals[nc++] = -a;
      }
    }
    cols[0] = P->gidx[i];
    vals[0] = diag;
    PetscCall(MatSetValues(e->A, 1, &P->gidx[i], nc, cols, vals, INSERT_VALUES));
    bb[r] = Source(sc, k, nb, P, i, dt);
    pp[r] = P->p[i];
    r++;
  }
  PetscCall(PetscFree2(cols, vals));
  PetscCall(VecRestoreArray(e->b, &bb));
  PetscCall(VecRestoreArray(e->p, &pp));
  PetscCall(MatAssemblyBegin(e->A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(e->A, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsPPESolve(MpsPPE *e, const MpsScene *sc, MpsParticles *P, MpsHalo *halo)
{
  const PetscReal *pp;

  PetscFunctionBegin;
  e->its    = 0;
  e->rnorm  = 0;
  e->reason = KSP_CONVERGED_ITS;
  if (e->nglobal > 0) {
    PetscCall(NewKSP(e));
    PetscCall(KSPSetOperators(e->ksp, e->A, e->A));
    PetscCall(KSPSolve(e->ksp, e->b, e->p));
    PetscCall(KSPGetConvergedReason(e->ksp, &e->reason));
    PetscCall(KSPGetIterationNumber(e->ksp, &e->its));
    PetscCall(KSPGetResidualNorm(e->ksp, &e->rnorm));
  }
  PetscCall(VecGetArrayRead(e->p, &pp));
  for (PetscInt i = 0, r = 0; i < P->nown; i++) {
    if (P->gidx[i] < 0) P->p[i] = 0;
    else {
      P->p[i] = pp[r++];
      if (sc->clamp_negative && P->p[i] < 0) P->p[i] = 0;
    }
  }
  PetscCall(VecRestoreArrayRead(e->p, &pp));
  PetscCall(MpsHaloRefreshReal(halo, P->p));
  PetscFunctionReturn(PETSC_SUCCESS);
}
