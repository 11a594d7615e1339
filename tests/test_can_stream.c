/* test_can_stream.c - the CAN frame scheduler, its accumulators and the
 * validating receiver (pedalsim/can_stream.h), driven by a synthetic rider
 * whose crank angle, torque and power have closed-form integrals, so every
 * accumulator is compared with an exact value; receiver-side quantities are
 * computed the way ANT+ / Bluetooth receivers do (differences modulo the
 * roll-over).
 *
 * With arguments `--candump LOG --csv CSV [--seconds S]` the program instead
 * writes the synthetic run as a candump -L log plus, per frame and signal,
 * the physical value handed to the encoder; tests/test_dbc_canmatrix.py
 * decodes the log with canmatrix and compares. */
#include <float.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "pedalsim/can_stream.h"
#include "pedalsim/error.h"
#include "ps_test.h"

#define DT 0.001
#define TWO_PI 6.283185307179586
/* the stream's own 2 pi (src/can_stream_internal.h), bit for bit */
#define PS_CAN_TWO_PI_TEST 6.283185307179586

/* ---- synthetic rider ---------------------------------------------------------- */
/* theta(t) = TH0 + W0 t + A sin(NU t); torque(theta) = TQ0 + TQ1 sin(2 theta)
 * (right leg: half + TQ1/2 sin(theta)); power = torque * omega; speed =
 * K omega, distance = K (theta - TH0). */
static double TH0 = 1.3;       /* rad, 75 deg: the paper's start angle */
static double W0 = 9.42477796; /* rad/s = 90 rpm */
static double AMP = 0.2, NU = 2.0;
static double TQ0 = 40.0, TQ1 = 25.0;
static const double K_SPEED = 0.9; /* m per rad of crank */

static double theta_at(double t) { return TH0 + W0 * t + AMP * sin(NU * t); }
static double omega_at(double t) { return W0 + AMP * NU * cos(NU * t); }
static double torque_of(double th) { return TQ0 + TQ1 * sin(2.0 * th); }
/* integral of torque d(theta) from TH0 to th: the crank work */
static double work_to(double th)
{
    return TQ0 * (th - TH0) - 0.5 * TQ1 * (cos(2.0 * th) - cos(2.0 * TH0));
}

static void rider(uint64_t step, ps_outputs *o)
{
    double t = (double)step * DT;
    double th = theta_at(t), w = omega_at(t), tq = torque_of(th);
    int j;
    memset(o, 0, sizeof *o);
    o->step = step;
    o->t_s = t;
    o->crank_angle_rad = th;
    o->cadence_rpm = w * 60.0 / TWO_PI;
    o->crank_torque_total_Nm = tq;
    o->crank_torque_Nm[PS_SIDE_RIGHT] = 0.5 * tq + 0.5 * TQ1 * sin(th);
    o->crank_torque_Nm[PS_SIDE_LEFT] = tq - o->crank_torque_Nm[PS_SIDE_RIGHT];
    o->crank_power_W = tq * w;
    o->speed_m_s = K_SPEED * w;
    o->distance_m = K_SPEED * (th - TH0);
    for (j = 0; j < PS_N_JOINT; j++) {
        o->joint_angle_rad[j] = 0.8 * sin(th + j);
        o->joint_rate_rad_s[j] = 0.8 * w * cos(th + j);
        o->active_torque_Nm[j] = 120.0 * sin(th + 0.5 * j);
        o->passive_torque_Nm[j] = 10.0 * cos(th + j);
    }
}

static void status_of(uint64_t tick, ps_can_status *st)
{
    memset(st, 0, sizeof *st);
    st->state = PS_CAN_STATUS_STATE_RUNNING_CHOICE;
    st->model = PS_MODEL_TRAINER;
    st->table = PS_CAN_RUN_INFO_TABLE_CRUISE_CHOICE;
    st->brake_mode = PS_CAN_FLYWHEEL_BRAKE_MODE_TORQUE_CHOICE;
    st->effort_pct = 62.5;
    st->target_cadence_rpm = 90.0;
    st->flywheel_rpm = 360.0 + (double)(tick % 100) * 0.37;
    st->brake_torque_Nm = 12.5 + (double)(tick % 50) * 0.013;
    st->brake_limit_Nm = 60.0;
    st->step_compute_mean_us = 41;
    st->step_compute_max_us = 180;
    st->wake_latency_mean_us = 33;
    st->wake_latency_max_us = 700;
    st->overruns = tick / 1000;
    st->tx_drops = tick / 333;
    st->rx_rejects = 70000 + tick; /* rolls over modulo 65536 */
}

/* Crossing time of theta = target in [t0, t1] (theta increasing there). */
static double crossing(double target, double t0, double t1)
{
    int i;
    for (i = 0; i < 80; i++) {
        double tm = 0.5 * (t0 + t1);
        if (theta_at(tm) < target) {
            t0 = tm;
        } else {
            t1 = tm;
        }
    }
    return 0.5 * (t0 + t1);
}

/* Every frame the stream sends must decode: each signal within its DBC
 * [min|max] (a value the encoder let through beyond it, such as a crank
 * angle of 360.00 deg, is a failed check here). */
static void decode(const ps_can_frame *f, size_t *msg, ps_can_db_phys *p)
{
    size_t i;
    *msg = PS_CAN_N_MSG;
    for (i = 0; i < PS_CAN_N_MSG; i++) {
        if (f->id == PS_CAN_DEFAULT_BASE_ID + ps_can_msg_table[i].offset) {
            *msg = i;
            PS_CHECK_EQ_INT(ps_can_db_decode(i, f->data, f->len, p), PS_OK);
            return;
        }
    }
}

static double mod_diff(double a, double b, double span)
{
    double d = a - b;
    while (d < 0) {
        d += span;
    }
    while (d >= span) {
        d -= span;
    }
    return d;
}

/* ---- schedule ---------------------------------------------------------------- */

static void schedule_follows_dbc_cycle_times(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    long count[PS_CAN_N_MSG] = {0};
    long first[PS_CAN_N_MSG], last[PS_CAN_N_MSG];
    int gap_bad[PS_CAN_N_MSG] = {0};
    size_t n, i, k, max_per_step = 0;
    long frames = 0;
    const long ticks = 10000;
    long t;
    double load;
    ps_can_tx_config_default(&cfg);
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    for (i = 0; i < PS_CAN_N_MSG; i++) {
        first[i] = last[i] = -1;
    }
    for (t = 0; t < ticks; t++) {
        rider((uint64_t)t, &o);
        status_of((uint64_t)t, &st);
        PS_CHECK_EQ_INT(ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n), PS_OK);
        if (n > max_per_step) {
            max_per_step = n;
        }
        for (k = 0; k < n; k++) {
            size_t m;
            ps_can_db_phys p;
            decode(&fr[k], &m, &p);
            PS_CHECK(m < PS_CAN_N_MSG);
            if (m >= PS_CAN_N_MSG) {
                continue;
            }
            PS_CHECK_EQ_INT(fr[k].len, 8);
            if (ps_can_msg_table[m].flags & PS_CAN_MSG_F_CRC) {
                PS_CHECK(ps_can_frame_crc_ok(&fr[k]));
            }
            /* alive counter: +1 modulo 16 per frame of the message */
            PS_CHECK_EQ_INT(ps_can_frame_alive(&fr[k]), count[m] % 16);
            if (last[m] >= 0 && t - last[m] != (long)ps_can_msg_table[m].cycle_ms) {
                gap_bad[m]++;
            }
            if (first[m] < 0) {
                first[m] = t;
            }
            last[m] = t;
            count[m]++;
            frames++;
        }
    }
    for (i = 0; i < PS_CAN_N_MSG; i++) {
        const ps_can_msg_info *mi = &ps_can_msg_table[i];
        if (mi->sender != PS_CAN_NODE_PEDALSIM) {
            PS_CHECK_EQ_INT(count[i], 0);
            continue;
        }
        PS_CHECK_EQ_INT(count[i], ticks / mi->cycle_ms + (ticks % mi->cycle_ms > mi->start_delay_ms));
        PS_CHECK_EQ_INT(first[i], mi->start_delay_ms);
        PS_CHECK_EQ_INT(gap_bad[i], 0);
    }
    PS_CHECK_LE(max_per_step, 2);
    PS_INFO("sizeof ps_can_tx %zu, ps_can_rx %zu, ps_can_db_phys %zu bytes", sizeof(ps_can_tx),
            sizeof(ps_can_rx), sizeof(ps_can_db_phys));
    load = (double)frames * 135.0 / ((double)ticks * DT) / 500000.0;
    PS_CHECK_LE(load, 0.5);
    PS_INFO("10 s at 1 kHz: %ld frames (%.1f frames/s), at most %zu per step, simulator bus "
            "load %.2f %% of 500 kbit/s (135 bits/frame worst case)", frames,
            (double)frames / ((double)ticks * DT), max_per_step, 100.0 * load);
}

static void config_is_checked(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n;
    long cnt = 0;
    int t;
    ps_can_tx_config_default(&cfg);
    cfg.base_id = 0x7FF;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_ERR_RANGE);
    ps_can_tx_config_default(&cfg);
    cfg.step_period_us = 3000; /* 10 ms is not a whole number of 3 ms steps */
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_ERR_RANGE);
    cfg.step_period_us = 0;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_ERR_RANGE);
    ps_can_tx_config_default(&cfg);
    cfg.msg_mask |= 1u << PS_CAN_MSG_CONTROL; /* not the simulator's to send */
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_ERR_RANGE);
    ps_can_tx_config_default(&cfg);
    cfg.phase_ms[PS_CAN_MSG_STATUS] = 70000;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_can_tx_init(NULL, &cfg), PS_ERR_ARG);
    /* 2 kHz: twice the steps per cycle; a phase override moves a message */
    ps_can_tx_config_default(&cfg);
    cfg.step_period_us = 500;
    cfg.msg_mask = 1u << PS_CAN_MSG_CRANK_TORQUE;
    cfg.phase_ms[PS_CAN_MSG_CRANK_TORQUE] = 3;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    rider(0, &o);
    status_of(0, &st);
    PS_CHECK_EQ_INT(ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES - 1, &n), PS_ERR_ARG);
    for (t = 0; t < 2000; t++) {
        PS_CHECK_EQ_INT(ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n), PS_OK);
        if (n > 0) {
            PS_CHECK_EQ_INT(t % 20, 6);
            PS_CHECK_EQ_INT(fr[0].id, 0x110);
        }
        cnt += (long)n;
    }
    PS_CHECK_EQ_INT(cnt, 100);
}

/* The edges of every configuration range are inside it, one past is not:
 * the highest base (0x7FF - PS_CAN_MAX_OFFSET, which puts AppUser at 0x7FF),
 * a 1-s step with nothing to send, the largest phase, the receiver's
 * largest counter gap and accept mask. A phase beyond the cycle is taken
 * modulo it ("Schedule": k mod P == Q mod P). */
static void config_edges_are_inside(void)
{
    const uint32_t top = PS_CAN_SFF_MASK - PS_CAN_MAX_OFFSET;
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_rx_config rc;
    ps_can_rx rx, rx_sim;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES], f;
    ps_can_db_phys p, q;
    ps_outputs o;
    ps_can_status st;
    size_t n, k, m;
    long first_status = -1, statuses = 0;
    int t, accepted = 0, sent = 0;
    /* transmitter and receiver at the highest base */
    ps_can_tx_config_default(&cfg);
    cfg.base_id = top;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    ps_can_rx_config_default(&rc);
    rc.base_id = top;
    rc.accept_mask = PS_CAN_RX_MASK_TRAINER;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &rc), PS_OK);
    rc.accept_mask = PS_CAN_RX_MASK_PEDALSIM;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx_sim, &rc), PS_OK);
    for (t = 0; t < 200; t++) {
        rider((uint64_t)t, &o);
        status_of((uint64_t)t, &st);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        for (k = 0; k < n; k++) {
            PS_CHECK(fr[k].id >= top && fr[k].id <= PS_CAN_SFF_MASK);
            if (fr[k].id != top + PS_CAN_JOINTS_OFFSET) { /* Joints: not the trainer's */
                sent++;
                accepted += ps_can_rx_accept(&rx, &fr[k], (uint64_t)t, &m, &q, NULL) == PS_OK;
            }
        }
    }
    PS_CHECK(sent > 0);
    PS_CHECK_EQ_INT(accepted, sent);
    memset(&p, 0, sizeof p);
    p.app_user.rider_mass = 70.0;
    p.app_user.bike_mass = 8.0;
    PS_CHECK(ps_can_encode_frame(PS_CAN_MSG_APP_USER, top, &p, 5, &f) >= 0);
    PS_CHECK_EQ_INT(f.id, PS_CAN_SFF_MASK);
    PS_CHECK(ps_can_frame_crc_ok(&f));
    PS_CHECK_EQ_INT(ps_can_frame_alive(&f), 5);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx_sim, &f, 0, &m, &q, NULL), PS_OK);
    PS_CHECK_EQ_INT(m, PS_CAN_MSG_APP_USER);
    PS_CHECK_NEAR(q.app_user.rider_mass, 70.0, 1e-9);
    PS_CHECK_EQ_INT(ps_can_encode_frame(PS_CAN_MSG_APP_USER, top + 1u, &p, 5, &f), PS_ERR_ARG);
    cfg.base_id = top + 1u;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_ERR_RANGE);
    rc.base_id = top + 1u;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &rc), PS_ERR_RANGE);
    /* encode_frame's alive counter is the one given, modulo 16 */
    PS_CHECK(ps_can_encode_frame(PS_CAN_MSG_APP_ERG, PS_CAN_DEFAULT_BASE_ID, &p, 0, &f) >= 0);
    PS_CHECK_EQ_INT(ps_can_frame_alive(&f), 0);
    PS_CHECK(ps_can_encode_frame(PS_CAN_MSG_APP_ERG, PS_CAN_DEFAULT_BASE_ID, &p, 21, &f) >= 0);
    PS_CHECK_EQ_INT(ps_can_frame_alive(&f), 5);
    /* the longest step, 1 s: only for a stream that sends nothing (every
     * message's cycle is shorter) */
    ps_can_tx_config_default(&cfg);
    cfg.msg_mask = 0;
    cfg.step_period_us = 1000000;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    cfg.step_period_us = 1000001;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_ERR_RANGE);
    /* phases: 65535 ms is the largest; 150 ms on the 100-ms Status is 50 */
    ps_can_tx_config_default(&cfg);
    cfg.phase_ms[PS_CAN_MSG_STATUS] = 65535;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    PS_CHECK_EQ_INT(tx.phase[PS_CAN_MSG_STATUS], 65535 % 100);
    cfg.phase_ms[PS_CAN_MSG_STATUS] = 65536;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_ERR_RANGE);
    cfg.msg_mask = 1u << PS_CAN_MSG_STATUS;
    cfg.phase_ms[PS_CAN_MSG_STATUS] = 150;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    for (t = 0; t < 1000; t++) {
        rider((uint64_t)t, &o);
        status_of((uint64_t)t, &st);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        if (n > 0) {
            PS_CHECK_EQ_INT(t % 100, 50);
            first_status = first_status < 0 ? t : first_status;
            statuses += (long)n;
        }
    }
    PS_CHECK_EQ_INT(first_status, 50);
    PS_CHECK_EQ_INT(statuses, 10);
    /* receiver: counter gap 14 is the largest; the accept mask has
     * PS_CAN_N_MSG bits */
    ps_can_rx_config_default(&rc);
    rc.max_counter_gap = 14;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &rc), PS_OK);
    rc.max_counter_gap = 0;
    rc.accept_mask = (1u << PS_CAN_N_MSG) - 1u;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &rc), PS_OK);
    rc.accept_mask = 1u << PS_CAN_N_MSG;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &rc), PS_ERR_RANGE);
}

