/*
 * run_hil.h - the hardware-in-the-loop parts of `pedalsim run`
 * (targets/linux): the simulated trainer (run_trainer.h), the scenario
 * player (scenario_file.h) and lock-step pacing against an external
 * controller. ps_run (run.h) holds one ps_run_hil; the period's hooks are
 * declared in run.h.
 *
 * Scenario player (run_scenario.c)
 *   At the start of every period, before receiving: applies the events due
 *   at this period (scenario_file.h "TIME"), advances the rider ramps, and
 *   sends the training-application frames (AppErg / AppSim /
 *   AppResistance / AppUser, ps_can_encode_frame: alive counter per message,
 *   Crc) - at the event and then every 1000 ms (their GenMsgCycleTime), so
 *   they never go stale at the controller (PsTimeoutTime 5 s). Run control
 *   events go through ps_run_state_control exactly like Control frames.
 *   Nothing is allocated; the frames go out through the CAN backend (and
 *   into the candump log with log:).
 *
 * Lock-step pacing (--lockstep MS, run_lockstep.c)
 *   For an external controller (socketcan only): after every period that
 *   sent CrankMotion, the runner waits - at most MS ms of wall time - until
 *   the receiver accepts a BrakeCommand frame (one the plant then refuses,
 *   run_trainer.h "Refused frames", is an answer too: counted, and the
 *   wait ends), then goes on to the next period. The
 *   controller (hil/trainer) answers each CrankMotion with one BrakeCommand,
 *   so every command is applied at the same simulator step whatever the
 *   machine's speed: with --fast the closed loop runs as fast as both
 *   processes can and the session is reproducible (same scenario, same
 *   binaries -> same CSV). It waits only while BrakeCommand is fresh or has
 *   never been received (so a run waits for its controller at the start);
 *   once it is stale (a controller killed) the run goes on at full speed in
 *   the fallback, and waiting resumes with the controller's next frame.
 *   SIGINT / SIGTERM end a wait at once (ps_run.stop_request), so a stop
 *   never waits out MS ms for a controller that is not there. The waits
 *   are reported on their own (lock-step line at exit), not as the step's
 *   compute time (rt_loop.h waited_ns).
 *   Timeouts, waits and the longest wait are counted and reported.
 *
 * Memory and time: part of ps_run; no allocation in the loop.
 */
#ifndef PS_RUN_HIL_H
#define PS_RUN_HIL_H

#include <stdint.h>

#include "pedalsim/can_db.h"
#include "run_trainer.h"
#include "scenario_file.h"

/* A linear ramp of one rider setting over ticks [t0, t1]. */
typedef struct {
    int on;
    uint64_t t0, t1;
    double v0, v1;
} ps_scn_ramp;

typedef struct {
    const ps_scn *scn;          /* NULL: no scenario                          */
    uint64_t period_us;
    size_t next;                /* next event to apply                        */
    ps_scn_ramp effort, cadence, power;
    int app_msg;                /* last of AppErg/AppSim/AppResistance (index),
                                   -1 = none                                  */
    ps_can_db_phys app;         /* its values                                 */
    int have_user;
    ps_can_db_phys user;
    uint64_t next_app_tick, next_user_tick;
    uint8_t alive[PS_CAN_N_MSG];
    uint64_t applied;           /* events applied                             */
    uint64_t refused;           /* run-control events the state refused       */
    int refused_line;           /* source line of the first one (0 = none)    */
    int refused_kind;           /* its command (ps_scn_kind)                  */
    int refused_code;           /* and the error ps_run_state_control gave    */
    uint64_t app_frames;        /* App frames sent                            */
    uint64_t app_send_errors;   /* App frames the backend refused             */
} ps_scn_player;

typedef struct {
    ps_run_trainer trainer;
    ps_scn *scn;                /* the loaded scenario (owned), or NULL       */
    ps_scn_player player;
    uint64_t end_tick;          /* periods the scenario's `end` allows, 0 = none */
    int lockstep_ms;            /* 0 = off                                    */
    uint64_t ls_waits;          /* periods that waited                        */
    uint64_t ls_timeouts;       /* waits that ended without a BrakeCommand    */
    int64_t ls_wait_max_ns, ls_wait_sum_ns;
} ps_run_hil;

/* Prepares the player for scn at the loop period. Checks that every `table`
 * event names a source this build has (available[], rider_source.h) and
 * that event times fit the tick counter; err gets "FILE:LINE: what".
 * Returns PS_OK or PS_ERR_FORMAT. *end_tick receives the period after which
 * the run ends when the scenario has `end` (else 0). */
int ps_scn_player_init(ps_scn_player *pl, const ps_scn *scn, uint64_t period_us,
                       const int *available, uint64_t *end_tick, char *err, size_t errlen);

/* Tick (period index) of a scenario time. */
uint64_t ps_scn_tick(const ps_scn_player *pl, double t_s);

/* Set-up of `pedalsim run` (run_scenario.c), declared in run.h with the
 * other hooks: ps_run_hil_open() after the run state is initialised (the
 * trainer plant with tp, the scenario of --scenario, --lockstep checks;
 * returns 0 or a PS_EXIT_* status with err set), ps_run_hil_close() at the
 * end (frees the scenario; safe on a zeroed ps_run). */

#endif /* PS_RUN_HIL_H */
