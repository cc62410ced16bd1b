/* mps_ppe_floor: the cost floor of one MPS pressure solve.
 *
 * Builds the MPS pressure matrix of a perfect square lattice (2D, spacing
 * l0 = 1) of nx x ny unknowns (default nx = round(sqrt(n)), ny = round(n/nx)): a_ij = w(r_ij) = re/r - 1 for r < re
 * (re = -re, default 3.1 l0 like radius_lap), diagonal = sum of w over ALL
 * lattice neighbours, those outside the block included (they are Dirichlet
 * P = 0 and eliminated). Rows are numbered row-major and distributed over
 * the ranks in contiguous blocks (MPIAIJ). It then times ONE CG + GAMG solve
 * the way the solver does it at a step that builds a new preconditioner: a
 * fresh KSP configured by MpsPPECreateKSP (prefix ppe_, CG, GAMG, rtol
 * 1e-8, unpreconditioned norm), zero initial guess, preconditioner set-up
 * included; repeated -repeat times, the minimum is reported. Any -ppe_
 * option overrides (e.g. -ppe_pc_type hypre).
 *
 *   mpiexec -n 2 mps_ppe_floor -n 20000 [-nx NX -ny NY] [-repeat 5] [-rhs ones|random]
 *
 * Prints one line of JSON on rank 0; peak_rss_growth_bytes is the growth of the
 * peak resident set (ru_maxrss) from after PetscInitialize to the end, summed
 * over ranks: matrix, vectors, KSP and preconditioner. spmv_ns_per_nonzero is
 * one bare product A x (fastest of 20) per stored nonzero: what the memory
 * hierarchy charges for the solve's main kernel at this size.
 */
#include <sys/resource.h>
#include <petscksp.h>
#include "mps_compat.h"
#include "mps_ppe.h"
#include "mps_log.h"

static double MaxRssBytes(void)
{
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return 1024.0 * (double)u.ru_maxrss;
}

static PetscReal W(PetscReal r, PetscReal re)
{
  return (r > 0 && r < re) ? re / r - 1.0 : 0.0;
}

