/* test_run_receive.c - the receive and command side of `pedalsim run`
 * (targets/linux/run.h, run_loop.c, run_lockstep.c) in process: a ps_run
 * set up as cmd_run.c does, its socketcan backend one end of an AF_UNIX
 * datagram pair (struct can_frame datagrams, as tests/test_can_backend.c
 * uses), the controller's frames written into the other end. Lock-step
 * waits (a refused answer ends one, a silent controller is not waited for),
 * the period's supervision (fallback 51 periods after the last command),
 * refused commands as counted rejects, and the Status fault flags
 * APP_STALE, RX_REJECT, CONTROL_STALE, OVERRUN, BUS_ERROR; the Timing
 * window; the accumulators re-based by a RESET. */
#include <linux/can.h>
#include <linux/can/error.h>
#include <signal.h>
#include <stdint.h>
#include <string.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include "../targets/linux/run.h"
#include "pedalsim/error.h"
#include "ps_test.h"

static ps_run r; /* large: static storage */
static unsigned char bctx_store[4096];
static int peer = -1;
static uint8_t alive[PS_CAN_N_MSG];

/* A run at 1 kHz, --fast, the trainer model from the start; lockstep_ms 0
 * = off. Returns 0 when everything was set up. */
static int setup(int lockstep_ms)
{
    char a0[] = "run", a1[] = "--fast", a2[] = "--can", a3[] = "socketcan:pair",
         a4[] = "--lockstep", ls[16];
    char *argv[] = {a0, a1, a2, a3, a4, ls};
    ps_params p;
    ps_trainer_params tp;
    ps_rider_source src[PS_RIDER_N_SOURCES];
    int avail[PS_RIDER_N_SOURCES];
    ps_rider_cmd cmd = {1.0, 0.0, 0.0};
    ps_can_tx_config tc;
    ps_can_rx_config rc;
    char err[256];
    int sv[2];
    if (peer >= 0) {
        (void)close(peer);
        ps_canb_close(&r.can);
    }
    memset(&r, 0, sizeof r);
    memset(alive, 0, sizeof alive);
    (void)snprintf(ls, sizeof ls, "%d", lockstep_ms > 0 ? lockstep_ms : 1);
    if (ps_run_opts_parse(&r.opt, lockstep_ms > 0 ? 6 : 4, argv) != 0) {
        return -1;
    }
    r.opt.model = PS_MODEL_TRAINER;
    r.period_ns = 1000000;
    r.period_us = 1000;
    ps_can_tx_config_default(&tc);
    ps_can_rx_config_default(&rc);
    if (ps_can_tx_init(&r.tx, &tc) != PS_OK || ps_can_rx_init(&r.rx, &rc) != PS_OK) {
        return -1;
    }
    ps_params_default(&p);
    ps_trainer_params_default(&tp);
    ps_rider_sources(src, avail, (ps_rider_builtin_ctx *)(void *)bctx_store);
    ps_rider_file_source(&r.file, src, avail);
    if (ps_rider_builtin_ctx_size() > sizeof bctx_store ||
        ps_run_state_init(&r.rs, &p, PS_MODEL_TRAINER, PS_RIDER_BUILTIN, &cmd, 1e-3, PS_RK_RK4,
                          src, avail, 1) != PS_OK ||
        ps_run_hil_open(&r, &p, &tp, avail, err, sizeof err) != 0) {
        return -1;
    }
    if (socketpair(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK, 0, sv) != 0) {
        return -1;
    }
    r.can.kind = PS_CANB_SOCKETCAN;
    r.can.fd = sv[0];
    peer = sv[1];
    return 0;
}

/* The controller (or application) sends message msg with values ph. */
static void peer_send(size_t msg, const ps_can_db_phys *ph)
{
    ps_can_frame f;
    struct can_frame cf;
    PS_CHECK(ps_can_encode_frame(msg, PS_CAN_DEFAULT_BASE_ID, ph, alive[msg], &f) >= 0);
    alive[msg] = (uint8_t)((alive[msg] + 1u) % PS_CAN_ALIVE_MODULO);
    memset(&cf, 0, sizeof cf);
    cf.can_id = f.id;
    cf.len = f.len;
    memcpy(cf.data, f.data, sizeof cf.data);
    PS_CHECK_EQ_INT((long long)write(peer, &cf, sizeof cf), (long long)sizeof cf);
}

