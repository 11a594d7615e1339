/* can_rx.c - the validating receiver of the CAN stream: identifier, length,
 * Crc, alive counter, contents; counters by reason; staleness.
 * See pedalsim/can_stream.h ("Receive validation", "Staleness rule"). */
#include "pedalsim/can_stream.h"

#include "pedalsim/error.h"

#define MAX_STEP_US 1000000u
#define MAX_GAP 14u

static const char *const reason_names[PS_CAN_RX_N_REASON] = {
    "unknown id", "bad dlc", "bad crc", "repeated counter", "skipped counter", "out of range",
};

const char *ps_can_rx_reason_name(ps_can_rx_reason reason)
{
    if ((unsigned)reason >= (unsigned)PS_CAN_RX_N_REASON) {
        return "?";
    }
    return reason_names[reason];
}

void ps_can_rx_config_default(ps_can_rx_config *cfg)
{
    if (cfg == NULL) {
        return;
    }
    cfg->base_id = PS_CAN_DEFAULT_BASE_ID;
    cfg->step_period_us = 1000u;
    cfg->accept_mask = PS_CAN_RX_MASK_PEDALSIM;
    cfg->max_counter_gap = 0;
}

int ps_can_rx_init(ps_can_rx *rx, const ps_can_rx_config *cfg)
{
    size_t i, r;
    const uint32_t all = (1u << PS_CAN_N_MSG) - 1u;
    if (rx == NULL || cfg == NULL) {
        return PS_ERR_ARG;
    }
    if (cfg->base_id > PS_CAN_SFF_MASK - PS_CAN_MAX_OFFSET || cfg->step_period_us == 0u ||
        cfg->step_period_us > MAX_STEP_US || cfg->max_counter_gap > MAX_GAP ||
        (cfg->accept_mask & ~all) != 0u) {
        return PS_ERR_RANGE;
    }
    rx->base_id = cfg->base_id;
    rx->accept_mask = cfg->accept_mask;
    rx->max_counter_gap = cfg->max_counter_gap;
    rx->unknown = 0;
    rx->rejected_total = 0;
    for (i = 0; i < PS_CAN_N_MSG; i++) {
        uint32_t t_us = (uint32_t)ps_can_msg_table[i].timeout_ms * 1000u;
        uint32_t t = t_us / cfg->step_period_us;
        rx->timeout[i] = (t_us != 0u && t == 0u) ? 1u : t;
        rx->have[i] = false;
        rx->have_ref[i] = false;
        rx->last_alive[i] = 0;
        rx->last_tick[i] = 0;
        rx->ref_tick[i] = 0;
        rx->msg[i].accepted = 0;
        rx->msg[i].resyncs = 0;
        rx->msg[i].lost = 0;
        for (r = 0; r < (size_t)PS_CAN_RX_N_REASON; r++) {
            rx->msg[i].rejected[r] = 0;
        }
    }
    return PS_OK;
}

static bool fresh(const ps_can_rx *rx, size_t i, uint64_t tick)
{
    if (!rx->have[i]) {
        return false;
    }
    if (rx->timeout[i] == 0u || tick <= rx->last_tick[i]) {
        return true;
    }
    return tick - rx->last_tick[i] <= (uint64_t)rx->timeout[i];
}

/* The counter reference is within the message's timeout (timeout 0: always). */
static bool ref_fresh(const ps_can_rx *rx, size_t i, uint64_t tick)
{
    if (rx->timeout[i] == 0u || tick <= rx->ref_tick[i]) {
        return true;
    }
    return tick - rx->ref_tick[i] <= (uint64_t)rx->timeout[i];
}

bool ps_can_rx_is_fresh(const ps_can_rx *rx, size_t msg, uint64_t tick)
{
    if (rx == NULL || msg >= PS_CAN_N_MSG || (rx->accept_mask & (1u << msg)) == 0u) {
        return false;
    }
    return fresh(rx, msg, tick);
}

void ps_can_rx_forget_counters(ps_can_rx *rx, uint32_t msg_mask)
{
    size_t i;
    if (rx == NULL) {
        return;
    }
    for (i = 0; i < PS_CAN_N_MSG; i++) {
        if ((msg_mask & (1u << i)) != 0u) {
            rx->have_ref[i] = false;
        }
    }
}

uint32_t ps_can_rx_stale_mask(const ps_can_rx *rx, uint64_t tick)
{
    uint32_t mask = 0;
    size_t i;
    if (rx == NULL) {
        return 0;
    }
    for (i = 0; i < PS_CAN_N_MSG; i++) {
        if ((rx->accept_mask & (1u << i)) != 0u && rx->timeout[i] != 0u && !fresh(rx, i, tick)) {
            mask |= 1u << i;
        }
    }
    return mask;
}

