#include "mps_ppe.h"
#include "mps_kernel.h"
#include "mps_boundary.h"
/* GAMG's aggressive coarsening levels as given (-ppe_pc_gamg_aggressive_coarsening,
 * or its deprecated alias -ppe_pc_gamg_square_graph); *given false: PETSc's default. */
static PetscErrorCode AggressiveLevels(PetscInt *levels, PetscBool *given)
{
  PetscFunctionBegin;
  PetscCall(PetscOptionsGetInt(NULL, "ppe_", "-pc_gamg_aggressive_coarsening", levels, given));
  if (!*given) PetscCall(PetscOptionsGetInt(NULL, "ppe_", "-pc_gamg_square_graph", levels, given));
  PetscFunctionReturn(PETSC_SUCCESS);
}

#if MPS_PPE_SHARED_GRAPH
  #include <petsc/private/matimpl.h> /* Mat's creategraph operation, set on the pressure matrix */

/* GAMG aggregates on a graph it makes from each level's matrix
 * (MatCreateGraph): in PETSc 3.18 a scaled copy, made while the matrix
 * lives, so that each new hierarchy held the finest matrix twice, the run's
 * memory peak. MIS aggregation reads only the graph's pattern, which is the
 * matrix's own (structurally symmetric); the scaled values serve a
 * threshold (-ppe_pc_gamg_threshold >= 0; off by default: -1), and then
 * the copy is made. */