static void peer_brake(int mode, double value)
{
    ps_can_db_phys ph;
    memset(&ph, 0, sizeof ph);
    ph.brake_command.brake_mode = mode;
    ph.brake_command.brake_torque = value;
    ph.brake_command.sim_grade = value;
    ph.brake_command.sim_crr = 0.004;
    ph.brake_command.sim_cd_a_rho = 0.51;
    peer_send(PS_CAN_MSG_BRAKE_COMMAND, &ph);
}

/* A controller that answers with a command the plant refuses (SimGrade
 * 150 %: inside the DBC's +-200 %, beyond the road law's +-100 %) has
 * answered: the lock-step wait ends on it, the refusal is counted. */
static void lockstep_ends_on_a_refused_answer(void)
{
    PS_CHECK_EQ_INT(setup(300), 0);
    peer_brake(PS_BRAKE_TORQUE, 2.0);
    ps_run_receive(&r, 0);
    PS_CHECK_EQ_INT((long long)r.hil.trainer.brake_frames, 1);
    peer_brake(PS_BRAKE_SIM, 150.0);
    ps_run_lockstep_wait(&r, 0, 1);
    PS_CHECK_EQ_INT((long long)r.hil.ls_waits, 1);
    PS_CHECK_EQ_INT((long long)r.hil.ls_timeouts, 0);
    PS_CHECK_LE((double)r.hil.ls_wait_max_ns, 100e6);
    PS_CHECK_EQ_INT((long long)r.hil.trainer.rx_refused_cmd, 1);
    PS_CHECK_EQ_INT((long long)r.hil.trainer.brake_frames, 1);
    PS_INFO("refused answer: the wait took %.3f ms (--lockstep 300)",
            (double)r.hil.ls_wait_max_ns * 1e-6);
}

static volatile sig_atomic_t stop_flag;

static void on_alarm(int sig)
{
    (void)sig;
    stop_flag = 1;
}

/* SIGINT / SIGTERM during a wait for a controller that never comes: the
 * wait ends with the signal, not after --lockstep's 3 s. (A SIGALRM 50 ms
 * into the wait sets the flag, as cmd_run.c's handler sets its own.) */
static void lockstep_ends_on_a_stop_request(void)
{
    struct sigaction sa;
    struct itimerval it;
    PS_CHECK_EQ_INT(setup(3000), 0);
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_alarm;
    (void)sigemptyset(&sa.sa_mask);
    PS_CHECK_EQ_INT(sigaction(SIGALRM, &sa, NULL), 0);
    stop_flag = 0;
    r.stop_request = &stop_flag;
    memset(&it, 0, sizeof it);
    it.it_value.tv_usec = 50000;
    PS_CHECK_EQ_INT(setitimer(ITIMER_REAL, &it, NULL), 0);
    ps_run_lockstep_wait(&r, 0, 1);
    PS_CHECK(stop_flag != 0);
    PS_CHECK_EQ_INT((long long)r.hil.ls_waits, 1);
    PS_CHECK_EQ_INT((long long)r.hil.ls_timeouts, 0);
    PS_CHECK_LE((double)r.hil.ls_wait_max_ns, 1e9);
    PS_INFO("signal 50 ms into the wait: it ended after %.1f ms (--lockstep 3000)",
            (double)r.hil.ls_wait_max_ns * 1e-6);
    r.stop_request = NULL;
}

static void periods(uint64_t n)
{
    uint64_t k;
    for (k = 0; k < n; k++) {
        ps_run_period(&r);
    }
}

static int app_stale(void)
{
    return (r.status.fault_flags & PS_CAN_STATUS_FAULT_FLAGS_APP_STALE_CHOICE) != 0;
}

/* Status.FaultFlags APP_STALE (hil/pedalsim.dbc): not before any App frame
 * (no application, nothing stale), raised once every App message that was
 * received has been silent for its PsTimeoutTime (5 s: from the 5001st
 * period after the last frame at 1 kHz), cleared by the next one. */