static void base_identifier_moves_the_set_and_the_crc(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_rx_config rc;
    ps_can_rx rx100, rx200;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    ps_can_db_phys p;
    size_t n, k, m;
    int t, acc200 = 0, rej100 = 0;
    ps_can_tx_config_default(&cfg);
    cfg.base_id = 0x200;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    ps_can_rx_config_default(&rc);
    rc.accept_mask = PS_CAN_RX_MASK_TRAINER;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx100, &rc), PS_OK);
    rc.base_id = 0x200;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx200, &rc), PS_OK);
    for (t = 0; t < 200; t++) {
        rider((uint64_t)t, &o);
        status_of((uint64_t)t, &st);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        for (k = 0; k < n; k++) {
            PS_CHECK(fr[k].id >= 0x210 && fr[k].id <= 0x21F);
            /* Joints is not for the trainer: unknown to its receiver */
            acc200 += ps_can_rx_accept(&rx200, &fr[k], (uint64_t)t, &m, &p, NULL) == PS_OK ||
                      fr[k].id == 0x200 + PS_CAN_JOINTS_OFFSET;
            rej100 += ps_can_rx_accept(&rx100, &fr[k], (uint64_t)t, &m, &p, NULL) != PS_OK;
            /* the same payload under the default base fails its Crc */
            if (ps_can_msg_table[m < PS_CAN_N_MSG ? m : 0].flags & PS_CAN_MSG_F_CRC) {
                ps_can_frame g = fr[k];
                g.id -= 0x100;
                PS_CHECK(!ps_can_frame_crc_ok(&g));
            }
        }
        if (t == 199) {
            PS_CHECK(acc200 > 0);
            PS_CHECK_EQ_INT(acc200, (int)tx.frames_sent);
            PS_CHECK_EQ_INT(rej100, (int)tx.frames_sent);
        }
    }
}

/* ---- accumulators ----------------------------------------------------------------- */

static void accumulators_match_closed_form(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n, k, m;
    const long ticks = 70000; /* 70 s: LastCrankEventTime and AccumTorque roll over */
    long t;
    double worst_evt = 0, worst_tq = 0, worst_e = 0, worst_cad = 0, worst_trq_rx = 0, worst_p = 0;
    int have_ev = 0, have_pw = 0, rollovers_time = 0, rollovers_torque = 0;
    ps_can_db_phys p, prev_ev, prev_pw;
    double prev_ev_t = 0, prev_pw_t = 0;
    memset(&prev_ev, 0, sizeof prev_ev);
    prev_pw = prev_ev;
    ps_can_tx_config_default(&cfg);
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    for (t = 0; t < ticks; t++) {
        rider((uint64_t)t, &o);
        status_of((uint64_t)t, &st);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        for (k = 0; k < n; k++) {
            decode(&fr[k], &m, &p);
            if (m == PS_CAN_MSG_CRANK_EVENT) {
                /* exact values: the last 2 pi k crossing before now */
                double th = o.crank_angle_rad;
                double kk = floor(th / TWO_PI), revs = kk - floor(TH0 / TWO_PI);
                double tc = crossing(kk * TWO_PI, 0.0, o.t_s);
                double acc = revs > 0 ? fmod(work_to(kk * TWO_PI) / TWO_PI, 2048.0) : 0.0;
                double e1 = fabs(p.crank_event.last_crank_event_time - (revs > 0 ? fmod(tc, 64.0) : 0.0));
                double e2 = fabs(p.crank_event.accum_torque - acc);
                if (e1 > 32.0) {
                    e1 = fabs(e1 - 64.0); /* a wrap between the two */
                }
                if (e2 > 1024.0) {
                    e2 = fabs(e2 - 2048.0);
                }
                PS_CHECK_EQ_INT(p.crank_event.crank_revolutions, fmod(revs, 65536.0));
                PS_CHECK_LE(e1, 1.0 / 1024.0 + 1e-6);
                PS_CHECK_LE(e2, 1.0 / 32.0 + 1e-6);
                if (e1 > worst_evt) {
                    worst_evt = e1;
                }
                if (e2 > worst_tq) {
                    worst_tq = e2;
                }
                /* receiver-side: cadence and mean torque over 1 s windows */
                if (have_ev && o.t_s - prev_ev_t >= 1.0) {
                    double dr = mod_diff(p.crank_event.crank_revolutions,
                                         prev_ev.crank_event.crank_revolutions, 65536.0);
                    double dtv = mod_diff(p.crank_event.last_crank_event_time,
                                          prev_ev.crank_event.last_crank_event_time, 64.0);
                    double dq = mod_diff(p.crank_event.accum_torque,
                                         prev_ev.crank_event.accum_torque, 2048.0);
                    if (p.crank_event.last_crank_event_time <
                        prev_ev.crank_event.last_crank_event_time) {
                        rollovers_time++;
                    }
                    if (p.crank_event.accum_torque < prev_ev.crank_event.accum_torque) {
                        rollovers_torque++;
                    }
                    if (dr > 0) {
                        /* true mean cadence between the two events */
                        double t_a = crossing((kk - dr) * TWO_PI, 0.0, o.t_s);
                        double cad_true = 60.0 * dr / (tc - t_a);
                        double cad = 60.0 * dr / dtv;
                        double ec = fabs(cad - cad_true), et = fabs(dq / dr - TQ0);
                        /* event times are quantised to 1/1024 s at both ends */
                        PS_CHECK_LE(ec, cad_true * (2.0 / 1024.0) / dtv + 1e-3);
                        PS_CHECK_LE(et, (1.0 / 32.0) / dr + 1e-3);
                        if (ec > worst_cad) {
                            worst_cad = ec;
                        }
                        if (et > worst_trq_rx) {
                            worst_trq_rx = et;
                        }
                    }
                    prev_ev = p;
                    prev_ev_t = o.t_s;
                }
                if (!have_ev && revs >= 1) {
                    prev_ev = p;
                    prev_ev_t = o.t_s;
                    have_ev = 1;
                }
            } else if (m == PS_CAN_MSG_POWER_ACCUM) {
                double e = work_to(o.crank_angle_rad);
                double ee = fabs(p.power_accum.accum_energy - floor(e));
                PS_CHECK_LE(ee, 1.0);
                /* floor of the trapezoid-integrated work vs the closed form: at most 1 apart */
                PS_CHECK_LE(fabs(mod_diff(p.power_accum.accum_power + 32768.0,
                                          fmod(floor(e / 0.02), 65536.0), 65536.0) - 32768.0), 1.0);
                PS_CHECK_EQ_INT(p.power_accum.power_event_count, (t / 20 + 1) % 256);
                if (ee > worst_e) {
                    worst_e = ee;
                }
                if (have_pw && o.t_s - prev_pw_t >= 2.0) {
                    double dev = mod_diff(p.power_accum.power_event_count,
                                          prev_pw.power_accum.power_event_count, 256.0);
                    double dp = mod_diff(p.power_accum.accum_power,
                                         prev_pw.power_accum.accum_power, 65536.0);
                    double p_true = (work_to(o.crank_angle_rad) -
                                     work_to(theta_at(prev_pw_t))) / (o.t_s - prev_pw_t);
                    double ep = fabs(dp / dev - p_true);
                    PS_CHECK_LE(ep, 1.0 / dev + 0.01);
                    if (ep > worst_p) {
                        worst_p = ep;
                    }
                    prev_pw = p;
                    prev_pw_t = o.t_s;
                }
                if (!have_pw) {
                    prev_pw = p;
                    prev_pw_t = o.t_s;
                    have_pw = 1;
                }
            } else if (m == PS_CAN_MSG_SPEED) {
                PS_CHECK_LE(fabs(p.speed.distance - fmod(o.distance_m, 4294967.296)), 0.001 + 1e-9);
                PS_CHECK_LE(fabs(p.speed.bike_speed - o.speed_m_s), 0.0005 + 1e-12);
            }
        }
    }
    PS_CHECK(rollovers_time >= 1);
    PS_CHECK(rollovers_torque >= 1);
    PS_INFO("70 s, %u crank revolutions: LastCrankEventTime error <= %.2e s (1/1024 = %.2e), "
            "AccumTorque error <= %.4f N*m, AccumEnergy error <= %.3f J",
            (unsigned)tx.crank_revs, worst_evt, 1.0 / 1024.0, worst_tq, worst_e);
    PS_INFO("receiver-side over ~1 s windows: cadence error <= %.4f rpm, mean torque error <= "
            "%.4f N*m; power over 2 s windows error <= %.3f W; %d event-time and %d torque "
            "roll-overs crossed", worst_cad, worst_trq_rx, worst_p, rollovers_time,
            rollovers_torque);
}

static void dropped_frames_lose_nothing(void)
{
    /* a receiver that misses 40 % of the accumulator frames still gets the
     * total revolutions, torque and energy right from the frames it sees */
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n, k, m;
    long t;
    uint64_t seed = 12345;
    double revs = 0, trq = 0, energy_ev = 0;
    int have = 0, dropped = 0, seen = 0;
    ps_can_db_phys p, first_ev, last_ev, first_pw, last_pw;
    memset(&first_ev, 0, sizeof first_ev);
    last_ev = first_pw = last_pw = first_ev;
    ps_can_tx_config_default(&cfg);
    (void)ps_can_tx_init(&tx, &cfg);
    for (t = 0; t < 30000; t++) {
        rider((uint64_t)t, &o);
        status_of((uint64_t)t, &st);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        for (k = 0; k < n; k++) {
            decode(&fr[k], &m, &p);
            if ((m != PS_CAN_MSG_CRANK_EVENT && m != PS_CAN_MSG_POWER_ACCUM) || tx.crank_revs < 1) {
                continue; /* the receiver starts at the first crank event */
            }
            seed = seed * 6364136223846793005ull + 1442695040888963407ull;
            if ((seed >> 33) % 10 < 4) {
                dropped++;
                continue;
            }
            seen++;
            if (m == PS_CAN_MSG_CRANK_EVENT) {
                if (have & 1) {
                    revs += mod_diff(p.crank_event.crank_revolutions,
                                     last_ev.crank_event.crank_revolutions, 65536.0);
                    trq += mod_diff(p.crank_event.accum_torque, last_ev.crank_event.accum_torque,
                                    2048.0);
                } else {
                    first_ev = p;
                }
                last_ev = p;
                have |= 1;
            } else {
                if (have & 2) {
                    energy_ev += mod_diff(p.power_accum.accum_energy,
                                          last_pw.power_accum.accum_energy, 16777216.0);
                } else {
                    first_pw = p;
                }
                last_pw = p;
                have |= 2;
            }
        }
    }
    PS_CHECK_EQ_INT(have, 3);
    PS_CHECK_EQ_INT(revs, last_ev.crank_event.crank_revolutions - first_ev.crank_event.crank_revolutions);
    PS_CHECK_NEAR(trq / revs, TQ0, (1.0 / 32.0) / revs + 1e-3);
    PS_CHECK_NEAR(energy_ev, last_pw.power_accum.accum_energy - first_pw.power_accum.accum_energy, 0.0);
    PS_INFO("%d of %d accumulator frames dropped: %.0f revolutions, mean torque %.4f N*m "
            "(true %.1f), %.0f J recovered from the rest", dropped, dropped + seen, revs,
            trq / revs, TQ0, energy_ev);
}

