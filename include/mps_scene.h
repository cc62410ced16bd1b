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
  /* prescribed motion (none when motion < 0) */
  PetscInt     motion; /* MpsMotionMode, or -1 */
  PetscReal    amplitude, period, ramp, hinge[3];
  PetscReal   *series_t, *series_q; /* motion from a time series (nseries > 0) */
  PetscInt     nseries;
} MpsSolid;

/* A rigid body: box or polygon (2D), solid or a hollow shell with an opening. */
typedef struct {
  char         name[64];
  PetscInt     dim;  /* of the scene */
  MpsSolidType type; /* MPS_SOLID_BOX or MPS_SOLID_POLYGON, in the upright position */
  PetscReal    min[3], max[3];
  PetscReal   *vert;
  PetscInt     nvert;
  PetscInt     shell; /* 0: solid; else shell thickness in layers */
  PetscInt     wall_layers, dummy_layers;
  PetscReal    mass, inertia, cog[3], heel, velocity[3];
  PetscReal    added_mass; /* stabilised coupling, 0 = off */
  PetscReal    mooring;    /* horizontal spring towards the initial centre of gravity [N/m per m span in 2D], 0 = off */
  PetscBool    fix[3]; /* 2D: x, z, roll; 3D: x, y, z */
  PetscBool    fix_rotation; /* 3D: all rotation held */
  PetscReal    release;      /* time [s] the held degrees of freedom are let go; 0 = held throughout */
  PetscInt     opening_side; /* 0 none, -1 left, +1 right */
  PetscReal    opening_bottom, opening_size;
} MpsBodySpec;

/* Velocity relaxed towards rest with strength s(x)^2 * rate, s rising from 0
 * at 'from' to 1 at 'to' along x (a damping beach). */
typedef struct {
  PetscReal from, to, rate;
} MpsDamping;

typedef struct {
  PetscReal min[3], max[3];
} MpsBlock;

typedef enum { MPS_PROBE_PRESSURE, MPS_PROBE_GAUGE, MPS_PROBE_FRONT, MPS_PROBE_ENERGY, MPS_PROBE_KINETIC } MpsProbeType;

typedef struct {
  char         name[64];
  MpsProbeType type;
  PetscReal    at[3];
  PetscInt     axis;  /* front: axis along which the front advances */
  PetscReal    width; /* gauge: half-width of the window the water column is averaged over; 0 = highest particle */
} MpsProbe;

typedef enum { MPS_GRADIENT_STANDARD, MPS_GRADIENT_SYMMETRIC, MPS_GRADIENT_CORRECTED } MpsGradientType;

typedef enum { MPS_SOURCE_STANDARD, MPS_SOURCE_MIXED, MPS_SOURCE_HS, MPS_SOURCE_ECS } MpsSourceType;

typedef struct {
  char          file[PETSC_MAX_PATH_LEN];
  char          name[128];
  PetscInt      dim;
  PetscReal     l0, rho, g[3], nu;
  PetscReal     end_time, output_interval, courant, dt_max;
  PetscReal     signal_speed; /* dt <= courant l0 / signal_speed; 0 = off */
  PetscReal     re_n, re_lap; /* influence radii in units of l0 */
  PetscReal     surface_beta, surface_count_ratio;
  PetscReal     collision_distance, collision_distance_wall, restitution;
  PetscReal     compressibility; /* 1/Pa, Ikeda et al. 2001 */
  PetscBool     clamp_negative;
  PetscInt      ppe_reuse;        /* steps a preconditioner may be kept */
  PetscReal     ppe_reuse_growth; /* ... while its iterations stay below this factor */
  PetscReal     halo_slack;       /* stray distance allowed meanwhile, in cells */
  MpsSourceType source;
  PetscReal     relaxation, relaxation_dt, mixed_gamma; /* relaxation_dt: 0 or the step the relaxation applies at */
  MpsGradientType gradient;
  PetscBool     hl;                     /* higher-order Laplacian */
  PetscBool     surface_hydrostatic;    /* free-surface particles at the hydrostatic pressure of their half spacing */
  PetscBool     body_pressure_fluid;    /* rigid surfaces take their pressure from the fluid next to them */
  PetscBool     wall_clamp;             /* fluid that crossed a wall's surface is put back on it */
  PetscReal     shifting;  /* particle shifting coefficient, 0 = off */
  PetscReal     rebalance_threshold;
  PetscInt      rebalance_every;
  PetscReal     max_speed;         /* blow-up guards: m/s, */
  PetscReal     min_distance;      /* l0, */
  PetscReal     headroom;          /* above the scene, in scene heights */
  PetscReal     max_density_ratio; /* n / n0 */
  PetscReal     noise_limit;  /* pressure_noise_limit [rho g l0]; 0 = off */
  PetscBool     leak_check;        /* stop when fluid has gone through a wall */
  PetscBool     contact;           /* body contact on */
  PetscReal     contact_stiffness, contact_damping, contact_friction, contact_gap;
  PetscInt      nfluid, nsolid, nprobe, nbody, ndamping;
  MpsBodySpec  *body;
  MpsDamping   *damping;
  MpsBlock     *fluid;
  MpsSolid     *solid;
  MpsProbe     *probe;
} MpsScene;

/* Reads FILE into the options database; keys already set (command line) win. */
PetscErrorCode MpsSceneLoad(const char file[]);
/* Resolves and validates the options into a scene. */
PetscErrorCode MpsSceneFromOptions(const char file[], MpsScene *);
/* After every option has been read: an option that is no scene key but
 * close to one (-end_tme, one edit per 8 characters) is an error, not
 * ignored, and so is a key of a list entry the scene does not have
 * (-walls_5_type with two walls). PETSc's own options, not yet read then,
 * pass. */
PetscErrorCode MpsSceneCheckOptions(MPI_Comm, const char file[], const MpsScene *);
PetscErrorCode MpsSceneDestroy(MpsScene *);
/* Does the damage opening of body b cut the particle at height x_up (world
 * coordinate along the vertical axis, body unheeled)? One rule for the
 * generator and the scene's check that an opening cuts a row. */
static inline PetscBool MpsOpeningCuts(const MpsBodySpec *b, PetscReal x_up)
{
  const PetscReal z = x_up - b->min[b->dim - 1];
  return (PetscBool)(z > b->opening_bottom && z < b->opening_bottom + b->opening_size);
}

static inline const char *MpsGradientName(MpsGradientType t)
{
  return t == MPS_GRADIENT_STANDARD ? "standard" : t == MPS_GRADIENT_SYMMETRIC ? "symmetric" : "corrected";
}
static inline const char *MpsSourceName(MpsSourceType t)
{
  static const char *names[] = {"standard", "mixed", "hs", "ecs"};
  return names[t];
}

/* Prints every scene key with its meaning and default. */
PetscErrorCode MpsSceneHelp(MPI_Comm);
