/* fuzz_table.c - libFuzzer target: ps_table_file_load (targets/linux/
 * table_io.h) on arbitrary bytes, written to a file first (the loader reads
 * files). A table it accepts passes the core's ps_table_check; a refusal
 * says "path:line: what" on one line and leaves no columns allocated. An
 * accepted table is then replayed as `pedalsim sim --table FILE --force`
 * does (table_replay.h: its map built from the trajectory, then the time
 * table and the map driving the simulator at the table's dt and method) for
 * up to 50 steps past its end: every excitation it gives is in [0, 1], and
 * a replay without a map stops at the table's end (PS_ERR_RANGE). */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "pedalsim/error.h"
#include "pedalsim/table.h"
#include "pedalsim/params.h"
#include "pedalsim/sim.h"
#include "table_io.h"
#include "table_replay.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static ps_sim sim;

/* The replay of an accepted table file (see the top). */
static void replay(const char *path, ps_model_kind model)
{
    static ps_replay r;
    ps_params p;
    char msg[8192];
    int warned = 0;
    uint64_t k, n;
    ps_params_default(&p);
    if (ps_replay_open(&r, path, model, &p, 1, &warned, msg, sizeof msg) != PS_OK) {
        abort(); /* it loaded just before; --force takes any parameter hash */
    }
    if (ps_sim_init(&sim, &p, model, r.tf.dt_s, r.tf.rk_method) == PS_OK) {
        n = (uint64_t)r.tf.n_steps + 50u;
        for (k = 0; k < n; k++) {
            ps_inputs in;
            ps_outputs out;
            size_t g;
            int rc;
            memset(&in, 0, sizeof in);
            rc = ps_replay_u(&r, ps_sim_outputs(&sim), in.u);
            if (rc != PS_OK) {
                if (rc != PS_ERR_RANGE || r.have_map || k != r.tf.n_steps) {
                    abort(); /* only a map-less replay ends, and at the table's end */
                }
                break;
            }
            for (g = 0; g < PS_N_GEN; g++) {
                if (!(in.u[g] >= 0.0 && in.u[g] <= 1.0)) {
                    abort();
                }
            }
            if (ps_sim_step(&sim, &in, &out) != PS_OK) {
                break; /* the model may fail on a table made for nothing */
            }
        }
    }
    ps_replay_close(&r);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static char path[64];
    static ps_table_file tf;
    char msg[8192];
    FILE *f;
    if (path[0] == '\0') {
        snprintf(path, sizeof path, "/tmp/ps-fuzz-table-%ld.csv", (long)getpid());
    }
    f = fopen(path, "wb");
    if (f == NULL) {
        abort();
    }
    if (size > 0 && fwrite(data, 1, size, f) != size) {
        abort();
    }
    if (fclose(f) != 0) {
        abort();
    }
    msg[0] = '\0';
    if (ps_table_file_load(path, &tf, msg, sizeof msg) == PS_OK) {
        ps_table t;
        const ps_model_kind model = tf.model;
        ps_table_file_view(&tf, &t);
        if (ps_table_check(&t) != PS_OK) {
            abort(); /* loaded a table the core refuses */
        }
        ps_table_file_free(&tf);
        replay(path, model);
    } else if (msg[0] == '\0' || strchr(msg, '\n') != NULL || tf.t_s != NULL ||
               strncmp(msg, path, strlen(path)) != 0) {
        abort();
    }
    return 0;
}
