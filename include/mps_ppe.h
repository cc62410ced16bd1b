#pragma once
#include "mps_compat.h"
/* The pressure Poisson equation: a global MPIAIJ matrix (rows = owned
 * fluid and wall particles), solved with KSP under the options prefix ppe_
 * (default CG + GAMG), warm started from the last solve (the particles'
 * pressure after the rows are numbered anew).
 * The GAMG hierarchy is kept for up to ppe_reuse steps while the row set
 * stays and the iterations do not grow past ppe_reuse_growth times. */
#include <petscksp.h>
/* GAMG aggregates on the matrix itself instead of a copy (ppe.c); written
 * against PETSc 3.18's MatCreateGraph, whose signature later releases change */
#define MPS_PPE_SHARED_GRAPH (PETSC_VERSION_GE(3, 18, 0) && PETSC_VERSION_LT(3, 19, 0))
#include "mps_halo.h"
#include "mps_operators.h"
#include "mps_scene.h"

typedef struct {
  MPI_Comm           comm;
  KSP                ksp; /* NULL: a new preconditioner at the next solve */
  Mat                A;   /* this step's operator, refilled in place while the preconditioner is kept */
  Vec                b, p;
  PetscInt           nlocal, nglobal, start; /* rows: all owned fluid and wall particles */
  PetscInt           age, its_fresh;         /* solves since the set-up; iterations of the first */
  PetscInt           nsetup;                 /* preconditioner set-ups so far */
  PetscInt          *capd, *capo;            /* each row's room in A's diagonal and off-diagonal blocks */
  PetscInt           nrefill;                /* assemblies into the arrays of the last preallocation */
  PetscInt           its;
  PetscReal          rnorm;
  KSPConvergedReason reason;
} MpsPPE;

PetscErrorCode MpsPPECreate(MPI_Comm, MpsPPE *);
/* Lets GAMG aggregate on a structurally symmetric AIJ matrix A itself, not
 * on a copy (MPS_PPE_SHARED_GRAPH; elsewhere nothing changes). After MatSetType. */
PetscErrorCode MpsPPEShareGraph(Mat A);
/* The pressure solver as the solver and the floor benchmark use it: prefix
 * ppe_, CG, GAMG, rtol 1e-8 on the unpreconditioned residual, warm start;
 * -ppe_ options override. */
PetscErrorCode MpsPPECreateKSP(MPI_Comm, KSP *);
/* KSPSetUp of a new solver, its Galerkin products freeing their intermediate
 * data as they finish (-mat_product_clear for the set-up alone, unless given). */
PetscErrorCode MpsPPESetUp(KSP);
PetscErrorCode MpsPPEDestroy(MpsPPE *);
/* Numbers the rows (owned fluid and wall particles; those on the free
 * surface are Dirichlet rows) unless the last preconditioner is kept, shares
 * the numbers with ghosts, assembles A and b. */
PetscErrorCode MpsPPEAssemble(MpsPPE *, const MpsScene *, const MpsOperatorConstants *, const MpsNeighbours *, MpsParticles *, MpsHalo *, PetscReal dt);
/* Drops the preconditioner. */
PetscErrorCode MpsPPEReset(MpsPPE *);
/* Would the preconditioner be kept at the next step, if the rows stay? */
PetscBool      MpsPPEMayKeep(const MpsPPE *, const MpsScene *);
/* Does the next solve build a new preconditioner (there are rows, and no
 * preconditioner is kept; a kept one that fails is replaced inside the solve)? */
PetscBool      MpsPPEWillSetUp(const MpsPPE *);
/* len[r] = the nonzeros of local row r of the last assembled matrix
 * (len holds e->nlocal entries); the load of row r's assembly and solve. */
PetscErrorCode MpsPPERowLengths(const MpsPPE *, PetscInt len[]);
/* Solves and scatters the pressure to the particles (ghosts refreshed). */
PetscErrorCode MpsPPESolve(MpsPPE *, const MpsScene *, MpsParticles *, MpsHalo *);
