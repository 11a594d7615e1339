/*
 * scenario_file.h - session scenarios for `pedalsim run --scenario FILE`
 * (targets/linux): a text file of time-stamped events that makes a
 * hardware-in-the-loop session reproducible. Examples: the .scn files in hil/scenarios.
 *
 * Format (one event per line; '#' starts a comment; blank lines ignored)
 *
 *     TIME COMMAND [ARGUMENTS]
 *
 *   TIME is seconds of scenario time, a number >= 0 (e.g. 0, 12.5), or
 *   +SECONDS after the previous event's time. Times must not decrease. The
 *   scenario clock is the runner's period counter: an event at TIME is
 *   applied at the start of period round(TIME / period), before that
 *   period's simulator step, whatever the wall clock does (so --fast runs,
 *   paced runs and slow machines apply it at the same step). It equals the
 *   simulation time when the run starts at once and never stops or resets.
 *
 * Commands (values in the units shown; ranges are those of the DBC signals
 * that carry them)
 *   Run control (as a Control frame's Command, model.h / run_state.h):
 *     start | stop | reset
 *     model ergometer|track|trainer     at the next reset / start from idle
 *     table builtin|file|cruise|passive rider source, likewise
 *     param NAME VALUE                  a model parameter (`pedalsim params`),
 *                                       likewise (e.g. param gear_ratio 2;
 *                                       whole numbers and switches in
 *                                       decimal digits); a start from idle
 *                                       re-initialises when a model, table
 *                                       or param line came since the last
 *                                       (run_state.h). pedalsim run follows
 *                                       the scenario's starts, stops and
 *                                       resets before the run and refuses
 *                                       (exit 2) one whose params break a
 *                                       relation between parameters
 *                                       (params.h), give the model no
 *                                       initial state (a pedal out of reach,
 *                                       a joint out of its range, a wheel
 *                                       off the ground) or change a file
 *                                       table's foot angles at a
 *                                       re-initialisation; it warns about a
 *                                       param of another model and one no
 *                                       re-initialisation follows
 *     end                               the run ends after this period
 *   Rider (rider_source.h; optional `ramp S`: linear change over S s; while
 *   a ramp runs it sets its value every period, over a Control frame's
 *   EffortLevel or TargetCadence received meanwhile):
 *     effort PCT [ramp S]      effort level 0..100 % (the ceiling in cadence
 *                              or power control, the effort otherwise)
 *     cadence RPM [ramp S]     target cadence 0..250 rpm (0 = none)
 *     power W [ramp S]         target crank power 0..4000 W, used while the
 *                              cadence target is 0 (0 = none)
 *   Training application (sent on the bus as the APP node's frames, repeated
 *   every 1 s as applications do, so the controller under test gets them):
 *     erg W                    AppErg: target power 0..4000 W
 *     sim GRADE [crr C] [cda K] [wind V]   (each option at most once)
 *                              AppSim: grade -200..200 %, Crr 0..0.01275
 *                              (default 0.004), Cd*A*rho 0..2.55 kg/m
 *                              (default 0.51), head wind -32.768..32.767 m/s
 *                              (default 0)
 *     resistance PCT           AppResistance: 0..100 %
 *     user RIDER_KG BIKE_KG    AppUser: 0.01..655.34 kg (0 is "not given"), 0..50 kg;
 *                              masses a trainer refuses (ps_app_user_ok: a
 *                              rider of 1..500 kg) are still sent, and the
 *                              simulator's own plant refuses them as a
 *                              refused scenario event
 *   The simulator's own brake command (the bench playing the controller;
 *   run_trainer.h "Command sources"):
 *     brake off | brake torque NM | brake erg W | brake resistance PCT |
 *     brake sim GRADE [crr C] [cda K] [wind V]
 *                              as the App commands, but straight to the
 *                              simulated plant: a grade within -100..100 %,
 *                              its road model's range (trainer.h); the
 *                              plant is the trainer model's, so pedalsim
 *                              run refuses a brake line where the
 *                              scenario's model is another
 *
 *   Only the most recent of erg / sim / resistance is repeated (it selects
 *   the controller's mode); user is repeated alongside.
 *
 * Errors
 *   ps_scn_load / ps_scn_parse return PS_OK, or PS_ERR_FORMAT with
 *   "FILE:LINE: what" in err (unknown command, missing or extra value, a
 *   value that is not a number or out of range, time going backwards, an
 *   event after `end`, a line over PS_SCN_MAX_LINE characters, a NUL byte,
 *   a UTF-8 byte-order mark or another control character (text_line.h),
 *   more than PS_SCN_MAX_EVENTS events), PS_ERR_STATE with "FILE: cannot
 *   read: reason" when the file cannot be read (missing, a folder,
 *   unreadable, larger than 64 MiB), PS_ERR_FULL when memory for its text
 *   cannot be allocated, PS_ERR_ARG for NULL or a name of PS_SCN_MAX_NAME
 *   bytes or more (messages name the whole path).
 *
 * Memory
 *   ps_scn holds every event (PS_SCN_MAX_EVENTS x 64 bytes, about 256 kB):
 *   allocate it once, before the loop. Parsing is the only I/O; applying
 *   events (run_scenario.c) allocates nothing.
 */
