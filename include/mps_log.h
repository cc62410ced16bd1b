#pragma once
#include "mps_compat.h"
/* Phase timing: one PetscLogEvent per phase (for -log_view) plus wall-clock
 * accumulators that feed summary.json. */
#include <petscsys.h>

typedef enum {
  MPS_PH_NEIGHBOUR, /* cell lists and neighbour pairs */
  MPS_PH_HALO,      /* ghost exchange, migration, repartitioning */
  MPS_PH_ASSEMBLY,  /* PPE matrix and right-hand side */
  MPS_PH_SOLVE,     /* KSP solve, preconditioner set-up included */
  MPS_PH_OUTPUT,    /* snapshots, series, probes */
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
