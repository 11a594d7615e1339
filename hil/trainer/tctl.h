/*
 * tctl.h - the reference smart-trainer controller of ps-trainer
 * (hil/trainer): frames in, frames out, no I/O, no clock of its own.
 *
 * What it does
 *   Consumes the simulator's frames (hil/pedalsim.dbc: CrankTorque,
 *   CrankMotion, Flywheel, CrankEvent, Speed, Status) and the training
 *   application's (AppErg, AppSim, AppResistance, AppUser), each validated
 *   by the core's receiver (pedalsim/can_stream.h: length, Crc, alive
 *   counter, ranges; a frame it refuses, or one of a message this node
 *   does not consume, is counted in rejected, by reason in rx, the last
 *   reason in rx_reason; up to PS_TCTL_COUNTER_GAP lost frames between two
 *   accepted ones are tolerated - a frame lost on the bus costs one control
 *   step, refusing the next ones would cost more - and counted in
 *   rx.msg[].lost, more are a skip the receiver refuses), and answers every
 *   accepted CrankMotion frame with one
 *   BrakeCommand (TORQUE, the flywheel torque of the control law; 10 ms,
 *   the DBC cycle) and every 10th with a TrainerStatus (100 ms), sent just
 *   before that BrakeCommand.
 *
 * Modes (ANT+ FE-C / FTMS semantics), from the command line or the App
 * messages (receiving AppErg selects ERG, AppSim SIM, AppResistance
 * RESISTANCE; a target held while the App message is stale, AppStale = 1):
 *   ERG         target power, 0.25 W resolution: pedalsim/trainer_ctl.h ERG
 *               law (ramp, low-cadence guard, stall release, P/omega
 *               feed-forward, power matching on the crank power the
 *               simulator streams) - TrainerStatus.SpiralGuard reports the
 *               guard / release;
 *   SIM         grade 0.01 %, Crr, Cd*A*rho, wind, user masses: the road
 *               physics of pedalsim/trainer.h with inertia emulation;
 *   RESISTANCE  fixed level, % of trainer_brake_max_Nm;
 *   AppUser     road mass = RiderMass + BikeMass, both within the
 *               PS_TCTL_*_KG ranges below; otherwise the frame is a counted
 *               rejection (rejected, user_rejected) and changes nothing
 *               (never a partial total);
 *   AppSim      a road that ps_road_check refuses (a grade beyond
 *               +-100 %, which the DBC's range allows) is a counted
 *               rejection (rejected, road_rejected) that changes nothing;
 *   TORQUE      a fixed flywheel torque (a test mode);
 *   OFF         0.
 *   Measurements: cadence (CrankMotion), flywheel speed and the plant's
 *   torque limit (Flywheel), per-revolution crank power from the CrankEvent
 *   accumulators: P = 2 pi dAccumTorque / dLastCrankEventTime over the
 *   revolutions completed since the previous control step (roll-over of
 *   each counter handled modulo its range). A CrankEvent that carries the
 *   zeros of "no event yet" (a sender that starts or restarts) is only a
 *   new starting point; so is one whose revolution comes
 *   PS_TCTL_EVENT_SPAN_US (60 s) or more of bus time or of the caller's
 *   clock after the starting point's (LastCrankEventTime wraps every 64 s:
 *   a revolution slower than 1 rpm, or a minute without CrankEvent, would
 *   measure a time modulo 64 s). An implausible difference is a counted rejection
 *   (rejected, and ev_too_fast / ev_too_strong), the event becoming the
 *   new starting point and the last good measurement staying in use:
 *   revolutions faster than PS_TCTL_MAX_CADENCE_RPM (dRevolutions * 60 s
 *   over dLastCrankEventTime, a zero time included), or a mean power above
 *   PS_ERG_MAX_W (no rider holds 4 kW over a revolution; a decrease of
 *   AccumTorque, which wraps to nearly 2048 N*m, reads as such too: the
 *   simulator never sends one, its revolutions of negative work add 0,
 *   pedalsim/can_stream.h, so there such a revolution measures 0 W).
 *
 * Time
 *   Control time is bus time: each accepted CrankMotion frame advances it by
 *   its 10-ms cycle, so the controller computes the same commands from the
 *   same frames however late they arrive (what makes lock-step sessions
 *   reproducible, run_hil.h). The fail-safe uses the caller's clock (wall
 *   time on a bus, the log's timestamps in a replay).
 *
 * Fail-safe (the documented rule)
 *   When no CrankMotion frame has been accepted for sim_timeout_ms (default
 *   100 ms, twice the message's 50-ms PsTimeoutTime) of the caller's clock,
 *   the controller cannot measure the rider any more: it enters FAILSAFE -
 *   the laws' state (ERG ramp, integrator, filters) is cleared, and every
 *   100 ms it sends BrakeCommand TORQUE 0 N*m (brake released: a brake
 *   without feedback can neither stall nor overload a rider) with a
 *   TrainerStatus FailSafe = 1, SimStale = 1. The next accepted CrankMotion
 *   leaves FAILSAFE; ERG then ramps up again from the measured power,
 *   which was cleared with the rest: from about 0 W, or from the first
 *   revolution measured after the gap. Bus time stands still while the
 *   simulator is silent, so entering FAILSAFE by this timeout also forgets
 *   every message's alive-counter reference (ps_can_rx_forget_counters): a
 *   restarted runner, whose counters start at 0 again, is accepted at once
 *   (it was refused as "repeated counter" until its counters passed the
 *   old ones, up to 0.5 s of fail-safe).
 *   ERG and SIM compute the torque from the flywheel speed: while no
 *   Flywheel frame has been accepted yet, or none for sim_timeout_ms of the
 *   caller's clock, their steps command 0 N*m (brake released; without a
 *   speed ERG would divide by its 1-rad/s floor and ask the brake maximum)
 *   with their state cleared, TrainerStatus SimStale = 1 (FailSafe stays 0:
 *   CrankMotion comes), counted in flywheel_missing; TORQUE, RESISTANCE and
 *   OFF need no speed.
 *   The simulator's own word counts too: an accepted Status with State
 *   STOPPED or FAULT (a paused simulation, or the last frame of a stopped
 *   runner, pedalsim/can_stream.h ps_can_tx_final_status) enters FAILSAFE
 *   at once - TrainerStatus FailSafe = 1, SimStale = 0 and BrakeCommand
 *   0 N*m in answer to that frame, then the keep-alive every 100 ms -
 *   and holds it while the simulator stays stopped, CrankMotion or not.
 *   A Status with another state (RUNNING after a START) lets the next
 *   accepted CrankMotion leave FAILSAFE.
 *
 * Memory: ps_tctl is about 1.9 kB (1888 bytes on x86-64), caller-owned;
 * nothing is allocated.
 */
