/*
 * pedalsim/can_stream.h - the CAN frame scheduler and the validating
 * receiver of pedalsim's message set (hil/pedalsim.dbc).
 *
 * What it does
 *   Transmit side (ps_can_tx): called once per loop period with the
 *   simulator's outputs of that period and a status struct, it decides which
 *   frames are due, fills them (generated codec pedalsim/can_db.h: rounded
 *   and saturated, never wrapped) and keeps the power-meter accumulators, so
 *   a receiver that misses frames loses nothing:
 *     CrankEvent:  crank revolutions, last crank event time (1/1024 s),
 *                  accumulated torque (1/32 N*m) - Bluetooth Cycling Power /
 *                  ANT+ crank-torque style, latched at each crank event;
 *     PowerAccum:  power event count, accumulated power (1 W), accumulated
 *                  energy (1 J) - ANT+ power-page style;
 *     Speed:       accumulated distance (1 mm).
 *   Receive side (ps_can_rx): validates and decodes incoming frames
 *   (Control, BrakeCommand, the App targets, TrainerStatus for the
 *   simulator; the simulator's frames for a trainer controller), counts
 *   every rejection by reason and message, and tells which messages are
 *   stale.
 *   ps_can_encode_frame() builds one protected frame of any message (for the
 *   tools and controllers that send Control, BrakeCommand, App frames).
 *
 * Schedule (deterministic, step-counter based)
 *   The tx object counts its own calls: tick = 0 on the first ps_can_tx_step
 *   after init, +1 per call; the caller calls it exactly once per loop
 *   period, also while the simulation is stopped (the heartbeat keeps
 *   going). Message m is due at tick k when
 *       k mod P(m) == Q(m) mod P(m),
 *       P(m) = GenMsgCycleTime(m) * 1000 / step_period_us   (steps, exact),
 *       Q(m) = phase_ms(m) * 1000 / step_period_us          (steps, floor),
 *   phase_ms defaulting to the DBC's GenMsgStartDelayTime, which spreads the
 *   frames so that no 1 ms step sends more than 2 (bus load: see the DBC's
 *   general comment; 17.5 % of 500 kbit/s worst case with every node).
 *   Frames come out in message-table order (ascending identifier). Nothing
 *   reads a clock: the same outputs give the same frames on every target.
 *
 * Accumulators
 *   Integrated from consecutive outputs (trapezoidal rule over each step):
 *   only when out->step is exactly the previous call's out->step + 1. Any
 *   other change of out->step (a simulator RESET, a skipped step) re-bases
 *   them without integrating, as does the first step after
 *   ps_can_tx_rebase (a re-initialised simulator whose step numbers do not
 *   show it); an unchanged out->step (stopped) adds nothing.
 *   They are never reset by a simulator RESET (only by ps_can_tx_init), so a
 *   receiver's differences stay valid across a reset. Nor does the time of
 *   CrankEvent.LastCrankEventTime go back: it is the simulation time plus an
 *   offset that grows at a re-base whose output is earlier than the last
 *   one (a RESET restarts the simulation's time at 0), so that the stream's
 *   time goes on from the last output's; 0 until the first such re-base.
 *   Roll-over is the documented modulo of each signal (e.g.
 *   LastCrankEventTime at 64 s),
 *   never a saturation. A crank event is the right crank passing top dead
 *   centre (unwrapped crank angle reaching the next multiple of 2 pi) going
 *   forward; its time and accumulated torque are interpolated linearly
 *   inside the step. AccumTorque adds each revolution's mean torque
 *   (integral of torque over crank angle / 2 pi); AccumPower adds each
 *   power event's crank work divided by the PowerAccum period (so
 *   dAccumPower / dEventCount is the mean power); AccumEnergy is the sum
 *   of the power events' crank work, floor. A revolution or power event
 *   with negative net work adds 0, as a power meter's does (ANT+ power is
 *   unsigned): the accumulators never decrease, so a receiver's unsigned
 *   difference modulo the roll-over is the increment (a decrease by one
 *   unit would read as a rise by 65535). CrankMotion.CrankPower and
 *   CrankTorque.TorqueTotal carry the signed values. So while no
 *   revolution has negative work, 2 pi times the AccumTorque total equals
 *   the crank work: the first revolution after
 *   ps_can_tx_init is a partial one (from the start angle to the first top
 *   dead centre), and until it CrankEvent carries zeros; receivers take the
 *   first crank event as their starting point, as Bluetooth and ANT+
 *   receivers do with their first two events.
 *   Torque and power are integrated as CrankTorque.TorqueTotal and
 *   CrankMotion.CrankPower can carry them: a value beyond their DBC range
 *   is limited to it and counts as a saturation (SATURATED bit), so one
 *   revolution adds at most 655.36 N*m to AccumTorque and one power event
 *   at most 8192 W to AccumPower, far inside their roll-over, and a
 *   receiver's difference never aliases.
 *   Any number of revolutions in one step counts at once (by division, not
 *   one by one). An output with a non-finite value among the ones
 *   integrated (time, crank angle, torque, power, distance), a crank angle
 *   beyond +-PS_CAN_MAX_CRANK_RAD (where 2 pi would no longer be resolved
 *   well), or an increment that overflows is skipped: nothing is
 *   integrated, it counts as a saturation (SATURATED bit), and the next
 *   step in range re-bases the accumulators as after a skipped step.
 *
 * Receive validation (ps_can_rx_accept), in this order
 *   1. identifier: an 11-bit data frame whose identifier is base + offset of
 *      a message in the receiver's accept mask; otherwise UNKNOWN_ID;
 *   2. length: exactly 8, otherwise BAD_DLC;
 *   3. Crc (messages that carry one), otherwise BAD_CRC;
 *   4. AliveCounter against the reference (the counter of the previous
 *      frame that passed steps 1..3), delta = (counter - reference) mod 16:
 *      0 -> REPEATED; 1 .. 1 + max_counter_gap -> passes; 8..15 beyond
 *      that (the counter is 1..8 behind: a late or replayed copy of an
 *      earlier frame) -> REPEATED too; the rest (2..7 with the strict
 *      default) -> SKIPPED. A gap of 6 or more leaves no SKIPPED band,
 *      one of 7 or more narrows the late band to 2 + max_counter_gap .. 15
 *      (at 14 only delta 0 is REPEATED): a 4-bit counter cannot tell a copy
 *      k behind from a sender 16 - k ahead. The first frame, and the first frame after the
 *      message went stale (before any frame was accepted: after the
 *      reference, set by refused frames, is older than the timeout), pass
 *      with any counter (a restarted sender
 *      resynchronises at once; a sender that jumped into the late band, 8..15
 *      ahead with the strict default, is such a restart: its frames are
 *      rejected until the message goes stale);
 *   5. contents: every signal the frame carries within its DBC [min|max],
 *      a defined multiplexer value; otherwise OUT_OF_RANGE.
 *   A frame that passes steps 1..3 and is not REPEATED becomes the counter
 *   reference even when step 4 or 5 rejects it (the sender's sequence did
 *   advance: one lost frame costs one rejected frame, not a cascade), except
 *   a SKIPPED one whose contents fail step 5 as well (more likely a corrupt
 *   frame that passed the Crc by chance); a REPEATED one never does (a late
 *   or replayed frame is never executed, and the genuine next frame is
 *   still accepted). A
 *   rejected frame changes nothing else but the counters; only accepted
 *   frames make a message fresh.
 *   Limits of the protection: a random 8-byte frame on a protected
 *   identifier passes the CRC-8 with probability 1/256 and then the counter
 *   check with 1/16 (tests/test_can_stream.c measures this under a flood).
 *   The scheme detects corruption, loss, repetition and silence; it does
 *   not authenticate senders.
 *
 * Staleness rule
 *   A consumed message with a DBC PsTimeoutTime T > 0 is fresh at tick k
 *   when a frame of it was accepted at tick a with k - a <= T * 1000 /
 *   step_period_us (floor, at least 1: a step longer than T still lets
 *   the message go stale, one tick after its frame); before its first
 *   accepted frame it is stale.
 *   E.g. BrakeCommand (10 ms cycle, T = 50 ms) goes stale 51 ticks after the
 *   last good frame at 1 kHz, i.e. within 41 ms of the first missing one, so
 *   the simulator's fallback begins well inside 100 ms. Messages with T = 0
 *   are never stale once received.
 *
 * Memory and time
 *   Both objects are caller-owned, fixed size (ps_can_tx 424 bytes,
 *   ps_can_rx 1088 bytes on x86-64), no heap, no statics. ps_can_tx_step costs
 *   O(number of messages) plus the packing of the due frames, whatever the
 *   values (a crank angle is reduced exactly: at most ~2100 shift-subtract
 *   steps of ps_fmod for the largest doubles, a few for real angles);
 *   ps_can_rx_accept one table scan, one CRC and one unpack.
 *
 * Threading
 *   One instance per thread; separate instances are independent.
 */