static void stopped_and_reset_simulation(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n;
    long t;
    uint32_t revs_before;
    double e_before, d_before;
    ps_can_tx_config_default(&cfg);
    (void)ps_can_tx_init(&tx, &cfg);
    status_of(0, &st);
    for (t = 0; t < 5000; t++) {
        rider((uint64_t)t, &o);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    }
    revs_before = tx.crank_revs;
    e_before = tx.energy_J;
    d_before = tx.distance_m;
    /* stopped: the same outputs for 2 s; the heartbeat goes on, nothing accumulates */
    {
        long status_frames = 0;
        uint32_t ev_before = tx.power_events;
        for (t = 0; t < 2000; t++) {
            size_t k;
            (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
            for (k = 0; k < n; k++) {
                status_frames += fr[k].id == PS_CAN_STATUS_FRAME_ID;
            }
        }
        PS_CHECK_EQ_INT(status_frames, 20);
        PS_CHECK_EQ_INT(tx.crank_revs, revs_before);
        PS_CHECK_EQ_INT(tx.energy_J == e_before, 1);
        PS_CHECK_EQ_INT(tx.power_events - ev_before, 100); /* events continue, zero power */
    }
    /* RESET: the simulator starts again at step 0; totals keep counting up,
     * and the crank events' time goes on from the last output's (it went
     * back by 5 s: a receiver read 62.5 s, modulo 64, between two events) */
    {
        double ev_t = floor(tx.last_event_t_s * 1024.0) / 1024.0, worst_back = 0.0; /* as sent */
        size_t k;
        size_t m;
        ps_can_db_phys p;
        for (t = 0; t < 5000; t++) {
            rider((uint64_t)t, &o);
            (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
            for (k = 0; k < n; k++) {
                decode(&fr[k], &m, &p);
                if (m == PS_CAN_MSG_CRANK_EVENT) {
                    const double e = p.crank_event.last_crank_event_time;
                    if (ev_t - e > worst_back) {
                        worst_back = ev_t - e;
                    }
                    ev_t = e;
                }
            }
        }
        PS_CHECK_EQ_INT(worst_back == 0.0, 1);
        PS_CHECK(tx.t_offset_s == 4999.0 * DT);
        PS_CHECK_NEAR(tx.last_event_t_s, 4999.0 * DT + (double)4999 * DT, 0.5);
        PS_INFO("after the reset the event time continues from %.3f s (offset %.3f s)",
                4999.0 * DT, tx.t_offset_s);
    }
    PS_CHECK(tx.crank_revs > revs_before);
    PS_CHECK_NEAR(tx.energy_J, 2.0 * e_before, 1e-6 * e_before);
    PS_CHECK_NEAR(tx.distance_m, 2.0 * d_before, 1e-9 * d_before);
    PS_CHECK_EQ_INT(tx.crank_revs, 2 * revs_before);
    PS_INFO("after stop + reset: %u revolutions (2 x %u), energy %.3f J (2 x %.3f)",
            (unsigned)tx.crank_revs, (unsigned)revs_before, tx.energy_J, e_before);
}

/* The last Status of a stream: out of schedule, STOPPED or FAULT, its alive
 * counter continuing the sequence (a strict receiver accepts it), the
 * schedule unmoved. */
static void final_status_continues_the_sequence(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx, before;
    ps_can_rx_config rcfg;
    ps_can_rx rx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES], f;
    ps_can_db_phys p;
    ps_outputs o;
    ps_can_status st;
    size_t n, k, m;
    long t, rejected = 0, status_frames = 0;
    uint8_t last_alive = 0;
    ps_can_tx_config_default(&cfg);
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    ps_can_rx_config_default(&rcfg);
    rcfg.accept_mask = PS_CAN_RX_MASK_TRAINER;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &rcfg), PS_OK);
    status_of(0, &st);
    for (t = 0; t < 350; t++) {
        rider((uint64_t)t, &o);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        for (k = 0; k < n; k++) {
            if (fr[k].id == PS_CAN_STATUS_FRAME_ID) {
                status_frames++;
                last_alive = (uint8_t)(fr[k].data[6] >> 4);
                rejected += ps_can_rx_accept(&rx, &fr[k], (uint64_t)t, &m, &p, NULL) != PS_OK;
            }
        }
    }
    PS_CHECK_EQ_INT(status_frames, 4); /* ticks 1, 101, 201, 301 */
    before = tx;
    PS_CHECK_EQ_INT(ps_can_tx_final_status(&tx, &o, &st, &f), PS_ERR_RANGE); /* RUNNING */
    PS_CHECK_EQ_INT(tx.alive[PS_CAN_MSG_STATUS], before.alive[PS_CAN_MSG_STATUS]);
    PS_CHECK_EQ_INT(tx.frames_sent, before.frames_sent);
    PS_CHECK_EQ_INT(ps_can_tx_final_status(NULL, &o, &st, &f), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_can_tx_final_status(&tx, &o, &st, NULL), PS_ERR_ARG);
    st.state = PS_CAN_STATUS_STATE_STOPPED_CHOICE;
    PS_CHECK_EQ_INT(ps_can_tx_final_status(&tx, &o, &st, &f), PS_OK);
    PS_CHECK_EQ_INT(f.id, PS_CAN_STATUS_FRAME_ID);
    PS_CHECK_EQ_INT(f.data[6] >> 4, (last_alive + 1u) % 16u);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 350, &m, &p, NULL), PS_OK);
    PS_CHECK_EQ_INT(m, PS_CAN_MSG_STATUS);
    PS_CHECK_EQ_INT(p.status.state, PS_CAN_STATUS_STATE_STOPPED_CHOICE);
    PS_CHECK_NEAR(p.status.sim_time, o.t_s, 0.0005);
    PS_CHECK_EQ_INT(rejected, 0);
    PS_CHECK_EQ_INT(tx.tick, before.tick);
    PS_CHECK_EQ_INT(memcmp(tx.due_in, before.due_in, sizeof tx.due_in), 0);
    PS_CHECK_EQ_INT(tx.frames_sent, before.frames_sent + 1u);
    st.state = PS_CAN_STATUS_STATE_FAULT_CHOICE;
    PS_CHECK_EQ_INT(ps_can_tx_final_status(&tx, &o, &st, &f), PS_OK);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 351, &m, &p, NULL), PS_OK);
    PS_CHECK_EQ_INT(p.status.state, PS_CAN_STATUS_STATE_FAULT_CHOICE);
    /* a stream without Status has no final Status */
    cfg.msg_mask &= ~(1u << PS_CAN_MSG_STATUS);
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    PS_CHECK_EQ_INT(ps_can_tx_final_status(&tx, &o, &st, &f), PS_ERR_STATE);
}