static PetscErrorCode Assemble(PetscInt nx, PetscInt ny, PetscReal re, Mat *A)
{
  const PetscInt R = (PetscInt)PetscFloorReal(re);
  PetscInt       lo, hi, nnb = 0, *di, *dj, *cols, *dnz, *onz, nlocal;
  PetscReal     *w, *vals, diag = 0;

  PetscFunctionBegin;
  /* stencil of the lattice inside re */
  PetscCall(PetscMalloc3((2 * R + 1) * (2 * R + 1), &di, (2 * R + 1) * (2 * R + 1), &dj, (2 * R + 1) * (2 * R + 1), &w));
  for (PetscInt b = -R; b <= R; b++)
    for (PetscInt a = -R; a <= R; a++) {
      const PetscReal ww = W(PetscSqrtReal((PetscReal)(a * a + b * b)), re);
      if (ww <= 0) continue;
      di[nnb] = a;
      dj[nnb] = b;
      w[nnb]  = ww;
      diag += ww;
      nnb++;
    }
  { /* contiguous blocks of rows, PETSc's default split */
    PetscInt N = nx * ny;
    nlocal     = PETSC_DECIDE;
    PetscCall(PetscSplitOwnership(PETSC_COMM_WORLD, &nlocal, &N));
    PetscCallMPI(MPI_Scan(&nlocal, &hi, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
    lo = hi - nlocal;
  }
  PetscCall(PetscCalloc2(nlocal + 1, &dnz, nlocal + 1, &onz));
  for (PetscInt row = lo; row < hi; row++) {
    const PetscInt i = row % nx, j = row / nx;
    dnz[row - lo] = 1;
    for (PetscInt q = 0; q < nnb; q++) {
      const PetscInt ii = i + di[q], jj = j + dj[q];
      if (ii < 0 || ii >= nx || jj < 0 || jj >= ny) continue;
      const PetscInt col = jj * nx + ii;
      if (col >= lo && col < hi) dnz[row - lo]++;
      else onz[row - lo]++;
    }
  }
  PetscCall(MatCreate(PETSC_COMM_WORLD, A));
  PetscCall(MatSetSizes(*A, nlocal, nlocal, nx * ny, nx * ny));
  PetscCall(MatSetType(*A, MATAIJ));
  PetscCall(MatSeqAIJSetPreallocation(*A, 0, dnz));
  PetscCall(MatMPIAIJSetPreallocation(*A, 0, dnz, 0, onz));
  PetscCall(MatSetOption(*A, MAT_SYMMETRIC, PETSC_TRUE));
  PetscCall(MatSetOption(*A, MAT_SPD, PETSC_TRUE));
  PetscCall(PetscFree2(dnz, onz));
  PetscCall(PetscMalloc2(nnb + 1, &cols, nnb + 1, &vals));
  for (PetscInt row = lo; row < hi; row++) {
    const PetscInt i = row % nx, j = row / nx;
    PetscInt       nc = 1;
    cols[0] = row;
    vals[0] = diag; /* neighbours outside the block are P = 0: eliminated */
    for (PetscInt q = 0; q < nnb; q++) {
      const PetscInt ii = i + di[q], jj = j + dj[q];
      if (ii < 0 || ii >= nx || jj < 0 || jj >= ny) continue;
      cols[nc]   = jj * nx + ii;
      vals[nc++] = -w[q];
    }
    PetscCall(MatSetValues(*A, 1, &row, nc, cols, vals, INSERT_VALUES));
  }
  PetscCall(MatAssemblyBegin(*A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(*A, MAT_FINAL_ASSEMBLY));
  PetscCall(PetscFree2(cols, vals));
  PetscCall(PetscFree3(di, dj, w));
  PetscFunctionReturn(PETSC_SUCCESS);
}

/* One solve as the solver does it each step: new KSP, set-up, solve. */
static PetscErrorCode SolveOnce(Mat A, Vec b, Vec x, PetscInt *its, PetscReal *rnorm, KSPConvergedReason *reason, char pctype[], size_t len)
{
  KSP    ksp;
  PC     pc;
  PCType t;

  PetscFunctionBegin;
  PetscCall(VecZeroEntries(x));
  PetscCall(MpsPPECreateKSP(PETSC_COMM_WORLD, &ksp)); /* the solver's own configuration */
  PetscCall(KSPSetInitialGuessNonzero(ksp, PETSC_FALSE));
  PetscCall(KSPGetPC(ksp, &pc));
  PetscCall(KSPSetOperators(ksp, A, A));
  PetscCall(KSPSetUp(ksp));
  PetscCall(KSPSolve(ksp, b, x));
  PetscCall(KSPGetIterationNumber(ksp, its));
  PetscCall(KSPGetResidualNorm(ksp, rnorm));
  PetscCall(KSPGetConvergedReason(ksp, reason));
  PetscCall(PCGetType(pc, &t));
  PetscCall(PetscStrncpy(pctype, t, len));
  PetscCall(KSPDestroy(&ksp));
  PetscFunctionReturn(PETSC_SUCCESS);
}

int main(int argc, char **argv)
{
  PetscInt           n = 20000, nx = 0, ny = 0, repeat = 5, its = 0, its_min = 0;
  PetscReal          re = 3.1, rnorm = 0, bnorm;
  PetscBool          set;
  char               rhs[32] = "ones", pctype[64] = "";
  Mat                A;
  Vec                b, x;
  double             t, tmin = 1e300, tasm, *all;
  PetscMPIInt        size;
  KSPConvergedReason reason = KSP_CONVERGED_ITERATING;

  PetscCall(PetscInitialize(&argc, &argv, NULL, "mps_ppe_floor: time one CG+GAMG MPS pressure solve on a perfect lattice"));
  double rss0 = MaxRssBytes(), rss1;
  MpsHeapSetUp(); /* as the solver */
  PetscCallMPI(MPI_Comm_size(PETSC_COMM_WORLD, &size));
  PetscOptionsBegin(PETSC_COMM_WORLD, NULL, "PPE floor options", NULL);
  PetscCall(PetscOptionsInt("-n", "target number of unknowns (square lattice)", NULL, n, &n, NULL));
  PetscCall(PetscOptionsInt("-nx", "lattice points along x (overrides -n)", NULL, nx, &nx, NULL));
  PetscCall(PetscOptionsInt("-ny", "lattice points along y (overrides -n)", NULL, ny, &ny, NULL));
  PetscCall(PetscOptionsReal("-re", "influence radius of the Laplacian [l0]", NULL, re, &re, NULL));
  PetscCall(PetscOptionsInt("-repeat", "timed solves; the minimum is reported", NULL, repeat, &repeat, NULL));
  PetscCall(PetscOptionsString("-rhs", "right-hand side: ones or random (fixed seed)", NULL, rhs, rhs, sizeof(rhs), &set));
  PetscOptionsEnd();
  if (nx <= 0 && ny <= 0) { /* nearly square, nx * ny as close to n as the rounding allows */
    nx = PetscMax(1, (PetscInt)(PetscSqrtReal((PetscReal)n) + 0.5));
    ny = PetscMax(1, (PetscInt)((PetscReal)n / nx + 0.5));
  } else if (nx <= 0) nx = PetscMax(1, (PetscInt)((PetscReal)n / ny + 0.5));
  else if (ny <= 0) ny = PetscMax(1, (PetscInt)((PetscReal)n / nx + 0.5));
  PetscCheck(repeat >= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-repeat must be >= 1");

  PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
  t = MPI_Wtime();
  PetscCall(Assemble(nx, ny, re, &A));
  PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
  tasm = MPI_Wtime() - t;

  PetscCall(MatCreateVecs(A, &x, &b));
  if (!strcmp(rhs, "random")) {
    PetscRandom r;
    PetscCall(PetscRandomCreate(PETSC_COMM_WORLD, &r));
    PetscCall(PetscRandomSetSeed(r, 12345));
    PetscCall(PetscRandomSeed(r));
    PetscCall(VecSetRandom(b, r));
    PetscCall(PetscRandomDestroy(&r));
  } else {
    PetscCheck(!strcmp(rhs, "ones"), PETSC_COMM_WORLD, PETSC_ERR_ARG_WRONG, "-rhs must be ones or random");
    PetscCall(VecSet(b, 1.0));
  }
  PetscCall(VecNorm(b, NORM_2, &bnorm));

  PetscCall(PetscMalloc1(repeat, &all));
  for (PetscInt k = 0; k < repeat; k++) {
    double dt;
    PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
    t = MPI_Wtime();
    PetscCall(SolveOnce(A, b, x, &its, &rnorm, &reason, pctype, sizeof(pctype)));
    dt = MPI_Wtime() - t;
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &dt, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD));
    all[k] = dt;
    if (dt < tmin) {
      tmin    = dt;
      its_min = its;
    }
  }
  double   tspmv = 1e300;
  MatInfo  info;
  for (int k = 0; k < 20; k++) {
    double dt;
    PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
    t = MPI_Wtime();
    PetscCall(MatMult(A, b, x));
    dt = MPI_Wtime() - t;
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &dt, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD));
    tspmv = PetscMin(tspmv, dt);
  }
  PetscCall(MatGetInfo(A, MAT_GLOBAL_SUM, &info));
  rss1 = MaxRssBytes() - rss0;
  PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, &rss1, 1, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "{\"peak_rss_growth_bytes\": %.0f, \"nonzeros\": %.0f, \"spmv_ns_per_nonzero\": %.4g, ", rss1, (double)info.nz_used, 1e9 * tspmv / PetscMax(1.0, (double)info.nz_used)));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "\"unknowns\": %" PetscInt_FMT ", \"nx\": %" PetscInt_FMT ", \"ny\": %" PetscInt_FMT ", \"ranks\": %d, \"re\": %g, \"pc_type\": \"%s\", \"rhs\": \"%s\", \"its\": %" PetscInt_FMT ", \"converged_reason\": \"%s\", \"rel_residual\": %.3e, \"seconds\": %.6g, \"assembly_seconds\": %.6g, \"seconds_all\": [",
                        nx * ny, nx, ny, (int)size, (double)re, pctype, rhs, its_min, KSPConvergedReasons[reason], (double)(bnorm > 0 ? rnorm / bnorm : rnorm), tmin, tasm));
  for (PetscInt k = 0; k < repeat; k++) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s%.6g", k ? ", " : "", all[k]));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "]}\n"));
  PetscCall(PetscFree(all));
  PetscCall(VecDestroy(&x));
  PetscCall(VecDestroy(&b));
  PetscCall(MatDestroy(&A));
  PetscCall(PetscFinalize());
  return reason < 0 ? 2 : 0;
}
