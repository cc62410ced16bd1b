/* The assembled PPE matrix: symmetric, positive diagonal, diagonally
 * dominant, free-surface rows decoupled, each row's length as the
 * partition reads it and its columns sorted; the solve converges, also in a
 * closed tank; a kept preconditioner gives the fresh one's pressure, its
 * solves start from the last solution, and one whose solve fails is
 * replaced and the solve tried again; a
 * matrix refilled in its last preallocation's arrays, or preallocated anew
 * when a row outgrows them, is the freshly assembled one; GAMG aggregates on
 * the matrix itself, not a copy, to the same preconditioner as on the copy
 * it makes when a threshold needs the values; its coarse matrices keep no
 * product data (1 and 2 ranks). */
#include "mps_test.h"
#include "mps_sim.h"
#include "mps_boundary.h"
#include "mps_log.h"
#include "mps_h5.h"

/* A simulation of `scene` with the options cleared but -quiet and, if
 * given, one more. */
static void Sim(MpsSim *s, const char *scene, const char *opt, const char *value)
{
  T(PetscOptionsClear(NULL));
  T(PetscOptionsSetValue(NULL, "-quiet", NULL));
  if (opt) T(PetscOptionsSetValue(NULL, opt, value));
  T(MpsSimCreate(PETSC_COMM_WORLD, scene, "test_ppe_out", PETSC_TRUE, NULL, s));
}

