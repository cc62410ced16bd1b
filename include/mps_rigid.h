#pragma once
#include "mps_compat.h"
/* Rigid groups of particles: free floating bodies (forces from the pressure
 * of their surface particles, seed eqs. 10-11, reduced to rank 0, integrated
 * there, state broadcast) and walls with prescribed motion (wave makers,
 * sloshing tanks). Every rank places its own particles of a group from the
 * group state and the particles' body-frame offsets. */
#include "mps_particles.h"

typedef enum { MPS_RIGID_FREE, MPS_RIGID_PRESCRIBED } MpsRigidType;
typedef enum { MPS_MOTION_SWAY, MPS_MOTION_HEAVE, MPS_MOTION_ROLL } MpsMotionMode;

/* State of one rigid group. 2D: x, vertical, roll about the out-of-plane axis;
 * the 3D path (quaternion, inertia tensor) keeps the same layout. */
typedef struct {
  char         name[64];
  MpsRigidType type;
  PetscReal    mass, inertia;  /* per unit span in 2D */
  PetscReal    G[3], V[3];     /* centre of gravity (reference point) and its velocity */
  PetscReal    theta, omega;   /* roll [rad], continuous past +-pi */
  PetscReal    G0[3], theta0;  /* initial */
  PetscBool    fix[3];         /* x, vertical, roll held */
  PetscReal    F[3], M;        /* last fluid force and moment about G */
  /* prescribed motion: q(t) = amp sin(2 pi t / period) times a ramp over ramp_time */
  MpsMotionMode mode;
  PetscReal    amp, period, ramp_time;
} MpsRigid;

/* Prescribed displacement (or angle) and its rate at time t. */
void MpsRigidPrescribed(const MpsRigid *, PetscReal t, PetscReal *q, PetscReal *qdot);
/* Piston stroke S for a wave of height H, period T in depth h (Biesel 1951):
 * H/S = 2 (cosh 2kh - 1)/(sinh 2kh + 2kh), omega^2 = g k tanh kh. */
PetscReal MpsPistonStroke(PetscReal H, PetscReal T, PetscReal h, PetscReal g, PetscReal *kh);

/* Fluid force and moment on every group from its owned surface particles,
 * summed to rank 0. dS = l0^(d-1). */
PetscErrorCode MpsRigidForces(MPI_Comm, PetscInt ngroup, MpsRigid *, const MpsParticles *, PetscInt dim, PetscReal l0);
/* Advances every group to time t + dt on rank 0 (free: symplectic Euler
 * under fluid force and gravity; prescribed: analytic) and broadcasts. */
PetscErrorCode MpsRigidAdvance(MPI_Comm, PetscInt ngroup, MpsRigid *, const PetscReal g[3], PetscReal t, PetscReal dt);
/* Places the particles of every group from the group states. */
PetscErrorCode MpsRigidPlace(PetscInt ngroup, const MpsRigid *, MpsParticles *);