static void counter_roll_overs(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n, k, m;
    long t;
    ps_can_db_phys p;
    int wrapped_revs = 0, wrapped_energy = 0, wrapped_counters = 0;
    ps_can_tx_config_default(&cfg);
    (void)ps_can_tx_init(&tx, &cfg);
    tx.crank_revs = 65533;                 /* near the 16-bit roll-over */
    tx.counted_energy_J = 16777216.0 - 200.0; /* near the 2^24 J roll-over */
    for (t = 0; t < 5000; t++) {
        rider((uint64_t)t, &o);
        status_of((uint64_t)t, &st);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        for (k = 0; k < n; k++) {
            decode(&fr[k], &m, &p);
            /* every frame, before and after the roll-over: the count modulo
             * the signal's range (2^16 revolutions, 2^8 events, 2^24 J) */
            if (m == PS_CAN_MSG_CRANK_EVENT) {
                wrapped_revs |= p.crank_event.crank_revolutions < 10;
                PS_CHECK_EQ_INT(p.crank_event.crank_revolutions, (tx.crank_revs) % 65536u);
            }
            if (m == PS_CAN_MSG_POWER_ACCUM) {
                wrapped_energy |= p.power_accum.accum_energy < 1000;
                PS_CHECK_EQ_INT(p.power_accum.accum_energy,
                                fmod(floor(tx.counted_energy_J), 16777216.0));
                PS_CHECK_EQ_INT(p.power_accum.power_event_count, tx.power_events % 256u);
            }
            if (m == PS_CAN_MSG_COUNTERS) {
                PS_CHECK_EQ_INT(p.counters.rx_reject_count, (70000 + t) % 65536);
                wrapped_counters = 1;
            }
            if (m == PS_CAN_MSG_RUN_INFO) {
                PS_CHECK_EQ_INT(p.run_info.step_counter, t);
            }
        }
    }
    PS_CHECK(wrapped_revs && wrapped_energy && wrapped_counters);
    /* RunInfo.StepCounter is the step number modulo 2^32 (first RunInfo at
     * tick 4, its phase) */
    {
        const uint64_t steps[2] = {0x80000007ull, 0x100000009ull};
        for (k = 0; k < 2; k++) {
            cfg.msg_mask = 1u << PS_CAN_MSG_RUN_INFO;
            (void)ps_can_tx_init(&tx, &cfg);
            rider(0, &o);
            o.step = steps[k];
            for (t = 0; t < 5; t++) {
                (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
            }
            PS_CHECK_EQ_INT(n, 1);
            decode(&fr[0], &m, &p);
            PS_CHECK_EQ_INT(p.run_info.step_counter, (double)(steps[k] & 0xFFFFFFFFull));
        }
    }
}

static void saturation_is_flagged_not_wrapped(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n, k, m;
    long t;
    ps_can_db_phys p;
    int sat_seen = 0, clean_after = 0, torque_checked = 0;
    ps_can_tx_config_default(&cfg);
    (void)ps_can_tx_init(&tx, &cfg);
    status_of(0, &st);
    for (t = 0; t < 400; t++) {
        rider((uint64_t)t, &o);
        if (t == 10) {
            o.crank_torque_total_Nm = 1000.0; /* above 655.34 N*m */
            o.crank_torque_Nm[PS_SIDE_LEFT] = NAN;
        }
        if (t == 20) {
            o.crank_angle_rad = NAN; /* the accumulators skip it */
        }
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        for (k = 0; k < n; k++) {
            decode(&fr[k], &m, &p);
            if (m == PS_CAN_MSG_CRANK_TORQUE && t == 10) {
                PS_CHECK_NEAR(p.crank_torque.torque_total, 655.34, 1e-9);
                PS_CHECK_NEAR(p.crank_torque.torque_left, 0.0, 0.0); /* start value */
                torque_checked = 1;
            }
            if (m == PS_CAN_MSG_STATUS) {
                int sat = ((unsigned)p.status.fault_flags &
                           PS_CAN_STATUS_FAULT_FLAGS_SATURATED_CHOICE) != 0;
                if (t < 100) {
                    PS_CHECK(!sat || t > 10);
                }
                if (t == 101) {
                    PS_CHECK(sat); /* latched since the previous Status */
                    sat_seen = 1;
                }
                if (t == 201) {
                    PS_CHECK(!sat);
                    clean_after = 1;
                }
            }
        }
    }
    PS_CHECK(torque_checked && sat_seen && clean_after);
    /* one per frame with a limited or replaced value and one per step the
     * accumulators limited or skipped: t = 10 the torque (accumulators and
     * the CrankTorque frame, whose NaN left torque is in the same frame),
     * t = 20 the angle (accumulators and the CrankMotion frame) */
    PS_CHECK_EQ_INT(tx.saturations, 4);
    PS_CHECK(isfinite(tx.energy_J));
    PS_INFO("saturated or non-finite frames counted: %llu", (unsigned long long)tx.saturations);
}

/* A torque and power spike far beyond the DBC ranges for one step between
 * two CrankTorque / CrankMotion frames (so no instantaneous frame sees it):
 * the accumulators integrate it limited to those ranges and flag it, so a
 * receiver's per-event differences never alias modulo the roll-over. */
static void accumulator_increments_never_alias(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n, k, m;
    long t;
    ps_can_db_phys p;
    double prev_power = -1.0, prev_torque = -1.0, prev_revs = -1.0;
    double worst_power = 0.0, worst_torque = 0.0;
    int sat_seen = 0, events = 0;
    ps_can_tx_config_default(&cfg);
    (void)ps_can_tx_init(&tx, &cfg);
    status_of(0, &st);
    for (t = 0; t < 2000; t++) {
        rider((uint64_t)t, &o);
        if (t == 1005) { /* CrankTorque / CrankMotion go out at t = 1000, 1010 */
            o.crank_power_W = 2e6;          /* 40 kJ per 20 ms event: 100000 W */
            o.crank_torque_total_Nm = 2e6;  /* 3000 N*m in the revolution      */
        }
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        for (k = 0; k < n; k++) {
            decode(&fr[k], &m, &p);
            if (m == PS_CAN_MSG_POWER_ACCUM) {
                if (prev_power >= 0.0) {
                    double d = mod_diff(p.power_accum.accum_power, prev_power, 65536.0);
                    worst_power = d > worst_power ? d : worst_power;
                }
                prev_power = p.power_accum.accum_power;
            }
            if (m == PS_CAN_MSG_CRANK_EVENT) {
                if (prev_revs >= 0.0 && p.crank_event.crank_revolutions != prev_revs) {
                    double d = mod_diff(p.crank_event.accum_torque, prev_torque, 2048.0) /
                               mod_diff(p.crank_event.crank_revolutions, prev_revs, 65536.0);
                    worst_torque = d > worst_torque ? d : worst_torque;
                    events++;
                }
                prev_revs = p.crank_event.crank_revolutions;
                prev_torque = p.crank_event.accum_torque;
            }
            if (m == PS_CAN_MSG_STATUS && t == 1101) {
                sat_seen = ((unsigned)p.status.fault_flags &
                            PS_CAN_STATUS_FAULT_FLAGS_SATURATED_CHOICE) != 0;
            }
        }
    }
    /* normal events: mean torque 40 N*m per revolution, mean power below
     * 65 N*m * 9.82 rad/s = 640 W per event; the spike step adds at most
     * 8192 W / 20 steps and 655.36 N*m * 0.0099 rad / 2 pi (unlimited it
     * added 100000 W, read modulo 65536, and 3000 N*m, modulo 2048) */
    PS_CHECK_LE(worst_power, 640.0 + 8192.0 / 20.0);
    PS_CHECK_LE(worst_torque, 42.0);
    PS_CHECK(events >= 2);
    PS_CHECK(sat_seen); /* the limited spike is flagged in the next Status */
    PS_CHECK(isfinite(tx.energy_J));
    PS_INFO("largest dAccumPower per event %.0f W, largest mean torque per revolution "
            "%.2f N*m over %d revolutions", worst_power, worst_torque, events);
}

/* A rider whose torque goes negative over part of each stroke (mean 5 N*m:
 * many 20-ms power events have negative work, no revolution has), then
 * one who brakes the crank (mean -10 N*m: every revolution negative). A
 * power meter's accumulators never decrease: each event or revolution of
 * negative work adds 0, so the unsigned difference a receiver takes
 * modulo the roll-over is the increment (a decrease would read as a rise
 * of nearly 65536 W or 2048 N*m). */
static void accumulators_never_decrease(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n, k, m;
    long t;
    ps_can_db_phys p;
    const double tq0_saved = TQ0;
    double prev_power = -1.0, prev_energy = -1.0, prev_torque = -1.0, prev_revs = -1.0;
    double prev_angle = TH0, want_J = 0.0, worst_J = 0.0, worst_rev = 0.0;
    int switched = 0, negative_pedalling = 0, negative_events = 0, events = 0, revolutions = 0, braking_revolutions = 0;
    ps_can_tx_config_default(&cfg);
    (void)ps_can_tx_init(&tx, &cfg);
    status_of(0, &st);
    TQ0 = 5.0;
    for (t = 0; t < 20000; t++) {
        if (t == 10000) {
            TQ0 = -10.0;
        }
        rider((uint64_t)t, &o);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        for (k = 0; k < n; k++) {
            decode(&fr[k], &m, &p);
            if (m == PS_CAN_MSG_POWER_ACCUM) {
                /* the event's work, closed form (TQ0 constant over the event) */
                double w = work_to(o.crank_angle_rad) - work_to(prev_angle);
                if (prev_power >= 0.0) {
                    double dp = mod_diff(p.power_accum.accum_power, prev_power, 65536.0);
                    double de = mod_diff(p.power_accum.accum_energy, prev_energy, 16777216.0);
                    PS_CHECK_LE(dp, 8192.0); /* never a decrease read as a rise */
                    PS_CHECK_LE(de, 8192.0 * 0.02);
                    events++;
                }
                if (t >= 10000 && !switched) {
                    switched = 1; /* the switch lies inside this event: resynchronise */
                    want_J = tx.counted_energy_J;
                } else {
                    negative_events += w < 0.0;
                    negative_pedalling += w < 0.0 && t < 10000;
                    want_J += w > 0.0 ? w : 0.0;
                }
                if (fabs(tx.counted_energy_J - want_J) > worst_J) {
                    worst_J = fabs(tx.counted_energy_J - want_J);
                }
                prev_angle = o.crank_angle_rad;
                prev_power = p.power_accum.accum_power;
                prev_energy = p.power_accum.accum_energy;
            }
            if (m == PS_CAN_MSG_CRANK_EVENT && p.crank_event.crank_revolutions != prev_revs) {
                if (prev_revs > 0.0) { /* the partial first revolution left out */
                    double dn = mod_diff(p.crank_event.crank_revolutions, prev_revs, 65536.0);
                    double dq = mod_diff(p.crank_event.accum_torque, prev_torque, 2048.0) / dn;
                    /* mean torque per revolution: TQ0, or 0 when negative */
                    double want = t < 10000 ? 5.0 : 0.0;
                    if (t < 9800 || t > 10800) {
                        PS_CHECK_LE(fabs(dq - want), 1.0 / 32.0 + 1e-9);
                        worst_rev = fabs(dq - want) > worst_rev ? fabs(dq - want) : worst_rev;
                        revolutions++;
                        braking_revolutions += t > 10000;
                    }
                }
                prev_revs = p.crank_event.crank_revolutions;
                prev_torque = p.crank_event.accum_torque;
            }
        }
    }
    TQ0 = tq0_saved;
    /* the case is not vacuous: many events and every braking revolution
     * had negative work */
    PS_CHECK(negative_pedalling >= 20 && negative_events >= 400);
    PS_CHECK(braking_revolutions >= 10);
    PS_CHECK(events >= 900);
    /* per-event sum of the positive work against the closed form: the
     * trapezoid rule's error only */
    PS_CHECK_LE(worst_J, 0.05);
    PS_CHECK(tx.energy_J < 0.0); /* the signed work: the braking dominates */
    PS_INFO("%d of %d power events (%d while pedalling) and %d of %d revolutions with negative work added 0; "
            "counted energy within %.2e J of the closed form, mean torque per revolution "
            "within %.4f N*m", negative_events, events, negative_pedalling, braking_revolutions, revolutions,
            worst_J, worst_rev);
}

/* A re-initialised simulator whose step numbers happen to continue the old
 * ones (a RESET and START within the first steps): after ps_can_tx_rebase
 * the first new outputs integrate nothing (without it the trapezoid ran
 * from the old outputs across the restart, over a negative time step), and
 * the steps after integrate as usual. */
static void rebase_after_reinit(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o, o2;
    ps_can_status st;
    size_t n;
    long t;
    double e, tq, revs;
    ps_can_tx_config_default(&cfg);
    (void)ps_can_tx_init(&tx, &cfg);
    status_of(0, &st);
    for (t = 0; t <= 1000; t++) {
        rider((uint64_t)t, &o);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    }
    e = tx.energy_J;
    tq = tx.rev_torque_Nm;
    revs = tx.crank_revs;
    PS_CHECK(e > 100.0);
    ps_can_tx_rebase(NULL); /* ignored */
    ps_can_tx_rebase(&tx);
    rider(1, &o); /* the restarted simulator's first step, numbered 1001 */
    o.step = 1001;
    (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    PS_CHECK(tx.energy_J == e && tx.rev_torque_Nm == tq && tx.crank_revs == revs);
    rider(2, &o2);
    o2.step = 1002;
    (void)ps_can_tx_step(&tx, &o2, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    PS_CHECK_NEAR(tx.energy_J - e, 0.5 * (o.crank_power_W + o2.crank_power_W) * DT, 1e-9);
    /* the same numbered as the last old step (a "stopped" step to the rule) */
    ps_can_tx_rebase(&tx);
    e = tx.energy_J;
    rider(0, &o);
    o.step = 1002;
    (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    rider(1, &o2);
    o2.step = 1003;
    (void)ps_can_tx_step(&tx, &o2, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    PS_CHECK_NEAR(tx.energy_J - e, 0.5 * (o.crank_power_W + o2.crank_power_W) * DT, 1e-9);
}

/* The CrankMotion frame a fresh transmitter sends for a rider at crank
 * angle a (the frames in fr[]; returns how many, 1 expected). */
/* Outputs of a still rider at crank angle a (rad), step s, t = s ms. */
static void still_at(ps_outputs *o, uint64_t s, double a)
{
    memset(o, 0, sizeof *o);
    o->step = s;
    o->t_s = (double)s * DT;
    o->crank_angle_rad = a;
}

/* Crank-event edges: an angle that reaches a top dead centre exactly is an
 * event in that step (latched in the CrankEvent frame of the step); a crank
 * that went back across its last top dead centre and stopped there counts
 * no second event when it passes it forward again; the
 * first event after a start exactly on a top dead centre (k 2 pi as a
 * double, whose quotient by 2 pi may round below k) is the next one, strictly
 * above the start, never the start itself. */
static void crank_event_edges(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    ps_can_db_phys p;
    size_t n, m;
    int k, bad_start = 0;
    status_of(0, &st);
    ps_can_tx_config_default(&cfg);
    cfg.msg_mask = 1u << PS_CAN_MSG_CRANK_EVENT; /* due at tick 2 */
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    still_at(&o, 0, 0.0);
    (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    still_at(&o, 1, 3.0);
    (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    still_at(&o, 2, PS_CAN_TWO_PI_TEST); /* exactly the first top dead centre */
    (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    PS_CHECK_EQ_INT(n, 1);
    decode(&fr[0], &m, &p);
    PS_CHECK_EQ_INT(m, PS_CAN_MSG_CRANK_EVENT);
    PS_CHECK_EQ_INT(p.crank_event.crank_revolutions, 1);
    PS_CHECK_NEAR(p.crank_event.last_crank_event_time, floor(0.002 * 1024.0) / 1024.0, 0.0);
    /* past the first top dead centre, back below it, stopped there (the
     * same step number: nothing added), forward again: the same top dead
     * centre is not a second event */
    (void)ps_can_tx_init(&tx, &cfg);
    still_at(&o, 0, 0.0);
    (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    still_at(&o, 1, PS_CAN_TWO_PI_TEST + 0.1);
    (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    PS_CHECK_EQ_INT(tx.crank_revs, 1);
    still_at(&o, 2, PS_CAN_TWO_PI_TEST - 0.1);
    for (k = 0; k < 3; k++) {
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    }
    still_at(&o, 3, PS_CAN_TWO_PI_TEST + 0.2);
    (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    PS_CHECK_EQ_INT(tx.crank_revs, 1);
    for (k = 1; k <= 200; k++) {
        const double on = (double)k * PS_CAN_TWO_PI_TEST;
        (void)ps_can_tx_init(&tx, &cfg);
        still_at(&o, 0, on);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        still_at(&o, 1, on + 0.01);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        bad_start += tx.crank_revs != 0 || !(tx.next_event_angle_rad > on);
    }
    PS_CHECK_EQ_INT(bad_start, 0);
}

/* The trapezoidal rule of "Accumulators": a torque linear in the crank
 * angle, c theta, over a first revolution from theta = 0 at 90 rpm has the
 * mean c pi, which the rule integrates exactly (the rectangle rule would be
 * half a step's torque change off, 0.075 N*m here). */
static void accumulators_use_the_trapezoidal_rule(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n;
    const double c = 100.0 / PS_CAN_TWO_PI_TEST, dth = 90.0 / 60.0 * PS_CAN_TWO_PI_TEST * DT;
    uint64_t s;
    status_of(0, &st);
    ps_can_tx_config_default(&cfg);
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    for (s = 0; tx.crank_revs == 0 && s < 2000; s++) {
        still_at(&o, s, (double)s * dth);
        o.crank_torque_total_Nm = c * o.crank_angle_rad;
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    }
    PS_CHECK_EQ_INT(tx.crank_revs, 1);
    PS_CHECK_NEAR(tx.event_torque_Nm, 50.0, 1e-3);
    PS_INFO("torque 0..100 N*m linear in the angle over the first revolution: AccumTorque "
            "%.6f N*m (exact 50)", tx.event_torque_Nm);
}

/* What is and is not a saturation or a skipped step: a power of exactly
 * -8192 W is CrankPower's minimum, inside its range (nothing counted); a
 * non-finite distance on the step the accumulators would re-base from
 * skips that step only (the next one is the base, as for a start there); an
 * increment of the distance that overflows is skipped, the distance stays
 * finite. */
static void accumulator_skips_and_limits(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx, ref;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n;
    uint64_t s;
    status_of(0, &st);
    ps_can_tx_config_default(&cfg);
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    for (s = 0; s < 300; s++) {
        rider(s, &o);
        o.crank_power_W = -8192.0;
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    }
    PS_CHECK_EQ_INT(tx.saturations, 0);
    /* NaN distance on the first step: the same sums as a start at step 1 */
    (void)ps_can_tx_init(&tx, &cfg);
    (void)ps_can_tx_init(&ref, &cfg);
    for (s = 0; s < 1500; s++) {
        rider(s, &o);
        if (s == 0) {
            o.distance_m = NAN;
        } else {
            (void)ps_can_tx_step(&ref, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        }
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    }
    PS_CHECK_EQ_INT(tx.saturations, 1);
    PS_CHECK(tx.crank_revs > 0);
    PS_CHECK_EQ_INT(tx.crank_revs, ref.crank_revs);
    PS_CHECK_NEAR(tx.energy_J, ref.energy_J, 0.0);
    PS_CHECK_NEAR(tx.event_torque_Nm, ref.event_torque_Nm, 0.0);
    PS_CHECK_NEAR(tx.distance_m, ref.distance_m, 0.0);
    /* a distance increment beyond DBL_MAX */
    (void)ps_can_tx_init(&tx, &cfg);
    for (s = 0; s < 10; s++) {
        rider(s, &o);
        o.distance_m = s == 1 ? -1.5e308 : s >= 2 ? 1.5e308 + (double)s : 0.0;
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    }
    PS_CHECK(isfinite(tx.distance_m));
    PS_CHECK_EQ_INT(tx.saturations, 1);
}

static size_t crank_motion_at(double a, const ps_can_status *st,
                              ps_can_frame fr[PS_CAN_TX_MAX_FRAMES])
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_outputs o;
    size_t n = 0;
    ps_can_tx_config_default(&cfg);
    cfg.msg_mask = 1u << PS_CAN_MSG_CRANK_MOTION;
    (void)ps_can_tx_init(&tx, &cfg);
    rider(0, &o);
    o.crank_angle_rad = a;
    (void)ps_can_tx_step(&tx, &o, st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    return n;
}

static void crank_angle_wraps_never_reads_360(void)
{
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_can_status st;
    const double cases[] = {0.0, -0.001, TWO_PI - 1e-9, 100.0 * TWO_PI + 1e-12, -3.0 * TWO_PI,
                            1e6};
    const double want[] = {0.0, 359.94, 0.0, 0.0, 0.0, fmod(1e6 * 57.29577951308232, 360.0)};
    size_t c, n, k, m;
    ps_can_db_phys p;
    status_of(0, &st);
    for (c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        n = crank_motion_at(cases[c], &st, fr);
        PS_CHECK_EQ_INT(n, 1);
        for (k = 0; k < n; k++) {
            decode(&fr[k], &m, &p);
            PS_CHECK(p.crank_motion.crank_angle < 360.0);
            PS_CHECK_NEAR(p.crank_motion.crank_angle, want[c], 0.005 + 1e-9);
        }
    }
}

/* A refused init on a running transmitter changes nothing: the whole
 * configuration is checked before anything is written. */
static void failed_init_leaves_transmitter_unchanged(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx, before;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n;
    uint64_t t;
    ps_can_tx_config_default(&cfg);
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_OK);
    for (t = 0; t < 777; t++) {
        rider(t, &o);
        status_of(t, &st);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    }
    memcpy(&before, &tx, sizeof tx);
    cfg.phase_ms[PS_CAN_MSG_JOINTS] = 70000; /* the last message: all others pass */
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_ERR_RANGE);
    PS_CHECK(memcmp(&before, &tx, sizeof tx) == 0);
    ps_can_tx_config_default(&cfg);
    cfg.phase_ms[PS_CAN_MSG_COUNTERS] = -2;
    cfg.step_period_us = 500;
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_ERR_RANGE);
    PS_CHECK(memcmp(&before, &tx, sizeof tx) == 0);
    ps_can_tx_config_default(&cfg);
    cfg.step_period_us = 5000; /* divides 10, 20, 50, 100 ms, not Joints' 16 ms (last) */
    PS_CHECK_EQ_INT(ps_can_tx_init(&tx, &cfg), PS_ERR_RANGE);
    PS_CHECK(memcmp(&before, &tx, sizeof tx) == 0);
    PS_INFO("tick %llu, frames %llu kept through 3 refused inits",
            (unsigned long long)tx.tick, (unsigned long long)tx.frames_sent);
}

/* CPU time of this thread: unlike the wall clock it does not run on while
 * the thread waits for a CPU on a loaded machine, so the bounds below
 * separate O(1) from a loop over the revolutions (1.6e11 iterations: many
 * CPU seconds) without depending on the machine's load. */
static double cpu_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Crank events are counted by division: a jump of 1.6e11 revolutions in one
 * step costs what one revolution costs (CPU time); an angle beyond
 * PS_CAN_MAX_CRANK_RAD (where adding 2 pi no longer changes a double above
 * ~1.4e17) is skipped and the stream keeps going. */
static void crank_events_cost_constant_time(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n;
    uint32_t revs;
    uint64_t sat;
    double t0, el, want;
    int rc, k;
    ps_can_tx_config_default(&cfg);
    (void)ps_can_tx_init(&tx, &cfg);
    status_of(0, &st);
    rider(0, &o);
    o.crank_angle_rad = 0.5;
    t0 = cpu_s();
    rc = ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    rider(1, &o);
    o.crank_angle_rad = 1e12;
    rc |= ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    el = cpu_s() - t0;
    PS_CHECK_EQ_INT(rc, PS_OK);
    PS_CHECK_LE(el, 0.05);
    want = floor(1e12 / TWO_PI); /* multiples of 2 pi in (0.5, 1e12] */
    PS_CHECK_EQ_INT(tx.crank_revs, (uint32_t)fmod(want, 4294967296.0));
    PS_CHECK(tx.next_event_angle_rad > 1e12 && tx.next_event_angle_rad <= 1e12 + TWO_PI);
    PS_CHECK_LE(tx.last_event_t_s, 0.001);
    PS_CHECK_LE(0.0, tx.last_event_t_s);
    PS_INFO("0.5 -> 1e12 rad in one step: %u events (mod 2^32), %.3g CPU s", tx.crank_revs, el);
    /* the ergometer's 1.13e18 rad (one step of 6.6e11 N*m) and beyond */
    revs = tx.crank_revs;
    sat = tx.saturations;
    t0 = cpu_s();
    for (k = 2; k < 6; k++) {
        static const double big[] = {1.13e18, 1.7e308, -9e99, 4e18};
        rider((uint64_t)k, &o);
        o.crank_angle_rad = big[k - 2];
        rc = ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        PS_CHECK_EQ_INT(rc, PS_OK);
    }
    el = cpu_s() - t0;
    PS_CHECK_LE(el, 0.05);
    PS_CHECK_EQ_INT(tx.crank_revs, revs);
    PS_CHECK_EQ_INT(tx.saturations - sat, 4);
    PS_CHECK(isfinite(tx.energy_J) && isfinite(tx.rev_torque_Nm));
    /* back in range: one re-basing step, then events as usual */
    for (k = 6; k < 2006; k++) {
        rider((uint64_t)k, &o);
        rc = ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        PS_CHECK_EQ_INT(rc, PS_OK);
    }
    want = floor(theta_at(2005 * DT) / TWO_PI) - floor(theta_at(6 * DT) / TWO_PI);
    PS_CHECK_EQ_INT(tx.crank_revs - revs, (long long)want);
    /* a huge torque at an angle in range: the overflowing increment is
     * skipped, the accumulators stay finite */
    rider(2006, &o);
    o.crank_torque_total_Nm = 1.7e308;
    (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    rider(2007, &o);
    o.crank_torque_total_Nm = 1.7e308;
    o.crank_power_W = 1.7e308;
    (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
    PS_CHECK(isfinite(tx.energy_J) && isfinite(tx.rev_torque_Nm) &&
             isfinite(tx.event_torque_Nm));
    PS_INFO("huge angles skipped in %.3g CPU s; %llu saturations", el,
            (unsigned long long)tx.saturations);
}

/* CrankMotion.CrankAngle for angles far beyond any run: reduced exactly,
 * in [0, 360), never a saturation of the angle (and no undefined
 * float-to-integer conversion, which the sanitised build traps). */
static void huge_crank_angles_wrap_exactly(void)
{
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_can_status st;
    const double cases[] = {4e18, -4e18, 9e99, 6.2097244310190562e25, 1e300, 1.7e308, -1.7e308,
                            DBL_MAX, 2.5e15};
    size_t c, n, m;
    ps_can_db_phys p;
    double worst = 0.0;
    status_of(0, &st);
    for (c = 0; c < sizeof cases / sizeof cases[0]; c++) {
        double deg = cases[c] * 57.29577951308232, want, d;
        if (!isfinite(deg)) {
            deg = fmod(cases[c], TWO_PI) * 57.29577951308232;
        }
        want = fmod(deg, 360.0);
        if (want < 0.0) {
            want += 360.0;
        }
        n = crank_motion_at(cases[c], &st, fr);
        PS_CHECK_EQ_INT(n, 1);
        if (n != 1) {
            continue;
        }
        decode(&fr[0], &m, &p);
        PS_CHECK(p.crank_motion.crank_angle >= 0.0 && p.crank_motion.crank_angle < 360.0);
        d = mod_diff(p.crank_motion.crank_angle, want, 360.0);
        d = d > 180.0 ? 360.0 - d : d;
        PS_CHECK_LE(d, 0.005 + 1e-9);
        worst = d > worst ? d : worst;
    }
    PS_INFO("worst |sent - exact residue| %.3g deg over %zu huge angles", worst,
            sizeof cases / sizeof cases[0]);
}

static void joints_round_robin(void)
{
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    size_t n, k, m;
    long t;
    int expect = 0, frames = 0;
    ps_can_db_phys p;
    ps_can_tx_config_default(&cfg);
    cfg.msg_mask = 1u << PS_CAN_MSG_JOINTS;
    (void)ps_can_tx_init(&tx, &cfg);
    status_of(0, &st);
    for (t = 0; t < 960; t++) {
        rider((uint64_t)t, &o);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        for (k = 0; k < n; k++) {
            double ang, act;
            decode(&fr[k], &m, &p);
            PS_CHECK_EQ_INT(p.joints.joint_index, expect);
            switch (expect) {
            case 0: ang = p.joints.hip_right_angle; act = p.joints.hip_right_active_torque; break;
            case 1: ang = p.joints.knee_right_angle; act = p.joints.knee_right_active_torque; break;
            case 2: ang = p.joints.ankle_right_angle; act = p.joints.ankle_right_active_torque; break;
            case 3: ang = p.joints.hip_left_angle; act = p.joints.hip_left_active_torque; break;
            case 4: ang = p.joints.knee_left_angle; act = p.joints.knee_left_active_torque; break;
            default: ang = p.joints.ankle_left_angle; act = p.joints.ankle_left_active_torque; break;
            }
            PS_CHECK_NEAR(ang, o.joint_angle_rad[expect], 0.00005 + 1e-12);
            PS_CHECK_NEAR(act, o.active_torque_Nm[expect], 0.01 + 1e-9);
            expect = (expect + 1) % 6;
            frames++;
        }
    }
    PS_CHECK_EQ_INT(frames, 60); /* 960 ms / 16 ms */
}

/* ---- receiver ------------------------------------------------------------------------ */

static ps_can_frame make(size_t msg, const ps_can_db_phys *p, uint8_t alive)
{
    ps_can_frame f;
    int rc = ps_can_encode_frame(msg, PS_CAN_DEFAULT_BASE_ID, p, alive, &f);
    PS_CHECK(rc >= 0);
    return f;
}

static void rx_accepts_and_decodes(void)
{
    ps_can_rx_config cfg;
    ps_can_rx rx;
    ps_can_db_phys p, q;
    ps_can_frame f;
    size_t m;
    ps_can_rx_reason why;
    ps_can_rx_config_default(&cfg);
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &cfg), PS_OK);
    memset(&p, 0, sizeof p);
    p.control.command = PS_CAN_CONTROL_COMMAND_START_CHOICE;
    p.control.model = PS_MODEL_TRAINER;
    p.control.table = PS_CAN_CONTROL_TABLE_CRUISE_CHOICE;
    p.control.effort_level = 75.5;
    p.control.target_cadence = 90;
    f = make(PS_CAN_MSG_CONTROL, &p, 7);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 0, &m, &q, &why), PS_OK);
    PS_CHECK_EQ_INT(m, PS_CAN_MSG_CONTROL);
    PS_CHECK_EQ_INT(q.control.command, PS_CAN_CONTROL_COMMAND_START_CHOICE);
    PS_CHECK_EQ_INT(q.control.model, PS_MODEL_TRAINER);
    PS_CHECK_NEAR(q.control.effort_level, 75.5, 0.0);
    PS_CHECK_EQ_INT(rx.msg[PS_CAN_MSG_CONTROL].resyncs, 1);
    memset(&p, 0, sizeof p);
    p.brake_command.brake_mode = PS_CAN_BRAKE_COMMAND_BRAKE_MODE_SIM_CHOICE;
    p.brake_command.sim_grade = -3.25;
    p.brake_command.sim_crr = 0.004;
    p.brake_command.sim_cd_a_rho = 0.51;
    p.brake_command.sim_wind_speed = -2.5;
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 0);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 1, &m, &q, &why), PS_OK);
    PS_CHECK_NEAR(q.brake_command.sim_grade, -3.25, 1e-9);
    PS_CHECK_NEAR(q.brake_command.sim_crr, 0.004, 1e-12);
    PS_CHECK_NEAR(q.brake_command.sim_cd_a_rho, 0.51, 1e-12);
    PS_CHECK_NEAR(q.brake_command.sim_wind_speed, -2.5, 1e-12);
    PS_CHECK_EQ_INT(q.brake_command.brake_torque, 0);
    memset(&p, 0, sizeof p);
    p.app_erg.target_power = 287.25;
    f = make(PS_CAN_MSG_APP_ERG, &p, 3);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 2, &m, &q, &why), PS_OK);
    PS_CHECK_NEAR(q.app_erg.target_power, 287.25, 0.0);
    PS_CHECK_EQ_INT(ps_can_rx_accept(NULL, &f, 2, &m, &q, &why), PS_ERR_ARG);
    PS_CHECK_EQ_INT(rx.rejected_total, 0);
}

static void rx_rejects_by_reason(void)
{
    ps_can_rx_config cfg;
    ps_can_rx rx;
    ps_can_db_phys p, q;
    ps_can_frame f, g;
    size_t m;
    ps_can_rx_reason why;
    uint8_t len;
    int i, b;
    uint64_t tick = 0;
    ps_can_rx_config_default(&cfg);
    (void)ps_can_rx_init(&rx, &cfg);
    memset(&p, 0, sizeof p);
    p.brake_command.brake_mode = PS_CAN_BRAKE_COMMAND_BRAKE_MODE_TORQUE_CHOICE;
    p.brake_command.brake_torque = 20.0;
    /* wrong DLC: every length but 8 */
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 0);
    for (len = 0; len < 8; len++) {
        g = f;
        g.len = len;
        PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &g, tick, &m, &q, &why), PS_ERR_LENGTH);
        PS_CHECK_EQ_INT(why, PS_CAN_RX_BAD_DLC);
        PS_CHECK_EQ_INT(m, PS_CAN_MSG_BRAKE_COMMAND);
    }
    PS_CHECK_EQ_INT(rx.msg[PS_CAN_MSG_BRAKE_COMMAND].rejected[PS_CAN_RX_BAD_DLC], 8);
    /* bad CRC: every single-bit flip */
    for (i = 0; i < 8; i++) {
        for (b = 0; b < 8; b++) {
            g = f;
            g.data[i] = (uint8_t)(g.data[i] ^ (1u << b));
            PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &g, tick, &m, &q, &why), PS_ERR_CRC);
        }
    }
    PS_CHECK_EQ_INT(ps_can_rx_rejected(&rx, PS_CAN_RX_BAD_CRC), 64);
    /* the counter sequence, frame by frame (OK = accepted, REP = REPEATED,
     * SKIP = SKIPPED):
     *   0 OK, 0 REP, 1 OK, 3 SKIP (becomes the reference), 4 OK;
     *   late and replayed copies (behind the reference: 4 and 2 after 6,
     *   deltas 14 and 12) are REP and do not become the reference, so the
     *   genuine 7 is accepted and a replayed copy is never executed again;
     *   out of order: 9 SKIP (one lost: the reference), 8 late REP, 10 OK;
     *   8 behind (2 after 10, delta 8) is the oldest a copy can be, 7 ahead
     *   (1 after 10) the largest skip; then 2, 3, 4 in sequence */
    {
        enum { OK = 0, REP = 1, SKIP = 2 };
        static const int seq[][2] = {{0, OK},  {0, REP}, {1, OK},  {3, SKIP}, {4, OK},  {5, OK},
                                     {6, OK},  {4, REP}, {2, REP}, {7, OK},   {9, SKIP}, {8, REP},
                                     {10, OK}, {2, REP}, {1, SKIP}, {2, OK},  {3, OK},  {4, OK}};
        size_t k;
        for (k = 0; k < sizeof seq / sizeof seq[0]; k++) {
            const int rc_want = seq[k][1] == OK ? PS_OK : PS_ERR_STALE;
            f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, (uint8_t)seq[k][0]);
            PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, tick++, &m, &q, &why), rc_want);
            if (seq[k][1] != OK) {
                PS_CHECK_EQ_INT(why, seq[k][1] == REP ? PS_CAN_RX_REPEATED : PS_CAN_RX_SKIPPED);
            }
        }
    }
    /* counter roll-over 15 -> 0 is in sequence */
    for (i = 5; i <= 17; i++) {
        f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, (uint8_t)(i % 16));
        PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, tick++, &m, &q, &why), PS_OK);
    }
    /* unknown: outside the set, a message the simulator sends itself, extended, RTR */
    g = f;
    g.id = 0x0FF;
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &g, tick, &m, &q, &why), PS_ERR_UNKNOWN);
    PS_CHECK_EQ_INT(m, PS_CAN_N_MSG);
    g.id = 0x134;
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &g, tick, &m, &q, &why), PS_ERR_UNKNOWN);
    g.id = PS_CAN_CRANK_TORQUE_FRAME_ID;
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &g, tick, &m, &q, &why), PS_ERR_UNKNOWN);
    g.id = PS_CAN_BRAKE_COMMAND_FRAME_ID | PS_CAN_EFF_FLAG;
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &g, tick, &m, &q, &why), PS_ERR_UNKNOWN);
    g.id = PS_CAN_BRAKE_COMMAND_FRAME_ID | PS_CAN_RTR_FLAG;
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &g, tick, &m, &q, &why), PS_ERR_UNKNOWN);
    PS_CHECK_EQ_INT(ps_can_rx_rejected(&rx, PS_CAN_RX_UNKNOWN_ID), 5);
    /* out of range with a valid Crc: Command 7, BrakeMode 9 */
    memset(&p, 0, sizeof p);
    f = make(PS_CAN_MSG_CONTROL, &p, 0);
    f.data[0] = 0x07;
    ps_can_frame_seal(&f);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, tick, &m, &q, &why), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(why, PS_CAN_RX_OUT_OF_RANGE);
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 2);
    f.data[0] = 0x09;
    ps_can_frame_seal(&f);
    {
        /* "nothing else changed": a rejected frame leaves *phys as it was
         * (it used to hold the rejected frame's decoded values) */
        ps_can_db_phys keep;
        memset(&q, 0x55, sizeof q);
        keep = q;
        PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, tick, &m, &q, &why), PS_ERR_RANGE);
        PS_CHECK(memcmp(&q, &keep, sizeof q) == 0);
    }
    /* its counter still counts: the next in-sequence frame is accepted */
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 3);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, tick, &m, &q, &why), PS_OK);
    PS_CHECK_EQ_INT(ps_can_rx_rejected(&rx, PS_CAN_RX_OUT_OF_RANGE), 2);
    /* a skip whose contents are out of range too (a corrupt frame that
     * passed the Crc by chance) is SKIPPED and leaves the reference: 4 after
     * 3 is still in sequence */
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 6);
    f.data[0] = 0x09;
    ps_can_frame_seal(&f);
    {
        ps_can_db_phys keep;
        memset(&q, 0x55, sizeof q);
        keep = q;
        PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, tick, &m, &q, &why), PS_ERR_STALE);
        PS_CHECK(memcmp(&q, &keep, sizeof q) == 0);
    }
    PS_CHECK_EQ_INT(why, PS_CAN_RX_SKIPPED);
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 4);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, tick, &m, &q, &why), PS_OK);
    PS_CHECK_EQ_INT(ps_can_rx_rejected(&rx, PS_CAN_RX_REPEATED), 1 + 4);
    PS_CHECK_EQ_INT(ps_can_rx_rejected(&rx, PS_CAN_RX_SKIPPED), 1 + 2 + 1);
    PS_CHECK_EQ_INT(rx.rejected_total, 8 + 64 + (1 + 4) + (1 + 2 + 1) + 5 + 2);
    for (i = 0; i < PS_CAN_RX_N_REASON; i++) {
        PS_INFO("%-16s %u", ps_can_rx_reason_name((ps_can_rx_reason)i),
                (unsigned)ps_can_rx_rejected(&rx, (ps_can_rx_reason)i));
    }
    PS_CHECK(strcmp(ps_can_rx_reason_name(PS_CAN_RX_N_REASON), "?") == 0);
}