#ifndef PS_TCTL_H
#define PS_TCTL_H

#include <stddef.h>
#include <stdint.h>

#include "pedalsim/can.h"
#include "pedalsim/can_stream.h"
#include "pedalsim/trainer.h"
#include "pedalsim/trainer_ctl.h"

#define PS_TCTL_MAX_OUT 2     /* frames one call can produce            */
#define PS_TCTL_CYCLE_US 10000u /* CrankMotion / BrakeCommand cycle       */
/* Plausibility of a CrankEvent difference: the highest cadence of a
 * revolution (TrainerStatus.MeasuredCadence's range, the ERG guard's). */
#define PS_TCTL_MAX_CADENCE_RPM 250.0
/* LastCrankEventTime wraps every 64 s: a difference between events this far
 * apart in bus time or on the caller's clock is ambiguous (tctl.h
 * "Measurements"), us. */
#define PS_TCTL_EVENT_SPAN_US 60000000u
/* AliveCounter gap the receiver tolerates: lost frames between two
 * accepted ones (pedalsim/can_stream.h max_counter_gap; the DBC's strict
 * rule is 0). */
#define PS_TCTL_COUNTER_GAP 3
/* Masses accepted from AppUser and the command line, kg: those the
 * simulator's plant takes too (pedalsim/trainer_ctl.h ps_app_user_ok). */
#define PS_TCTL_RIDER_MIN_KG PS_APP_USER_RIDER_MIN_KG
#define PS_TCTL_RIDER_MAX_KG PS_APP_USER_RIDER_MAX_KG
#define PS_TCTL_BIKE_MAX_KG PS_APP_USER_BIKE_MAX_KG
/* BrakeCommand.BrakeTorque's DBC maximum, N*m: the commanded torque never
 * exceeds it, also for a plant whose trainer_brake_max_Nm (up to 1000) is
 * larger (the law's limit, so ERG's anti-windup sees the bound too). */
#define PS_TCTL_MAX_TORQUE_NM 655.35

typedef struct {
    uint32_t base_id;           /* identifier base (0x100)                     */
    int mode;                   /* PS_BRAKE_* at start                         */
    ps_brake_cmd cmd;           /* targets at start (road masses included)     */
    ps_trainer_params tp;       /* plant model the laws assume                 */
    ps_erg_params ep;
    double axle_inertia_kgm2;   /* flywheel at the axle, for SIM               */
    double sim_timeout_ms;      /* fail-safe after this long without CrankMotion */
} ps_tctl_config;

