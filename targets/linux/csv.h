/*
 * csv.h - the CSV log of `pedalsim sim`: one header line of unit-carrying
 * column names (cadence_rpm, hip_r_rad, ...), then one row per logged step,
 * every number printed with %.17g so it reads back to the same double.
 *
 * The log is written as out_file.h says: to a unique temporary file next
 * to the target (<path>.tmp.XXXXXX) renamed onto it by ps_csv_commit(), so
 * a failed or interrupted run leaves the old file (or none) and no partial
 * output behind; a symbolic link is followed (the link is kept); a device
 * or FIFO (/dev/null, a pipe to a reader) is written directly, never
 * replaced by a regular file.
 *
 * Columns (see csv.c for the list): time and step; crank angle, cadence,
 * acceleration, per-leg and total crank torque, power; speed and distance;
 * per joint (hip/knee/ankle, _r/_l) angle, rate, acceleration (as computed
 * by the model, not differenced), active and passive torque; activations
 * and excitations of the 12 generators; tyre forces and slips; frame pitch
 * and heave; loop-closure errors; energy, work, losses and the energy
 * residual; the drive branch.
 *
 * A row is the state after a step; its input columns (the excitations
 * u_*, brake_Nm) are the inputs held over that step. Row 0, the initial
 * state, is written with the excitations 0 and the run's constant brake.
 * (A table's row k holds the excitations applied over the step that
 * starts at row k: table_io.h.)
 */
#ifndef PS_CSV_H
#define PS_CSV_H

#include <stddef.h>
#include <stdio.h>

#include "out_file.h"
#include "pedalsim/sim.h"

typedef struct {
    ps_out out;  /* the output file (out_file.h)           */
    FILE *f;     /* = out.f                                */
    unsigned long rows;
} ps_csv;

/* Opens the output (ps_out_open: an empty path, a folder, a missing or
 * unwritable folder are refused here, before any computation) and writes
 * the header. 0, or -1 with msg. */
int ps_csv_open(ps_csv *c, const char *path, char *msg, size_t msg_size);

/* One row for the outputs o of a step driven by inputs in. 0 or -1 (write
 * error; check at commit). */
int ps_csv_row(ps_csv *c, const ps_outputs *o, const ps_inputs *in);

/* Flushes, closes and renames onto the target (ps_out_commit). 0, or -1
 * with msg (the temporary file is then removed, the target untouched). */
int ps_csv_commit(ps_csv *c, char *msg, size_t msg_size);

/* Closes and removes the temporary file (after an error). */
void ps_csv_abort(ps_csv *c);

#endif /* PS_CSV_H */
