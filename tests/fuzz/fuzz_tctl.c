/* fuzz_tctl.c - libFuzzer target: the reference trainer controller
 * (hil/trainer/tctl.h) fed a sequence of frames built from the input. Each
 * record of 10 bytes is: message selector, clock advance (ms), 8 payload
 * bytes. The selector picks one of the messages the controller receives
 * (or, for a selector's top bit, an arbitrary identifier and length as
 * given); unless its bit 6 is set, the frame gets the next alive counter
 * of its message and a correct Crc, so the fuzzer reaches the laws and not
 * only the receiver's checks. Every frame the controller sends must be a
 * BrakeCommand or TrainerStatus of 8 bytes with a correct Crc and every
 * signal within its DBC range. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/can.h"
#include "pedalsim/can_db.h"
#include "fuzz_frame.h"
#include "pedalsim/error.h"
#include "tctl.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static void check_out(const ps_tctl *t, const ps_can_frame *out, size_t n)
{
    size_t i;
    if (n > PS_TCTL_MAX_OUT) {
        abort();
    }
    for (i = 0; i < n; i++) {
        const ps_can_frame *f = &out[i];
        const uint32_t off = f->id - t->cfg.base_id;
        if (f->len != 8 || !ps_can_frame_crc_ok(f)) {
            abort();
        }
        if (off == ps_can_msg_table[PS_CAN_MSG_BRAKE_COMMAND].offset) {
            ps_can_brake_command_t raw;
            if (ps_can_brake_command_unpack(&raw, f->data, f->len) != PS_OK ||
                !ps_can_brake_command_is_in_range(&raw)) {
                abort();
            }
        } else if (off == ps_can_msg_table[PS_CAN_MSG_TRAINER_STATUS].offset) {
            ps_can_trainer_status_t raw;
            if (ps_can_trainer_status_unpack(&raw, f->data, f->len) != PS_OK ||
                !ps_can_trainer_status_is_in_range(&raw)) {
                abort();
            }
        } else {
            abort();
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static ps_tctl t;
    ps_tctl_config cfg;
    uint8_t alive[PS_CAN_N_MSG];
    size_t rx[PS_CAN_N_MSG], n_rx = 0, m, pos;
    int64_t now_ns = 0;
    ps_tctl_config_default(&cfg);
    if (ps_tctl_init(&t, &cfg) != PS_OK) {
        abort();
    }
    for (m = 0; m < PS_CAN_N_MSG; m++) {
        if (ps_can_msg_table[m].receivers & PS_CAN_NODE_TRAINER) {
            rx[n_rx++] = m;
        }
        alive[m] = 0;
    }
    for (pos = 0; pos + 10 <= size; pos += 10) {
        const uint8_t sel = data[pos];
        ps_can_frame f, out[PS_TCTL_MAX_OUT];
        size_t n_out = 0;
        now_ns += (int64_t)data[pos + 1] * 1000000;
        fuzz_frame(&f, t.cfg.base_id, rx, n_rx, alive, sel, data + pos + 2);
        if (ps_tctl_frame(&t, &f, now_ns, out, &n_out) == PS_OK) {
            check_out(&t, out, n_out);
        }
        n_out = 0;
        if (ps_tctl_poll(&t, now_ns, out, &n_out) == PS_OK) {
            check_out(&t, out, n_out);
        }
    }
    return 0;
}
