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

/* Index of signal `name` in message msg, or -1. */
static int signal_index(size_t msg, const char *name)
{
    int k;
    for (k = 0; k < ps_can_msg_table[msg].n_signals; k++) {
        if (strcmp(ps_can_msg_table[msg].signals[k].name, name) == 0) {
            return k;
        }
    }
    return -1;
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
        memset(&f, 0, sizeof f);
        memcpy(f.data, data + pos + 2, 8);
        if (sel & 0x80u) {
            f.id = (t.cfg.base_id + (sel & 0x1Fu)) & 0x7FFu;
            f.len = (uint8_t)(data[pos + 2] % 9u);
        } else {
            const size_t msg = rx[(sel & 0x3Fu) % n_rx];
            const int a = signal_index(msg, "AliveCounter");
            f.id = t.cfg.base_id + ps_can_msg_table[msg].offset;
            f.len = ps_can_msg_table[msg].length;
            if (!(sel & 0x40u)) {
                if (a >= 0) { /* 4 bits within one byte (52|4 in the DBC) */
                    const ps_can_signal_info *s = &ps_can_msg_table[msg].signals[a];
                    const unsigned byte = s->start / 8u, shift = s->start % 8u;
                    const unsigned v = alive[msg]++ & 0x0Fu;
                    if (s->length != 4 || shift > 4u) {
                        abort();
                    }
                    f.data[byte] = (uint8_t)((f.data[byte] & ~(0x0Fu << shift)) | (v << shift));
                }
                if (ps_can_msg_table[msg].flags & PS_CAN_MSG_F_CRC) {
                    ps_can_frame_seal(&f);
                }
            }
        }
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
