/* run_scenario.c - the scenario player and the set-up / report of the
 * hardware-in-the-loop parts of `pedalsim run` (run_hil.h). */
#include <inttypes.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "config.h"
#include "param_text.h"
#include "pedalsim/error.h"
#include "run.h"
#include "sim_why.h"

#define APP_CYCLE_US ((uint64_t)1000000u) /* GenMsgCycleTime of the App messages */

uint64_t ps_scn_tick(const ps_scn_player *pl, double t_s)
{
    return (uint64_t)llround(t_s * 1e6 / (double)pl->period_us);
}

int ps_scn_player_init(ps_scn_player *pl, const ps_scn *scn, uint64_t period_us,
                       const int *available, uint64_t *end_tick, char *err, size_t errlen)
{
    static const char *const tables[PS_RIDER_N_SOURCES] = {"builtin", "file", "cruise",
                                                            "passive"};
    size_t i;
    memset(pl, 0, sizeof *pl);
    pl->scn = scn;
    pl->period_us = period_us;
    pl->app_msg = -1;
    *end_tick = 0;
    if (scn == NULL) {
        return PS_OK;
    }
    for (i = 0; i < scn->n; i++) {
        const ps_scn_event *e = &scn->ev[i];
        if (e->kind == PS_SCN_TABLE && !available[e->i]) {
            (void)snprintf(err, errlen, "%s:%d: table %s: %s", scn->name, e->line,
                           tables[e->i],
                           e->i == PS_RIDER_FILE
                               ? "no table to replay: give --table file:PATH or file:builtin"
                               : "not available in this build");
            return PS_ERR_FORMAT;
        }
        if (e->kind == PS_SCN_END) {
            *end_tick = ps_scn_tick(pl, e->t_s) + 1u;
        }
    }
    return PS_OK;
}

/* ---- applying events ---------------------------------------------------------- */

/* Counts event e as refused with error rc (the first refusal is kept). */
static void refuse(ps_scn_player *pl, const ps_scn_event *e, int rc)
{
    if (pl->refused == 0u) { /* the first one is the cause of the others */
        pl->refused_line = e->line;
        pl->refused_kind = e->kind;
        pl->refused_code = rc;
    }
    pl->refused++;
}

static void control(ps_run *r, int command, const ps_scn_event *e)
{
    ps_run_state *rs = &r->rs;
    const ps_rider_cmd keep = rs->cmd; /* exact values, not Control's resolution */
    ps_can_control_phys c;
    memset(&c, 0, sizeof c);
    c.command = command;
    c.model = (double)rs->next_model;
    c.table = rs->next_table;
    c.effort_level = rs->cmd.effort * 100.0;
    c.target_cadence = rs->cmd.target_cadence_rpm;
    {
        const int rc = ps_run_state_control(rs, &c);
        if (rc != PS_OK) {
            refuse(&r->hil.player, e, rc);
        }
    }
    rs->cmd = keep;
}

static void send_app(ps_run *r, int msg, const ps_can_db_phys *phys, uint64_t t_us)
{
    ps_scn_player *pl = &r->hil.player;
    ps_can_frame f;
    if (ps_can_encode_frame((size_t)msg, r->opt.can_base, phys, pl->alive[msg], &f) < 0) {
        pl->app_send_errors++;
        return;
    }
    pl->alive[msg] = (uint8_t)((pl->alive[msg] + 1u) % PS_CAN_ALIVE_MODULO);
    if (ps_canb_send(&r->can, &f, t_us) == PS_OK) {
        pl->app_frames++;
    } else {
        pl->app_send_errors++;
    }
}

static void app_target(ps_run *r, int msg, const ps_can_db_phys *phys, uint64_t t_us)
{
    ps_scn_player *pl = &r->hil.player;
    pl->app_msg = msg;
    pl->app = *phys;
    send_app(r, msg, phys, t_us);
    pl->next_app_tick = r->tick + APP_CYCLE_US / pl->period_us;
}

static void ramp_or_set(ps_run *r, ps_scn_ramp *rp, double *target, double value, double ramp_s)
{
    rp->on = 0;
    if (ramp_s > 0.0) {
        rp->on = 1;
        rp->t0 = r->tick;
        rp->t1 = r->tick + ps_scn_tick(&r->hil.player, ramp_s);
        rp->v0 = *target;
        rp->v1 = value;
        if (rp->t1 > rp->t0) {
            return;
        }
        rp->on = 0;
    }
    *target = value;
}