#ifndef PEDALSIM_CAN_STREAM_H
#define PEDALSIM_CAN_STREAM_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "pedalsim/can.h"
#include "pedalsim/can_db.h"
#include "pedalsim/sim.h"

/* ---- transmit side --------------------------------------------------------- */

/* At most this many frames come out of one ps_can_tx_step (every message the
 * simulator sends due at once); size the caller's frame array with it. */
#define PS_CAN_TX_MAX_FRAMES PS_CAN_N_MSG

/* Phase value meaning "use the DBC's GenMsgStartDelayTime". */
#define PS_CAN_PHASE_DBC (-1)

/* Largest |crank angle| (rad, unwrapped) the accumulators follow: 1e12 rad
 * = 1.6e11 revolutions (3000 years at 100 rpm), where a double still
 * resolves the angle to 1.2e-4 rad. Beyond it the step is skipped
 * ("Accumulators"); CrankMotion.CrankAngle still wraps exactly. */
#define PS_CAN_MAX_CRANK_RAD 1e12

typedef struct {
    uint32_t base_id;        /* identifier of offset 0; 0 .. 0x7FF - PS_CAN_MAX_OFFSET;
                                default PS_CAN_DEFAULT_BASE_ID (0x100)               */
    uint32_t step_period_us; /* loop period in us, 1 .. 1000000; must divide every
                                sent message's cycle time (default 1000 = 1 kHz)      */
    uint32_t msg_mask;       /* bit i set = send message index i; only messages the
                                DBC has PEDALSIM send may be set (default: all of them) */
    int32_t phase_ms[PS_CAN_N_MSG]; /* per message phase 0..65535 ms, or
                                PS_CAN_PHASE_DBC (default)                           */
} ps_can_tx_config;

