/* test_param_models.c - which models a parameter acts on (params.h,
 * ps_params_acts_on): a parameter marked as acting on other models only
 * changes nothing in a model's trajectory, bit for bit, at either end of
 * its range, whether or not the options it belongs to are on (drag,
 * rolling resistance, wheel bearings, a brake, a rolling start); and each
 * parameter marked for some models only does change the trajectory of a
 * model it is marked for (the mark is not wider than the code needs). */
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/excitation.h"
#include "pedalsim/params.h"
#include "pedalsim/sim.h"
#include "ps_test.h"

#define N_STEPS 300 /* 0.3 s at 1 ms: the crank turns, the tyres slip */

/* The options that make model-specific parameters act: base 1 turns on
 * every loss and load the models have, from a rolling start. */
static void base_params(ps_params *p, int base)
{
    ps_params_default(p);
    if (base == 1) {
        p->bearing_loss_enable = 1.0;
        p->drag_cda_m2 = 0.3;
        p->rolling_crr = 0.005;
        p->init_cadence_rpm = 60.0;
    }
}

/* Runs N_STEPS of the built-in excitation; returns a running FNV-1a over
 * every step's return code and state bits (0 when init fails). */
static unsigned long long trajectory(const ps_params *p, ps_model_kind model, int base)
{
    static ps_sim sim; /* large: static storage */
    ps_inputs in;
    unsigned long long h = 14695981039346656037ull;
    int k;
    if (ps_sim_init(&sim, p, model, 1e-3, PS_RK_RK4) != PS_OK) {
        return 0;
    }
    memset(&in, 0, sizeof in);
    in.brake_torque_Nm = base == 1 ? 15.0 : 0.0;
    for (k = 0; k < N_STEPS; k++) {
        const unsigned char *b = (const unsigned char *)sim.x;
        size_t i;
        int rc;
        ps_excitation_builtin(p, ps_sim_outputs(&sim)->crank_angle_rad, in.u);
        rc = ps_sim_step(&sim, &in, NULL);
        h = (h ^ (unsigned long long)(rc + 100)) * 1099511628211ull;
        for (i = 0; i < sizeof sim.x; i++) {
            h = (h ^ b[i]) * 1099511628211ull;
        }
        if (rc != PS_OK) {
            break;
        }
    }
    {
        /* and the outputs that are not the state: energies, work, losses */
        const ps_outputs *o = ps_sim_outputs(&sim);
        const double v[5] = {o->energy_J, o->work_in_J, o->work_loss_J, o->speed_m_s,
                             o->distance_m};
        const unsigned char *b = (const unsigned char *)v;
        size_t i;
        for (i = 0; i < sizeof v; i++) {
            h = (h ^ b[i]) * 1099511628211ull;
        }
    }
    return h;
}

static void other_models_parameters_change_nothing(void)
{
    int model, base;
    size_t i, n_runs = 0, n_refused = 0;
    for (model = 0; model < 3; model++) {
        for (base = 0; base < 2; base++) {
            ps_params p0;
            unsigned long long h0;
            base_params(&p0, base);
            h0 = trajectory(&p0, (ps_model_kind)model, base);
            PS_CHECK(h0 != 0);
            for (i = 0; i < ps_params_count(); i++) {
                const ps_param_desc *d = ps_params_desc_at(i);
                int k;
                if (ps_params_acts_on(d, model)) {
                    continue;
                }
                for (k = 0; k < 2; k++) {
                    ps_params p = p0;
                    const double v = k == 0 ? d->min : d->max;
                    unsigned long long h;
                    PS_CHECK_EQ_INT(ps_params_set(&p, d->name, v), PS_OK);
                    if (ps_params_check(&p, NULL) != PS_OK) {
                        n_refused++; /* a relation with a shared parameter */
                        continue;
                    }
                    h = trajectory(&p, (ps_model_kind)model, base);
                    n_runs++;
                    PS_CHECK(h == h0);
                    if (h != h0) {
                        printf("       model %d, base %d: %s = %g changes the trajectory\n",
                               model, base, d->name, v);
                    }
                }
            }
        }
    }
    PS_INFO("%zu runs of other models' parameters at their limits, all bit for bit the base "
            "run; %zu limits refused by a relation",
            n_runs, n_refused);
}

static void marked_parameters_act(void)
{
    size_t i, n_marked = 0;
    for (i = 0; i < ps_params_count(); i++) {
        const ps_param_desc *d = ps_params_desc_at(i);
        int model, base, k, acts = 0;
        if (d->models == PS_PARAM_ALL_MODELS) {
            continue;
        }
        n_marked++;
        for (model = 0; model < 3; model++) {
            if (!ps_params_acts_on(d, model)) {
                continue;
            }
            for (base = 0; base < 2; base++) {
                ps_params p0;
                unsigned long long h0;
                base_params(&p0, base);
                h0 = trajectory(&p0, (ps_model_kind)model, base);
                for (k = 0; k < 2; k++) {
                    ps_params p = p0;
                    (void)ps_params_set(&p, d->name, k == 0 ? d->min : d->max);
                    if (ps_params_check(&p, NULL) == PS_OK &&
                        trajectory(&p, (ps_model_kind)model, base) != h0) {
                        acts = 1;
                    }
                }
            }
        }
        PS_CHECK(acts);
        if (!acts) {
            printf("       %s changes no trajectory of the models it is marked for\n", d->name);
        }
    }
    PS_INFO("%zu parameters act on some models only; each changes a model it is marked for",
            n_marked);
}

static void acts_on_edges(void)
{
    const ps_param_desc *e = ps_params_find("ergo_inertia_kgm2");
    const ps_param_desc *g = ps_params_find("gravity_m_s2");
    PS_CHECK(e != NULL && g != NULL);
    if (e == NULL || g == NULL) {
        return;
    }
    PS_CHECK(ps_params_acts_on(e, PS_MODEL_ERGOMETER));
    PS_CHECK(!ps_params_acts_on(e, PS_MODEL_TRACK));
    PS_CHECK(!ps_params_acts_on(e, PS_MODEL_TRAINER));
    PS_CHECK(ps_params_acts_on(e, -1) && ps_params_acts_on(e, 3)); /* not a model: all */
    PS_CHECK(ps_params_acts_on(g, PS_MODEL_TRACK) && ps_params_acts_on(g, PS_MODEL_TRAINER));
}

int main(void)
{
    PS_RUN(acts_on_edges);
    PS_RUN(other_models_parameters_change_nothing);
    PS_RUN(marked_parameters_act);
    return ps_test_summary("param_models");
}