#ifndef PS_SCENARIO_FILE_H
#define PS_SCENARIO_FILE_H

#include <stddef.h>

#define PS_SCN_MAX_EVENTS 4096
#define PS_SCN_MAX_LINE 1024
#define PS_SCN_MAX_TIME_S 1e7
#define PS_SCN_MAX_NAME 4096 /* PATH_MAX: the longest path open() takes */

typedef enum {
    PS_SCN_START = 0,
    PS_SCN_STOP,
    PS_SCN_RESET,
    PS_SCN_END,
    PS_SCN_MODEL,      /* i = ps_model_kind                                */
    PS_SCN_TABLE,      /* i = PS_RIDER_* table value                       */
    PS_SCN_EFFORT,     /* v[0] %, ramp_s                                   */
    PS_SCN_CADENCE,    /* v[0] rpm, ramp_s                                 */
    PS_SCN_POWER,      /* v[0] W, ramp_s                                   */
    PS_SCN_APP_ERG,    /* v[0] W                                           */
    PS_SCN_APP_SIM,    /* v[0] grade %, v[1] crr, v[2] cda_rho, v[3] wind  */
    PS_SCN_APP_RESISTANCE, /* v[0] %                                       */
    PS_SCN_APP_USER,   /* v[0] rider kg, v[1] bike kg                      */
    PS_SCN_BRAKE,      /* i = PS_BRAKE_* mode; v as the app's (torque: v[0]) */
    PS_SCN_PARAM,      /* i = ps_params table index, v[0] value           */
    PS_SCN_N_KIND
} ps_scn_kind;

typedef struct {
    double t_s;        /* scenario time                                    */
    double v[4];
    double ramp_s;     /* 0 = at once                                      */
    int kind;          /* ps_scn_kind                                      */
    int i;             /* enumerated argument                              */
    int line;          /* source line, for messages                        */
} ps_scn_event;

typedef struct {
    char name[PS_SCN_MAX_NAME]; /* file name as given (for messages)       */
    size_t n;
    int has_end;
    ps_scn_event ev[PS_SCN_MAX_EVENTS];
} ps_scn;

/* An err buffer of this size holds every message whole. */
#define PS_SCN_ERR_MAX (PS_SCN_MAX_NAME + PS_SCN_MAX_LINE + 512)

/* Reads and parses the file at path. */
int ps_scn_load(ps_scn *s, const char *path, char *err, size_t errlen);

/* Parses text (NUL-terminated) as the contents of a file called name. */
int ps_scn_parse(ps_scn *s, const char *name, const char *text, char *err, size_t errlen);

/* Name of a command ("start", "erg", ...); "?" when out of range. */
const char *ps_scn_kind_name(int kind);

#endif /* PS_SCENARIO_FILE_H */
