/*
 * csv.c - CSV log writer of `pedalsim sim` (csv.h).
 */
#include "csv.h"

#include <string.h>

static const char *const joint_name[3] = {"hip", "knee", "ankle"};
static const char *const side_name[2] = {"r", "l"};
static const char *const gen_name[6] = {"hip_ext", "hip_flex", "knee_ext",
                                        "knee_flex", "ankle_pf", "ankle_df"};
static const char *const wheel_name[2] = {"rear", "front"};

/* Emits every column: header == 1 prints names, else values. */
static void emit(FILE *f, int header, const ps_outputs *o, const ps_inputs *in)
{
    int first = 1, s, j, g, w;
    char nm[64];
#define COL(name, value)                                                                           \
    do {                                                                                           \
        if (!first) {                                                                              \
            fputc(',', f);                                                                         \
        }                                                                                          \
        first = 0;                                                                                 \
        if (header) {                                                                              \
            fputs(name, f);                                                                        \
        } else {                                                                                   \
            fprintf(f, "%.17g", (double)(value));                                                  \
        }                                                                                          \
    } while (0)
    COL("t_s", o->t_s);
    COL("step", o->step);
    COL("crank_angle_rad", o->crank_angle_rad);
    COL("cadence_rpm", o->cadence_rpm);
    COL("crank_accel_rad_s2", o->crank_accel_rad_s2);
    COL("crank_torque_r_Nm", o->crank_torque_Nm[0]);
    COL("crank_torque_l_Nm", o->crank_torque_Nm[1]);
    COL("crank_torque_Nm", o->crank_torque_total_Nm);
    COL("crank_power_W", o->crank_power_W);
    COL("speed_m_s", o->speed_m_s);
    COL("distance_m", o->distance_m);
    for (s = 0; s < 2; s++) {
        for (j = 0; j < 3; j++) {
            const int k = s * 3 + j;
            snprintf(nm, sizeof nm, "%s_%s_rad", joint_name[j], side_name[s]);
            COL(nm, o->joint_angle_rad[k]);
            snprintf(nm, sizeof nm, "%s_%s_rad_s", joint_name[j], side_name[s]);
            COL(nm, o->joint_rate_rad_s[k]);
            snprintf(nm, sizeof nm, "%s_%s_rad_s2", joint_name[j], side_name[s]);
            COL(nm, o->joint_accel_rad_s2[k]);
            snprintf(nm, sizeof nm, "%s_%s_active_Nm", joint_name[j], side_name[s]);
            COL(nm, o->active_torque_Nm[k]);
            snprintf(nm, sizeof nm, "%s_%s_passive_Nm", joint_name[j], side_name[s]);
            COL(nm, o->passive_torque_Nm[k]);
        }
    }
    for (s = 0; s < 2; s++) {
        for (g = 0; g < 6; g++) {
            snprintf(nm, sizeof nm, "act_%s_%s", gen_name[g], side_name[s]);
            COL(nm, o->activation[s * 6 + g]);
        }
    }
    for (s = 0; s < 2; s++) {
        for (g = 0; g < 6; g++) {
            snprintf(nm, sizeof nm, "u_%s_%s", gen_name[g], side_name[s]);
            COL(nm, in->u[s * 6 + g]);
        }
    }
    for (w = 0; w < 2; w++) {
        snprintf(nm, sizeof nm, "tyre_fz_%s_N", wheel_name[w]);
        COL(nm, o->tyre_fz_N[w]);
        snprintf(nm, sizeof nm, "tyre_fx_%s_N", wheel_name[w]);
        COL(nm, o->tyre_fx_N[w]);
        snprintf(nm, sizeof nm, "tyre_slip_%s", wheel_name[w]);
        COL(nm, o->tyre_slip[w]);
    }
    COL("frame_pitch_rad", o->frame_pitch_rad);
    COL("frame_heave_m", o->frame_heave_m);
    COL("brake_Nm", in->brake_torque_Nm);
    COL("constraint_pos_m", o->constraint_pos_m);
    COL("constraint_vel_m_s", o->constraint_vel_m_s);
    COL("constraint_drift_m", o->constraint_drift_m);
    COL("energy_J", o->energy_J);
    COL("work_in_J", o->work_in_J);
    COL("work_loss_J", o->work_loss_J);
    COL("loss_drive_J", o->loss_drive_J);
    COL("loss_tyre_J", o->loss_tyre_J);
    COL("loss_friction_J", o->loss_friction_J);
    COL("loss_brake_J", o->loss_brake_J);
    COL("work_constraint_J", o->work_constraint_J);
    COL("energy_residual_J", o->energy_residual_J);
    COL("drive_branch", o->drive_branch);
#undef COL
    fputc('\n', f);
}

int ps_csv_open(ps_csv *c, const char *path, char *msg, size_t msg_size)
{
    memset(c, 0, sizeof *c);
    if (ps_out_open(&c->out, path, msg, msg_size) != 0) {
        return -1;
    }
    c->f = c->out.f;
    {
        ps_outputs o;
        ps_inputs in;
        memset(&o, 0, sizeof o);
        memset(&in, 0, sizeof in);
        emit(c->f, 1, &o, &in);
    }
    return 0;
}

int ps_csv_row(ps_csv *c, const ps_outputs *o, const ps_inputs *in)
{
    emit(c->f, 0, o, in);
    c->rows++;
    return ferror(c->f) ? -1 : 0;
}

int ps_csv_commit(ps_csv *c, char *msg, size_t msg_size)
{
    c->f = NULL;
    return ps_out_commit(&c->out, msg, msg_size);
}

void ps_csv_abort(ps_csv *c)
{
    c->f = NULL;
    ps_out_abort(&c->out);
}
