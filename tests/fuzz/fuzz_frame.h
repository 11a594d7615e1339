/* fuzz_frame.h - one CAN frame from a fuzzer's record, for the frame
 * fuzzers (fuzz_tctl.c, fuzz_run.c). A record is a selector byte and 8
 * payload bytes:
 *   selector bit 7 set: identifier base_id + (selector & 0x1F), length
 *     payload[0] % 9, the payload as given (anything a bus could carry);
 *   otherwise: message msgs[(selector & 0x3F) % n_msgs] with its DBC length,
 *     and unless bit 6 is set its next alive counter (alive[], one per
 *     message, from 0) and a correct Crc, so the frame passes the
 *     receiver's checks and reaches the logic behind it. */
#ifndef PS_FUZZ_FRAME_H
#define PS_FUZZ_FRAME_H

#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/can.h"
#include "pedalsim/can_db.h"

/* Index of signal `name` in message msg, or -1. */
static int fuzz_signal_index(size_t msg, const char *name)
{
    int k;
    for (k = 0; k < ps_can_msg_table[msg].n_signals; k++) {
        if (strcmp(ps_can_msg_table[msg].signals[k].name, name) == 0) {
            return k;
        }
    }
    return -1;
}

static void fuzz_frame(ps_can_frame *f, uint32_t base_id, const size_t *msgs, size_t n_msgs,
                       uint8_t alive[PS_CAN_N_MSG], uint8_t sel, const uint8_t payload[8])
{
    memset(f, 0, sizeof *f);
    memcpy(f->data, payload, 8);
    if (sel & 0x80u) {
        f->id = (base_id + (sel & 0x1Fu)) & 0x7FFu;
        f->len = (uint8_t)(payload[0] % 9u);
    } else {
        const size_t msg = msgs[(sel & 0x3Fu) % n_msgs];
        const int a = fuzz_signal_index(msg, "AliveCounter");
        f->id = base_id + ps_can_msg_table[msg].offset;
        f->len = ps_can_msg_table[msg].length;
        if (!(sel & 0x40u)) {
            if (a >= 0) { /* 4 bits within one byte (52|4 in the DBC) */
                const ps_can_signal_info *s = &ps_can_msg_table[msg].signals[a];
                const unsigned byte = s->start / 8u, shift = s->start % 8u;
                const unsigned v = alive[msg]++ & 0x0Fu;
                if (s->length != 4 || shift > 4u) {
                    abort();
                }
                f->data[byte] = (uint8_t)((f->data[byte] & ~(0x0Fu << shift)) | (v << shift));
            }
            if (ps_can_msg_table[msg].flags & PS_CAN_MSG_F_CRC) {
                ps_can_frame_seal(f);
            }
        }
    }
}

#endif /* PS_FUZZ_FRAME_H */
