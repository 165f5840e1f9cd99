/* soil_contact.h - a wheel on soft soil in ODE: the wheel's state into terra, terra's forces
 * back onto the body. The shear goes through a contact joint with force-dependent slip, so
 * the solver treats its stiffness in the slip velocity implicitly; the rest is an explicit
 * force at the wheel centre. */
#ifndef ROVERLAB_SIM_SOIL_CONTACT_H
#define ROVERLAB_SIM_SOIL_CONTACT_H
#include <ode/ode.h>

#include "wheel_soil.h"

/* fills in's kinematic fields from the wheel body and its world axle */
void sim_soil_contact_wheel_state(dBodyID body, const double axle[3], TerraWheelIn *in);

/* applies out to the body: the centre force now, the shear as a contact joint in group
 * (feedback into fb; its contact into spec unless NULL). returns the joint, or 0 when the
 * wheel has no soil contact. */
dJointID sim_soil_contact_apply(dWorldID world, dJointGroupID group, dBodyID body,
                                const TerraWheelOut *out, double step_s, double gravity,
                                dJointFeedback *fb, dContact *spec);

/* one wheel's soil contact for the coming step, as the rover run and the wheel test bed take
 * it: the wheel's state from its body and world axle, terra's slice forces on the grid, and
 * those applied to the body (sim_soil_contact_apply). Returns the shear joint, or 0. */
dJointID sim_soil_contact_step(dWorldID world, dJointGroupID group, dBodyID body,
                               const double axle[3], const TerraHeightfield *hf,
                               const TerraSoilTable *table, TerraWheelIn *in,
                               TerraWheelState *st, TerraWheelOut *out, double step_s,
                               dJointFeedback *fb, dContact *spec);

/* an ODE world as every simulation here sets it up: ODE initialised for this thread, its
 * random state reset (QuickStep reorders its rows with it), the joint error reduction 0.2, a
 * constraint force mixing of 1e-9 on the joints, a contact surface layer of 0.1 mm, no
 * auto-disabling, QuickStep's iteration count (for the iterative solver) */
dWorldID sim_ode_world_create(int quickstep_iterations);

/* the force the soil put on the wheel in the last step, world [N], from the explicit part and
 * the joint's feedback (joint 0: explicit part only) */
void sim_soil_contact_force(const TerraWheelOut *out, dJointID joint, const dJointFeedback *fb,
                            double f[3]);

#endif