static void rx_counter_gap_option(void)
{
    ps_can_rx_config cfg;
    ps_can_rx rx;
    ps_can_db_phys p, q;
    ps_can_frame f;
    size_t m;
    ps_can_rx_config_default(&cfg);
    cfg.max_counter_gap = 2;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &cfg), PS_OK);
    memset(&p, 0, sizeof p);
    f = make(PS_CAN_MSG_APP_ERG, &p, 0);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 0, &m, &q, NULL), PS_OK);
    f = make(PS_CAN_MSG_APP_ERG, &p, 3); /* two lost: tolerated, counted */
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 1, &m, &q, NULL), PS_OK);
    PS_CHECK_EQ_INT((long long)rx.msg[PS_CAN_MSG_APP_ERG].lost, 2);
    f = make(PS_CAN_MSG_APP_ERG, &p, 4); /* the next: none lost */
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 2, &m, &q, NULL), PS_OK);
    PS_CHECK_EQ_INT((long long)rx.msg[PS_CAN_MSG_APP_ERG].lost, 2);
    f = make(PS_CAN_MSG_APP_ERG, &p, 8); /* three lost: refused, not counted as lost */
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 3, &m, &q, NULL), PS_ERR_STALE);
    PS_CHECK_EQ_INT((long long)rx.msg[PS_CAN_MSG_APP_ERG].lost, 2);
    cfg.max_counter_gap = 15;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &cfg), PS_ERR_RANGE);
    /* the bands of every gap (can_stream.h, step 4), from a reference of 0:
     * 1 .. 1 + gap pass, 0 and 8..15 beyond that are REPEATED, the rest
     * SKIPPED (none from a gap of 6) */
    {
        unsigned g, d, n_skipped[15] = {0}, n_repeated[15] = {0};
        int wrong = 0;
        for (g = 0; g <= 14u; g++) {
            for (d = 0; d < 16u; d++) {
                ps_can_rx_reason why = PS_CAN_RX_N_REASON;
                int rc;
                const int pass = d >= 1u && d <= 1u + g;
                const int late = d == 0u || (d >= 8u && d > 1u + g);
                cfg.max_counter_gap = (uint8_t)g;
                PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &cfg), PS_OK);
                f = make(PS_CAN_MSG_APP_ERG, &p, 0);
                PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 0, &m, &q, NULL), PS_OK);
                f = make(PS_CAN_MSG_APP_ERG, &p, (uint8_t)d);
                rc = ps_can_rx_accept(&rx, &f, 1, &m, &q, &why);
                if (pass ? rc != PS_OK
                         : rc != PS_ERR_STALE ||
                               why != (late ? PS_CAN_RX_REPEATED : PS_CAN_RX_SKIPPED)) {
                    wrong++;
                }
                n_skipped[g] += (unsigned)(!pass && !late);
                n_repeated[g] += (unsigned)late;
            }
        }
        PS_CHECK_EQ_INT(wrong, 0);
        PS_CHECK(n_skipped[0] == 6u && n_repeated[0] == 9u);  /* 2..7; 0, 8..15 */
        PS_CHECK(n_skipped[5] == 1u && n_skipped[6] == 0u && n_repeated[6] == 9u);
        PS_CHECK(n_repeated[7] == 8u && n_repeated[14] == 1u); /* 0, 9..15; 0 */
    }
}

