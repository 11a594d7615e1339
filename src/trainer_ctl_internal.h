/* trainer_ctl_internal.h - shared between trainer_ctl.c and trainer_erg.c. */
#ifndef PS_TRAINER_CTL_INTERNAL_H
#define PS_TRAINER_CTL_INTERNAL_H

#include "pedalsim/trainer_ctl.h"

/* ERG state back to the start of a session (keeps the last revolution's
 * power as the ramp's starting point, clamped to [0, PS_ERG_MAX_W]). */
void ps_erg_reset(ps_brake_ctl *c);

/* ERG flywheel torque for target_W (validated) with limit_Nm > 0. */
double ps_erg_step(ps_brake_ctl *c, double target_W, const ps_brake_meas *m, double limit_Nm);

#endif /* PS_TRAINER_CTL_INTERNAL_H */