/* Everything the frames carry that is not in ps_outputs: supplied by the
 * caller (the Linux runner, a bare-metal port) at every step. */
typedef struct {
    uint8_t state;              /* PS_CAN_STATUS_STATE_*_CHOICE (INIT..FAULT)        */
    uint8_t model;              /* ps_model_kind                                     */
    uint8_t table;              /* PS_CAN_RUN_INFO_TABLE_*_CHOICE                     */
    uint8_t brake_mode;         /* PS_CAN_FLYWHEEL_BRAKE_MODE_*_CHOICE (OFF..FALLBACK)*/
    uint16_t fault_flags;       /* PS_CAN_STATUS_FAULT_FLAGS_*_CHOICE bits; the stream
                                   adds SATURATED itself; the signal has 12 bits:
                                   bits 12..15 are not sent                          */
    double effort_pct;          /* rider effort level in use, 0..100 %               */
    double target_cadence_rpm;  /* effort controller's cadence target, 0 = none      */
    double flywheel_rpm;        /* trainer/ergometer flywheel speed, >= 0            */
    double brake_torque_Nm;     /* brake torque the plant applies, >= 0              */
    double brake_limit_Nm;      /* plant's brake torque limit at this speed, >= 0    */
    uint32_t step_compute_mean_us; /* real-time figures over the last 100 ms; */
    uint32_t step_compute_max_us;  /* 0 when not measured (batch runs); sent
                                      saturated at 8191 us (SATURATED)      */
    uint32_t wake_latency_mean_us;
    uint32_t wake_latency_max_us;
    uint64_t overruns;          /* cumulative counts; sent modulo 65536              */
    uint64_t tx_drops;
    uint64_t rx_rejects;
} ps_can_status;

