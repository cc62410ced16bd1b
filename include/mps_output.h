#pragma once
#include "mps_compat.h"
/* What a run leaves behind: parallel HDF5 snapshots with one XDMF index,
 * series.csv, summary.json and the options used. */
#include "mps_scene.h"
#include "mps_particles.h"

typedef struct {
  MPI_Comm  comm;
  char      dir[PETSC_MAX_PATH_LEN];
  FILE     *series; /* rank 0 */
  char     *row;    /* rank 0: the text of series.csv's last row, which a checkpoint keeps to know its run's directory by */
  PetscInt  nsnap;
  PetscReal *snap_time;
  PetscInt  *snap_count;
  PetscInt  snap_cap;
  double    snap_bytes, snap_seconds; /* snapshot data written and the time it took (this run) */
} MpsOutput;

/* Checks that DIR can be written and holds no earlier run (unless
 * overwrite, which removes it), creates it, records the options; with resume,
 * that DIR holds the run of sc that a restart at time t continues: one whose
 * series.csv has this scene's columns and, where the checkpoint kept one,
 * the very row it wrote at time t. A resumed output keeps the snapshot list
 * and the row that MpsCheckpointRead put in it. Collective. */
PetscErrorCode MpsOutputCreate(MPI_Comm, const char dir[], PetscBool overwrite, PetscBool resume, const MpsScene *sc, PetscReal t, MpsOutput *);
/* Restart: keeps the rows of series.csv up to time t, then appends. */
PetscErrorCode MpsOutputSeriesResume(MpsOutput *, PetscReal t);
PetscErrorCode MpsOutputSeriesHeader(MpsOutput *, const MpsScene *);
/* An input error where two of series.csv's columns would share a name. */
PetscErrorCode MpsOutputCheckColumns(const MpsScene *);
PetscErrorCode MpsOutputSeriesRow(MpsOutput *, PetscReal t, PetscReal dt, PetscInt its, PetscReal rnorm, PetscInt64 np, PetscInt nvalue, const PetscReal value[]);
PetscErrorCode MpsOutputSnapshot(MpsOutput *, const MpsScene *, const MpsParticles *, PetscReal t);
PetscErrorCode MpsOutputDestroy(MpsOutput *);
