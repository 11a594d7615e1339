/*
 * table_io.h - optimal-table files: the CSV format written by `pedalsim
 * optimize` and read by `pedalsim sim --table`, `plot` and `table2c`
 * (targets/linux).
 *
 * Format (text, one record per line, '\n' line ends, '\r\n' read too;
 * format version 1)
 *   # pedalsim-table v1                      first line, exactly
 *   # model: track                           ergometer | track | trainer
 *   # param_hash: 0x0123456789abcdef         ps_table_params_hash (table.h)
 *   # dt_s: 0.001                            simulation step, s
 *   # rk: rk4                                integrator (rk.h names)
 *   # steps: 6000                            number of data rows
 *   # init_foot_angle_r_rad: -0.35           initial absolute sole angles
 *   # init_foot_angle_l_rad: -0.70             the table was made with
 *   # distance_m: 27.9                       objective at steps * dt
 *   # end_crank_angle_rad: 14.2              state at the end (t = steps dt)
 *   # end_cadence_rpm: 59.2
 *   # seed: 1                                optional: optimiser seed
 *   # solver: ...                            optional: free text, one line
 *   # policy: time free 17 fr fl lon loff r  optional: the optimiser's policy
 *   # policy_node: s v1 ... v36                (with one policy_node line per
 *                                              node; see "Policy" below)
 *   # note: ...                              optional, repeatable, ignored
 *   t_s,u_r_hip_ext,...,cadence_rpm          the column names, exactly
 *   0,0,0.5,...                              one row per simulation step
 *   Header values are %.17g decimals (exact round trip), the hash is 16 hex
 *   digits. Every data row k (k = 0 .. steps - 1) has 33 comma-separated
 *   numbers:
 *     t_s                      = k * dt_s, the start of step k
 *     u_<s>_<gen> (12)         excitations applied over step k, in [0, 1],
 *                              multiples of 2^-15 (table.h), in generator
 *                              order: s = r, l; gen = hip_ext, hip_flex,
 *                              knee_ext, knee_flex, ankle_pf, ankle_df
 *     a_<s>_<gen> (12)         activations at t_s, in [0, 1]
 *     tau_<s>_<joint>_Nm (6)   net active joint torques at t_s (joint
 *                              convention: hip, knee flexion +, ankle
 *                              dorsiflexion +)
 *     crank_angle_rad          unwrapped crank angle at t_s
 *     cadence_rpm              cadence at t_s
 *   Row 0 is the initial state. Numbers are %.17g, so a replay can compare
 *   every value bit for bit.
 *
 * Validation on load (each failure: "FILE:LINE: what", PS_ERR_FORMAT;
 * the CLI exits 2)
 *   missing or wrong first line (a UTF-8 byte-order mark named as such), an
 *   unsupported format version, a line
 *   that does not end with '\n' (a truncated file: every line, the last
 *   included, must), a NUL byte or another control character in a line
 *   (text_line.h; a CR not followed by LF: CR-only line ends), an empty
 *   line (in the header, among the rows or after them), a header line that is not
 *   "# key: value", an unknown or repeated key, a missing required key, an
 *   unknown model or integrator name, a solver text longer than
 *   PS_TABLE_SOLVER_MAX - 1 characters, a malformed hash (exactly 0x and 16
 *   hex digits) or number (steps and seed: decimal digits only, no blank,
 *   sign or prefix; seed within 2^64 - 1), dt or steps out of range, wrong
 *   column names or count (an empty name, ",,", a leading or trailing
 *   comma included), a
 *   non-numeric, NaN or infinite value, an excitation or activation outside
 *   [0, 1], a time that does not increase (non-monotonic) or is not k * dt
 *   (non-uniform, relative tolerance 1e-9), a cadence outside [-600, 600]
 *   rpm, a crank angle beyond +-1e9 rad, a crank angle that is not
 *   continuous (its change over a step differs from the trapezoid of the
 *   two rows' cadences, (c_k + c_k+1) / 2 * 2 pi / 60 * dt_s, by more than
 *   2 pi dt_s rad, a tenth of the travel at 600 rpm; the committed tables
 *   differ by at most 2.6e-6 rad at dt 1 ms; the header's end state is
 *   checked as a row after the last, reported at its header line), fewer
 *   data rows than `steps`
 *   (truncated file) or more, an unreadable file. An excitation that is not
 *   a multiple of 2^-15 is rounded to the nearest one and counted
 *   (rounded_u; the CLI warns).
 *
 * Policy (optional; written by `pedalsim optimize`, read by its --start)
 *   The decision variables the table was made from (optimize_policy.h), so
 *   a later search can resume from them. "# policy: AXIS LEGS N FR FL LON
 *   LOFF RAMP": AXIS time (nodes in s) or cadence (rpm), LEGS mirrored or
 *   free, N nodes (1 .. PS_TABLE_POLICY_MAX_NODES), then the initial foot
 *   angles (rad), the lead times of the rising and falling edges (s) and
 *   the edge width (rad). Then exactly N lines "# policy_node: S V...", in
 *   strictly increasing S (the node's time or cadence), each with 3 values
 *   per generator (on rad, len rad, amp), 6 generators (right leg) when
 *   mirrored, else 12 (sim.h order). Numbers %.17g, single blanks between
 *   them. Refused on load: a malformed or non-finite number, a wrong count,
 *   an unknown axis or legs word, policy_node lines without a policy line
 *   before them, more or fewer than N, node values not increasing. The
 *   values are not range-checked here: a search clips them to its boxes.
 *
 * Model and parameters (ps_table_file_match)
 *   A table made for another model kind is refused, as is one whose initial
 *   foot angles are outside the ranges of init_foot_angle_r_rad and
 *   init_foot_angle_l_rad (PS_ERR_RANGE, --force or not), and one whose
 *   foot angles differ from angles the parameters set away from their
 *   defaults (PS_ERR_MISMATCH: ps_table_foot_conflict). A table whose parameter
 *   hash differs from the parameters in use (after setting the table's
 *   initial foot angles) was optimised for another rider or bicycle: it is
 *   refused by default; with force = 1 it is accepted with a warning (the
 *   replay is then not the optimum of the parameters in use).
 *
 * Memory
 *   ps_table_file_load allocates the columns on the heap (288 bytes a row:
 *   1.7 MB for 6 s at 1 ms) for the header's step count, but for no more
 *   rows than the rest of a regular file can hold (a short file that claims
 *   1e7 steps is reported truncated where it ends); ps_table_file_free
 *   releases them. Writing allocates nothing.
 */