typedef struct {
    uint32_t base_id;
    uint32_t msg_mask;
    uint32_t period[PS_CAN_N_MSG]; /* steps; 0 = not sent                        */
    uint32_t phase[PS_CAN_N_MSG];  /* steps, < period                            */
    uint32_t due_in[PS_CAN_N_MSG]; /* steps until the next frame (0 = this tick):
                                      counts down, so no 64-bit division is needed */
    uint8_t alive[PS_CAN_N_MSG];   /* next alive counter per message             */
    uint64_t tick;                 /* calls since init                           */
    uint64_t frames_sent;          /* frames produced since init                 */
    uint64_t saturations;          /* signal values saturated since init         */
    bool saturated_since_status;   /* latched into the next Status frame         */
    uint8_t joint_next;            /* next JointIndex of the Joints round robin  */
    /* accumulators */
    bool have_prev;
    uint64_t prev_step;
    double prev_t_s, prev_angle_rad, prev_torque_Nm, prev_power_W, prev_distance_m;
    double next_event_angle_rad;   /* crank angle of the next crank event        */
    uint32_t crank_revs;           /* completed revolutions (mod 2^32)           */
    double last_event_t_s;         /* stream time of the last event: simulation
                                      time plus t_offset_s                     */
    double t_offset_s;             /* added to the simulation time so that the
                                      stream's time never goes back (a RESET
                                      restarts the simulation's at 0)          */
    bool have_time;                /* prev_t_s holds an output's time          */
    double rev_torque_Nm;          /* torque sum of the revolution in progress
                                      (signed: work / 2 pi since the last event) */
    double event_torque_Nm;        /* AccumTorque latched at the last event
                                      (wrapped modulo 2048 N*m; never decreases) */
    double energy_J;               /* crank work since init (signed)             */
    double event_energy_J;         /* energy_J at the last power event           */
    double counted_energy_J;       /* AccumEnergy / AccumPower: each power
                                      event's crank work, a negative one as 0    */
    double distance_m;             /* distance since init                        */
    uint32_t power_events;         /* PowerAccum events since init               */
} ps_can_tx;

/* The defaults above. Cannot fail (a NULL cfg is ignored). */
void ps_can_tx_config_default(ps_can_tx_config *cfg);

/* Validates cfg and starts a schedule at tick 0 with zero accumulators.
 * Returns PS_OK; PS_ERR_ARG for NULL pointers; PS_ERR_RANGE for a base
 * identifier that does not fit 11 bits with the whole message set, a step
 * period out of range or not dividing a sent message's cycle time, a phase
 * out of range, or a mask bit of a message the simulator does not send.
 * The whole configuration is checked before anything is written: on an
 * error *tx is left as it was (a running transmitter keeps its schedule,
 * counters and accumulators). */
int ps_can_tx_init(ps_can_tx *tx, const ps_can_tx_config *cfg);

/* One loop period: integrates the accumulators from out, then writes the
 * frames due at this tick to frames[0..*n_frames-1] (capacity must be at
 * least PS_CAN_TX_MAX_FRAMES) and advances the tick. Each frame is complete:
 * identifier, len 8, payload, alive counter, Crc. Returns PS_OK, PS_ERR_ARG
 * for NULL pointers or a capacity below PS_CAN_TX_MAX_FRAMES (then nothing
 * changes). Non-finite outputs are sent as the signal's start value and
 * saturated ones as the nearest limit; both raise the SATURATED fault bit of
 * the next Status frame and count in tx->saturations - never an error, the
 * stream keeps going. The crank angle (CrankMotion.CrankAngle) wraps
 * modulo 360 degrees for every finite value, reduced exactly (it is never
 * saturated); a non-finite angle sends 0 and counts as non-finite. */
