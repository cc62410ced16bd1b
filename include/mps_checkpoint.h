#pragma once
#include "mps_compat.h"
/* Checkpoint and restart: one HDF5 file per checkpoint with everything the
 * run needs (particles, rigid groups, partition, time, step, counters,
 * snapshot list, the options used), written atomically (write, flush,
 * rename); the last K are kept. */
#include "mps_sim.h"

PetscErrorCode MpsCheckpointWrite(MpsSim *);
/* Replaces the particles and state of a freshly created simulation by the
 * checkpoint's; fails with a message naming the file and the reason
 * (not a checkpoint, truncated, another scene or dimension) before
 * anything is written. */
PetscErrorCode MpsCheckpointRead(MpsSim *, const char path[]);
