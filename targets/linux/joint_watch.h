/*
 * joint_watch.h - where a run's joints leave the human range the model is
 * valid in (pedalsim/model.h: hip -30..150, knee -10..160, ankle -70..50
 * deg; ps_sim_init refuses an initial posture outside it, a run is not
 * stopped there: the trainer sessions drive the legs through the straight
 * knee). For the command line's summaries (`pedalsim sim`).
 */
#ifndef PS_JOINT_WATCH_H
#define PS_JOINT_WATCH_H

#include <stddef.h>

#include "pedalsim/sim.h"

typedef struct {
    int first_joint;        /* -1: no output outside so far; else its joint  */
    double first_t_s;       /* (index side*3 + joint, as ps_outputs)          */
    int worst_joint;        /* the joint of the largest excess (-1: none)    */
    double worst_excess_rad, worst_angle_rad, worst_t_s;
} ps_joint_watch;

void ps_joint_watch_init(ps_joint_watch *w);

/* Takes the joint angles of one output (NaN counts as outside). */
void ps_joint_watch_add(ps_joint_watch *w, const ps_outputs *o);

/* One summary phrase: "within ..." or "OUTSIDE (the worst joint, its angle
 * and time, its range, the first time outside)". */
void ps_joint_watch_text(const ps_joint_watch *w, char *buf, size_t size);

#endif /* PS_JOINT_WATCH_H */