int ps_can_tx_step(ps_can_tx *tx, const ps_outputs *out, const ps_can_status *st,
                   ps_can_frame *frames, size_t capacity, size_t *n_frames);

/* The simulator was re-initialised (its outputs start again): the next
 * ps_can_tx_step re-bases the accumulators from its outputs without
 * integrating, whatever their step number, as after a skipped step. The
 * step-number rule alone misses a re-initialisation that lands on the
 * previous step number or the one after it (a RESET and START within the
 * first steps). Nothing else changes; a NULL tx is ignored. */
void ps_can_tx_rebase(ps_can_tx *tx);

/* The last Status frame of a stream, sent out of schedule when the
 * simulator stops for good (end of its run, a signal, a fault), so that a
 * supervising receiver learns it at once instead of by the 500 ms timeout.
 * st->state must be STOPPED or FAULT; out is the last step's outputs (its
 * SimTime goes in the frame). The frame uses and advances Status's alive
 * counter, so a receiver sees an unbroken sequence; the schedule (tick,
 * due times) does not move. Returns PS_OK; PS_ERR_ARG for NULL pointers;
 * PS_ERR_STATE when the stream does not send Status (msg_mask);
 * PS_ERR_RANGE for another state (nothing is written then). */
int ps_can_tx_final_status(ps_can_tx *tx, const ps_outputs *out, const ps_can_status *st,
                           ps_can_frame *f);

/* ---- receive side ------------------------------------------------------------- */

/* Rejection reasons (index of the counters). */
typedef enum {
    PS_CAN_RX_UNKNOWN_ID = 0, /* not an 11-bit data frame of an accepted message */
    PS_CAN_RX_BAD_DLC,        /* length other than 8                            */
    PS_CAN_RX_BAD_CRC,        /* Crc mismatch                                   */
    PS_CAN_RX_REPEATED,       /* alive counter equal to or behind the reference */
    PS_CAN_RX_SKIPPED,        /* alive counter jumped by more than allowed      */
    PS_CAN_RX_OUT_OF_RANGE,   /* a signal outside [min|max] / undefined mux     */
    PS_CAN_RX_N_REASON
} ps_can_rx_reason;

/* Node masks for ps_can_rx_config.accept_mask: the messages the DBC lists
 * each node as a receiver of (generated from the DBC's receiver lists). */
#define PS_CAN_RX_MASK_SIMULATOR PS_CAN_RX_MASK_PEDALSIM

typedef struct {
    uint32_t base_id;        /* as ps_can_tx_config.base_id                      */
    uint32_t step_period_us; /* the receiver's tick, 1 .. 1000000 us             */
    uint32_t accept_mask;    /* bit i set = consume message index i (e.g.
                                PS_CAN_RX_MASK_PEDALSIM / PS_CAN_RX_MASK_TRAINER) */
    uint8_t max_counter_gap; /* lost frames tolerated between two accepted ones:
                                0 (default, strict: any skip rejects) .. 14      */
} ps_can_rx_config;

typedef struct {
    uint32_t accepted;                    /* frames accepted                     */
    uint32_t rejected[PS_CAN_RX_N_REASON]; /* frames rejected, by reason          */
    uint32_t resyncs;                     /* first frames / frames after staleness
                                             accepted without counter check      */
    uint32_t lost;                        /* frames missing before accepted ones:
                                             the counter gaps max_counter_gap
                                             tolerated (0 when strict)           */
} ps_can_rx_msg_stats;

typedef struct {
    uint32_t base_id;
    uint32_t accept_mask;
    uint8_t max_counter_gap;
    uint32_t timeout[PS_CAN_N_MSG];      /* steps; 0 = no timeout                  */
    bool have[PS_CAN_N_MSG];             /* a frame was accepted (ever)           */
    uint8_t last_alive[PS_CAN_N_MSG];    /* counter reference                     */
    bool have_ref[PS_CAN_N_MSG];         /* last_alive is valid                   */
    uint64_t ref_tick[PS_CAN_N_MSG];     /* tick at which last_alive was set       */
    uint64_t last_tick[PS_CAN_N_MSG];    /* tick of the last accepted frame        */
    ps_can_rx_msg_stats msg[PS_CAN_N_MSG];
    uint32_t unknown;                    /* UNKNOWN_ID rejections (no message)    */
    uint32_t rejected_total;             /* all rejections, every reason          */
} ps_can_rx;

