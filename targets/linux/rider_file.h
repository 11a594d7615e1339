/*
 * rider_file.h - the runner's FILE rider source (rider_source.h): an
 * optimal table replayed in real time (targets/linux).
 *
 * What it does
 *   `pedalsim run --table file:PATH` (or file:builtin, the build's own
 *   optimal table of the model) opens the table before the loop
 *   (table_replay.h: validated on load, refused when made for another
 *   model or other parameters), sets its initial foot angles in the run's
 *   parameters (every source of the session starts from them), and then
 *   gives the excitations of each step:
 *     - on the table's own model, the time table's row of the step while
 *       it lasts, then its crank-angle x cadence map: on the run's step
 *       and integrator this is `pedalsim sim --table` step for step;
 *     - on another model, where the load differs from the optimisation's
 *       (the trainer, which takes the ergometer's tables: the same rider
 *       and crank; or after a Control Model change), the map from the
 *       start, at the crank angle and cadence of the moment;
 *     - every excitation scaled by the effort level (EffortLevel,
 *       --effort; at 100 % the table's own values).
 *   A reset (Control RESET, a model or source change) starts the table
 *   again from its first row.
 *
 *   Refused at open (the message says which and what to change): a table
 *   without a map (less than one revolution: the runner runs on after
 *   the table), a table whose step or integrator is not the run's (the
 *   step is the loop period: --rate 1000 gives the 1-ms step of the
 *   committed tables; --rk).
 *
 * Memory
 *   ps_rider_file is the caller's (a few kB); a file's columns and map are
 *   on the heap from ps_rider_file_open to ps_rider_file_close. fill()
 *   allocates nothing: a table row or map cell lookup.
 */
#ifndef PS_RIDER_FILE_H
#define PS_RIDER_FILE_H

#include <stddef.h>

#include "pedalsim/params.h"
#include "rider_source.h"
#include "table_replay.h"

typedef struct {
    ps_replay replay;
    ps_model_kind table_model;  /* the model the table was made for        */
    ps_table_player player;     /* time table + map, or map only            */
    int open;
    int ready;                  /* reset succeeded                          */
} ps_rider_file;

/* Opens spec (a table file path or "builtin") for a run of `model` with
 * step dt_s and rk_method; sets the table's initial foot angles in *p.
 * PS_OK (with force, a parameter-hash mismatch too: *warned = 1 and msg
 * the warning); otherwise an error with msg ("PATH:LINE: what", a
 * mismatch, a step or integrator other than the run's, no map). */
int ps_rider_file_open(ps_rider_file *f, const char *spec, ps_model_kind model, ps_params *p,
                       int force, int *warned,
                       double dt_s, int rk_method, char *msg, size_t msg_size);

/* Makes FILE available in out[] / available[] (rider_source.h), its
 * context f (open). */
void ps_rider_file_source(ps_rider_file *f, ps_rider_source out[PS_RIDER_N_SOURCES],
                          int available[PS_RIDER_N_SOURCES]);

void ps_rider_file_close(ps_rider_file *f);

#endif /* PS_RIDER_FILE_H */