static PetscErrorCode GraphIsMatrix(Mat A, PetscBool symmetrize, PetscBool scale, PetscReal filter, Mat *G)
{
  PetscFunctionBegin;
  if (filter >= 0) {
    PetscErrorCode (*copy)(Mat, PetscBool, PetscBool, PetscReal, Mat *) = NULL;
    PetscCall(PetscObjectQueryFunction((PetscObject)A, "MpsCreateGraphCopy_C", &copy));
    PetscCheck(copy, PetscObjectComm((PetscObject)A), PETSC_ERR_PLIB, "the matrix's own graph operation was not kept");
    PetscCall((*copy)(A, symmetrize, scale, filter, G));
  } else {
    PetscCall(PetscObjectReference((PetscObject)A));
    *G = A;
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Coarsenings that read the graph's values or copy it anyway: heavy-edge
 * matching (-ppe_mat_coarsen_type hem), MIS-k and aggressive levels (MIS-2). */
static PetscErrorCode GraphValuesRead(PetscBool *values)
{
  PetscInt  levels = 0;
  char      type[64] = "";
  PetscBool set, mis = PETSC_TRUE;

  PetscFunctionBegin;
  PetscCall(AggressiveLevels(&levels, &set));
  PetscCall(PetscOptionsGetString(NULL, "ppe_", "-mat_coarsen_type", type, sizeof(type), &set));
  if (!set) PetscCall(PetscOptionsGetString(NULL, NULL, "-mat_coarsen_type", type, sizeof(type), NULL));
  if (type[0]) PetscCall(PetscStrcmp(type, MATCOARSENMIS, &mis));
  *values = (PetscBool)(levels > 0 || !mis);
  PetscFunctionReturn(PETSC_SUCCESS);
}
#endif

PetscErrorCode MpsPPEShareGraph(Mat A)
{
  PetscFunctionBegin;
#if MPS_PPE_SHARED_GRAPH
  PetscBool values = PETSC_TRUE;
  PetscCall(GraphValuesRead(&values));
  if (!values) {
    PetscCall(PetscObjectComposeFunction((PetscObject)A, "MpsCreateGraphCopy_C", A->ops->creategraph));
    A->ops->creategraph = GraphIsMatrix;
  }
#else
  (void)A;
#endif
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsPPECreateKSP(MPI_Comm comm, KSP *ksp)
{
  PC pc;

  PetscFunctionBegin;
  PetscCall(KSPCreate(comm, ksp));
  PetscCall(KSPSetOptionsPrefix(*ksp, "ppe_"));
  PetscCall(KSPSetType(*ksp, KSPCG));
  PetscCall(KSPGetPC(*ksp, &pc));
  PetscCall(PCSetType(pc, PCGAMG));
  PetscCall(KSPSetNormType(*ksp, KSP_NORM_UNPRECONDITIONED)); /* a residual users can read */
  PetscCall(KSPSetTolerances(*ksp, 1e-8, 1e-50, PETSC_DEFAULT, 500));
  PetscCall(KSPSetInitialGuessNonzero(*ksp, PETSC_TRUE)); /* warm start */
  PetscCall(KSPSetFromOptions(*ksp));
  {
    /* the MPS stencil (~30 neighbours in 2D) is wide already: aggregating on it
     * without aggressive coarsening (MIS-2; PETSc's default 1 level) took 12.7 instead of 19 iterations and 1.45
     * instead of 1.78 KiB/particle, 11 % less time (80k dam break, 1 rank).
     * Set after the options (before them it is overwritten), unless given. */
    PetscInt  levels;
    PetscBool given;
    PetscCall(AggressiveLevels(&levels, &given));
    if (!given) PetscCall(PCGAMGSetAggressiveLevels(pc, 0));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsPPESetUp(KSP ksp)
{
  PetscBool given;

  PetscFunctionBegin;
  /* GAMG's Galerkin products keep their intermediate data on each result
   * for a numeric product again on the same pattern, which a kept hierarchy
   * never asks for (PCSetReusePreconditioner) and a new one starts from
   * scratch: freed inside the set-up it stays out of its peak (80k 2D dam
   * break, 2 ranks: 1.60 -> 1.39 KiB/particle). Only for the set-up, so that
   * no later product, checkpoint or -options_left sees the option. */
  PetscCall(PetscOptionsHasName(NULL, NULL, "-mat_product_clear", &given));
  if (!given) PetscCall(PetscOptionsSetValue(NULL, "-mat_product_clear", "true"));
  PetscCall(KSPSetUp(ksp));
  if (!given) PetscCall(PetscOptionsClearValue(NULL, "-mat_product_clear"));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsPPEReset(MpsPPE *e)
{
  PetscFunctionBegin;
  PetscCall(KSPDestroy(&e->ksp));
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
  PetscCall(MpsPPEReset(e));
  PetscCall(MatDestroy(&e->A));
  PetscCall(PetscFree2(e->capd, e->capo));
  PetscCall(VecDestroy(&e->b));
  PetscCall(VecDestroy(&e->p));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Every fluid and wall particle is a row; those on the free surface are
 * Dirichlet rows (p = 0, or surface_pressure: hydrostatic; decoupled), so the row set only changes when
 * particles leave, arrive or are lost, and a preconditioner can outlive a step. */
static inline PetscBool Row(const MpsParticles *P, PetscInt i)
{
  return (PetscBool)(P->kind[i] == MPS_FLUID || P->kind[i] == MPS_WALL);
}

static inline PetscBool Unknown(const MpsParticles *P, PetscInt i)
{
  return (PetscBool)(P->gidx[i] >= 0 && P->flag[i] == MPS_INNER);
}

/* Is j inside i's Laplacian radius? One test for the preallocation's count and the fill, so that no row
 * outgrows the room its count gave it (the rows go in whole: MAT_SORTED_FULL). */
static inline PetscBool InLaplacian(const MpsOperatorConstants *k, const MpsParticles *P, PetscInt i, PetscInt j, PetscReal *d2)
{
  *d2 = MpsDist2(&P->x[3 * i], &P->x[3 * j]);
  return (PetscBool)(*d2 < k->re_lap * k->re_lap);
}

PetscBool MpsPPEWillSetUp(const MpsPPE *e)
{
  return (PetscBool)(!e->ksp && e->nglobal > 0);
}

/* Keep the last preconditioner? Only while every rank has the rows it was
 * built for (no particle gone or arrived: arrivals carry gidx = -1), it is
 * younger than ppe_reuse steps and the last solve needed at most
 * ppe_reuse_growth times the iterations of the solve right after its set-up. */
PetscBool MpsPPEMayKeep(const MpsPPE *e, const MpsScene *sc)
{
  return (PetscBool)(e->ksp && e->age < sc->ppe_reuse && e->reason >= 0 && e->its <= sc->ppe_reuse_growth * e->its_fresh);
}

static PetscErrorCode KeepPreconditioner(MpsPPE *e, const MpsScene *sc, const MpsParticles *P, PetscBool *keep)
{
  PetscInt n = 0, ok;

  PetscFunctionBegin;
  ok = MpsPPEMayKeep(e, sc);
  for (PetscInt i = 0; ok && i < P->nown; i++) {
    if (!Row(P, i)) continue;
    if (P->gidx[i] < 0) ok = 0;
    n++;
  }
  if (n != e->nlocal) ok = 0;
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &ok, 1, MPIU_INT, MPI_MIN, e->comm));
  *keep = (PetscBool)ok;
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Right-hand side of -lap P = b at unknown i (the sign flipped, so that the
 * matrix is positive definite). */
/* A Dirichlet row's value: 0, or (surface_pressure: hydrostatic) the value Assemble put in P->p. */
static inline PetscReal SurfaceValue(const MpsScene *sc, const MpsParticles *P, PetscInt i)
{
  return sc->surface_hydrostatic ? P->p[i] : 0;
}

/* The particles' own value for row i's initial guess. */
static inline PetscReal Guess(const MpsScene *sc, const MpsParticles *P, PetscInt i)
{
  return P->flag[i] == MPS_INNER ? P->p[i] : SurfaceValue(sc, P, i);
}

static PetscReal Source(const MpsScene *sc, const MpsOperatorConstants *k, const MpsNeighbours *nb, const MpsParticles *P, PetscInt i, PetscReal dt)
{
  const PetscReal rdt2 = sc->rho / (dt * dt), dn = (P->n[i] - k->n0) / k->n0;
  switch (sc->source) {
  case MPS_SOURCE_STANDARD:
    if (sc->relaxation_dt > 0 && dt < sc->relaxation_dt) return sc->relaxation * (dt / sc->relaxation_dt) * rdt2 * dn; /* a fixed rate per unit time */
    return sc->relaxation * rdt2 * (P->n[i] - k->n0) / k->n0; /* this order: results bit for bit as before */
  case MPS_SOURCE_MIXED: return sc->mixed_gamma * rdt2 * dn - (1 - sc->mixed_gamma) * sc->rho / dt * MpsDivergence(k, nb, P, i);
  case MPS_SOURCE_HS: return sc->rho / (k->n0 * dt) * MpsNumberDensityRate(k, nb, P, i);
  case MPS_SOURCE_ECS: { /* error compensation with dynamic coefficients, at the predicted state */
    const PetscReal rate = MpsNumberDensityRate(k, nb, P, i), beta = PetscAbsReal(dt * rate / k->n0);
    return (1 + PetscAbsReal(dn)) * sc->rho / (k->n0 * dt) * rate + beta * rdt2 * dn;
  }
  }
  return 0;
}

/* Room for each row's entries: while every row fits the last preallocation
 * the matrix keeps its arrays (MatResetPreallocation). Arrays this large,
 * allocated anew, are mapped afresh (MpsHeapSetUp's threshold) and fault in
 * page by page when first written: at 80k particles, more than half of the
 * assembly. A new preallocation leaves `slack` spare entries per row: PPE_SLACK
 * when the matrix may outlive a step (ppe_reuse), none when it never does. */
#define PPE_SLACK 4
static PetscErrorCode Preallocate(MpsPPE *e, const PetscInt dnz[], const PetscInt onz[], PetscInt slack)
{
  PetscInt fits = e->capd != NULL;

  PetscFunctionBegin;
  for (PetscInt r = 0; fits && r < e->nlocal; r++) fits = dnz[r] <= e->capd[r] && onz[r] <= e->capo[r];
  PetscCall(MPIU_Allreduce(MPI_IN_PLACE, &fits, 1, MPIU_INT, MPI_MIN, e->comm)); /* one path on every rank */
  if (fits) {
    PetscCall(MatResetPreallocation(e->A));
    e->nrefill++;
  } else {
    PetscCall(PetscFree2(e->capd, e->capo));
    PetscCall(PetscMalloc2(e->nlocal + 1, &e->capd, e->nlocal + 1, &e->capo));
    for (PetscInt r = 0; r < e->nlocal; r++) {
      e->capd[r] = PetscMin(dnz[r] + slack, e->nlocal);
      e->capo[r] = PetscMin(onz[r] + slack, e->nglobal - e->nlocal);
    }
    PetscCall(MatXAIJSetPreallocation(e->A, 1, e->capd, e->capo, NULL, NULL));
  }
  /* a row past its room is a bug in the count: stop, do not let AIJ grow the arrays */
  PetscCall(MatSetOption(e->A, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_TRUE));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsPPERowLengths(const MpsPPE *e, PetscInt len[])
{
  Mat       blocks[2] = {e->A, NULL};
  PetscBool mpi;

  PetscFunctionBegin;
  PetscCheck(e->A, PETSC_COMM_SELF, PETSC_ERR_ARG_WRONGSTATE, "no pressure matrix assembled yet");
  PetscCall(PetscArrayzero(len, e->nlocal));
  PetscCall(PetscObjectTypeCompare((PetscObject)e->A, MATMPIAIJ, &mpi));
  if (mpi) PetscCall(MatMPIAIJGetSeqAIJ(e->A, &blocks[0], &blocks[1], NULL)); /* owned columns, then the others */
  for (int b = 0; b < 2 && blocks[b]; b++) {
    const PetscInt *ia, *ja;
    PetscInt        n;
    PetscBool       done;
    PetscCall(MatGetRowIJ(blocks[b], 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done));
    PetscCheck(done && n == e->nlocal, PETSC_COMM_SELF, PETSC_ERR_PLIB, "the pressure matrix's row structure is not at hand");
    for (PetscInt r = 0; r < n; r++) len[r] += ia[r + 1] - ia[r];
    PetscCall(MatRestoreRowIJ(blocks[b], 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done));
  }
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Sorts a row by column, values along (insertion: fewer moves than a quicksort on these rows). */
static inline void SortRow(PetscInt n, PetscInt cols[], PetscReal vals[])
{
  for (PetscInt a = 1; a < n; a++) {
    const PetscInt    c = cols[a];
    const PetscReal   v = vals[a];
    PetscInt          b = a;
    for (; b > 0 && cols[b - 1] > c; b--) {
      cols[b] = cols[b - 1];
      vals[b] = vals[b - 1];
    }
    cols[b] = c;
    vals[b] = v;
  }
}

/* One sorted row into A. MPIAIJ inserts entry by entry (16 ns an entry
 * against SeqAIJ's 3.4 for a sorted row copied whole; 2D tank, 5 mm, 2
 * ranks): the columns this rank owns, a contiguous run of the sorted row, go
 * into the diagonal block Ad as a whole row of local numbers, the others
 * through A. Ad is NULL on one rank (A is SeqAIJ). */
static PetscErrorCode InsertRow(const MpsPPE *e, Mat Ad, PetscInt grow, PetscInt nc, PetscInt cols[], const PetscScalar vals[])
{
  PetscInt lo = 0, hi;

  PetscFunctionBegin;
  if (!Ad) {
    PetscCall(MatSetValues(e->A, 1, &grow, nc, cols, vals, INSERT_VALUES));
    PetscFunctionReturn(PETSC_SUCCESS);
  }
  while (lo < nc && cols[lo] < e->start) lo++;
  for (hi = lo; hi < nc && cols[hi] < e->start + e->nlocal; hi++) cols[hi] -= e->start;
  const PetscInt lrow = grow - e->start;
  PetscCall(MatSetValues(Ad, 1, &lrow, hi - lo, cols + lo, vals + lo, INSERT_VALUES));
  if (lo > 0) PetscCall(MatSetValues(e->A, 1, &grow, lo, cols, vals, INSERT_VALUES));
  if (hi < nc) PetscCall(MatSetValues(e->A, 1, &grow, nc - hi, cols + hi, vals + hi, INSERT_VALUES));
  PetscFunctionReturn(PETSC_SUCCESS);
}

PetscErrorCode MpsPPEAssemble(MpsPPE *e, const MpsScene *sc, const MpsOperatorConstants *k, const MpsNeighbours *nb, MpsParticles *P, MpsHalo *halo, PetscReal dt)
{
  PetscInt    *dnz, *onz, *cols, maxrow = 1;
  PetscBool   keep = PETSC_FALSE, mpi;
  Mat          Ad = NULL;
  PetscReal  *vals, *bb, *pp;
  const PetscReal rdt2 = sc->rho / (dt * dt);

  PetscFunctionBegin;
  PetscCall(KeepPreconditioner(e, sc, P, &keep));
  if (!keep) { /* number the rows anew */
    PetscInt start = 0;
    PetscCall(MpsPPEReset(e)); /* first: it holds the last matrix and its GAMG hierarchy (the memory peak) */
    PetscCall(MatDestroy(&e->A));
    PetscCall(PetscFree2(e->capd, e->capo));
    PetscCall(VecDestroy(&e->b));
    PetscCall(VecDestroy(&e->p));
    e->nlocal = 0;
    for (PetscInt i = 0; i < P->nown; i++) e->nlocal += Row(P, i);
    PetscCallMPI(MPI_Exscan(&e->nlocal, &start, 1, MPIU_INT, MPI_SUM, e->comm));
    {
      PetscMPIInt rank;
      PetscCallMPI(MPI_Comm_rank(e->comm, &rank));
      if (rank == 0) start = 0;
    }
    PetscCall(MPIU_Allreduce(&e->nlocal, &e->nglobal, 1, MPIU_INT, MPI_SUM, e->comm));
    for (PetscInt i = 0, g = start; i < P->nown; i++) P->gidx[i] = Row(P, i) ? g++ : -1;
    e->start = start;
  }
  PetscCall(MpsHaloRefreshInt(halo, P->gidx)); /* the ghosts are new each step */
  if (sc->surface_hydrostatic) { /* the surface values enter their neighbours' right-hand sides, ghosts' too */
    for (PetscInt i = 0; i < P->nown; i++)
      if (P->flag[i] != MPS_INNER) P->p[i] = P->kind[i] == MPS_FLUID ? MpsSurfacePressureHydrostatic(k, nb, P, sc->rho, sc->g, i) : 0;
    PetscCall(MpsHaloRefreshReal(halo, P->p));
  }

  PetscCall(PetscCalloc2(e->nlocal + 1, &dnz, e->nlocal + 1, &onz));
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscInt r = P->gidx[i] - e->start; /* particles are re-sorted each step; rows keep their numbers */
    if (P->gidx[i] < 0) continue;
    dnz[r] = 1;
    for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) { /* every neighbour that is a row: an unknown now or once it, or i, leaves the surface */
      const PetscInt j = nb->idx[q];
      PetscReal      d2;
      if (P->gidx[j] < 0 || !InLaplacian(k, P, i, j, &d2)) continue;
      if (j < P->nown) dnz[r]++;
      else onz[r]++;
    }
    maxrow = PetscMax(maxrow, dnz[r] + onz[r]);
  }
  if (!e->A) {
    PetscCall(MatCreate(e->comm, &e->A));
    PetscCall(MatSetSizes(e->A, e->nlocal, e->nlocal, e->nglobal, e->nglobal));
    PetscCall(MatSetType(e->A, MATAIJ));
    PetscCall(MpsPPEShareGraph(e->A));
  }
  /* a kept preconditioner's matrix is refilled in place, so that its finest
   * level smooths with this step's operator and one matrix is held, not two */
  PetscCall(Preallocate(e, dnz, onz, sc->ppe_reuse > 0 ? PPE_SLACK : 0));
  PetscCall(MatSetOption(e->A, MAT_SYMMETRIC, PETSC_TRUE));
  PetscCall(MatSetOption(e->A, MAT_SPD, PETSC_TRUE));
  PetscCall(MatSetOption(e->A, MAT_SORTED_FULL, PETSC_TRUE)); /* each row whole and sorted in one call: AIJ copies it in */
  /* No I-nodes (groups of consecutive rows with one pattern): a matrix
   * refilled in place kept the groups of an earlier pattern, and its product
   * read entries that its rows no longer hold (a small cluster's Dirichlet
   * row came out 4e7 where its one entry times the guess was 0, and the
   * solve diverged). MPS rows rarely share a pattern, so there is little to
   * group anyway. */
  PetscCall(MatSetOption(e->A, MAT_USE_INODES, PETSC_FALSE));
  PetscCall(PetscObjectTypeCompare((PetscObject)e->A, MATMPIAIJ, &mpi));
  if (mpi) { /* MPIAIJ ignores MAT_SORTED_FULL; its diagonal block takes it */
    PetscCall(MatMPIAIJGetSeqAIJ(e->A, &Ad, NULL, NULL));
    PetscCall(MatSetOption(Ad, MAT_SORTED_FULL, PETSC_TRUE));
  }
  PetscCall(PetscFree2(dnz, onz));
  if (!e->b) PetscCall(MatCreateVecs(e->A, &e->p, &e->b));
  PetscCall(VecGetArray(e->b, &bb));
  PetscCall(VecGetArray(e->p, &pp));
  PetscCall(PetscMalloc2(maxrow, &cols, maxrow, &vals));
  for (PetscInt i = 0; i < P->nown; i++) {
    const PetscInt r    = P->gidx[i] - e->start;
    PetscInt       nc   = 1;
    PetscReal      diag = sc->compressibility * rdt2, bsurf = 0;
    if (P->gidx[i] < 0) continue;
    for (PetscInt q = nb->off[i]; q < nb->off[i + 1]; q++) {
      const PetscInt j = nb->idx[q];
      PetscReal      d2;
      if (!Row(P, j) || !InLaplacian(k, P, i, j, &d2)) continue;
      const PetscReal a = MpsLaplacianCoefficient(k, PetscSqrtReal(d2));
      diag += a;
      if (P->flag[i] == MPS_INNER && Unknown(P, j)) {
        cols[nc]   = P->gidx[j];
        vals[nc++] = -a;
      } else if (P->flag[i] == MPS_INNER && sc->surface_hydrostatic) bsurf += a * P->p[j]; /* a known neighbour's value */
    }
    if (diag <= 0) diag = 1; /* a Dirichlet row keeps its diagonal, the scale of its neighbours' (1: spray alone, no compressibility) */
    cols[0] = P->gidx[i];
    vals[0] = diag;
    SortRow(nc, cols, vals); /* AIJ inserts a sorted row without shifting its entries */
    PetscCall(InsertRow(e, Ad, P->gidx[i], nc, cols, vals));
    bb[r] = P->flag[i] == MPS_INNER ? Source(sc, k, nb, P, i, dt) + bsurf : diag * SurfaceValue(sc, P, i);
    /* warm start; while the rows keep their numbers an unknown starts from the
     * last solve's own value, which P->p holds clamped (80k dam break: 10.0
     * instead of 10.4 iterations per solve) */
    if (!keep || P->flag[i] != MPS_INNER) pp[r] = Guess(sc, P, i);
  }
  PetscCall(PetscFree2(cols, vals));
  PetscCall(VecRestoreArray(e->b, &bb));
  PetscCall(VecRestoreArray(e->p, &pp));
  PetscCall(MatAssemblyBegin(e->A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(e->A, MAT_FINAL_ASSEMBLY));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* CG on this step's operator; GAMG's coarse levels are those of the last
 * set-up unless `fresh`, its finest level is this step's operator (refilled
 * in place) and its smoother's Jacobi diagonal is recomputed. */
static PetscErrorCode SolveWithPreconditioner(MpsPPE *e, PetscBool fresh)
{
  PC        pc;
  PetscBool multigrid;

  PetscFunctionBegin;
  PetscCall(KSPGetPC(e->ksp, &pc));
  PetscCall(PCSetReusePreconditioner(pc, (PetscBool)!fresh));
  PetscCall(KSPSetOperators(e->ksp, e->A, e->A));
  if (fresh) PetscCall(MpsPPESetUp(e->ksp));
  PetscCall(PetscObjectTypeCompareAny((PetscObject)pc, &multigrid, PCGAMG, PCMG, ""));
  if (!fresh && multigrid) { /* other preconditioners (hypre's copy, Jacobi's diagonal) stay as they were built */
    PetscInt nl;
    KSP      smoother;
    PetscCall(PCMGGetLevels(pc, &nl));
    PetscCall(PCMGGetSmoother(pc, nl - 1, &smoother));
    PetscCall(KSPSetOperators(smoother, e->A, e->A));
  }
  PetscCall(KSPSolve(e->ksp, e->b, e->p));
  PetscCall(KSPGetConvergedReason(e->ksp, &e->reason));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* Every row's guess from the particles (P->p is still the last step's). */
static PetscErrorCode GuessFromParticles(MpsPPE *e, const MpsScene *sc, const MpsParticles *P)
{
  PetscReal *pp;

  PetscFunctionBegin;
  PetscCall(VecGetArray(e->p, &pp));
  for (PetscInt i = 0; i < P->nown; i++)
    if (P->gidx[i] >= 0) pp[P->gidx[i] - e->start] = Guess(sc, P, i);
  PetscCall(VecRestoreArray(e->p, &pp));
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
    if (e->ksp) { /* kept: the operator is this step's, the preconditioner the old one's */
      PetscCall(SolveWithPreconditioner(e, PETSC_FALSE));
      e->age++;
      if (e->reason < 0) { /* try once more with a fresh one, from the particles' pressure: the failed iterate may hold NaN */
        PetscCall(MpsPPEReset(e));
        PetscCall(GuessFromParticles(e, sc, P));
      }
    }
    if (!e->ksp) { /* GAMG in PETSc 3.18 cannot be reset to other sizes: a new hierarchy is a new KSP */
      PetscCall(MpsPPECreateKSP(e->comm, &e->ksp));
      PetscCall(SolveWithPreconditioner(e, PETSC_TRUE));
      e->age = 0;
      e->nsetup++;
    }
    PetscCall(KSPGetIterationNumber(e->ksp, &e->its));
    PetscCall(KSPGetResidualNorm(e->ksp, &e->rnorm));
    if (e->age == 0) e->its_fresh = e->its;
  }
  PetscCall(VecGetArrayRead(e->p, &pp));
  for (PetscInt i = 0; i < P->nown; i++) {
    if (P->gidx[i] < 0) P->p[i] = 0;
    else if (P->flag[i] != MPS_INNER) P->p[i] = SurfaceValue(sc, P, i);
    else {
      P->p[i] = pp[P->gidx[i] - e->start];
      if (sc->clamp_negative && P->p[i] < 0) P->p[i] = 0;
    }
  }
  PetscCall(VecRestoreArrayRead(e->p, &pp));
  PetscCall(MpsHaloRefreshReal(halo, P->p));
  PetscFunctionReturn(PETSC_SUCCESS);
}
