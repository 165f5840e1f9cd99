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
 * (feedback into fb). returns the joint, or 0 when the wheel has no soil contact. */
dJointID sim_soil_contact_apply(dWorldID world, dJointGroupID group, dBodyID body,
                                const TerraWheelOut *out, double step_s, double gravity,
                                dJointFeedback *fb);

/* the force the soil put on the wheel in the last step, world [N], from the explicit part and
 * the joint's feedback (joint 0: explicit part only) */
void sim_soil_contact_force(const TerraWheelOut *out, dJointID joint, const dJointFeedback *fb,
                            double f[3]);

#endif