static void app_targets_stale_flag(void)
{
    ps_can_db_phys ph;
    uint64_t k, first = 0;
    PS_CHECK_EQ_INT(setup(0), 0);
    periods(10);
    PS_CHECK(!app_stale());
    memset(&ph, 0, sizeof ph);
    ph.app_erg.target_power = 200.0;
    peer_send(PS_CAN_MSG_APP_ERG, &ph); /* received in period 10 */
    for (k = 10; k < 6000 && first == 0; k++) {
        ps_run_period(&r);
        if (app_stale()) {
            first = k;
        }
    }
    PS_CHECK_EQ_INT((long long)r.rx_accepted[PS_CAN_MSG_APP_ERG], 1);
    PS_CHECK_EQ_INT((long long)first, 5011);
    memset(&ph, 0, sizeof ph);
    ph.app_user.rider_mass = 80.0;
    ph.app_user.bike_mass = 8.0;
    peer_send(PS_CAN_MSG_APP_USER, &ph);
    ps_run_period(&r);
    PS_CHECK(!app_stale());
    PS_CHECK_NEAR(r.hil.trainer.mass_kg, 88.0, 1e-9);
    PS_INFO("AppErg at period 10: APP_STALE from period %llu, cleared by an AppUser frame",
            (unsigned long long)first);
}

static int bus_error(void)
{
    return (r.status.fault_flags & PS_CAN_STATUS_FAULT_FLAGS_BUS_ERROR_CHOICE) != 0;
}

/* An error frame as the controller's driver reports it (linux/can/error.h):
 * class bits cls, data[1] = d1 (the controller state with CAN_ERR_CRTL). */
static void peer_err(uint32_t cls, uint8_t d1)
{
    struct can_frame cf;
    memset(&cf, 0, sizeof cf);
    cf.can_id = CAN_ERR_FLAG | cls;
    cf.len = 8;
    cf.data[1] = d1;
    PS_CHECK_EQ_INT((long long)write(peer, &cf, sizeof cf), (long long)sizeof cf);
}

/* Status.FaultFlags BUS_ERROR is "CAN bus error frames or error-passive"
 * (hil/pedalsim.dbc): an error-passive controller sends one error frame
 * when it gets there and none while it stays, so the flag must hold until
 * the driver reports the recovery (error-active, or warning level only),
 * not drop at the next Status frame; bus-off likewise until a restart. */
static void error_passive_holds_bus_error(void)
{
    PS_CHECK_EQ_INT(setup(0), 0);
    periods(150);
    PS_CHECK(!bus_error());
    peer_err(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_PASSIVE);
    periods(1);
    PS_CHECK(bus_error());
    periods(500); /* five Status frames later: still error-passive */
    PS_CHECK(bus_error());
    peer_err(CAN_ERR_CRTL, CAN_ERR_CRTL_RX_OVERFLOW); /* not a state change */
    periods(300);
    PS_CHECK(bus_error());
    peer_err(CAN_ERR_CRTL, CAN_ERR_CRTL_ACTIVE);
    periods(1);
    PS_CHECK(bus_error()); /* an error frame since the previous Status */
    periods(300);
    PS_CHECK(!bus_error());
    /* bus-off holds it too, until the controller is restarted */
    peer_err(CAN_ERR_BUSOFF, 0);
    periods(300);
    PS_CHECK(bus_error());
    peer_err(CAN_ERR_RESTARTED, 0);
    periods(300);
    PS_CHECK(!bus_error());
    PS_CHECK_EQ_INT((long long)r.can.st.err_frames, 5);
}

/* The first answer of a controller may be one the plant refuses: it ends
 * the wait too. A controller gone silent (BrakeCommand stale) is not waited
 * for at all. */
static void lockstep_first_answer_and_silence(void)
{
    PS_CHECK_EQ_INT(setup(300), 0);
    peer_brake(PS_BRAKE_SIM, 150.0);
    ps_run_lockstep_wait(&r, 0, 1);
    PS_CHECK_EQ_INT((long long)r.hil.ls_waits, 1);
    PS_CHECK_EQ_INT((long long)r.hil.ls_timeouts, 0);
    PS_CHECK_LE((double)r.hil.ls_wait_max_ns, 100e6);
    PS_CHECK_EQ_INT((long long)r.hil.trainer.rx_refused_cmd, 1);
    PS_CHECK_EQ_INT((long long)r.hil.trainer.brake_frames, 0);
    peer_brake(PS_BRAKE_TORQUE, 2.0);
    ps_run_receive(&r, 0); /* accepted at tick 0 */
    r.tick = 60;           /* stale from tick 51 */
    ps_run_lockstep_wait(&r, 0, 1);
    PS_CHECK_EQ_INT((long long)r.hil.ls_waits, 1);
    PS_CHECK_EQ_INT((long long)r.hil.ls_timeouts, 0);
}

