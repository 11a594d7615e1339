/*
 * rider_source.h - where the runner's rider gets its muscle excitations
 * (targets/linux): the seam between `pedalsim run` and the excitation
 * generators.
 *
 * What it is
 *   A ps_rider_source is a small vtable. Once per simulator step the runner
 *   asks the source selected by the Control frame's Table signal (or the
 *   command line) to fill ps_inputs.u[] (and, if it wants, the extra joint
 *   torques) from the simulator's latest outputs and the rider settings
 *   (effort level, target cadence). Sources available now:
 *     BUILTIN  the built-in crank-angle excitation pattern
 *              (pedalsim/excitation.h), scaled by the effort level;
 *     PASSIVE  all excitations 0 (a passive rider: the crank is driven by
 *              inertia and the brake only);
 *     CRUISE   the long-session rider (pedalsim/rider.h): the excitation
 *              pattern scaled by an effort controller that holds the target
 *              cadence, or the target power when the cadence target is 0,
 *              with the effort level as its ceiling; fixed effort when both
 *              targets are 0. (Pattern: the crank-angle x cadence
 *              optimal-table map of the model - for the trainer, the
 *              ergometer's if it has none - when the build has one
 *              (pedalsim/table.h ps_table_builtin_map), else the built-in
 *              pattern.)
 *     FILE     an optimal table (rider_file.h; available when the command
 *              line gave one: ps_rider_file_source).
 *   An unavailable source is NULL in the runner's table; selecting it is
 *   refused and counted (the current one stays).
 *
 * Contract for implementations
 *   reset() is called at every simulator (re)initialisation, before the
 *   first step; fill() once per step, from the loop thread. Both must be
 *   real-time safe: no allocation, no I/O, no locks, bounded time. fill()
 *   writes every u[] in [0, 1] (the simulator rejects others) and leaves
 *   the rest of *in as the runner prepared it (zeroed, brake set).
 *   Both return PS_OK or a negative PS_ERR_* (the runner then flags a
 *   simulation fault and stops integrating).
 */
#ifndef PS_RIDER_SOURCE_H
#define PS_RIDER_SOURCE_H

#include <stddef.h>

#include "pedalsim/params.h"
#include "pedalsim/sim.h"

/* The rider settings in use, as last set by the command line or Control. */
typedef struct {
    double effort;             /* 0..1 (EffortLevel / 100)                     */
    double target_cadence_rpm; /* 0 = none                                     */
    double target_power_W;     /* CRUISE with cadence 0: crank power, 0 = none */
} ps_rider_cmd;

typedef struct {
    const char *name;
    void *ctx;
    int (*reset)(void *ctx, const ps_params *p, ps_model_kind model, double dt_s);
    int (*fill)(void *ctx, const ps_rider_cmd *cmd, const ps_outputs *now, ps_inputs *in);
} ps_rider_source;

/* Table values of the Control / RunInfo frames (hil/pedalsim.dbc). */
#define PS_RIDER_BUILTIN 0
#define PS_RIDER_FILE 1
#define PS_RIDER_CRUISE 2
#define PS_RIDER_PASSIVE 3
#define PS_RIDER_N_SOURCES 4

/* The sources this build provides, indexed by table value (NULL = not
 * available yet). The contexts are the caller's: `builtin_ctx` must point
 * to a ps_rider_builtin_ctx (below) that outlives the sources; BUILTIN and
 * CRUISE share it (both need it; NULL leaves both unavailable). */
typedef struct ps_rider_builtin_ctx ps_rider_builtin_ctx;
size_t ps_rider_builtin_ctx_size(void); /* bytes to allocate for it */

/* Scales u[] by the effort level clamped to [0, 1] (NaN reads as 0); at
 * 1 the values are unchanged (BUILTIN and FILE). */
void ps_rider_scale(double u[PS_N_GEN], double effort);

/* The CRUISE rider's effort in use (0 before its first step). */
double ps_rider_cruise_effort(const ps_rider_builtin_ctx *c);
void ps_rider_sources(ps_rider_source out[PS_RIDER_N_SOURCES], int available[PS_RIDER_N_SOURCES],
                      ps_rider_builtin_ctx *builtin_ctx);

#endif /* PS_RIDER_SOURCE_H */
