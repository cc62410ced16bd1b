#pragma once
#include "mps_compat.h"
/* Contact of floating bodies with walls and with each other: a penalty
 * spring-dashpot along the normal with regularised Coulomb friction, acting
 * on the bodies' surface particles. Against walls (fixed or moving) the gap
 * is measured to the wall's exact geometry, so a body slides smoothly along
 * an inclined slipway; between bodies it is measured between particles.
 * Contact begins at a gap of contact_gap l0 between the surfaces, before
 * the pressure of the two solids' wall particles (which meet in the PPE at
 * zero gap, as an undamped cushion) takes over.
 * The stiffness follows from the body's mass per surface particle and the
 * largest time step, k = s m_p (0.5/dt_max)^2, so the contact stays stable
 * under the explicit integrator whatever the body. */
#include "mps_scene.h"
#include "mps_grid.h"
#include "mps_particles.h"
#include "mps_rigid.h"

/* Adds the contact forces on every free body from its owned surface
 * particles to loc (6 per rigid group: force, then the moment vector about
 * G; in 2D the moment is its out-of-plane component). 2D and 3D alike: the
 * walls' geometry (tank, box) and the body-body pairs are dimension-free. */
PetscErrorCode MpsContactForces(const MpsScene *, const MpsNeighbours *, const MpsParticles *, const MpsRigid *, PetscReal *loc);
