#pragma once
#include "mps_compat.h"
/* Phase timing: one PetscLogEvent per phase (for -log_view) plus wall-clock
 * accumulators that feed summary.json; and the heap's set-up, so that the
 * resident set (peak_rss) is what is in use. */
#include <petscsys.h>

typedef enum {
  MPS_PH_NEIGHBOUR, /* cell lists and neighbour pairs */
  MPS_PH_HALO,      /* ghost exchange, migration, repartitioning */
  MPS_PH_ASSEMBLY,  /* PPE matrix and right-hand side */
  MPS_PH_SOLVE,     /* KSP solve, preconditioner set-up included */
  MPS_PH_OUTPUT,    /* snapshots, series, probes, pressure noise */
  MPS_PH_EXPLICIT,  /* viscosity, gravity, collision */
  MPS_PH_DENSITY,   /* number density and free surface */
  MPS_PH_GRADIENT,  /* pressure gradient and correction */
  MPS_PH_RIGID,     /* body forces, rank-0 integration, broadcast, placement */
  MPS_PH_COUNT
} MpsPhase;

PetscErrorCode MpsLogRegister(void);
PetscErrorCode MpsPhaseBegin(MpsPhase);
PetscErrorCode MpsPhaseEnd(MpsPhase);
double         MpsPhaseSeconds(MpsPhase);
const char    *MpsPhaseName(MpsPhase);
void           MpsPhaseReset(void);
/* Arrays of 256 KiB or more (the pressure matrix at each preconditioner
 * set-up, the neighbour lists when they outgrow their room: each a little
 * larger or smaller than the last; the matrix's per-row arrays and the
 * preallocation's counts) get their own mappings (where the heap's free
 * space cannot hold them: glibc's rule),
 * returned when freed: in the heap they rarely fit their predecessor's hole,
 * which stayed resident, and the peak resident set counted a second matrix
 * (80k dam break: 1.43 -> 1.18 KiB/particle; 1 MiB -> 256 KiB threshold
 * 1.009 -> 0.989). The price: a new mapping
 * faults in page by page when first written, so what is rebuilt every step
 * keeps its storage (the pressure matrix between preconditioner set-ups, the
 * cell sort in place). Call once after MPI is up. */
void MpsHeapSetUp(void);