/* The defaults above (accept mask PS_CAN_RX_MASK_PEDALSIM). Cannot fail. */
void ps_can_rx_config_default(ps_can_rx_config *cfg);

/* Returns PS_OK, PS_ERR_ARG for NULL, PS_ERR_RANGE for a bad base identifier,
 * step period, counter gap or a mask bit beyond PS_CAN_N_MSG. */
int ps_can_rx_init(ps_can_rx *rx, const ps_can_rx_config *cfg);

/* Validates one received frame at the receiver's tick `tick` (its own step
 * counter, non-decreasing). On acceptance returns PS_OK, sets *msg to the
 * message index and *phys to the decoded physical values (the union member
 * of that message; signals of other multiplexer values are 0). On rejection
 * returns, with the reason counted and nothing else changed but the
 * counter reference (a frame that passed steps 1..3, "Receive validation"):
 *   PS_ERR_UNKNOWN  UNKNOWN_ID      PS_ERR_LENGTH   BAD_DLC
 *   PS_ERR_CRC      BAD_CRC         PS_ERR_STALE    REPEATED or SKIPPED
 *   PS_ERR_RANGE    OUT_OF_RANGE
 * *msg is set to the message index for every reason but UNKNOWN_ID
 * (PS_CAN_N_MSG then). PS_ERR_ARG for NULL pointers (nothing counted).
 * reason (may be NULL) receives the ps_can_rx_reason of a rejection. */
int ps_can_rx_accept(ps_can_rx *rx, const ps_can_frame *f, uint64_t tick, size_t *msg,
                     ps_can_db_phys *phys, ps_can_rx_reason *reason);

/* True when message index msg is consumed and fresh at tick (rule above). */
bool ps_can_rx_is_fresh(const ps_can_rx *rx, size_t msg, uint64_t tick);

/* Forgets the alive-counter reference of every message in msg_mask: its
 * next frame is accepted whatever its counter (a resync, counted), as after
 * the message's timeout. For a receiver whose tick stands still while the
 * sender is silent (a tick counted in the sender's own frames) and whose
 * own clock says the sender fell silent: a restarted sender, which counts
 * from 0 again, is then accepted at once instead of being rejected as
 * REPEATED until its counter passes the old one. Freshness and the
 * counters are kept. NULL: nothing. */
void ps_can_rx_forget_counters(ps_can_rx *rx, uint32_t msg_mask);

/* Bit i set = consumed message i has a timeout and is stale at tick. */
uint32_t ps_can_rx_stale_mask(const ps_can_rx *rx, uint64_t tick);

/* Rejections of one reason summed over all messages (UNKNOWN_ID included);
 * 0 for an invalid reason. */
uint32_t ps_can_rx_rejected(const ps_can_rx *rx, ps_can_rx_reason reason);

/* Short name of a reason ("unknown id", "bad dlc", ...); "?" when invalid. */
const char *ps_can_rx_reason_name(ps_can_rx_reason reason);

/* ---- building one frame --------------------------------------------------------- */

/* Encodes message index msg from physical values into a complete frame:
 * identifier base_id + offset, len 8, payload (rounded and saturated),
 * AliveCounter = alive mod 16, Crc when the message has one.
 * Returns a non-negative set of PS_CAN_ENC_* flags (0 = every value exact
 * within its resolution; PS_CAN_ENC_SATURATED / PS_CAN_ENC_NONFINITE when a
 * value was clamped or replaced - the frame is still valid), or PS_ERR_ARG
 * for NULL pointers / a bad index / a base identifier out of range. */
int ps_can_encode_frame(size_t msg, uint32_t base_id, const ps_can_db_phys *phys,
                        uint8_t alive, ps_can_frame *f);

#endif /* PEDALSIM_CAN_STREAM_H */
