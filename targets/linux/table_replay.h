/*
 * table_replay.h - drive `pedalsim sim` / `plot` from an optimal table:
 * a table file or the built-in table of the model (targets/linux).
 *
 * ps_replay_open() loads the table (FILE, validated by table_io.h) or picks
 * the built-in one ("builtin", pedalsim/table.h), checks it against the
 * model kind and the parameters in use (model mismatch: refused; parameter
 * hash mismatch: refused unless force, then a warning), sets the table's
 * initial foot angles in *p, and reports the table's dt and integrator, so
 * the replay runs exactly as the optimisation did. ps_replay_u() then gives
 * the excitations of each step: the time table's row while it lasts, then
 * the crank-angle x cadence map (a file's map is built on load; a run
 * longer than the table continues on its feedback form). A file whose map
 * cannot be built (a trajectory of less than one revolution) still opens:
 * r->note says why, have_map = 0, and the replay ends with the table
 * (ps_replay_u: PS_ERR_RANGE); a front end warns and refuses a run longer
 * than the table before it starts.
 *
 * Replaying a table on the model, parameters, dt and integrator it was
 * made with reproduces its trajectory bit for bit (same binary) and its
 * distance exactly: every input is the stored excitation, and the step is
 * pure (sim.h).
 *
 * Memory: a file's columns and map on the heap until ps_replay_close.
 */
#ifndef PS_TABLE_REPLAY_H
#define PS_TABLE_REPLAY_H

#include <stddef.h>

#include "pedalsim/table.h"
#include "table_io.h"

typedef struct {
    int builtin;             /* 1: the built-in table                  */
    ps_table_file tf;        /* the loaded file (builtin = 0)           */
    ps_table table;          /* view of the time table                  */
    ps_table_map map;        /* the map (built from the file, or the
                                built-in one)                           */
    uint16_t *map_q;         /* heap storage of a file's map            */
    int have_map;
    ps_table_player player;
    const char *name;        /* path or "builtin"                       */
    char note[1024];         /* non-fatal findings to warn about ("" if
                                none): excitations rounded to 2^-15,
                                the map could not be built             */
} ps_replay;

/* spec: a table file path or "builtin". Returns PS_OK (msg may hold a
 * warning: *warned = 1), or an error with msg (file:line: what, model or
 * hash mismatch, no built-in table for the model). */
int ps_replay_open(ps_replay *r, const char *spec, ps_model_kind model, ps_params *p, int force,
                   int *warned, char *msg, size_t msg_size);

/* The same for a table file the caller has loaded (ps_table_file_load), so
 * that a file is read once: *tf is taken over (zeroed here; freed by
 * ps_replay_close, also when this fails) and spec names it in messages. */
int ps_replay_open_file(ps_replay *r, ps_table_file *tf, const char *spec, ps_model_kind model,
                        ps_params *p, int force, int *warned, char *msg, size_t msg_size);

/* Excitations for the step after now (ps_table_player_u). */
int ps_replay_u(const ps_replay *r, const ps_outputs *now, double u[PS_N_GEN]);

/* A file table's recorded row k against the replay's outputs o at t_k
 * (k = 0 .. n_steps; the last row, the end state, has the crank angle and
 * cadence only): -1 when the activations, net active torques, crank angle
 * and cadence are the same values (the replay's as the file records them,
 * ps_table_written_value: a subnormal as 0), else the first column that differs
 * (ps_table_column_name) with *want the table's value and *got the
 * replay's. -1 for the built-in table (it records excitations only) and
 * for k beyond the table. */
int ps_replay_row_differs(const ps_replay *r, uint32_t k, const ps_outputs *o, double *want,
                          double *got);

void ps_replay_close(ps_replay *r);

#endif /* PS_TABLE_REPLAY_H */
