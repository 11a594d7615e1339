/* joint_watch.c - joints outside the model's human range (joint_watch.h). */
#include "joint_watch.h"

#include <math.h>
#include <stdio.h>

#include "pedalsim/model.h"

static const double lo_rad[3] = {PS_MODEL_HIP_MIN_RAD, PS_MODEL_KNEE_MIN_RAD,
                                 PS_MODEL_ANKLE_MIN_RAD};
static const double hi_rad[3] = {PS_MODEL_HIP_MAX_RAD, PS_MODEL_KNEE_MAX_RAD,
                                 PS_MODEL_ANKLE_MAX_RAD};
static const char *const joint_name[3] = {"hip flexion", "knee flexion", "ankle dorsiflexion"};

#define DEG (180.0 / 3.14159265358979323846)

void ps_joint_watch_init(ps_joint_watch *w)
{
    w->first_joint = -1;
    w->first_t_s = 0.0;
    w->worst_joint = -1;
    w->worst_excess_rad = 0.0;
    w->worst_angle_rad = 0.0;
    w->worst_t_s = 0.0;
}

void ps_joint_watch_add(ps_joint_watch *w, const ps_outputs *o)
{
    int j;
    for (j = 0; j < PS_N_JOINT; j++) {
        const double a = o->joint_angle_rad[j];
        const double lo = lo_rad[j % 3], hi = hi_rad[j % 3];
        double ex;
        if (a >= lo && a <= hi) {
            continue;
        }
        ex = a < lo ? lo - a : (a > hi ? a - hi : HUGE_VAL); /* NaN: the largest */
        if (w->first_joint < 0) {
            w->first_joint = j;
            w->first_t_s = o->t_s;
        }
        if (w->worst_joint < 0 || ex > w->worst_excess_rad) {
            w->worst_joint = j;
            w->worst_excess_rad = ex;
            w->worst_angle_rad = a;
            w->worst_t_s = o->t_s;
        }
    }
}

void ps_joint_watch_text(const ps_joint_watch *w, char *buf, size_t size)
{
    if (w->worst_joint < 0) {
        (void)snprintf(buf, size,
                       "within the human range the model is valid in (hip -30..150, knee "
                       "-10..160, ankle -70..50 deg)");
        return;
    }
    (void)snprintf(buf, size,
                   "OUTSIDE  (the %s %s reached %.2f deg at t = %.6g s, its range %.0f..%.0f "
                   "deg; first outside at t = %.6g s, the %s %s: the model is not valid there)",
                   w->worst_joint < 3 ? "right" : "left", joint_name[w->worst_joint % 3],
                   w->worst_angle_rad * DEG, w->worst_t_s, lo_rad[w->worst_joint % 3] * DEG,
                   hi_rad[w->worst_joint % 3] * DEG, w->first_t_s,
                   w->first_joint < 3 ? "right" : "left", joint_name[w->first_joint % 3]);
}
