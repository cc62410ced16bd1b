#pragma once
#include "mps_compat.h"
/* Scene input: a YAML file read with libyaml, checked against a schema of
 * known keys and inserted into the PETSc options database (so every key can
 * be overridden on the command line), then resolved into MpsScene. */
#include <petscsys.h>

typedef enum { MPS_SOLID_TANK, MPS_SOLID_BOX, MPS_SOLID_POLYGON } MpsSolidType;

typedef struct {
  MpsSolidType type;
  PetscReal    min[3], max[3]; /* tank: interior; box: the solid */
  PetscReal   *vert;           /* polygon (2D): x0,y0,x1,y1,... */
  PetscInt     nvert;
  PetscInt     wall_layers, dummy_layers;
  PetscBool    open_top;
} MpsSolid;

typedef struct {
  PetscReal min[3], max[3];
} MpsBlock;

typedef enum { MPS_PROBE_PRESSURE, MPS_PROBE_GAUGE, MPS_PROBE_FRONT } MpsProbeType;

typedef struct {
  char         name[64];
  MpsProbeType type;
  PetscReal    at[3];
  PetscInt     axis; /* front: axis along which the front advances */
} MpsProbe;

typedef enum { MPS_SOURCE_STANDARD, MPS_SOURCE_MIXED } MpsSourceType;

typedef struct {
  char          file[PETSC_MAX_PATH_LEN];
  char          name[128];
  PetscInt      dim;
  PetscReal     l0, rho, g[3], nu;
  PetscReal     end_time, output_interval, courant, dt_max;
  PetscReal     re_n, re_lap; /* influence radii in units of l0 */
  PetscReal     surface_beta, surface_count_ratio;
  PetscReal     collision_distance, restitution;
  PetscReal     compressibility; /* 1/Pa, Ikeda et al. 2001 */
  PetscBool     clamp_negative;
  MpsSourceType source;
  PetscReal     relaxation, mixed_gamma;
  PetscReal     rebalance_threshold;
  PetscInt      rebalance_every;
  PetscReal     max_speed; /* blow-up guard, m/s */
  PetscInt      nfluid, nsolid, nprobe;
  MpsBlock     *fluid;
  MpsSolid     *solid;
  MpsProbe     *probe;
} MpsScene;

/* Reads FILE into the options database; keys already set (command line) win. */
PetscErrorCode MpsSceneLoad(const char file[]);
/* Resolves and validates the options into a scene. */
PetscErrorCode MpsSceneFromOptions(const char file[], MpsScene *);
PetscErrorCode MpsSceneDestroy(MpsScene *);
/* Prints every scene key with its meaning and default. */
PetscErrorCode MpsSceneHelp(MPI_Comm);