static void ramp_step(const ps_run *r, ps_scn_ramp *rp, double *target)
{
    if (!rp->on) {
        return;
    }
    if (r->tick >= rp->t1) {
        *target = rp->v1;
        rp->on = 0;
    } else {
        const double f = (double)(r->tick - rp->t0) / (double)(rp->t1 - rp->t0);
        *target = rp->v0 + (rp->v1 - rp->v0) * f;
    }
}

static void brake(ps_run *r, const ps_scn_event *e)
{
    ps_brake_cmd c = r->hil.trainer.flat;
    c.mode = e->i;
    c.torque_Nm = e->v[0];
    c.erg_power_W = e->v[0];
    c.resistance_pct = e->v[0];
    if (e->i == PS_BRAKE_SIM) {
        c.road.grade = e->v[0] * 0.01;
        c.road.crr = e->v[1];
        c.road.cda_rho_kg_m = e->v[2];
        c.road.wind_m_s = e->v[3];
    }
    ps_run_trainer_local(&r->hil.trainer, &c);
}

static void apply(ps_run *r, const ps_scn_event *e, uint64_t t_us)
{
    ps_scn_player *pl = &r->hil.player;
    ps_run_state *rs = &r->rs;
    ps_can_db_phys ph;
    memset(&ph, 0, sizeof ph);
    switch (e->kind) {
    case PS_SCN_START:
        control(r, PS_CAN_CONTROL_COMMAND_START_CHOICE, e);
        break;
    case PS_SCN_STOP:
        control(r, PS_CAN_CONTROL_COMMAND_STOP_CHOICE, e);
        break;
    case PS_SCN_RESET:
        control(r, PS_CAN_CONTROL_COMMAND_RESET_CHOICE, e);
        break;
    case PS_SCN_MODEL:
        rs->next_model = (ps_model_kind)e->i;
        break;
    case PS_SCN_TABLE:
        rs->next_table = e->i;
        break;
    case PS_SCN_EFFORT:
        ramp_or_set(r, &pl->effort, &rs->cmd.effort, e->v[0] * 0.01, e->ramp_s);
        break;
    case PS_SCN_CADENCE:
        ramp_or_set(r, &pl->cadence, &rs->cmd.target_cadence_rpm, e->v[0], e->ramp_s);
        break;
    case PS_SCN_POWER:
        ramp_or_set(r, &pl->power, &rs->cmd.target_power_W, e->v[0], e->ramp_s);
        break;
    case PS_SCN_APP_ERG:
        ph.app_erg.target_power = e->v[0];
        app_target(r, (int)PS_CAN_MSG_APP_ERG, &ph, t_us);
        break;
    case PS_SCN_APP_SIM:
        ph.app_sim.grade = e->v[0];
        ph.app_sim.crr = e->v[1];
        ph.app_sim.cd_a_rho = e->v[2];
        ph.app_sim.wind_speed = e->v[3];
        app_target(r, (int)PS_CAN_MSG_APP_SIM, &ph, t_us);
        break;
    case PS_SCN_APP_RESISTANCE:
        ph.app_resistance.resistance_level = e->v[0];
        app_target(r, (int)PS_CAN_MSG_APP_RESISTANCE, &ph, t_us);
        break;
    case PS_SCN_APP_USER:
        ph.app_user.rider_mass = e->v[0];
        ph.app_user.bike_mass = e->v[1];
        pl->have_user = 1;
        pl->user = ph;
        send_app(r, (int)PS_CAN_MSG_APP_USER, &ph, t_us);
        /* the simulator consumes AppUser itself as well (run_trainer.h);
         * masses a trainer refuses (ps_app_user_ok) still go on the bus, for
         * the controller under test, but its own plant refuses them as a
         * scenario event, not as a received frame */
        if (ps_app_user_ok(e->v[0], e->v[1])) {
            (void)ps_run_trainer_frame(&r->hil.trainer, PS_CAN_MSG_APP_USER, &ph, r->tick);
        } else {
            refuse(pl, e, PS_ERR_RANGE);
        }
        pl->next_user_tick = r->tick + APP_CYCLE_US / pl->period_us;
        break;
    case PS_SCN_BRAKE:
        brake(r, e);
        break;
    case PS_SCN_PARAM:
        /* checked at load; the simulator takes it at the next re-initialisation */
        (void)ps_run_state_set_param(rs, ps_params_desc_at((size_t)e->i), e->v[0]);
        break;
    default: /* PS_SCN_END: max_periods does it */
        break;
    }
}