/* ps_can_rx_forget_counters: a restarted sender (counter back at 0, no
 * tick in between) is REPEATED until its counters are forgotten, then
 * accepted at once as a resync; only the messages of the mask. */
static void rx_forget_counters(void)
{
    ps_can_rx_config cfg;
    ps_can_rx rx;
    ps_can_db_phys p, q;
    ps_can_frame f;
    size_t m;
    ps_can_rx_config_default(&cfg);
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &cfg), PS_OK);
    memset(&p, 0, sizeof p);
    f = make(PS_CAN_MSG_APP_ERG, &p, 5);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 10, &m, &q, NULL), PS_OK);
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 5);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 10, &m, &q, NULL), PS_OK);
    f = make(PS_CAN_MSG_APP_ERG, &p, 0);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 10, &m, &q, NULL), PS_ERR_STALE);
    ps_can_rx_forget_counters(&rx, 1u << PS_CAN_MSG_APP_ERG);
    ps_can_rx_forget_counters(NULL, 0xFFFFFFFFu); /* ignored */
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 10, &m, &q, NULL), PS_OK);
    PS_CHECK_EQ_INT(rx.msg[PS_CAN_MSG_APP_ERG].resyncs, 2); /* the first frame, this one */
    PS_CHECK(ps_can_rx_is_fresh(&rx, PS_CAN_MSG_APP_ERG, 10)); /* freshness kept */
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 0); /* not in the mask: still behind */
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 10, &m, &q, NULL), PS_ERR_STALE);
}

static void rx_staleness_rule(void)
{
    ps_can_rx_config cfg;
    ps_can_rx rx;
    ps_can_db_phys p, q;
    ps_can_frame f;
    size_t m;
    uint64_t t, last = 0, stale_at = 0;
    uint8_t a = 0;
    ps_can_rx_config_default(&cfg);
    (void)ps_can_rx_init(&rx, &cfg);
    memset(&p, 0, sizeof p);
    p.brake_command.brake_mode = PS_CAN_BRAKE_COMMAND_BRAKE_MODE_TORQUE_CHOICE;
    PS_CHECK(!ps_can_rx_is_fresh(&rx, PS_CAN_MSG_BRAKE_COMMAND, 0)); /* never received */
    PS_CHECK(ps_can_rx_stale_mask(&rx, 0) & (1u << PS_CAN_MSG_BRAKE_COMMAND));
    /* the controller sends every 10 ms until t = 1000, then goes silent */
    for (t = 0; t < 1200; t++) {
        if (t % 10 == 0 && t <= 1000) {
            f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, a++);
            PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, t, &m, &q, NULL), PS_OK);
            last = t;
        }
        if (t > 0 && !ps_can_rx_is_fresh(&rx, PS_CAN_MSG_BRAKE_COMMAND, t) && stale_at == 0) {
            stale_at = t;
        }
    }
    PS_CHECK_EQ_INT(last, 1000);
    PS_CHECK_EQ_INT(stale_at, 1000 + PS_CAN_BRAKE_COMMAND_TIMEOUT_MS + 1);
    PS_CHECK(ps_can_rx_stale_mask(&rx, 1100) & (1u << PS_CAN_MSG_BRAKE_COMMAND));
    /* the restarted controller begins at counter 0 again: accepted at once */
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 0);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 1200, &m, &q, NULL), PS_OK);
    PS_CHECK(ps_can_rx_is_fresh(&rx, PS_CAN_MSG_BRAKE_COMMAND, 1200));
    PS_CHECK_EQ_INT(rx.msg[PS_CAN_MSG_BRAKE_COMMAND].resyncs, 2);
    PS_INFO("BrakeCommand every 10 ms, last at t = %llu ms: stale from t = %llu ms (%llu ms "
            "after the first missing frame)", (unsigned long long)last,
            (unsigned long long)stale_at, (unsigned long long)(stale_at - last - 10));
}

/* Staleness at step periods that do not divide the timeout (floor of
 * T * 1000 / step_period_us), or exceed it (at least one step: never the
 * "no timeout" of T = 0), and for a message without a timeout (Joints at
 * the application: never stale once received, never in the stale mask). */