uint32_t ps_can_rx_rejected(const ps_can_rx *rx, ps_can_rx_reason reason)
{
    uint32_t n = 0;
    size_t i;
    if (rx == NULL || (unsigned)reason >= (unsigned)PS_CAN_RX_N_REASON) {
        return 0;
    }
    for (i = 0; i < PS_CAN_N_MSG; i++) {
        n += rx->msg[i].rejected[reason];
    }
    if (reason == PS_CAN_RX_UNKNOWN_ID) {
        n += rx->unknown;
    }
    return n;
}

static int reject(ps_can_rx *rx, size_t i, ps_can_rx_reason why, ps_can_rx_reason *reason)
{
    static const int codes[PS_CAN_RX_N_REASON] = {
        PS_ERR_UNKNOWN, PS_ERR_LENGTH, PS_ERR_CRC, PS_ERR_STALE, PS_ERR_STALE, PS_ERR_RANGE,
    };
    if (i < PS_CAN_N_MSG) {
        rx->msg[i].rejected[why]++;
    } else {
        rx->unknown++;
    }
    rx->rejected_total++;
    if (reason != NULL) {
        *reason = why;
    }
    return codes[why];
}

/* Index of the accepted message with this identifier, PS_CAN_N_MSG if none. */
static size_t lookup(const ps_can_rx *rx, const ps_can_frame *f)
{
    size_t i;
    uint32_t off;
    if (!ps_can_frame_is_sff_data(f) || f->id < rx->base_id ||
        f->id - rx->base_id > PS_CAN_MAX_OFFSET) {
        return PS_CAN_N_MSG;
    }
    off = f->id - rx->base_id;
    for (i = 0; i < PS_CAN_N_MSG; i++) {
        if (ps_can_msg_table[i].offset == off) {
            return (rx->accept_mask & (1u << i)) != 0u ? i : PS_CAN_N_MSG;
        }
    }
    return PS_CAN_N_MSG;
}

int ps_can_rx_accept(ps_can_rx *rx, const ps_can_frame *f, uint64_t tick, size_t *msg,
                     ps_can_db_phys *phys, ps_can_rx_reason *reason)
{
    size_t i;
    uint8_t alive, delta = 1u;
    bool resync;
    ps_can_db_phys ph; /* decoded here: *phys changes only on acceptance */
    if (rx == NULL || f == NULL || msg == NULL || phys == NULL) {
        return PS_ERR_ARG;
    }
    i = lookup(rx, f);
    *msg = i;
    if (i == PS_CAN_N_MSG) {
        return reject(rx, i, PS_CAN_RX_UNKNOWN_ID, reason);
    }
    if (f->len != ps_can_msg_table[i].length) {
        return reject(rx, i, PS_CAN_RX_BAD_DLC, reason);
    }
    if ((ps_can_msg_table[i].flags & PS_CAN_MSG_F_CRC) != 0u && !ps_can_frame_crc_ok(f)) {
        return reject(rx, i, PS_CAN_RX_BAD_CRC, reason);
    }
    alive = ps_can_frame_alive(f);
    /* no reference, or the message stale; before its first accepted frame,
     * a reference set only by refused frames (out of range) older than the
     * timeout: it no longer holds a restarted sender's counter back */
    resync = !rx->have_ref[i] || (rx->have[i] ? !fresh(rx, i, tick) : !ref_fresh(rx, i, tick));
    if (!resync) {
        delta = ps_can_alive_delta(rx->last_alive[i], alive);
        /* 0, or behind the reference (8..15 beyond the tolerated gap): a
         * repeated or late copy; it must not become the reference, or the
         * genuine next frame would be rejected and a replayed one accepted */
        if (delta == 0u || (delta >= PS_CAN_ALIVE_BEHIND && delta > 1u + rx->max_counter_gap)) {
            return reject(rx, i, PS_CAN_RX_REPEATED, reason);
        }
        if (delta > 1u + rx->max_counter_gap) {
            /* the sender advanced past lost frames: the reference moves on,
             * unless the contents are invalid too (more likely a chance
             * Crc pass of a corrupt frame than a genuine one) */
            if (ps_can_db_decode(i, f->data, f->len, &ph) == PS_OK) {
                rx->last_alive[i] = alive;
                rx->ref_tick[i] = tick;
            }
            return reject(rx, i, PS_CAN_RX_SKIPPED, reason);
        }
    }
    rx->last_alive[i] = alive;
    rx->ref_tick[i] = tick;
    rx->have_ref[i] = true;
    if (ps_can_db_decode(i, f->data, f->len, &ph) != PS_OK) {
        return reject(rx, i, PS_CAN_RX_OUT_OF_RANGE, reason);
    }
    *phys = ph;
    if (resync) {
        rx->msg[i].resyncs++;
    } else {
        rx->msg[i].lost += (uint32_t)delta - 1u; /* a tolerated gap */
    }
    rx->msg[i].accepted++;
    rx->have[i] = true;
    rx->last_tick[i] = tick;
    return PS_OK;
}