void ps_run_scenario_period(ps_run *r, uint64_t t_us)
{
    ps_scn_player *pl = &r->hil.player;
    const ps_scn *s = pl->scn;
    if (s == NULL) {
        return;
    }
    while (pl->next < s->n && ps_scn_tick(pl, s->ev[pl->next].t_s) <= r->tick) {
        apply(r, &s->ev[pl->next], t_us);
        pl->next++;
        pl->applied++;
    }
    ramp_step(r, &pl->effort, &r->rs.cmd.effort);
    ramp_step(r, &pl->cadence, &r->rs.cmd.target_cadence_rpm);
    ramp_step(r, &pl->power, &r->rs.cmd.target_power_W);
    if (pl->have_user && r->tick >= pl->next_user_tick) {
        send_app(r, (int)PS_CAN_MSG_APP_USER, &pl->user, t_us);
        pl->next_user_tick = r->tick + APP_CYCLE_US / pl->period_us;
    }
    if (pl->app_msg >= 0 && r->tick >= pl->next_app_tick) {
        send_app(r, pl->app_msg, &pl->app, t_us);
        pl->next_app_tick = r->tick + APP_CYCLE_US / pl->period_us;
    }
}

/* ---- set-up and report ---------------------------------------------------------- */

/* At a re-initialisation (event i) with parameters p on `model`: 1 (err
 * set) when the table of --table file: would replay its rows there (on
 * its own model) under parameters whose hash differs from its own, as
 * --param would be refused; 0 otherwise. */
static int table_hash_differs(const ps_scn *scn, size_t i, const ps_params *p,
                              ps_model_kind model, const ps_rider_file *file, int force,
                              char *err, size_t errlen)
{
    const ps_scn_event *e = &scn->ev[i];
    char who[128] = "";
    uint64_t h;
    size_t j;
    if (file == NULL || !file->open || model != file->table_model) {
        return 0;
    }
    h = ps_table_params_hash(p, model);
    if (h == file->replay.table.param_hash) {
        return 0;
    }
    for (j = i; j-- > 0 && scn->ev[j].kind != PS_SCN_PARAM;) {
    }
    if (j != (size_t)-1) {
        (void)snprintf(who, sizeof who, " (the last: param %s on line %d)",
                       ps_params_desc_at((size_t)scn->ev[j].i)->name, scn->ev[j].line);
    }
    (void)snprintf(err, errlen,
                   "%s:%d: %s: the parameters set so far%s hash to 0x%016" PRIx64
                   ", the table %s was optimised for 0x%016" PRIx64 "%s",
                   scn->name, e->line, ps_scn_kind_name(e->kind), who, h, file->replay.name,
                   file->replay.table.param_hash,
                   force ? " (--force: replaying anyway; the result is not the optimum of "
                           "these parameters)"
                         : " (--force replays it anyway)");
    return 1;
}

/* The scenario's own course of the run state, followed before the run
 * (run_state.h): param, model and table lines take effect at the next
 * re-initialisation, which a reset does, and a start from IDLE when one of
 * them came since the last; the run begins IDLE with --idle, else RUNNING.
 * (Control frames from the bus can add re-initialisations; they are not
 * known here.) At each re-initialisation the parameters so far, from p0
 * (defaults, --param, the table's foot angles), must keep the relations of
 * ps_params_check (refused at the line of that reset or start, naming the
 * param line that set the last entry involved), give the model an initial
 * state, keep a file table's own foot angles and, without --force, its
 * parameter hash. A param line for a parameter that does not act on the
 * model set up there gets a warning, as --param does, and so does one that
 * no re-initialisation follows. A brake line while the model is not the
 * trainer is refused: the simulator's brake acts on the trainer plant only
 * (run_trainer.h). */