static void rx_staleness_at_other_rates(void)
{
    ps_can_rx_config cfg;
    ps_can_rx rx;
    ps_can_db_phys p, q;
    ps_can_frame f;
    size_t m;
    const uint32_t bc = 1u << PS_CAN_MSG_BRAKE_COMMAND, jt = 1u << PS_CAN_MSG_JOINTS;
    memset(&p, 0, sizeof p);
    p.brake_command.brake_mode = PS_CAN_BRAKE_COMMAND_BRAKE_MODE_TORQUE_CHOICE;
    /* 3-ms ticks: 50 ms is 16 whole ticks */
    ps_can_rx_config_default(&cfg);
    cfg.step_period_us = 3000;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &cfg), PS_OK);
    PS_CHECK_EQ_INT(rx.timeout[PS_CAN_MSG_BRAKE_COMMAND], 16);
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 0);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 100, &m, &q, NULL), PS_OK);
    PS_CHECK(ps_can_rx_is_fresh(&rx, PS_CAN_MSG_BRAKE_COMMAND, 116));
    PS_CHECK(!ps_can_rx_is_fresh(&rx, PS_CAN_MSG_BRAKE_COMMAND, 117));
    PS_CHECK_EQ_INT(ps_can_rx_stale_mask(&rx, 116) & bc, 0);
    PS_CHECK_EQ_INT(ps_can_rx_stale_mask(&rx, 117) & bc, bc);
    /* 1-s ticks: the 50-ms timeout is one tick, not none */
    cfg.step_period_us = 1000000;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &cfg), PS_OK);
    PS_CHECK_EQ_INT(rx.timeout[PS_CAN_MSG_BRAKE_COMMAND], 1);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 7, &m, &q, NULL), PS_OK);
    PS_CHECK(ps_can_rx_is_fresh(&rx, PS_CAN_MSG_BRAKE_COMMAND, 8));
    PS_CHECK(!ps_can_rx_is_fresh(&rx, PS_CAN_MSG_BRAKE_COMMAND, 9));
    PS_CHECK_EQ_INT(ps_can_rx_stale_mask(&rx, 9) & bc, bc);
    /* Joints has no PsTimeoutTime */
    ps_can_rx_config_default(&cfg);
    cfg.accept_mask = PS_CAN_RX_MASK_APP;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &cfg), PS_OK);
    PS_CHECK_EQ_INT(rx.timeout[PS_CAN_MSG_JOINTS], 0);
    PS_CHECK(!ps_can_rx_is_fresh(&rx, PS_CAN_MSG_JOINTS, 0)); /* never received */
    PS_CHECK_EQ_INT(ps_can_rx_stale_mask(&rx, 0) & jt, 0);    /* ... but not stale */
    memset(&p, 0, sizeof p);
    p.joints.joint_index = 2;
    p.joints.ankle_right_angle = 0.5;
    f = make(PS_CAN_MSG_JOINTS, &p, 3);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 10, &m, &q, NULL), PS_OK);
    PS_CHECK_NEAR(q.joints.ankle_right_angle, 0.5, 1e-4);
    PS_CHECK(ps_can_rx_is_fresh(&rx, PS_CAN_MSG_JOINTS, 10));
    PS_CHECK(ps_can_rx_is_fresh(&rx, PS_CAN_MSG_JOINTS, 1000000000u));
    PS_CHECK_EQ_INT(ps_can_rx_stale_mask(&rx, 1000000000u) & jt, 0);
}

/* The counter reference: a first frame that fails step 5 (out of range)
 * still sets it, so its repetition is REPEATED, not a resynchronisation
 * (until that reference is older than the message's timeout);
 * with a gap option of 7 or more a delta of 1 + gap (8 and beyond) passes,
 * one more is "behind" (REPEATED). */
static void rx_counter_reference_rules(void)
{
    ps_can_rx_config cfg;
    ps_can_rx rx;
    ps_can_db_phys p, q;
    ps_can_frame f;
    size_t m;
    ps_can_rx_reason why;
    ps_can_rx_config_default(&cfg);
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &cfg), PS_OK);
    memset(&p, 0, sizeof p);
    p.brake_command.brake_mode = PS_CAN_BRAKE_COMMAND_BRAKE_MODE_TORQUE_CHOICE;
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 5);
    f.data[0] = 0x09; /* BrakeMode 9: undefined */
    ps_can_frame_seal(&f);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 0, &m, &q, &why), PS_ERR_RANGE);
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 5); /* valid, same counter */
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 1, &m, &q, &why), PS_ERR_STALE);
    PS_CHECK_EQ_INT(why, PS_CAN_RX_REPEATED);
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 6);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 2, &m, &q, &why), PS_OK);
    PS_CHECK_EQ_INT(rx.msg[PS_CAN_MSG_BRAKE_COMMAND].resyncs, 0);
    /* such a reference, once older than the timeout, holds a restarted
     * sender back no more: its first frame passes with any counter (it was
     * REPEATED for counters 0..5, the message stale all the while) */
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &cfg), PS_OK);
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 5);
    f.data[0] = 0x09;
    ps_can_frame_seal(&f);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 0, &m, &q, &why), PS_ERR_RANGE);
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 0);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, (uint64_t)rx.timeout[PS_CAN_MSG_BRAKE_COMMAND],
                                     &m, &q, &why),
                    PS_ERR_STALE); /* within the timeout: still the reference */
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 100000, &m, &q, &why), PS_OK);
    PS_CHECK_EQ_INT(rx.msg[PS_CAN_MSG_BRAKE_COMMAND].resyncs, 1);
    /* gap option 10: 11 ahead passes, then 12 ahead (4 behind) does not */
    cfg.max_counter_gap = 10;
    PS_CHECK_EQ_INT(ps_can_rx_init(&rx, &cfg), PS_OK);
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 0);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 0, &m, &q, &why), PS_OK);
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 11);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 1, &m, &q, &why), PS_OK);
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, (11 + 12) % 16);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 2, &m, &q, &why), PS_ERR_STALE);
    PS_CHECK_EQ_INT(why, PS_CAN_RX_REPEATED);
    f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, (11 + 1) % 16);
    PS_CHECK_EQ_INT(ps_can_rx_accept(&rx, &f, 3, &m, &q, &why), PS_OK);
}

/* Fuzz: random and mutated frames of every DLC 0..8 for the simulator's
 * and the trainer's receivers; every accepted frame must be valid by the
 * test's own checks (length, bitwise CRC, ranges from the table). */
static uint64_t fz = 0xC0FFEEull;
static uint64_t fuzz_rng(void)
{
    fz ^= fz << 13;
    fz ^= fz >> 7;
    fz ^= fz << 17;
    return fz;
}

static int independently_valid(size_t msg, const ps_can_frame *f)
{
    const ps_can_msg_info *mi = &ps_can_msg_table[msg];
    ps_can_db_phys p;
    if (f->len != 8) {
        return 0;
    }
    if (mi->flags & PS_CAN_MSG_F_CRC) {
        uint8_t c = 0xFF;
        uint8_t bytes[9];
        int i, b;
        bytes[0] = (uint8_t)(f->id & 0xFF);
        bytes[1] = (uint8_t)((f->id >> 8) & 0x07);
        memcpy(bytes + 2, f->data, 7);
        for (i = 0; i < 9; i++) {
            c ^= bytes[i];
            for (b = 0; b < 8; b++) {
                c = (uint8_t)((c & 0x80) ? (c << 1) ^ 0x1D : c << 1);
            }
        }
        c = (uint8_t)(c ^ 0xFFu);
        if (c != f->data[7]) {
            return 0;
        }
    }
    return ps_can_db_decode(msg, f->data, 8, &p) == PS_OK;
}

static void rx_fuzz_never_accepts_invalid(void)
{
    ps_can_rx_config cfg;
    ps_can_rx rx_sim, rx_tr;
    long trials = getenv("PS_SANITIZE") ? 100000 : 400000, i;
    long accepted = 0, bad_accept = 0;
    uint32_t by_len[9] = {0};
    ps_can_rx_config_default(&cfg);
    (void)ps_can_rx_init(&rx_sim, &cfg);
    cfg.accept_mask = PS_CAN_RX_MASK_TRAINER;
    (void)ps_can_rx_init(&rx_tr, &cfg);
    for (i = 0; i < trials; i++) {
        ps_can_frame f;
        ps_can_db_phys q;
        size_t m, msg = (size_t)(fuzz_rng() % PS_CAN_N_MSG);
        int b, mode = (int)(fuzz_rng() % 4);
        f.id = PS_CAN_DEFAULT_BASE_ID + ps_can_msg_table[msg].offset;
        f.len = (uint8_t)(fuzz_rng() % 9);
        for (b = 0; b < 8; b++) {
            f.data[b] = (uint8_t)fuzz_rng();
        }
        if (mode == 0) {
            f.id = (uint32_t)(fuzz_rng() & 0x7FF); /* any identifier */
        } else if (mode >= 2) {
            /* a correctly sealed frame with random contents, sometimes corrupted */
            ps_can_frame_seal(&f);
            if (mode == 3) {
                f.data[fuzz_rng() % 8] ^= (uint8_t)(1u << (fuzz_rng() % 8));
            }
        }
        if (ps_can_rx_accept(&rx_sim, &f, (uint64_t)i, &m, &q, NULL) == PS_OK) {
            accepted++;
            by_len[f.len]++;
            bad_accept += !independently_valid(m, &f) ||
                          (PS_CAN_RX_MASK_PEDALSIM & (1u << m)) == 0;
        }
        if (ps_can_rx_accept(&rx_tr, &f, (uint64_t)i, &m, &q, NULL) == PS_OK) {
            accepted++;
            by_len[f.len]++;
            bad_accept += !independently_valid(m, &f) ||
                          (PS_CAN_RX_MASK_TRAINER & (1u << m)) == 0;
        }
    }
    PS_CHECK_EQ_INT(bad_accept, 0);
    for (i = 0; i < 8; i++) {
        PS_CHECK_EQ_INT(by_len[i], 0);
    }
    PS_CHECK(accepted > 1000);
    PS_INFO("%ld fuzz frames x 2 receivers: %ld accepted (all independently valid, all DLC 8), "
            "rejected: sim %u (dlc %u, crc %u, counter %u, range %u, unknown %u)", trials,
            accepted, (unsigned)rx_sim.rejected_total,
            (unsigned)ps_can_rx_rejected(&rx_sim, PS_CAN_RX_BAD_DLC),
            (unsigned)ps_can_rx_rejected(&rx_sim, PS_CAN_RX_BAD_CRC),
            (unsigned)(ps_can_rx_rejected(&rx_sim, PS_CAN_RX_REPEATED) +
                       ps_can_rx_rejected(&rx_sim, PS_CAN_RX_SKIPPED)),
            (unsigned)ps_can_rx_rejected(&rx_sim, PS_CAN_RX_OUT_OF_RANGE),
            (unsigned)ps_can_rx_rejected(&rx_sim, PS_CAN_RX_UNKNOWN_ID));
}

static void rx_flood_does_not_starve_valid_stream(void)
{
    /* Between the genuine 10 ms brake commands, 20 frames per ms on the same
     * identifier. (a) Malformed frames - wrong DLC, bit errors, replays of
     * the last genuine frame: every genuine command is accepted. (b) Random
     * payloads: 1 in 256 passes the CRC-8 by chance; such a frame can cost at
     * most the next genuine frame (its counter becomes the reference), and is
     * accepted only if its counter and contents happen to be valid too. */
    ps_can_rx_config cfg;
    ps_can_rx rx;
    ps_can_db_phys p, q;
    ps_can_frame f, last;
    size_t m;
    uint64_t t;
    int g, pass, genuine, genuine_ok;
    uint8_t a;
    ps_can_rx_config_default(&cfg);
    memset(&p, 0, sizeof p);
    p.brake_command.brake_mode = PS_CAN_BRAKE_COMMAND_BRAKE_MODE_TORQUE_CHOICE;
    p.brake_command.brake_torque = 15.0;
    for (pass = 0; pass < 2; pass++) {
        (void)ps_can_rx_init(&rx, &cfg);
        genuine = genuine_ok = 0;
        a = 0;
        last = make(PS_CAN_MSG_BRAKE_COMMAND, &p, 15);
        for (t = 0; t < 10000; t++) {
            if (t % 10 == 0) {
                f = make(PS_CAN_MSG_BRAKE_COMMAND, &p, a++);
                genuine++;
                genuine_ok += ps_can_rx_accept(&rx, &f, t, &m, &q, NULL) == PS_OK;
                last = f;
            }
            for (g = 0; g < 20; g++) {
                int b;
                if (pass == 0) {
                    f = last;
                    switch (fuzz_rng() % 3) {
                    case 0: f.len = (uint8_t)(fuzz_rng() % 8); break;
                    case 1: f.data[fuzz_rng() % 8] ^= (uint8_t)(1u << (fuzz_rng() % 8)); break;
                    default: break; /* replay */
                    }
                } else {
                    f.id = PS_CAN_BRAKE_COMMAND_FRAME_ID;
                    f.len = (uint8_t)(fuzz_rng() % 9);
                    for (b = 0; b < 8; b++) {
                        f.data[b] = (uint8_t)fuzz_rng();
                    }
                }
                (void)ps_can_rx_accept(&rx, &f, t, &m, &q, NULL);
            }
        }
        {
            const ps_can_rx_msg_stats *s_ = &rx.msg[PS_CAN_MSG_BRAKE_COMMAND];
            long passed_crc = (long)s_->accepted + (long)s_->rejected[PS_CAN_RX_REPEATED] +
                              (long)s_->rejected[PS_CAN_RX_SKIPPED] +
                              (long)s_->rejected[PS_CAN_RX_OUT_OF_RANGE] - genuine;
            long garbage_ok = (long)s_->accepted - genuine_ok;
            if (pass == 0) {
                PS_CHECK_EQ_INT(genuine_ok, genuine);
                PS_CHECK_EQ_INT(garbage_ok, 0);
                PS_INFO("flood of 200000 malformed frames (DLC, bit errors, replays): %d of %d "
                        "genuine commands accepted, %u rejected", genuine_ok, genuine,
                        (unsigned)rx.rejected_total);
            } else {
                /* random lengths 0..8: expected CRC passes 200000 / 9 / 256 = 86.8
                 * (standard deviation 9.3) */
                PS_CHECK(passed_crc > 50 && passed_crc < 125);
                PS_CHECK_LE(genuine - genuine_ok, passed_crc);
                PS_INFO("flood of 200000 random frames: %ld passed the CRC by chance (expected "
                        "86.8), %ld of those accepted, %d of %d genuine commands accepted",
                        passed_crc, garbage_ok, genuine_ok, genuine);
            }
        }
    }
}

/* ---- candump writer for tests/test_dbc_canmatrix.py -------------------------------- */

static void csv_signal(FILE *c, long n, const char *msg, const char *sig, double v,
                       const char *kind)
{
    fprintf(c, "%ld,%s,%s,%.17g,%s\n", n, msg, sig, v, kind);
}

