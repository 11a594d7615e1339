/*
 * pedalsim/can.h - a classic CAN frame and the end-to-end protection of
 * pedalsim's message set.
 *
 * What it does
 *   ps_can_frame is the core's CAN frame (same fields and meaning as Linux
 *   struct can_frame: identifier, length 0..8, payload). The helpers place
 *   and check the two protection fields every pedalsim message carries at a
 *   fixed position (hil/pedalsim.dbc; the codec generator rejects a DBC that
 *   puts them elsewhere):
 *
 *     AliveCounter  4 bits, bits 52..55 = high nibble of data[6]; +1 modulo
 *                   16 at each transmission of that message.
 *     Crc           data[7] = CRC-8 SAE J1850 (pedalsim/crc8.h) over
 *                   { id & 0xFF, (id >> 8) & 0x07, data[0], ..., data[6] }:
 *                   the 11-bit identifier as two bytes, low byte first,
 *                   then payload bytes 0..6 (the alive counter included).
 *                   Only messages whose DBC entry has a Crc signal carry it
 *                   (all but Joints).
 *
 *   Covering the identifier means a frame copied to another identifier (or
 *   sent for another base identifier) fails the check.
 *
 * Memory and time
 *   No state; a few byte operations per call. Freestanding, reentrant.
 */
#ifndef PEDALSIM_CAN_H
#define PEDALSIM_CAN_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#define PS_CAN_MAX_DLC 8u
#define PS_CAN_SFF_MASK 0x7FFu          /* 11-bit identifier                     */
#define PS_CAN_EFF_FLAG 0x80000000u     /* same flag bits as Linux can_id; frames */
#define PS_CAN_RTR_FLAG 0x40000000u     /* carrying them are not pedalsim frames  */
#define PS_CAN_ERR_FLAG 0x20000000u

/* Fixed positions of the protection fields (checked against the DBC by
 * hil/tools/dbcgen.py). */
#define PS_CAN_ALIVE_START_BIT 52u
#define PS_CAN_ALIVE_BITS 4u
#define PS_CAN_ALIVE_MODULO 16u
#define PS_CAN_CRC_BYTE 7u

typedef struct ps_can_frame {
    uint32_t id;     /* 11-bit identifier; flag bits as PS_CAN_*_FLAG        */
    uint8_t len;     /* data length code 0..8                                 */
    uint8_t data[8]; /* payload; bytes at and beyond len are 0 when built here */
} ps_can_frame;

/* Sets id, len and zeroes the payload. Returns PS_OK, or PS_ERR_ARG for a
 * NULL frame, an identifier beyond 11 bits or len > 8. */
int ps_can_frame_init(ps_can_frame *f, uint32_t id, uint8_t len);

/* True when the frame is a plain 11-bit data frame (no EFF/RTR/ERR flag). */
bool ps_can_frame_is_sff_data(const ps_can_frame *f);

/* The alive counter of data[6] (0..15). */
uint8_t ps_can_frame_alive(const ps_can_frame *f);

/* Writes the alive counter (taken modulo 16) into data[6]'s high nibble,
 * leaving its low nibble alone. */
void ps_can_frame_set_alive(ps_can_frame *f, uint8_t alive);

/* CRC-8 SAE J1850 over the identifier and data[0..6] as described above.
 * Only the identifier's low 11 bits are used. */
uint8_t ps_can_frame_crc(const ps_can_frame *f);

/* Writes ps_can_frame_crc() into data[7]. */
void ps_can_frame_seal(ps_can_frame *f);

/* True when data[7] equals ps_can_frame_crc(). */
bool ps_can_frame_crc_ok(const ps_can_frame *f);

/* Forward distance from alive counter `from` to `to` modulo 16 (0..15):
 * 1 = the next frame, 0 = repeated, k > 1 = k - 1 frames missing. */
uint8_t ps_can_alive_delta(uint8_t from, uint8_t to);

/* Deltas from this on are read as "behind": the counter of a frame 1..8
 * older than the reference (a late or replayed copy), not as 7..14 lost
 * frames (ps_can_rx_accept, can_stream.h). */
#define PS_CAN_ALIVE_BEHIND 8u

#endif /* PEDALSIM_CAN_H */