#ifndef PS_TABLE_IO_H
#define PS_TABLE_IO_H

#include <stddef.h>
#include <stdint.h>

#include "pedalsim/params.h"
#include "pedalsim/table.h"

#define PS_TABLE_FILE_COLUMNS 33
/* Crank state limits of a table file (checked on load): |cadence| at most
 * the optimiser's failure limit (PS_OPT_MAX_CADENCE_RPM), |crank angle| at
 * most PS_TABLE_MAX_CRANK_RAD (table.h), and the crank angle continuous:
 * each step's change within PS_TABLE_FILE_CRANK_TOL * dt_s rad of the
 * trapezoid of the two rows' cadences. */
#define PS_TABLE_FILE_MAX_CADENCE_RPM 600.0
#define PS_TABLE_FILE_CRANK_TOL 6.283185307179586 /* rad/s: a tenth of 600 rpm */
#define PS_TABLE_SOLVER_MAX 2048
#define PS_TABLE_POLICY_MAX_NODES 33   /* = PS_POLICY_MAX_NODES     */
#define PS_TABLE_POLICY_NODE_VALUES 36 /* 12 generators x 3 values */
#define PS_TABLE_POLICY_GLOBALS 5      /* foot r, l, leads, ramp   */

/* The optimiser's policy a table was made from (see "Policy" above). */
typedef struct {
    int present;                 /* 0: the file has no policy lines      */
    int axis;                    /* 0 time (s), 1 cadence (rpm)          */
    int mirrored;                /* 1: 6 generators per node, else 12     */
    int n_nodes;                 /* 1 .. PS_TABLE_POLICY_MAX_NODES       */
    double global[PS_TABLE_POLICY_GLOBALS];
    double node[PS_TABLE_POLICY_MAX_NODES];
    double value[PS_TABLE_POLICY_MAX_NODES][PS_TABLE_POLICY_NODE_VALUES];
} ps_table_policy;

typedef struct {
    ps_model_kind model;
    uint64_t param_hash;
    double dt_s;
    int rk_method;
    uint32_t n_steps;
    double foot_r_rad, foot_l_rad;
    double distance_m;
    double end_crank_rad, end_cadence_rpm;
    int have_seed;
    uint64_t seed;
    char solver[PS_TABLE_SOLVER_MAX];
    ps_table_policy policy;
    /* columns, n_steps rows each */
    double *t_s;
    double *u;             /* n_steps x PS_N_GEN (= u_q / 2^15)     */
    uint16_t *u_q;         /* n_steps x PS_N_GEN                     */
    double *act;           /* n_steps x PS_N_GEN                     */
    double *torque_Nm;     /* n_steps x PS_N_JOINT                   */
    double *crank_rad;     /* n_steps + 1 (the last = end_crank_rad) */
    double *cadence_rpm;   /* n_steps + 1                            */
    size_t rounded_u;      /* excitations rounded on load            */
} ps_table_file;