static uint16_t flags(void)
{
    return r.status.fault_flags;
}

/* The period's supervision: a controller that goes silent is in the
 * fallback from the period that finds BrakeCommand stale (51 periods after
 * the last frame at 1 kHz), flagged in Status.FaultFlags and
 * Flywheel.BrakeMode; a command the plant refuses is a counted reject
 * (Status.RxRejects, RX_REJECT in the next Status frame only), never an
 * accepted frame, nor a command that ends the fallback. */
static void fallback_and_rejects_in_the_period(void)
{
    uint64_t k, first = 0;
    PS_CHECK_EQ_INT(setup(0), 0);
    for (k = 0; k < 300; k++) {
        if (k % 10 == 0 && k <= 100) {
            peer_brake(PS_BRAKE_TORQUE, 2.0);
        }
        ps_run_period(&r);
        if (first == 0 && r.hil.trainer.fallback) {
            first = k;
        }
    }
    PS_CHECK_EQ_INT((long long)first, 151);
    PS_CHECK((flags() & PS_CAN_STATUS_FAULT_FLAGS_BRAKE_FALLBACK_CHOICE) != 0);
    PS_CHECK_EQ_INT(r.status.brake_mode, PS_BRAKE_FALLBACK);
    PS_CHECK_EQ_INT((long long)r.rx_accepted[PS_CAN_MSG_BRAKE_COMMAND], 11);
    PS_CHECK_EQ_INT(flags() & PS_CAN_STATUS_FAULT_FLAGS_RX_REJECT_CHOICE, 0);
    PS_CHECK_EQ_INT((long long)ps_run_rx_rejects(&r), 0);
    peer_brake(PS_BRAKE_SIM, 150.0); /* within the DBC, beyond the law */
    ps_run_period(&r);
    PS_CHECK_EQ_INT((long long)r.hil.trainer.rx_refused_cmd, 1);
    PS_CHECK_EQ_INT((long long)ps_run_rx_rejects(&r), 1);
    PS_CHECK_EQ_INT((long long)r.status.rx_rejects, 1);
    PS_CHECK((flags() & PS_CAN_STATUS_FAULT_FLAGS_RX_REJECT_CHOICE) != 0);
    PS_CHECK_EQ_INT((long long)r.rx_accepted[PS_CAN_MSG_BRAKE_COMMAND], 11);
    PS_CHECK(r.hil.trainer.fallback);
    periods(250); /* Status frames at periods 301 and 401 */
    PS_CHECK_EQ_INT(flags() & PS_CAN_STATUS_FAULT_FLAGS_RX_REJECT_CHOICE, 0);
    PS_CHECK(r.hil.trainer.fallback);
    /* an error frame does not end the period's receiving: the command
     * behind it is applied in the same period */
    peer_err(CAN_ERR_ACK, 0);
    peer_brake(PS_BRAKE_TORQUE, 2.0);
    ps_run_period(&r);
    PS_CHECK_EQ_INT((long long)r.hil.trainer.brake_frames, 12);
    PS_CHECK(!r.hil.trainer.fallback);
}

/* CONTROL_STALE only once a Control frame was received (1000 ms, from the
 * 1001st period after it); OVERRUN for an overrun since the previous
 * Status frame. */