static double wrapf(double x, double span) { return x - span * floor(x / span); }

static int write_candump(const char *log_path, const char *csv_path, double seconds)
{
    FILE *lg = fopen(log_path, "w"), *c = fopen(csv_path, "w");
    ps_can_tx_config cfg;
    ps_can_tx tx;
    ps_can_frame fr[PS_CAN_TX_MAX_FRAMES];
    ps_outputs o;
    ps_can_status st;
    long t, ticks = (long)(seconds * 1000.0), nframe = 0;
    size_t n, k, b;
    if (lg == NULL || c == NULL) {
        fprintf(stderr, "test_can_stream: cannot create %s or %s\n", log_path, csv_path);
        return 2;
    }
    fprintf(c, "frame,message,signal,value,kind\n");
    ps_can_tx_config_default(&cfg);
    (void)ps_can_tx_init(&tx, &cfg);
    for (t = 0; t < ticks; t++) {
        rider((uint64_t)t, &o);
        status_of((uint64_t)t, &st);
        (void)ps_can_tx_step(&tx, &o, &st, fr, PS_CAN_TX_MAX_FRAMES, &n);
        for (k = 0; k < n; k++) {
            size_t m;
            ps_can_db_phys p;
            const char *name;
            decode(&fr[k], &m, &p);
            name = ps_can_msg_table[m].name;
            fprintf(lg, "(%ld.%06ld) vcan0 %03X#", 1700000000L + t / 1000, (t % 1000) * 1000L,
                    (unsigned)fr[k].id);
            for (b = 0; b < fr[k].len; b++) {
                fprintf(lg, "%02X", fr[k].data[b]);
            }
            fprintf(lg, "\n");
            /* the values handed to the encoder (not read back from the frame) */
            switch (m) {
            case PS_CAN_MSG_CRANK_TORQUE:
                csv_signal(c, nframe, name, "TorqueTotal", o.crank_torque_total_Nm, "round");
                csv_signal(c, nframe, name, "TorqueRight", o.crank_torque_Nm[0], "round");
                csv_signal(c, nframe, name, "TorqueLeft", o.crank_torque_Nm[1], "round");
                break;
            case PS_CAN_MSG_CRANK_MOTION:
                csv_signal(c, nframe, name, "Cadence", o.cadence_rpm, "round");
                csv_signal(c, nframe, name, "CrankPower", o.crank_power_W, "round");
                csv_signal(c, nframe, name, "CrankAngle",
                           wrapf(o.crank_angle_rad * 180.0 / M_PI, 360.0), "angle");
                break;
            case PS_CAN_MSG_FLYWHEEL:
                csv_signal(c, nframe, name, "FlywheelSpeed", st.flywheel_rpm, "round");
                csv_signal(c, nframe, name, "BrakeTorqueActual", st.brake_torque_Nm, "round");
                csv_signal(c, nframe, name, "BrakeTorqueLimit", st.brake_limit_Nm, "round");
                csv_signal(c, nframe, name, "BrakeMode", st.brake_mode, "round");
                break;
            case PS_CAN_MSG_CRANK_EVENT:
                csv_signal(c, nframe, name, "CrankRevolutions", tx.crank_revs % 65536u, "floor");
                csv_signal(c, nframe, name, "LastCrankEventTime", wrapf(tx.last_event_t_s, 64.0),
                           "floor");
                csv_signal(c, nframe, name, "AccumTorque", wrapf(tx.event_torque_Nm, 2048.0),
                           "floor");
                break;
            case PS_CAN_MSG_POWER_ACCUM:
                csv_signal(c, nframe, name, "PowerEventCount", tx.power_events % 256u, "floor");
                csv_signal(c, nframe, name, "AccumPower", wrapf(tx.counted_energy_J / 0.02, 65536.0),
                           "floor");
                csv_signal(c, nframe, name, "AccumEnergy", wrapf(tx.counted_energy_J, 16777216.0),
                           "floor");
                break;
            case PS_CAN_MSG_SPEED:
                csv_signal(c, nframe, name, "BikeSpeed", o.speed_m_s, "round");
                csv_signal(c, nframe, name, "Distance", wrapf(tx.distance_m, 4294967.296), "floor");
                break;
            case PS_CAN_MSG_STATUS:
                csv_signal(c, nframe, name, "SimTime", o.t_s, "round");
                csv_signal(c, nframe, name, "State", st.state, "round");
                csv_signal(c, nframe, name, "Model", st.model, "round");
                csv_signal(c, nframe, name, "FaultFlags", st.fault_flags, "round");
                break;
            case PS_CAN_MSG_RUN_INFO:
                csv_signal(c, nframe, name, "StepCounter", (double)o.step, "round");
                csv_signal(c, nframe, name, "EffortLevel", st.effort_pct, "round");
                csv_signal(c, nframe, name, "Table", st.table, "round");
                csv_signal(c, nframe, name, "TargetCadence", st.target_cadence_rpm, "round");
                break;
            case PS_CAN_MSG_TIMING:
                csv_signal(c, nframe, name, "StepComputeMean", st.step_compute_mean_us, "round");
                csv_signal(c, nframe, name, "StepComputeMax", st.step_compute_max_us, "round");
                csv_signal(c, nframe, name, "WakeLatencyMean", st.wake_latency_mean_us, "round");
                csv_signal(c, nframe, name, "WakeLatencyMax", st.wake_latency_max_us, "round");
                break;
            case PS_CAN_MSG_COUNTERS:
                csv_signal(c, nframe, name, "OverrunCount", (double)(st.overruns % 65536u), "round");
                csv_signal(c, nframe, name, "TxDropCount", (double)(st.tx_drops % 65536u), "round");
                csv_signal(c, nframe, name, "RxRejectCount", (double)(st.rx_rejects % 65536u),
                           "round");
                break;
            case PS_CAN_MSG_JOINTS: {
                static const char *const jn[6] = {"HipRight", "KneeRight", "AnkleRight",
                                                  "HipLeft", "KneeLeft", "AnkleLeft"};
                int j = (tx.joint_next + 5) % 6;
                char sig[64];
                csv_signal(c, nframe, name, "JointIndex", j, "round");
                snprintf(sig, sizeof sig, "%sAngle", jn[j]);
                csv_signal(c, nframe, name, sig, o.joint_angle_rad[j], "round");
                snprintf(sig, sizeof sig, "%sRate", jn[j]);
                csv_signal(c, nframe, name, sig, o.joint_rate_rad_s[j], "round");
                snprintf(sig, sizeof sig, "%sActiveTorque", jn[j]);
                csv_signal(c, nframe, name, sig, o.active_torque_Nm[j], "round");
                snprintf(sig, sizeof sig, "%sPassiveTorque", jn[j]);
                csv_signal(c, nframe, name, sig, o.passive_torque_Nm[j], "round");
                break;
            }
            default:
                break;
            }
            nframe++;
        }
    }
    /* the other nodes' messages (every multiplexer value), built with
     * ps_can_encode_frame */
    {
        enum { N_OTHER = 11 };
        long tt = ticks;
        int j;
        for (j = 0; j < N_OTHER; j++) {
            ps_can_db_phys p;
            ps_can_frame f;
            size_t msg;
            const char *name;
            memset(&p, 0, sizeof p);
            switch (j) {
            case 0: msg = PS_CAN_MSG_CONTROL; break;
            case 1: case 2: case 3: case 4: case 5: msg = PS_CAN_MSG_BRAKE_COMMAND; break;
            case 6: msg = PS_CAN_MSG_TRAINER_STATUS; break;
            case 7: msg = PS_CAN_MSG_APP_ERG; break;
            case 8: msg = PS_CAN_MSG_APP_SIM; break;
            case 9: msg = PS_CAN_MSG_APP_RESISTANCE; break;
            default: msg = PS_CAN_MSG_APP_USER; break;
            }
            name = ps_can_msg_table[msg].name;
#define SET(field, sig, v) (p.field = (v), csv_signal(c, nframe, name, sig, (v), "round"))
            switch (j) {
            case 0:
                SET(control.command, "Command", 3);
                SET(control.model, "Model", 1);
                SET(control.table, "Table", 2);
                SET(control.effort_level, "EffortLevel", 33.3);
                SET(control.target_cadence, "TargetCadence", 110);
                break;
            case 1: SET(brake_command.brake_mode, "BrakeMode", 0); break;
            case 2:
                SET(brake_command.brake_mode, "BrakeMode", 1);
                SET(brake_command.brake_torque, "BrakeTorque", 23.456);
                break;
            case 3:
                SET(brake_command.brake_mode, "BrakeMode", 2);
                SET(brake_command.erg_target_power, "ErgTargetPower", 312.3);
                break;
            case 4:
                SET(brake_command.brake_mode, "BrakeMode", 3);
                SET(brake_command.sim_grade, "SimGrade", -4.37);
                SET(brake_command.sim_crr, "SimCrr", 0.0041);
                SET(brake_command.sim_cd_a_rho, "SimCdARho", 0.55);
                SET(brake_command.sim_wind_speed, "SimWindSpeed", -3.33);
                break;
            case 5:
                SET(brake_command.brake_mode, "BrakeMode", 4);
                SET(brake_command.resistance_level, "ResistanceLevel", 37.6);
                break;
            case 6:
                SET(trainer_status.trainer_mode, "TrainerMode", 2);
                SET(trainer_status.fail_safe, "FailSafe", 1);
                SET(trainer_status.spiral_guard, "SpiralGuard", 0);
                SET(trainer_status.sim_stale, "SimStale", 1);
                SET(trainer_status.app_stale, "AppStale", 0);
                SET(trainer_status.measured_power, "MeasuredPower", -12.6);
                SET(trainer_status.target_power, "TargetPower", 250.1);
                SET(trainer_status.measured_cadence, "MeasuredCadence", 88.6);
                break;
            case 7: SET(app_erg.target_power, "TargetPower", 199.9); break;
            case 8:
                SET(app_sim.grade, "Grade", 12.34);
                SET(app_sim.crr, "Crr", 0.005);
                SET(app_sim.cd_a_rho, "CdARho", 0.4);
                SET(app_sim.wind_speed, "WindSpeed", 7.777);
                break;
            case 9: SET(app_resistance.resistance_level, "ResistanceLevel", 64.4); break;
            default:
                SET(app_user.rider_mass, "RiderMass", 71.234);
                SET(app_user.bike_mass, "BikeMass", 8.93);
                break;
            }
#undef SET
            (void)ps_can_encode_frame(msg, PS_CAN_DEFAULT_BASE_ID, &p, (uint8_t)j, &f);
            fprintf(lg, "(%ld.%06ld) vcan0 %03X#", 1700000000L + tt / 1000, (tt % 1000) * 1000L,
                    (unsigned)f.id);
            for (b = 0; b < f.len; b++) {
                fprintf(lg, "%02X", f.data[b]);
            }
            fprintf(lg, "\n");
            nframe++;
        }
    }
    if (fclose(lg) != 0 || fclose(c) != 0) {
        fprintf(stderr, "test_can_stream: write error\n");
        return 2;
    }
    printf("wrote %ld frames (%.1f s) to %s and %s\n", nframe, seconds, log_path, csv_path);
    return 0;
}

int main(int argc, char **argv)
{
    if (argc > 1) {
        const char *log_path = NULL, *csv_path = NULL;
        double seconds = 3.0;
        int i;
        for (i = 1; i + 1 < argc; i += 2) {
            if (strcmp(argv[i], "--candump") == 0) {
                log_path = argv[i + 1];
            } else if (strcmp(argv[i], "--csv") == 0) {
                csv_path = argv[i + 1];
            } else if (strcmp(argv[i], "--seconds") == 0) {
                seconds = atof(argv[i + 1]);
            }
        }
        if (log_path == NULL || csv_path == NULL || (argc - 1) % 2 != 0 || seconds <= 0) {
            fprintf(stderr, "usage: %s [--candump LOG --csv CSV [--seconds S]]\n", argv[0]);
            return 2;
        }
        return write_candump(log_path, csv_path, seconds);
    }
    PS_RUN(schedule_follows_dbc_cycle_times);
    PS_RUN(config_is_checked);
    PS_RUN(config_edges_are_inside);
    PS_RUN(base_identifier_moves_the_set_and_the_crc);
    PS_RUN(accumulators_match_closed_form);
    PS_RUN(dropped_frames_lose_nothing);
    PS_RUN(stopped_and_reset_simulation);
    PS_RUN(final_status_continues_the_sequence);
    PS_RUN(counter_roll_overs);
    PS_RUN(saturation_is_flagged_not_wrapped);
    PS_RUN(accumulator_increments_never_alias);
    PS_RUN(accumulators_never_decrease);
    PS_RUN(crank_event_edges);
    PS_RUN(accumulators_use_the_trapezoidal_rule);
    PS_RUN(accumulator_skips_and_limits);
    PS_RUN(rebase_after_reinit);
    PS_RUN(crank_angle_wraps_never_reads_360);
    PS_RUN(failed_init_leaves_transmitter_unchanged);
    PS_RUN(crank_events_cost_constant_time);
    PS_RUN(huge_crank_angles_wrap_exactly);
    PS_RUN(joints_round_robin);
    PS_RUN(rx_accepts_and_decodes);
    PS_RUN(rx_rejects_by_reason);
    PS_RUN(rx_counter_gap_option);
    PS_RUN(rx_forget_counters);
    PS_RUN(rx_staleness_rule);
    PS_RUN(rx_staleness_at_other_rates);
    PS_RUN(rx_counter_reference_rules);
    PS_RUN(rx_fuzz_never_accepts_invalid);
    PS_RUN(rx_flood_does_not_starve_valid_stream);
    return ps_test_summary("can_stream");
}