/* Allocates the columns for n_steps rows (zeroed) and clears the metadata.
 * 0, or -1 out of memory. */
int ps_table_file_alloc(ps_table_file *tf, uint32_t n_steps);

void ps_table_file_free(ps_table_file *tf);

/* The core view of the file's excitations (valid while tf lives). */
void ps_table_file_view(const ps_table_file *tf, ps_table *t);

/* Writes tf to path by the rule of out_file.h (a unique temporary file
 * renamed into place, so a failed write leaves the old file and no partial
 * table; a symbolic link followed; a device or FIFO written directly).
 * Activations, torques, crank angle and cadence below the normal double
 * range (2.2e-308: an activation decaying for tens of seconds) are written
 * as 0, since the loader refuses subnormal numbers (num_parse.h): see
 * ps_table_written_value. 0, or -1 with msg set ("path: what"). */
int ps_table_file_write(const char *path, const ps_table_file *tf, char *msg, size_t msg_size);

/* The value ps_table_file_write records for a trajectory value v: v, or 0
 * for a subnormal v (0 < |v| < DBL_MIN). */
double ps_table_written_value(double v);

/* Loads and validates path. PS_OK, or PS_ERR_FORMAT with msg =
 * "path:line: what", or "path: what" when it cannot be opened or is a
 * folder, "'': cannot open: an empty file name" for "" (tf is then
 * empty). */
int ps_table_file_load(const char *path, ps_table_file *tf, char *msg, size_t msg_size);

/* 1 (msg set) when *p's initial foot angles were set away from the
 * defaults (a config file, --param) to values other than a table's: the
 * table's replace them, so such a setting would be dropped without a
 * word. 0 otherwise. */
int ps_table_foot_conflict(const ps_params *p, double foot_r_rad, double foot_l_rad, char *msg,
                           size_t msg_size);

/* Checks tf against the model kind and parameters in use: *p gets the
 * table's initial foot angles, then its hash is compared. PS_OK (msg empty,
 * or a warning when forced past a hash mismatch: *warned = 1),
 * PS_ERR_MISMATCH with msg, or PS_ERR_RANGE with msg (a foot angle outside
 * its parameter's range; *p unchanged). */
int ps_table_file_match(const ps_table_file *tf, ps_model_kind model, ps_params *p, int force,
                        int *warned, char *msg, size_t msg_size);

/* Grid options of the crank-angle x cadence map made from a table file
 * (table2c --angle-step / --cadence-step; sim and plot use 5 deg x 5 rpm). */
#define PS_TABLE_ANGLE_STEP_MIN_DEG 0.1    /* 3600 columns (PS_TABLE_MAX_ANGLE) */
#define PS_TABLE_ANGLE_STEP_MAX_DEG 180.0  /* 2 columns                        */
#define PS_TABLE_CADENCE_STEP_MIN_RPM 0.01
#define PS_TABLE_CADENCE_STEP_MAX_RPM 100.0

/* Sets m's grid (n_angle, n_cadence, cadence_step_rpm; not u_q) for the
 * trajectory of a loaded tf: n_angle = 360 / angle_step_deg columns
 * (angle_step_deg in [0.1, 180] and dividing 360 within 1e-9), rows at
 * 0, step, 2 step, ... up to one row above the highest cadence of the
 * trajectory (cadence_step_rpm in [0.01, 100]). PS_OK, or PS_ERR_RANGE
 * with msg: an option out of range, or a step that would need more than
 * PS_TABLE_MAX_CADENCE rows (the message gives the largest cadence that
 * step could cover, (PS_TABLE_MAX_CADENCE - 2) * step, and the smallest
 * step of 6 significant digits that covers the table, accepted as
 * printed). */
int ps_table_file_map_grid(const ps_table_file *tf, double angle_step_deg,
                           double cadence_step_rpm, ps_table_map *m, char *msg, size_t msg_size);

/* Column name of column c (0 .. PS_TABLE_FILE_COLUMNS - 1). */
const char *ps_table_column_name(int c);

/* Model kind name ("ergometer", "track", "trainer"). */
const char *ps_table_model_name(ps_model_kind m);

#endif /* PS_TABLE_IO_H */