static void control_stale_and_overrun_flags(void)
{
    ps_can_db_phys ph;
    PS_CHECK_EQ_INT(setup(0), 0);
    periods(1200);
    PS_CHECK_EQ_INT(flags() & PS_CAN_STATUS_FAULT_FLAGS_CONTROL_STALE_CHOICE, 0);
    memset(&ph, 0, sizeof ph);
    ph.control.command = PS_CAN_CONTROL_COMMAND_NONE_CHOICE;
    ph.control.model = PS_MODEL_TRAINER;
    ph.control.table = PS_CAN_CONTROL_TABLE_BUILTIN_CHOICE;
    ph.control.effort_level = 100.0;
    peer_send(PS_CAN_MSG_CONTROL, &ph); /* period 1200 */
    periods(1001);
    PS_CHECK_EQ_INT(flags() & PS_CAN_STATUS_FAULT_FLAGS_CONTROL_STALE_CHOICE, 0);
    periods(1);
    PS_CHECK((flags() & PS_CAN_STATUS_FAULT_FLAGS_CONTROL_STALE_CHOICE) != 0);
    peer_send(PS_CAN_MSG_CONTROL, &ph);
    periods(1);
    PS_CHECK_EQ_INT(flags() & PS_CAN_STATUS_FAULT_FLAGS_CONTROL_STALE_CHOICE, 0);
    PS_CHECK_EQ_INT(flags() & PS_CAN_STATUS_FAULT_FLAGS_OVERRUN_CHOICE, 0);
    r.loop.overruns = 1;
    periods(1);
    PS_CHECK((flags() & PS_CAN_STATUS_FAULT_FLAGS_OVERRUN_CHOICE) != 0);
    periods(200);
    PS_CHECK_EQ_INT(flags() & PS_CAN_STATUS_FAULT_FLAGS_OVERRUN_CHOICE, 0);
}

/* Timing carries the figures of the periods since the previous Timing
 * frame (phase 6 ms, every 100): a late wake-up at period 50 is in the
 * frame of period 106, not in the one of period 206. */
static void timing_window_restarts(void)
{
    uint64_t k;
    PS_CHECK_EQ_INT(setup(0), 0);
    r.opt.fast = 0; /* figures measured (set by hand here) */
    for (k = 0; k <= 206; k++) {
        r.loop.last_latency_ns = k == 50 ? 900000 : 20000;
        r.loop.last_compute_ns = 30000;
        ps_run_period(&r);
        if (k == 106) {
            PS_CHECK_EQ_INT(r.status.wake_latency_max_us, 900);
        }
    }
    PS_CHECK_EQ_INT(r.status.wake_latency_max_us, 20);
    PS_CHECK_EQ_INT(r.status.wake_latency_mean_us, 20);
    PS_CHECK_EQ_INT(r.status.step_compute_max_us, 30);
}

/* RESET and START in one period, from step 1 to step 1 again (with another
 * effort): the accumulators re-base on the new outputs (run_state.h
 * `inits`), the step numbers alone would read it as a stopped step. */
static void reset_rebases_the_accumulators(void)
{
    ps_can_db_phys ph;
    PS_CHECK_EQ_INT(setup(0), 0);
    periods(1);
    PS_CHECK_EQ_INT((long long)r.rs.out.step, 1);
    memset(&ph, 0, sizeof ph);
    ph.control.command = PS_CAN_CONTROL_COMMAND_RESET_CHOICE;
    ph.control.model = PS_MODEL_TRAINER;
    ph.control.table = PS_CAN_CONTROL_TABLE_BUILTIN_CHOICE;
    ph.control.effort_level = 0.0;
    peer_send(PS_CAN_MSG_CONTROL, &ph);
    ph.control.command = PS_CAN_CONTROL_COMMAND_START_CHOICE;
    peer_send(PS_CAN_MSG_CONTROL, &ph);
    periods(1);
    PS_CHECK_EQ_INT((long long)r.rs.inits, 2);
    PS_CHECK_EQ_INT((long long)r.rs.out.step, 1);
    PS_CHECK_EQ_INT((long long)r.tx.prev_step, 1);
    PS_CHECK_NEAR(r.tx.prev_torque_Nm, r.rs.out.crank_torque_total_Nm, 0.0);
    PS_CHECK_NEAR(r.tx.prev_angle_rad, r.rs.out.crank_angle_rad, 0.0);
}

int main(void)
{
    PS_RUN(lockstep_ends_on_a_refused_answer);
    PS_RUN(lockstep_ends_on_a_stop_request);
    PS_RUN(app_targets_stale_flag);
    PS_RUN(error_passive_holds_bus_error);
    PS_RUN(lockstep_first_answer_and_silence);
    PS_RUN(fallback_and_rejects_in_the_period);
    PS_RUN(control_stale_and_overrun_flags);
    PS_RUN(timing_window_restarts);
    PS_RUN(reset_rebases_the_accumulators);
    if (peer >= 0) {
        (void)close(peer);
        ps_canb_close(&r.can);
    }
    ps_run_hil_close(&r);
    return ps_test_summary("test_run_receive");
}