static void Check(const char *scene, PetscBool closed)
{
  MpsSim    s;
  PetscBool sym;
  Vec       one, r;
  PetscInt  ncand = 0, nall, ndir = 0, ndirall;
  const PetscReal *ra;

  Sim(&s, scene, NULL, NULL);
  T(MpsFreeSurface(&s.k, &s.P, s.count, s.scene.surface_beta, s.scene.surface_count_ratio));
  T(MpsHaloRefreshInt(&s.halo, s.P.flag));
  T(MpsPPEAssemble(&s.ppe, &s.scene, &s.k, &s.nb, &s.P, &s.halo, 1e-3));
  T(MatIsSymmetric(s.ppe.A, 1e-12, &sym));
  assert_true(sym);
  for (PetscInt i = 0; i < s.P.nown; i++) ncand += s.P.kind[i] != MPS_DUMMY;
  T(MPI_Allreduce(&ncand, &nall, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  assert_int_equal(s.ppe.nglobal, nall); /* every fluid and wall particle is a row */
  for (PetscInt i = 0; i < s.P.nown; i++) {
    PetscInt ncols;
    if (s.P.gidx[i] < 0 || s.P.flag[i] == MPS_INNER) continue;
    ndir++;
    T(MatGetRow(s.ppe.A, s.P.gidx[i], &ncols, NULL, NULL));
    assert_int_equal(ncols, 1); /* Dirichlet: decoupled */
    T(MatRestoreRow(s.ppe.A, s.P.gidx[i], &ncols, NULL, NULL));
  }
  T(MPI_Allreduce(&ndir, &ndirall, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
  {  /* the rows' lengths the partition weighs them by: each row's nonzeros */
    PetscInt *len, ncols;
    T(PetscMalloc1(s.ppe.nlocal + 1, &len));
    T(MpsPPERowLengths(&s.ppe, len));
    for (PetscInt r = 0; r < s.ppe.nlocal; r++) {
      const PetscInt *cols;
      T(MatGetRow(s.ppe.A, s.ppe.start + r, &ncols, &cols, NULL));
      assert_int_equal(len[r], ncols);
      for (PetscInt c = 1; c < ncols; c++) assert_true(cols[c - 1] < cols[c]); /* stored sorted, as AIJ's row-whole insertion assumes */
      T(MatRestoreRow(s.ppe.A, s.ppe.start + r, &ncols, &cols, NULL));
    }
    T(PetscFree(len));
  }
  if (closed) assert_int_equal(ndirall, 0);
  else assert_true(ndirall > 0);
  /* A 1 >= 0 row by row: diagonal dominance, the ground of CG's SPD requirement */
  T(MatCreateVecs(s.ppe.A, &one, &r));
  T(VecSet(one, 1.0));
  T(MatMult(s.ppe.A, one, r));
  T(VecGetArrayRead(r, &ra));
  for (PetscInt i = 0; i < s.ppe.nlocal; i++) assert_true(ra[i] >= -1e-9);
  T(VecRestoreArrayRead(r, &ra));
  T(VecDestroy(&one));
  T(VecDestroy(&r));
  T(MpsPPESolve(&s.ppe, &s.scene, &s.P, &s.halo));
  assert_true(s.ppe.reason > 0);
  T(MpsSimDestroy(&s));
}

/* Two steps' systems (particles moved a little in between): solved with the
 * first step's preconditioner kept (its matrix refilled in place) and with a
 * new one, the pressures agree to the solver's tolerance; with GAMG (finest
 * level on the new operator), hypre and Jacobi (as they were built). */
static void KeptPreconditioner(const char *pc)
{
  MpsSim      s;
  PetscReal   rmin, err, pmax;
  Vec         kept;
  Mat         first = NULL;
  PetscRandom rnd;
  Sim(&s, MPS_TEST_DATA "/tiny_tank.yaml", pc ? "-ppe_pc_type" : NULL, pc);
  assert_true(s.scene.ppe_reuse > 0); /* the default */
  T(PetscRandomCreate(PETSC_COMM_SELF, &rnd));
  for (int step = 0; step < 2; step++) {
    if (step) {
      for (PetscInt i = 0; i < s.P.nown; i++) {
        PetscReal d;
        if (s.P.kind[i] != MPS_FLUID) continue;
        T(PetscRandomGetValueReal(rnd, &d));
        s.P.x[3 * i] += 0.02 * s.scene.l0 * (d - 0.5);
      }
      T(MpsHaloRefreshVec(&s.halo, s.P.x));
    }
    T(MpsNumberDensity(&s.k, &s.nb, &s.P, s.count, &rmin));
    T(MpsFreeSurface(&s.k, &s.P, s.count, s.scene.surface_beta, s.scene.surface_count_ratio));
    T(MpsHaloRefreshInt(&s.halo, s.P.flag));
    T(MpsPPEAssemble(&s.ppe, &s.scene, &s.k, &s.nb, &s.P, &s.halo, 1e-3));
    T(MpsPPESolve(&s.ppe, &s.scene, &s.P, &s.halo));
    assert_true(s.ppe.reason > 0);
    if (!step) first = s.ppe.A;
  }
  assert_int_equal(s.ppe.nsetup, 1);
  assert_int_equal(s.ppe.age, 1);
  assert_ptr_equal(s.ppe.A, first); /* refilled in place */
  T(VecDuplicate(s.ppe.p, &kept));
  T(VecCopy(s.ppe.p, kept));
  for (PetscInt i = 0; i < s.P.nown; i++) s.P.p[i] = 0; /* the fresh solve starts from zero, not from the answer */
  T(MpsPPEReset(&s.ppe));
  T(MpsPPEAssemble(&s.ppe, &s.scene, &s.k, &s.nb, &s.P, &s.halo, 1e-3));
  T(MpsPPESolve(&s.ppe, &s.scene, &s.P, &s.halo));
  assert_int_equal(s.ppe.nsetup, 2);
  T(VecNorm(s.ppe.p, NORM_INFINITY, &pmax)); /* the raw solution: here mostly suction, clipped on the particles */
  T(VecAXPY(kept, -1.0, s.ppe.p));
  T(VecNorm(kept, NORM_INFINITY, &err));
  assert_true(pmax > 0);
  assert_true(err < 1e-6 * pmax);
  T(VecDestroy(&kept));
  T(PetscRandomDestroy(&rnd));
  T(MpsSimDestroy(&s));
  T(PetscOptionsClear(NULL));
}

static void test_kept_gamg(void **state)
{
  (void)state;
  KeptPreconditioner(NULL);
}

/* preconditioners that are not multigrid keep what they built (hypre its own
 * copy of the matrix) */
static void test_kept_hypre(void **state)
{
  (void)state;
  KeptPreconditioner("hypre");
}

static void test_kept_jacobi(void **state)
{
  (void)state;
  KeptPreconditioner("jacobi");
}

/* One fluid particle on each rank, inside the water, by 1.5 l0, the
 * neighbour lists built anew: pairs leave the Laplacian's radius and others
 * enter it, so the matrix's pattern changes, by a few entries a row. (Only
 * one: the lattice puts neighbours at exactly r_e, and small moves of all of
 * them would take many across it at once; and not next to a wall, where a
 * move of 1.5 l0 adds more rows to its own than any step would.) */
static void MoveFluid(MpsSim *s)
{
  for (PetscInt i = 0; i < s->P.nown; i++) {
    const PetscReal *x = &s->P.x[3 * i], l0 = s->scene.l0;
    if (s->P.kind[i] != MPS_FLUID || x[0] < 5 * l0 || x[0] > 0.2 - 7 * l0 || x[1] < 5 * l0 || x[1] > 0.1 - 5 * l0) continue;
    s->P.x[3 * i] += 1.5 * l0;
    break;
  }
  T(MpsHaloRefreshVec(&s->halo, s->P.x));
  T(MpsNeighboursBuild(&s->nb, s->scene.dim, &s->P, PetscMax(s->k.re_n, s->k.re_lap)));
}

/* The tiny tank at its own spacing, or at `spacing` (an option value) */
static void TinyTankAt(MpsSim *s, const char *spacing)
{
  Sim(s, MPS_TEST_DATA "/tiny_tank.yaml", spacing ? "-spacing" : NULL, spacing);
}

static void TinyTank(MpsSim *s)
{
  TinyTankAt(s, NULL);
}

/* Number density and the free surface at the current positions. */
static void SurfaceFlags(MpsSim *s)
{
  PetscReal rmin;
  T(MpsNumberDensity(&s->k, &s->nb, &s->P, s->count, &rmin));
  T(MpsFreeSurface(&s->k, &s->P, s->count, s->scene.surface_beta, s->scene.surface_count_ratio));
}

static void AssembleStep(MpsSim *s)
{
  SurfaceFlags(s);
  T(MpsHaloRefreshInt(&s->halo, s->P.flag));
  T(MpsPPEAssemble(&s->ppe, &s->scene, &s->k, &s->nb, &s->P, &s->halo, 1e-3));
}

/* The matrix as it stands equals, entry for entry and in structure, the one
 * a new preallocation assembles; then a solve, so that the next step keeps
 * this preconditioner. */
static void AssertSameAsFresh(MpsSim *s)
{
  Mat       kept;
  PetscBool eq;
  T(MatDuplicate(s->ppe.A, MAT_COPY_VALUES, &kept));
  T(MpsPPEReset(&s->ppe));
  T(MpsPPEAssemble(&s->ppe, &s->scene, &s->k, &s->nb, &s->P, &s->halo, 1e-3));
  assert_true(s->ppe.A != kept);
  T(MatEqual(kept, s->ppe.A, &eq));
  assert_true(eq);
  T(MatDestroy(&kept));
  T(MpsPPESolve(&s->ppe, &s->scene, &s->P, &s->halo));
  assert_true(s->ppe.reason > 0);
}

/* A kept preconditioner's solve that fails (here: its guess is NaN, as a
 * diverged iterate can be) is tried again with a fresh one, from the
 * particles' pressure, not from the failed iterate. */
static void test_kept_fails(void **state)
{
  MpsSim s;
  (void)state;
  TinyTank(&s);
  for (int step = 0; step < 2; step++) {
    AssembleStep(&s);
    if (step) {
      assert_non_null(s.ppe.ksp); /* kept */
      T(VecSet(s.ppe.p, NAN));
    }
    T(MpsPPESolve(&s.ppe, &s.scene, &s.P, &s.halo));
    assert_true(s.ppe.reason > 0);
  }
  assert_int_equal(s.ppe.nsetup, 2); /* the retry's */
  assert_int_equal(s.ppe.age, 0);
  for (PetscInt i = 0; i < s.P.nown; i++) assert_false(PetscIsInfOrNanReal(s.P.p[i]));
  T(MpsSimDestroy(&s));
  T(PetscOptionsClear(NULL));
}

/* While the preconditioner is kept, an unknown's initial guess is the last
 * solve's own value (negative ones too), not the particles' pressure. */
static void test_warm_start(void **state)
{
  MpsSim             s;
  Vec                last;
  const PetscScalar *la, *pa;
  PetscInt           nonzero = 0, differ = 0;
  (void)state;
  TinyTank(&s);
  AssembleStep(&s);
  T(MpsPPESolve(&s.ppe, &s.scene, &s.P, &s.halo));
  assert_true(s.ppe.reason > 0);
  T(VecDuplicate(s.ppe.p, &last));
  T(VecCopy(s.ppe.p, last));
  for (PetscInt i = 0; i < s.P.nown; i++) s.P.p[i] = 0;
  AssembleStep(&s);
  assert_non_null(s.ppe.ksp); /* kept */
  T(VecGetArrayRead(last, &la));
  T(VecGetArrayRead(s.ppe.p, &pa));
  for (PetscInt i = 0; i < s.P.nown; i++) {
    const PetscInt r = s.P.gidx[i] - s.ppe.start;
    if (s.P.gidx[i] < 0 || s.P.flag[i] != MPS_INNER) continue;
    if (pa[r] != la[r]) differ++;
    if (la[r] != 0) nonzero++;
  }
  T(VecRestoreArrayRead(s.ppe.p, &pa));
  T(VecRestoreArrayRead(last, &la));
  assert_int_equal(MPI_Allreduce(MPI_IN_PLACE, &nonzero, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD), MPI_SUCCESS);
  assert_int_equal(differ, 0);
  assert_true(nonzero > 0); /* the guess is not the particles' zeros */
  T(VecDestroy(&last));
  T(MpsSimDestroy(&s));
  T(PetscOptionsClear(NULL));
}

static void test_refill(void **state)
{
  MpsSim      s;
  MatInfo     info;
  (void)state;
  TinyTank(&s);
  AssembleStep(&s);
  T(MpsPPESolve(&s.ppe, &s.scene, &s.P, &s.halo));
  assert_int_equal(s.ppe.nrefill, 0); /* a first matrix is preallocated */
  MoveFluid(&s);
  AssembleStep(&s);
  assert_int_equal(s.ppe.nrefill, 1); /* the rows fit: the arrays are kept */
  T(MatGetInfo(s.ppe.A, MAT_LOCAL, &info));
  assert_true(info.mallocs == 0); /* and AIJ did not grow them */
  AssertSameAsFresh(&s);
  MoveFluid(&s);
  if (s.ppe.nlocal > 0) s.ppe.capd[0] = 0; /* one row (on each rank) outgrows its room */
  AssembleStep(&s);
  assert_int_equal(s.ppe.nrefill, 1); /* so every rank preallocates anew */
  AssertSameAsFresh(&s);
  T(MpsSimDestroy(&s));
  T(PetscOptionsClear(NULL));
}

/* The matrix's product equals that of its own rows (copied row by row into
 * a new matrix). */
static void AssertProductOfRows(Mat A)
{
  Mat         B;
  Vec         x, y, z;
  PetscRandom rnd;
  PetscInt    rs, re;
  PetscReal   err, ref;

  T(MatGetOwnershipRange(A, &rs, &re));
  T(MatCreate(PETSC_COMM_WORLD, &B));
  T(MatSetSizes(B, re - rs, re - rs, PETSC_DETERMINE, PETSC_DETERMINE));
  T(MatSetType(B, MATAIJ));
  T(MatXAIJSetPreallocation(B, 1, NULL, NULL, NULL, NULL));
  T(MatSetOption(B, MAT_NEW_NONZERO_ALLOCATION_ERR, PETSC_FALSE));
  for (PetscInt i = rs; i < re; i++) {
    PetscInt           nc;
    const PetscInt    *c;
    const PetscScalar *v;
    T(MatGetRow(A, i, &nc, &c, &v));
    T(MatSetValues(B, 1, &i, nc, c, v, INSERT_VALUES));
    T(MatRestoreRow(A, i, &nc, &c, &v));
  }
  T(MatAssemblyBegin(B, MAT_FINAL_ASSEMBLY));
  T(MatAssemblyEnd(B, MAT_FINAL_ASSEMBLY));
  T(MatCreateVecs(A, &x, &y));
  T(VecDuplicate(y, &z));
  T(PetscRandomCreate(PETSC_COMM_WORLD, &rnd));
  T(VecSetRandom(x, rnd));
  T(MatMult(A, x, y));
  T(MatMult(B, x, z));
  T(VecNorm(z, NORM_INFINITY, &ref));
  T(VecAXPY(y, -1.0, z));
  T(VecNorm(y, NORM_INFINITY, &err));
  assert_true(err <= 1e-12 * ref);
  T(PetscRandomDestroy(&rnd));
  T(VecDestroy(&x));
  T(VecDestroy(&y));
  T(VecDestroy(&z));
  T(MatDestroy(&B));
}

/* The droplets' water lifted into clusters of five above its tank, each
 * cluster's rows unknowns: consecutive rows with one pattern, which PETSc's
 * AIJ groups as I-nodes (it does where they save a fifth of the rows). At
 * the next step the clusters are Dirichlet rows again, a diagonal each, and
 * the matrix is refilled in place. Its product must still be its rows':
 * with I-nodes the groups of the earlier pattern outlived the refill (rows
 * inserted sorted and whole do not count as a new pattern) and the product
 * read entries the rows no longer held. */
static void test_refill_product(void **state)
{
  MpsSim      s;
  PetscMPIInt rank;
  PetscInt    n = 0;
  (void)state;
  Sim(&s, MPS_TEST_DATA "/droplets.yaml", NULL, NULL);
  T(MPI_Comm_rank(PETSC_COMM_WORLD, &rank));
  for (PetscInt i = 0; i < s.P.nown; i++) {
    const PetscReal d[5][2] = {{0, 0}, {0.8, 0}, {-0.8, 0}, {0, 0.8}, {0, -0.8}}, l0 = s.scene.l0;
    const PetscInt  c = n / 5;
    if (s.P.kind[i] != MPS_FLUID || c >= 4) continue;
    /* 6 l0 apart, each rank's in its own row, 5 l0 and more above the walls */
    s.P.x[3 * i]     = -0.04 + 0.06 * c + d[n % 5][0] * l0;
    s.P.x[3 * i + 1] = 0.11 + 0.06 * rank + d[n % 5][1] * l0;
    n++;
  }
  assert_true(n >= 10); /* two clusters at least on each rank */
  T(MpsHaloRefreshVec(&s.halo, s.P.x));
  T(MpsNeighboursBuild(&s.nb, s.scene.dim, &s.P, PetscMax(s.k.re_n, s.k.re_lap)));
  SurfaceFlags(&s);
  for (PetscInt i = 0; i < s.P.nown; i++)
    if (s.P.kind[i] == MPS_FLUID && s.P.x[3 * i + 1] > 0.09) s.P.flag[i] = MPS_INNER;
  T(MpsHaloRefreshInt(&s.halo, s.P.flag));
  T(MpsPPEAssemble(&s.ppe, &s.scene, &s.k, &s.nb, &s.P, &s.halo, 1e-3));
  AssertProductOfRows(s.ppe.A);
  T(MpsPPESolve(&s.ppe, &s.scene, &s.P, &s.halo)); /* the rows keep their numbers */
  AssembleStep(&s);                                 /* the clusters on the surface */
  assert_int_equal(s.ppe.nrefill, 1);
  AssertProductOfRows(s.ppe.A);
  T(MpsSimDestroy(&s));
  T(PetscOptionsClear(NULL));
}

/* The pressure matrix is its own aggregation graph (no copy) unless a
 * threshold drops couplings by value; a threshold on the finest level that
 * drops none (1e-10: the weakest scaled coupling here is far above it) builds
 * on the copy the same preconditioner: the same iterations, the same
 * pressure. With aggressive coarsening GAMG gets the copy. */
static void test_graph(void **state)
{
  MpsSim    s;
  Vec       shared;
  PetscInt  its;
  PetscReal err, pmax;
  (void)state;
  TinyTank(&s);
  AssembleStep(&s);
#if MPS_PPE_SHARED_GRAPH
  {
    Mat     G;
    MatInfo ia, ig;
    T(MatCreateGraph(s.ppe.A, PETSC_TRUE, PETSC_TRUE, -1, &G));
    assert_ptr_equal(G, s.ppe.A);
    T(MatDestroy(&G));
    T(MatCreateGraph(s.ppe.A, PETSC_TRUE, PETSC_TRUE, 1e-10, &G));
    assert_true(G != s.ppe.A);
    T(MatGetInfo(s.ppe.A, MAT_GLOBAL_SUM, &ia));
    T(MatGetInfo(G, MAT_GLOBAL_SUM, &ig));
    assert_true(ig.nz_used == ia.nz_used); /* it drops nothing */
    T(MatDestroy(&G));
  }
#endif
  for (PetscInt i = 0; i < s.P.nown; i++) s.P.p[i] = 0;
  T(MpsPPESolve(&s.ppe, &s.scene, &s.P, &s.halo));
  assert_true(s.ppe.reason > 0);
  its = s.ppe.its;
  T(VecDuplicate(s.ppe.p, &shared));
  T(VecCopy(s.ppe.p, shared));
  T(PetscOptionsSetValue(NULL, "-ppe_pc_gamg_threshold", "1e-10,-1,-1,-1,-1,-1,-1,-1"));
  for (PetscInt i = 0; i < s.P.nown; i++) s.P.p[i] = 0;
  T(MpsPPEReset(&s.ppe));
  T(MpsPPEAssemble(&s.ppe, &s.scene, &s.k, &s.nb, &s.P, &s.halo, 1e-3));
  T(MpsPPESolve(&s.ppe, &s.scene, &s.P, &s.halo));
  assert_true(s.ppe.reason > 0);
  assert_int_equal(s.ppe.its, its);
  T(VecNorm(s.ppe.p, NORM_INFINITY, &pmax));
  T(VecAXPY(shared, -1.0, s.ppe.p));
  T(VecNorm(shared, NORM_INFINITY, &err));
  assert_true(pmax > 0);
  assert_true(err <= 1e-12 * pmax);
  T(VecDestroy(&shared));
  T(MpsSimDestroy(&s));
#if MPS_PPE_SHARED_GRAPH
  {
    Mat G;
    TinyTank(&s);
    T(PetscOptionsSetValue(NULL, "-ppe_pc_gamg_aggressive_coarsening", "1"));
    AssembleStep(&s);
    T(MatCreateGraph(s.ppe.A, PETSC_TRUE, PETSC_TRUE, -1, &G));
    assert_true(G != s.ppe.A);
    T(MatDestroy(&G));
    T(MpsSimDestroy(&s));
  }
#endif
  T(PetscOptionsClear(NULL));
}

/* GAMG's coarse matrices keep no Galerkin product data once set up
 * (MpsPPESetUp: -mat_product_clear for the set-up alone), unless the option
 * says otherwise. */
static void Products(PetscBool cleared)
{
  MpsSim   s;
  PC       pc;
  PetscInt nl, nptap = 0;
  TinyTankAt(&s, "0.0025"); /* three levels: one between the matrix and the coarsest */
  if (!cleared) T(PetscOptionsSetValue(NULL, "-mat_product_clear", "false")); /* read at the set-up */
  AssembleStep(&s);
  T(MpsPPESolve(&s.ppe, &s.scene, &s.P, &s.halo));
  assert_true(s.ppe.reason > 0);
  T(KSPGetPC(s.ppe.ksp, &pc));
  T(PCMGGetLevels(pc, &nl));
  assert_true(nl >= 3);
  for (PetscInt l = 0; l < nl - 1; l++) { /* 0 the coarsest, nl - 1 the pressure matrix */
    KSP            smoother;
    Mat            Ac;
    MatProductType type;
    T(PCMGGetSmoother(pc, l, &smoother));
    T(KSPGetOperators(smoother, &Ac, NULL));
    T(MatProductGetType(Ac, &type));
    if (cleared) assert_int_equal(type, MATPRODUCT_UNSPECIFIED);
    nptap += type == MATPRODUCT_PtAP;
  }
  if (!cleared) assert_true(nptap > 0); /* the level below the matrix, unless GAMG moved it to fewer ranks */
  else {
    PetscBool left;
    T(PetscOptionsHasName(NULL, NULL, "-mat_product_clear", &left));
    assert_false(left); /* set for the set-up alone */
  }
  T(MpsSimDestroy(&s));
  T(PetscOptionsClear(NULL));
}

static void test_products(void **state)
{
  (void)state;
  Products(PETSC_TRUE);
  Products(PETSC_FALSE);
}

static void test_open_tank(void **state)
{
  (void)state;
  Check(MPS_TEST_DATA "/tiny_tank.yaml", PETSC_FALSE);
}

static void test_closed_tank(void **state)
{
  (void)state;
  Check(MPS_TEST_DATA "/closed_tank.yaml", PETSC_TRUE);
}

int main(int argc, char **argv)
{
  const struct CMUnitTest tests[] = {cmocka_unit_test(test_open_tank), cmocka_unit_test(test_closed_tank), cmocka_unit_test(test_kept_gamg), cmocka_unit_test(test_kept_hypre), cmocka_unit_test(test_kept_jacobi), cmocka_unit_test(test_kept_fails), cmocka_unit_test(test_warm_start), cmocka_unit_test(test_refill), cmocka_unit_test(test_refill_product), cmocka_unit_test(test_graph), cmocka_unit_test(test_products)};
  int failed, any;
  MpsH5BeforeInit(); /* it writes snapshots, as the solver does */
  if (PetscInitialize(&argc, &argv, NULL, NULL)) return 1;
  if (MpsLogRegister()) return 1;
  failed = cmocka_run_group_tests(tests, NULL, NULL);
  MPI_Allreduce(&failed, &any, 1, MPI_INT, MPI_MAX, PETSC_COMM_WORLD);
  if (PetscFinalize()) return 1;
  return any ? 1 : 0;
}