static int check_params(const ps_scn *scn, const ps_params *p0, const ps_run_state *rs,
                        int method, const ps_rider_file *file, int force, char *err,
                        size_t errlen)
{
    ps_params p = *p0;
    ps_model_kind model = rs->model, next_model = rs->model;
    int table = rs->table, next_table = rs->table, state = rs->state;
    size_t i, first_param = 0;
    int warned = 0, pending = 0;
    for (i = 0; i < scn->n; i++) {
        const ps_scn_event *e = &scn->ev[i];
        size_t bad = 0, idx[3], n_idx = 0, k, j;
        char what[256];
        switch (e->kind) {
        case PS_SCN_PARAM:
            (void)ps_params_set(&p, ps_params_desc_at((size_t)e->i)->name, e->v[0]);
            if (!pending) {
                first_param = i;
            }
            pending = 1;
            continue;
        case PS_SCN_MODEL:
            next_model = (ps_model_kind)e->i;
            continue;
        case PS_SCN_TABLE:
            next_table = e->i;
            continue;
        case PS_SCN_BRAKE:
            if (model != PS_MODEL_TRAINER) {
                (void)snprintf(err, errlen,
                               "%s:%d: brake: the simulator's brake acts on the trainer model "
                               "only, and the model here is %s (a 'model trainer' line, then "
                               "a reset, sets it)",
                               scn->name, e->line, ps_run_model_name(model));
                return PS_ERR_FORMAT;
            }
            continue;
        case PS_SCN_STOP:
            if (state == (int)PS_RUN_RUNNING) {
                state = (int)PS_RUN_STOPPED;
            }
            continue;
        case PS_SCN_START:
            if (state != (int)PS_RUN_IDLE) { /* resumes, or nothing: no re-initialisation */
                state = (int)PS_RUN_RUNNING;
                continue;
            }
            state = (int)PS_RUN_RUNNING;
            if (next_model == model && next_table == table && !pending) {
                continue;
            }
            break;
        case PS_SCN_RESET:
            state = (int)PS_RUN_IDLE;
            break;
        default:
            continue;
        }
        /* a re-initialisation: model next_model with the parameters p */
        if (ps_params_check(&p, &bad) == PS_OK) {
            /* the relations hold; the model must also have an initial state
             * there (the pedals within reach, the joints in their range) */
            const char *reason = "";
            if (ps_sim_setup_probe(&p, next_model, rs->dt_s, method, &reason) != PS_OK) {
                (void)snprintf(err, errlen,
                               "%s:%d: %s: the %s model cannot be set up from the parameters "
                               "set so far: %s",
                               scn->name, e->line, ps_scn_kind_name(e->kind),
                               ps_run_model_name(next_model), reason);
                return PS_ERR_FORMAT;
            }
            if (file != NULL && file->open && next_model == file->table_model &&
                ps_table_foot_conflict(&p, file->replay.table.foot_r_rad,
                                       file->replay.table.foot_l_rad, what, sizeof what)) {
                (void)snprintf(err, errlen, "%s:%d: %s: %s", scn->name, e->line,
                               ps_scn_kind_name(e->kind), what);
                return PS_ERR_FORMAT;
            }
            if (table_hash_differs(scn, i, &p, next_model, file, force, err, errlen)) {
                if (!force) {
                    return PS_ERR_FORMAT;
                }
                if (!warned) { /* once: the first such re-initialisation */
                    fprintf(stderr, "pedalsim run: warning: %s\n", err);
                    warned = 1;
                }
                err[0] = '\0';
            }
            for (j = first_param; pending && j < i; j++) {
                const ps_scn_event *q = &scn->ev[j];
                const ps_param_desc *d = ps_params_desc_at((size_t)q->i);
                if (q->kind == PS_SCN_PARAM && !ps_params_acts_on(d, (int)next_model)) {
                    fprintf(stderr,
                            "pedalsim run: warning: %s:%d: param %s acts on %s: it changes "
                            "nothing on the %s model the %s on line %d sets up\n",
                            scn->name, q->line, d->name, ps_param_models_words(d),
                            ps_run_model_name(next_model), ps_scn_kind_name(e->kind), e->line);
                }
            }
            model = next_model;
            table = next_table;
            pending = 0;
            continue;
        }
        if (ps_config_relation(&p, bad, idx, &n_idx, what, sizeof what) != 0) {
            (void)snprintf(what, sizeof what, "%s: value out of range",
                           ps_params_desc_at(bad) != NULL ? ps_params_desc_at(bad)->name : "?");
        }
        for (j = i; j-- > 0;) { /* the last param line that set an entry involved */
            const ps_scn_event *q = &scn->ev[j];
            for (k = 0; q->kind == PS_SCN_PARAM && k < n_idx && q->i != (int)idx[k]; k++) {
            }
            if (q->kind == PS_SCN_PARAM && k < n_idx) {
                break;
            }
        }
        if (j != (size_t)-1) {
            (void)snprintf(err, errlen, "%s:%d: %s: the parameters set so far break a relation "
                                        "(param %s on line %d): %s",
                           scn->name, e->line, ps_scn_kind_name(e->kind),
                           ps_params_desc_at((size_t)scn->ev[j].i)->name, scn->ev[j].line, what);
        } else {
            (void)snprintf(err, errlen, "%s:%d: %s: the parameters set so far break a relation: %s",
                           scn->name, e->line, ps_scn_kind_name(e->kind), what);
        }
        return PS_ERR_FORMAT;
    }
    if (pending) {
        fprintf(stderr,
                "pedalsim run: warning: %s:%d: param %s: no reset or start from idle follows "
                "in the scenario, so it takes effect only at a Control frame's RESET\n",
                scn->name, scn->ev[first_param].line,
                ps_params_desc_at((size_t)scn->ev[first_param].i)->name);
    }
    return PS_OK;
}

