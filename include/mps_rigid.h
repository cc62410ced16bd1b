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
  PetscBool    fix[3];         /* x, vertical, roll held ... */
  PetscReal    release;        /* ... until this time (0: throughout) */
  PetscReal    F[3], M;        /* last fluid force and moment about G */
  PetscReal    Fc[3], Mc;      /* last contact force and moment about G */
  PetscReal    A[3];           /* last acceleration: x, vertical, roll */
  PetscReal    added_mass;     /* artificial added mass of the stabilised coupling [kg] */
  PetscReal    mooring;        /* horizontal spring stiffness towards G0 (0 = none) */
  PetscInt     nsurf;          /* surface particles (contact stiffness per particle) */
  /* 3D (dim 3): orientation q (body to world, unit quaternion w, x, y, z),
   * angular momentum L in body axes, principal moments I3 along them,
   * moments as vectors, roll/pitch/yaw kept continuous */
  PetscInt     dim;
  PetscReal    q[4], L[3], I3[3], Mv[3], Mcv[3], euler[3];
  PetscBool    fix_rotation;
  /* prescribed motion: q(t) = amp sin(2 pi t / period) times a ramp over ramp_time */
  MpsMotionMode mode;
  PetscReal    amp, period, ramp_time;
  const PetscReal *series_t, *series_q; /* or a time series, linear between rows, held outside them */
  PetscInt     nseries;
} MpsRigid;

/* series.csv columns per body: x, z, roll, fluid fx, fz, m, contact fx, fz, m */
enum { MPS_BODY_COLUMNS = 9, MPS_BODY_COLUMNS_3D = 12 }; /* 3D: x, y, z, roll, pitch, yaw, fx, fy, fz, mx, my, mz */

/* The state that changes with time, packed for broadcasts and checkpoints. */
enum { MPS_RIGID_NSTATE = 35 };
void MpsRigidPack(const MpsRigid *, double v[MPS_RIGID_NSTATE]);
void MpsRigidUnpack(const double v[MPS_RIGID_NSTATE], MpsRigid *);

/* Rotation of the upright body frame (MpsParticles.nrm, r0) to the world:
 * the roll theta in 2D, the quaternion in 3D. */
void MpsRigidMatrix(const MpsRigid *, PetscInt dim, PetscReal R[9]);
/* x in the frame where group r had its initial pose; a direction of that
 * frame back in the world; the velocity of the group's point at x. */
void MpsRigidToInitialFrame(const MpsRigid *, const PetscReal x[3], PetscReal xl[3]);
void MpsRigidDirectionToWorld(const MpsRigid *, const PetscReal nl[3], PetscReal n[3]);
void MpsRigidPointVelocity(const MpsRigid *, const PetscReal x[3], PetscReal v[3]);

/* Prescribed displacement (or angle) and its rate at time t: a ramped sine
 * or a time series. */
void MpsRigidPrescribed(const MpsRigid *, PetscReal t, PetscReal *q, PetscReal *qdot);
/* Piston stroke S for a wave of height H, period T in depth h (Biesel 1951):
 * H/S = 2 (cosh 2kh - 1)/(sinh 2kh + 2kh), omega^2 = g k tanh kh. */
PetscReal MpsPistonStroke(PetscReal H, PetscReal T, PetscReal h, PetscReal g, PetscReal *kh);

/* Fluid force and moment on every group from its owned surface particles
 * at pressure p (one per owned particle), dS = l0^(d-1), and the contact forces of this rank (contact: 6 per group,
 * force then moment about G, or NULL), summed to rank 0. */
PetscErrorCode MpsRigidForces(MPI_Comm, PetscInt ngroup, MpsRigid *, const MpsParticles *, const PetscReal p[], PetscInt dim, PetscReal l0, const PetscReal *contact);
/* Advances every group to time t + dt on rank 0 (free: symplectic Euler
 * under fluid and contact forces and gravity; with an added mass m_a the
 * stabilised form (m + m_a) a = F + m g + m_a a_previous for translation
 * (a large artificial inertia in roll lags the response and makes it
 * worse: measured in docs/stress.md); prescribed:
 * analytic) and broadcasts. */
PetscErrorCode MpsRigidAdvance(MPI_Comm, PetscInt ngroup, MpsRigid *, const PetscReal g[3], PetscReal t, PetscReal dt);
/* A 3D free group at rest, heeled (rolled about x) by heel. */
void MpsRigidInit3(MpsRigid *, PetscReal heel);
/* Rotation matrix of a unit quaternion (w, x, y, z), row-major. */
void MpsQuaternionMatrix(const PetscReal q[4], PetscReal R[9]);

/* Places the particles of every group from the group states. */
PetscErrorCode MpsRigidPlace(PetscInt ngroup, const MpsRigid *, MpsParticles *);
