/* fuzz_sim.c - libFuzzer target: the simulator (pedalsim/sim.h) for any
 * parameter set a config could give and any inputs a caller could pass.
 * The input picks the model, step, method and up to 16 parameters (each a
 * value within its table range, whole for integer and switch entries), then
 * the inputs: per chunk of steps, excitations in [0, 1], extra joint
 * torques and a brake torque within PS_SIM_MAX_TORQUE_NM. ps_sim_init either
 * refuses the set (an error, nothing else) or the simulator runs up to 400
 * steps: each step returns PS_OK with every output checked below finite, or
 * an error, after which it stops. Never a crash, undefined behaviour or a
 * hang (libFuzzer's -timeout). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/math.h"
#include "pedalsim/params.h"
#include "pedalsim/rk.h"
#include "pedalsim/sim.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

static ps_sim sim;

/* Next byte, 0 past the end. */
static unsigned take(const uint8_t *data, size_t size, size_t *pos)
{
    return *pos < size ? data[(*pos)++] : 0u;
}

static double unit16(const uint8_t *data, size_t size, size_t *pos)
{
    const unsigned hi = take(data, size, pos), lo = take(data, size, pos);
    return (double)(hi * 256u + lo) / 65535.0;
}

static void check_outputs(const ps_outputs *o)
{
    size_t j;
    if (!ps_isfinite(o->t_s) || !ps_isfinite(o->crank_angle_rad) || !ps_isfinite(o->cadence_rpm) ||
        !ps_isfinite(o->crank_power_W) || !ps_isfinite(o->speed_m_s) ||
        !ps_isfinite(o->distance_m)) {
        abort();
    }
    for (j = 0; j < PS_N_JOINT; j++) {
        if (!ps_isfinite(o->joint_angle_rad[j]) || !ps_isfinite(o->active_torque_Nm[j]) ||
            !ps_isfinite(o->passive_torque_Nm[j])) {
            abort();
        }
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const double dts[4] = {1e-3, 2.5e-3, 5e-3, 2e-2};
    ps_params p;
    ps_inputs in;
    ps_outputs out;
    size_t pos = 0, i, n_set, steps = 0;
    const ps_model_kind model = (ps_model_kind)(take(data, size, &pos) % 3u);
    const double dt = dts[take(data, size, &pos) % 4u];
    const int method = (int)(take(data, size, &pos) % 4u);
    ps_params_default(&p);
    n_set = take(data, size, &pos) % 17u;
    for (i = 0; i < n_set; i++) {
        const ps_param_desc *d = ps_params_desc_at(take(data, size, &pos) % ps_params_count());
        double v = d->min + (d->max - d->min) * unit16(data, size, &pos);
        if (d->kind != PS_PARAM_REAL) {
            v = ps_round(v);
        }
        if (ps_params_set(&p, d->name, v) != PS_OK && d->kind == PS_PARAM_REAL) {
            abort(); /* a value within the entry's own range */
        }
    }
    if (ps_params_check(&p, NULL) != PS_OK ||
        ps_sim_init(&sim, &p, model, dt, method) != PS_OK) {
        return 0;
    }
    memset(&in, 0, sizeof in);
    while (steps < 400) {
        /* a chunk: its length in steps, then its inputs */
        const size_t chunk = 1u + take(data, size, &pos) % 64u;
        size_t k;
        for (i = 0; i < PS_N_GEN; i++) {
            in.u[i] = unit16(data, size, &pos);
        }
        for (i = 0; i < PS_N_JOINT; i++) {
            const unsigned sel = take(data, size, &pos);
            in.joint_torque_Nm[i] = sel < 240u ? 0.0
                                               : (2.0 * unit16(data, size, &pos) - 1.0) *
                                                     (sel == 255u ? PS_SIM_MAX_TORQUE_NM : 500.0);
        }
        in.brake_torque_Nm = model == PS_MODEL_TRACK ? 0.0 : 200.0 * unit16(data, size, &pos);
        for (k = 0; k < chunk && steps < 400; k++, steps++) {
            if (ps_sim_step(&sim, &in, &out) != PS_OK) {
                return 0;
            }
            check_outputs(&out);
        }
        if (pos >= size) {
            break;
        }
    }
    return 0;
}