/* Defaults: ERG 200 W, the parameter defaults, I_fw = 2.3225 kg*m^2 (the
 * trainer model's trainer_inertia_kgm2; direct drive, no rear wheel), road
 * masses 75 + 10 kg (FE-C defaults), fail-safe 100 ms. */
void ps_tctl_config_default(ps_tctl_config *c);

typedef struct {
    ps_tctl_config cfg;
    ps_can_rx rx;
    ps_brake_ctl law;
    ps_brake_cmd cmd;           /* mode and targets in use                     */
    uint64_t tick;              /* accepted CrankMotion frames                 */
    int64_t last_motion_ns;     /* caller's clock at the last one              */
    int have_motion;
    int failsafe;               /* in FAILSAFE (stale or simulator stopped)    */
    int stale;                  /* the simulator's CrankMotion is stale        */
    int sim_stopped;            /* the last Status said STOPPED or FAULT       */
    int64_t next_failsafe_ns;   /* next fail-safe keep-alive                   */
    /* latest measurements */
    double cadence_rpm, crank_power_W, torque_Nm, flywheel_rad_s, limit_Nm, brake_actual_Nm;
    double speed_m_s;
    int have_flywheel;
    int64_t last_flywheel_ns;   /* caller's clock at the last Flywheel          */
    int flywheel_stale;         /* ERG / SIM with no Flywheel yet, or none for
                                   sim_timeout_ms: the brake released
                                   (Fail-safe)                                */
    /* crank-event accumulators (raw units) */
    int have_event;
    uint32_t ev_revs, ev_time, ev_torque;
    uint64_t ev_tick;           /* bus time and caller's clock of the starting point */
    int64_t ev_ns;
    double rev_power_W;         /* mean power of the revolutions of the last update */
    int rev_new;
    double rev_time_s;
    /* output */
    double out_torque_Nm;       /* last commanded flywheel torque              */
    uint8_t alive_brake, alive_status;
    /* counters */
    uint64_t frames_in, rejected, brake_sent, status_sent, app_frames;
    uint64_t ev_too_fast;       /* CrankEvents rejected: above PS_TCTL_MAX_CADENCE_RPM */
    uint64_t ev_too_strong;     /* ... a revolution above PS_ERG_MAX_W          */
    uint64_t user_rejected;     /* AppUser frames with masses out of range      */
    uint64_t road_rejected;     /* AppSim frames whose road ps_road_check refuses
                                   (a grade beyond +-100 %, in DBC range)       */
    ps_can_rx_reason rx_reason; /* the receiver's reason for the last frame it
                                   rejected (rx.rejected_total counts them)     */
    uint64_t clamped;           /* frames sent with a value outside its DBC
                                   signal's range, sent as the nearest limit
                                   (e.g. MeasuredCadence above 250 rpm)         */
    uint64_t failsafes;         /* FAILSAFE entries on stale CrankMotion        */
    uint64_t flywheel_missing;  /* ERG / SIM steps released for want of a fresh
                                   Flywheel frame                              */
    uint64_t sim_stops;         /* ... on a Status STOPPED / FAULT              */
} ps_tctl;

/* Validates the configuration (modes, targets, parameters). PS_OK,
 * PS_ERR_ARG, PS_ERR_RANGE, PS_ERR_NONFINITE. */
int ps_tctl_init(ps_tctl *t, const ps_tctl_config *cfg);

/* One received frame at the caller's clock now_ns. Writes the frames to
 * send to out[0..*n_out-1] (capacity PS_TCTL_MAX_OUT). Returns PS_OK
 * (also for frames it rejects or ignores: counted), PS_ERR_ARG for NULL. */
int ps_tctl_frame(ps_tctl *t, const ps_can_frame *f, int64_t now_ns, ps_can_frame *out,
                  size_t *n_out);

/* The fail-safe clock: call it at least every 10 ms of the caller's clock
 * (and before each frame in a replay). Enters FAILSAFE when due and sends
 * its keep-alive frames. Returns PS_OK, PS_ERR_ARG. */
int ps_tctl_poll(ps_tctl *t, int64_t now_ns, ps_can_frame *out, size_t *n_out);

/* Whether the App targets are stale at the present bus time. */
int ps_tctl_app_stale(const ps_tctl *t);

#endif /* PS_TCTL_H */
