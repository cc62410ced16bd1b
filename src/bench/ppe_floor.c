/* mps_ppe_floor: the cost floor of one MPS pressure solve.
 *
 * Builds the MPS pressure matrix of a perfect square (2D) or cubic (3D,
 * -dim 3) lattice, spacing l0 = 1, of nx x ny (x nz) unknowns (default: as
 * near a square or cube of n unknowns as rounding allows): a_ij = w(r_ij) = re/r - 1 for r < re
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
 *   mpiexec -n 2 mps_ppe_floor -n 20000 [-dim 3] [-nx NX -ny NY -nz NZ] [-repeat 5] [-rhs ones|random]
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

/* The lattice: m[0] x m[1] x m[2] points (m[2] = 1 in 2D), numbered x fastest. */
static PetscErrorCode Assemble(PetscInt dim, const PetscInt m[3], PetscReal re, Mat *A)
{
  const PetscInt R = (PetscInt)PetscFloorReal(re), Rz = dim == 3 ? R : 0, S = (2 * R + 1) * (2 * R + 1) * (2 * Rz + 1);
  const PetscInt N = m[0] * m[1] * m[2];
  PetscInt       lo, hi, nnb = 0, (*off)[3], *cols, *dnz, *onz, nlocal;
  PetscReal     *w, *vals, diag = 0;

  PetscFunctionBegin;
  /* stencil of the lattice inside re */
  PetscCall(PetscMalloc2(S, &off, S, &w));
  for (PetscInt c = -Rz; c <= Rz; c++)
    for (PetscInt b = -R; b <= R; b++)
      for (PetscInt a = -R; a <= R; a++) {
        const PetscReal ww = W(PetscSqrtReal((PetscReal)(a * a + b * b + c * c)), re);
        if (ww <= 0) continue;
        off[nnb][0] = a;
        off[nnb][1] = b;
        off[nnb][2] = c;
        w[nnb]      = ww;
        diag += ww;
        nnb++;
      }
  { /* contiguous blocks of rows, PETSc's default split */
    PetscInt n = N;
    nlocal     = PETSC_DECIDE;
    PetscCall(PetscSplitOwnership(PETSC_COMM_WORLD, &nlocal, &n));
    PetscCallMPI(MPI_Scan(&nlocal, &hi, 1, MPIU_INT, MPI_SUM, PETSC_COMM_WORLD));
    lo = hi - nlocal;
  }
  PetscCall(PetscMalloc2(nnb + 1, &cols, nnb + 1, &vals));
  PetscCall(PetscCalloc2(nlocal + 1, &dnz, nlocal + 1, &onz));
  /* pass 0 counts the row lengths, pass 1 inserts */
  for (int pass = 0; pass < 2; pass++) {
    if (pass == 1) {
      PetscCall(MatCreate(PETSC_COMM_WORLD, A));
      PetscCall(MatSetSizes(*A, nlocal, nlocal, N, N));
      PetscCall(MatSetType(*A, MATAIJ));
      PetscCall(MpsPPEShareGraph(*A)); /* as the solver's matrix */
      PetscCall(MatSeqAIJSetPreallocation(*A, 0, dnz));
      PetscCall(MatMPIAIJSetPreallocation(*A, 0, dnz, 0, onz));
      PetscCall(MatSetOption(*A, MAT_SYMMETRIC, PETSC_TRUE));
      PetscCall(MatSetOption(*A, MAT_SPD, PETSC_TRUE));
    }
    for (PetscInt row = lo; row < hi; row++) {
      const PetscInt p[3] = {row % m[0], (row / m[0]) % m[1], row / (m[0] * m[1])};
      PetscInt       nc   = 1;
      cols[0]             = row;
      vals[0]             = diag; /* neighbours outside the block are P = 0: eliminated */
      for (PetscInt q = 0; q < nnb; q++) {
        PetscInt qq[3], inside = 1;
        for (int d = 0; d < 3; d++) {
          qq[d] = p[d] + off[q][d];
          inside &= qq[d] >= 0 && qq[d] < m[d];
        }
        if (!inside) continue;
        cols[nc]   = (qq[2] * m[1] + qq[1]) * m[0] + qq[0];
        vals[nc++] = -w[q];
      }
      if (pass == 1) {
        PetscCall(MatSetValues(*A, 1, &row, nc, cols, vals, INSERT_VALUES));
        continue;
      }
      for (PetscInt k = 0; k < nc; k++) {
        if (cols[k] >= lo && cols[k] < hi) dnz[row - lo]++;
        else onz[row - lo]++;
      }
    }
  }
  PetscCall(MatAssemblyBegin(*A, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(*A, MAT_FINAL_ASSEMBLY));
  PetscCall(PetscFree2(dnz, onz));
  PetscCall(PetscFree2(cols, vals));
  PetscCall(PetscFree2(off, w));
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
  PetscCall(MpsPPESetUp(ksp));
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
  PetscInt           n = 20000, dim = 2, m[3] = {0, 0, 0}, repeat = 5, its = 0, its_min = 0;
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
  PetscCall(PetscOptionsInt("-dim", "2 (square lattice) or 3 (cubic)", NULL, dim, &dim, NULL));
  PetscCall(PetscOptionsInt("-nx", "lattice points along x (overrides -n)", NULL, m[0], &m[0], NULL));
  PetscCall(PetscOptionsInt("-ny", "lattice points along y (overrides -n)", NULL, m[1], &m[1], NULL));
  PetscCall(PetscOptionsInt("-nz", "lattice points along z, 3D (overrides -n)", NULL, m[2], &m[2], NULL));
  PetscCall(PetscOptionsReal("-re", "influence radius of the Laplacian [l0]", NULL, re, &re, NULL));
  PetscCall(PetscOptionsInt("-repeat", "timed solves; the minimum is reported", NULL, repeat, &repeat, NULL));
  PetscCall(PetscOptionsString("-rhs", "right-hand side: ones or random (fixed seed)", NULL, rhs, rhs, sizeof(rhs), &set));
  PetscOptionsEnd();
  PetscCheck(dim == 2 || dim == 3, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-dim must be 2 or 3, got %" PetscInt_FMT, dim);
  PetscCheck(dim == 3 || m[2] <= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_WRONG, "-nz needs -dim 3");
  if (dim == 2) m[2] = 1;
  { /* the sides not given: equal, their product times the given ones as near n as rounding allows */
    PetscInt  free = 0;
    PetscReal rest = (PetscReal)n;
    for (int d = 0; d < dim; d++) {
      if (m[d] > 0) rest /= (PetscReal)m[d];
      else free++;
    }
    for (int d = 0; d < dim; d++) {
      if (m[d] > 0) continue;
      m[d] = PetscMax(1, (PetscInt)(PetscPowReal(rest, 1.0 / free) + 0.5));
      rest /= (PetscReal)m[d];
      free--;
    }
  }
  PetscCheck(repeat >= 1, PETSC_COMM_WORLD, PETSC_ERR_ARG_OUTOFRANGE, "-repeat must be >= 1");

  PetscCallMPI(MPI_Barrier(PETSC_COMM_WORLD));
  t = MPI_Wtime();
  PetscCall(Assemble(dim, m, re, &A));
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
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "\"unknowns\": %" PetscInt_FMT ", \"dim\": %" PetscInt_FMT ", \"nx\": %" PetscInt_FMT ", \"ny\": %" PetscInt_FMT ", \"nz\": %" PetscInt_FMT ", \"ranks\": %d, \"re\": %g, \"pc_type\": \"%s\", \"rhs\": \"%s\", \"its\": %" PetscInt_FMT ", \"converged_reason\": \"%s\", \"rel_residual\": %.3e, \"seconds\": %.6g, \"assembly_seconds\": %.6g, \"seconds_all\": [",
                        m[0] * m[1] * m[2], dim, m[0], m[1], m[2], (int)size, (double)re, pctype, rhs, its_min, KSPConvergedReasons[reason], (double)(bnorm > 0 ? rnorm / bnorm : rnorm), tmin, tasm));
  for (PetscInt k = 0; k < repeat; k++) PetscCall(PetscPrintf(PETSC_COMM_WORLD, "%s%.6g", k ? ", " : "", all[k]));
  PetscCall(PetscPrintf(PETSC_COMM_WORLD, "]}\n"));
  PetscCall(PetscFree(all));
  PetscCall(VecDestroy(&x));
  PetscCall(VecDestroy(&b));
  PetscCall(MatDestroy(&A));
  PetscCall(PetscFinalize());
  return reason < 0 ? 2 : 0;
}
