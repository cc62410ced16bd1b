#pragma once
#include "mps_compat.h"
/* Particle generation from the scene's primitives: every point of one lattice
 * (spacing l0, offset l0/2 from the first tank's interior corner) is fluid,
 * wall, dummy or nothing. */
#include "mps_scene.h"

/* group: -1 for fixed walls and fluid, else the rigid group (bodies first,
 * then moving walls in scene order); r0: offset from the group's reference
 * point in the upright body frame; nrm: body-frame normal into the solid of
 * a surface particle of a body (zero otherwise). */
typedef PetscErrorCode (*MpsLatticeVisitor)(void *ctx, const PetscReal x[3], PetscInt kind, PetscInt64 id, PetscInt group, const PetscReal r0[3], const PetscReal nrm[3]);

/* Bounding box of every particle the scene generates. */
PetscErrorCode MpsGeometryBounds(const MpsScene *, PetscReal lo[3], PetscReal hi[3]);
/* Calls visit for every particle, in the same order on every rank; fails
 * with a message naming the keys when fluid overlaps a wall or leaves the tank. */
PetscErrorCode MpsGeometryGenerate(const MpsScene *, MpsLatticeVisitor visit, void *ctx);
/* Mass, moment of inertia about the centre of gravity and the centre of
 * gravity of body b (defaults resolved: density times area, uniform solid). */
void MpsBodyProperties(const MpsBodySpec *, PetscReal *mass, PetscReal *inertia, PetscReal cog[3]);
/* 3D box body: principal moments of inertia about the centre of gravity
 * along the body axes, and the largest product of inertia the offset of
 * the centre of gravity adds (the integrator needs it zero). */
void MpsBodyInertia3(const MpsBodySpec *, PetscReal mass, const PetscReal cog[3], PetscReal Ip[3], PetscReal *offdiag);
/* Outline of body b in its upright frame, as a solid (vert shared with b). */
MpsSolid MpsBodyOutline(const MpsBodySpec *);
/* Number of rigid groups: bodies, then walls with prescribed motion. */
PetscInt MpsRigidGroupCount(const MpsScene *);
/* Rigid group of wall w, or -1 for a fixed wall. */
PetscInt MpsWallGroup(const MpsScene *, PetscInt w);
/* Depth of x inside solid s (> 0 inside, <= 0 outside). */
PetscReal MpsSolidDepth(const MpsSolid *, PetscInt dim, const PetscReal x[3]);
/* The same, signed: minus the distance to the solid outside it (a tank's
 * interior is outside; an open tank has no lid, and the tops of its walls
 * are surfaces). */
PetscReal MpsSolidSignedDepth(const MpsSolid *, PetscInt dim, const PetscReal x[3]);
/* Unit normal out of the solid at x (central differences of width h);
 * false where it is undefined. */
PetscBool MpsSolidOutwardNormal(const MpsSolid *, PetscInt dim, const PetscReal x[3], PetscReal h, PetscReal n[3]);