int ps_run_hil_open(ps_run *r, const ps_params *p, const ps_trainer_params *tp,
                    const int *available, char *err, size_t errlen)
{
    ps_run_hil *h = &r->hil;
    ps_erg_params ep;
    uint64_t end_tick = 0;
    int rc;
    ps_erg_params_default(&ep);
    rc = ps_run_trainer_init(&h->trainer, tp, &ep, p, r->rs.dt_s);
    if (rc != PS_OK) {
        (void)snprintf(err, errlen, "the trainer plant rejects its parameters: %s",
                       ps_strerror(rc));
        return PS_EXIT_USAGE;
    }
    r->rs.trainer = &h->trainer;
    ps_run_trainer_reset(&h->trainer, r->rs.model, &r->rs.params);
    h->lockstep_ms = r->opt.lockstep_ms;
    if (r->opt.scenario_path != NULL) {
        h->scn = (ps_scn *)calloc(1, sizeof *h->scn);
        if (h->scn == NULL) {
            (void)snprintf(err, errlen, "out of memory for the scenario");
            return PS_EXIT_FAIL;
        }
        rc = ps_scn_load(h->scn, r->opt.scenario_path, err, errlen);
        if (rc != PS_OK) {
            /* a bad or unreadable file is bad input (exit 2, as for --table
             * and the parameter files); only a lack of memory is not */
            return rc == PS_ERR_FORMAT || rc == PS_ERR_STATE ? PS_EXIT_USAGE : PS_EXIT_FAIL;
        }
        if (check_params(h->scn, p, &r->rs, r->opt.rk_method, &r->file, r->opt.force, err,
                         errlen) != PS_OK) {
            return PS_EXIT_USAGE;
        }
    }
    rc = ps_scn_player_init(&h->player, h->scn, r->period_us, available, &end_tick, err, errlen);
    if (rc != PS_OK) {
        return PS_EXIT_USAGE;
    }
    h->end_tick = end_tick;
    if (end_tick != 0 && (r->max_periods == 0 || end_tick < r->max_periods)) {
        r->max_periods = end_tick;
    }
    return 0;
}

void ps_run_hil_close(ps_run *r)
{
    free(r->hil.scn);
    r->hil.scn = NULL;
    r->hil.player.scn = NULL;
}

void ps_run_hil_report(const ps_run *r, FILE *f)
{
    static const char *const src[3] = {"default road", "scenario", "CAN"};
    static const char *const mode[6] = {"OFF", "TORQUE", "ERG", "SIM", "RESISTANCE", "FALLBACK"};
    const ps_run_hil *h = &r->hil;
    const ps_run_trainer *t = &h->trainer;
    if (t->active) {
        const int m = ps_run_trainer_mode(t);
        fprintf(f,
                "  trainer: brake %s from the %s, %" PRIu64 " BrakeCommand frames, %" PRIu64
                " fallbacks%s, %" PRIu64 " refused commands, %" PRIu64 " refused measurements\n",
                mode[m >= 0 && m < 6 ? m : 0], src[t->source >= 0 && t->source < 3 ? t->source : 0],
                t->brake_frames, t->fallbacks, t->fallback ? " (active at the end)" : "",
                t->ctl_errors, t->meas_errors);
    }
    if (h->player.scn != NULL) {
        fprintf(f,
                "  scenario: %s, %zu of %zu events applied, %" PRIu64 " refused, %" PRIu64
                " App frames sent (%" PRIu64 " failed)\n",
                h->player.scn->name, h->player.next, h->player.scn->n, h->player.refused,
                h->player.app_frames, h->player.app_send_errors);
        if (h->player.refused > 0u) {
            fprintf(f, "  scenario: first refused: %s:%d: %s: %s\n", h->player.scn->name,
                    h->player.refused_line, ps_scn_kind_name(h->player.refused_kind),
                    ps_strerror(h->player.refused_code));
        }
    }
    if (h->lockstep_ms > 0) {
        fprintf(f,
                "  lockstep: %" PRIu64 " waits, %" PRIu64 " timeouts (%d ms), mean %.1f us, "
                "max %.1f us\n",
                h->ls_waits, h->ls_timeouts, h->lockstep_ms,
                h->ls_waits > 0 ? (double)h->ls_wait_sum_ns * 1e-3 / (double)h->ls_waits : 0.0,
                (double)h->ls_wait_max_ns * 1e-3);
    }
}
