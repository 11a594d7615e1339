/* fuzz_run.c - libFuzzer target: the receiving side of `pedalsim run`
 * (targets/linux/run_loop.c's order, without its clock and I/O): frames
 * through the simulator's receiver (pedalsim/can_stream.h ps_can_rx_accept),
 * accepted ones to the trainer plant (run_trainer.h) and the Control ones
 * to the run state machine (run_state.h), then the supervision and one
 * period, on the trainer model with the built-in rider. Each record of 10
 * bytes: a selector, a number of periods to run after the frame (0..15),
 * and 8 payload bytes. The selector picks a message the simulator receives,
 * and gives it the next alive counter and a correct Crc unless its bit 6
 * is set; with its top bit, the identifier and length are arbitrary.
 * After every period: a known state, outputs finite unless FAULT, and the
 * CAN status fields the trainer fills finite. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/can.h"
#include "pedalsim/can_db.h"
#include "pedalsim/can_stream.h"
#include "fuzz_frame.h"
#include "pedalsim/error.h"
#include "pedalsim/math.h"
#include "pedalsim/trainer.h"
#include "pedalsim/trainer_ctl.h"
#include "rider_source.h"
#include "run_state.h"
#include "run_trainer.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static ps_run_state rs;
static ps_run_trainer trainer;
static unsigned char bctx_store[4096];

static void check_period(void)
{
    ps_can_status st;
    size_t j;
    if (rs.state != PS_RUN_IDLE && rs.state != PS_RUN_RUNNING && rs.state != PS_RUN_STOPPED &&
        rs.state != PS_RUN_FAULT) {
        abort();
    }
    if (rs.state != PS_RUN_FAULT) {
        if (!ps_isfinite(rs.out.crank_power_W) || !ps_isfinite(rs.out.distance_m) ||
            !ps_isfinite(rs.out.speed_m_s)) {
            abort();
        }
        for (j = 0; j < PS_N_JOINT; j++) {
            if (!ps_isfinite(rs.out.joint_angle_rad[j])) {
                abort();
            }
        }
    }
    memset(&st, 0, sizeof st);
    ps_run_trainer_status(&trainer, &rs.out, &st);
    if (!ps_isfinite(st.flywheel_rpm) || !ps_isfinite(st.brake_torque_Nm) ||
        !ps_isfinite(st.brake_limit_Nm) || st.brake_torque_Nm < 0.0) {
        abort();
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    ps_params p;
    ps_trainer_params tp;
    ps_erg_params ep;
    ps_rider_source src[PS_RIDER_N_SOURCES];
    int avail[PS_RIDER_N_SOURCES];
    ps_rider_cmd cmd = {1.0, 0.0, 0.0};
    ps_can_rx rx;
    ps_can_rx_config rc;
    uint8_t alive[PS_CAN_N_MSG];
    size_t msgs[PS_CAN_N_MSG], n_msgs = 0, m, pos;
    uint64_t tick = 0;
    ps_params_default(&p);
    ps_trainer_params_default(&tp);
    ps_erg_params_default(&ep);
    ps_rider_sources(src, avail, (ps_rider_builtin_ctx *)(void *)bctx_store);
    if (ps_rider_builtin_ctx_size() > sizeof bctx_store ||
        ps_run_state_init(&rs, &p, PS_MODEL_TRAINER, PS_RIDER_BUILTIN, &cmd, 1e-3, PS_RK_RK4, src,
                          avail, 1) != PS_OK ||
        ps_run_trainer_init(&trainer, &tp, &ep, &p, rs.dt_s) != PS_OK) {
        abort();
    }
    rs.trainer = &trainer;
    ps_run_trainer_reset(&trainer, rs.model, &rs.params);
    ps_can_rx_config_default(&rc);
    if (ps_can_rx_init(&rx, &rc) != PS_OK) {
        abort();
    }
    for (m = 0; m < PS_CAN_N_MSG; m++) {
        if (rc.accept_mask & (1u << m)) {
            msgs[n_msgs++] = m;
        }
        alive[m] = 0;
    }
    for (pos = 0; pos + 10 <= size; pos += 10) {
        const uint8_t sel = data[pos];
        const unsigned periods = data[pos + 1] & 0x0Fu;
        ps_can_frame f;
        ps_can_db_phys phys;
        size_t msg = PS_CAN_N_MSG;
        unsigned k;
        fuzz_frame(&f, rc.base_id, msgs, n_msgs, alive, sel, data + pos + 2);
        if (ps_can_rx_accept(&rx, &f, tick, &msg, &phys, NULL) == PS_OK &&
            ps_run_trainer_frame(&trainer, msg, &phys, tick) == PS_OK &&
            msg == PS_CAN_MSG_CONTROL) {
            (void)ps_run_state_control(&rs, &phys.control);
        }
        for (k = 0; k < periods; k++) {
            ps_run_trainer_supervise(&trainer, &rx, tick);
            (void)ps_run_state_period(&rs);
            check_period();
            tick++;
        }
    }
    return 0;
}
