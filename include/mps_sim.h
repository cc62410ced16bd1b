#pragma once
#include "mps_compat.h"
/* The simulation: set-up from a scene and the time loop. */
#include "mps_scene.h"
#include "mps_grid.h"
#include "mps_halo.h"
#include "mps_ppe.h"
#include "mps_output.h"
#include "mps_rigid.h"

typedef struct {
  MPI_Comm             comm;
  PetscMPIInt          rank, size;
  MpsScene             scene;
  MpsOperatorConstants k;
  MpsGrid              grid;
  PetscInt            *owner, *cellw; /* cell -> rank, cell weights (MPS_NCON per cell) */
  MpsParticles         P;
  MpsNeighbours        nb;
  MpsHalo              halo;
  MpsPPE               ppe;
  MpsOutput            out;
  PetscInt             ngroup; /* rigid groups: bodies, then moving walls */
  MpsRigid            *rigid;
  PetscInt            *count;   /* neighbour counts of owned particles */
  PetscReal           *scratch; /* 3 per owned particle */
  PetscReal           *pbody;   /* pressure of owned particles on the bodies (body_pressure: fluid) */
  PetscInt             scratch_cap;
  PetscReal            t, dt, t_out, t_ckpt; /* next output and checkpoint times */
  PetscReal            ckpt_every;
  PetscInt             ckpt_keep, nckpt;
  char                 ckpt_path[8][PETSC_MAX_PATH_LEN + 64];
  PetscBool            restarted, same_partition;
  PetscInt             step, nrebalance;
  PetscInt64           nclamp; /* fluid particles put back on a wall's surface (wall_clamp), this rank */
  /* pressure noise in rho g l0 (MpsPressureRoughness): this step's, its
   * average over NOISE_TIME and that average's largest value and time; the
   * fraction of inner fluid at zero pressure, this step's, its average and
   * that average's largest value */
  PetscReal            noise, noise_avg, noise_max, noise_tmax, zero, zero_avg, zero_max;
  /* parallel statistics for summary.json: this rank's ghosts summed over
   * steps (the halo volume), and the load imbalance max/mean at the checks */
  PetscReal            ghost_sum, imb_first, imb_max, imb_sum, imb_trigger, imb_after_sum;
  PetscInt             imb_n, imb_after_n;
  PetscBool            imb_after_pending;
  PetscInt64           nglobal0, pstep, total_its;
  double               setup_time, rss0;
  PetscBool            quiet;
  char                 status[64], message[512];
  char                 command[4096]; /* the command line, for the run log */
} MpsSim;

/* restart: a checkpoint file to continue from, or NULL. */
PetscErrorCode MpsSimCreate(MPI_Comm, const char scene_file[], const char outdir[], PetscBool overwrite, const char restart[], MpsSim *);
/* SIGTERM/SIGINT: finish the step, checkpoint, stop; a second signal exits at once. */
PetscErrorCode MpsSimInstallSignals(void);
PetscErrorCode MpsSimRun(MpsSim *);
PetscErrorCode MpsSimDestroy(MpsSim *);
