/*
 * cmd_params.c - `pedalsim params [--model ergometer|track|trainer]
 * [--config FILE]`: prints every parameter as `name = value unit  # source`
 * (SI units, %.17g; a parameter of some models only says which), then
 * the derived quantities (marked `# derived: ...`, not settable), then,
 * with --model, the model's initial state.
 * The parameter lines are themselves a valid config file.
 * Exit 2, nothing printed, when the config file is refused or, with
 * --model, the model cannot be set up from the parameters.
 */
#include <stdio.h>
#include <string.h>

#include "cli.h"
#include "config.h"
#include "param_text.h"
#include "pedalsim/error.h"
#include "pedalsim/params.h"
#include "pedalsim/sim.h"
#include "sim_why.h"

int ps_cmd_params(int argc, char **argv);

static void usage(FILE *f)
{
    fprintf(f, "usage: pedalsim params [--model ergometer|track|trainer] [--config FILE]\n"
               "  Prints every model parameter as `name = value unit` (SI units), the\n"
               "  derived segment geometry and inertias, and with --model the initial state.\n"
               "  Exit status: 0 printed; 1 standard output could not be written; 2 bad\n"
               "  options or config, or (--model) no initial state from these parameters:\n"
               "  nothing printed.\n");
}

static ps_sim sim; /* several kB: not on the stack */

/* The model's initial state (ps_sim_init has succeeded on sim). */
static void print_state(ps_model_kind kind, const char *kname)
{
    const ps_outputs *o;
    int i;
    o = ps_sim_outputs(&sim);
    printf("# initial state (model %s): computed, not settable\n", kname);
    printf("#   crank_angle_rad = %.17g rad\n", o->crank_angle_rad);
    for (i = 0; i < PS_N_JOINT; i++) {
        static const char *const jn[3] = {"hip", "knee", "ankle"};
        printf("#   %s_%s_rad = %.17g rad\n", jn[i % 3], i < 3 ? "r" : "l", o->joint_angle_rad[i]);
    }
    printf("#   crank_torque_Nm = %.17g N*m (legs at rest under gravity)\n",
           o->crank_torque_total_Nm);
    printf("#   energy_J = %.17g J\n", o->energy_J);
    if (kind == PS_MODEL_TRACK) {
        const double *x = sim.x;
        printf("#   bb_height_m = %.17g m\n", x[sim.model.x_q + sim.model.q_z]);
        printf("#   frame_pitch_rad = %.17g rad\n", x[sim.model.x_q + sim.model.q_pitch]);
        printf("#   tyre_fz_rear_N = %.17g N\n", o->tyre_fz_N[0]);
        printf("#   tyre_fz_front_N = %.17g N\n", o->tyre_fz_N[1]);
    }
    ps_sim_terminate(&sim);
}

int ps_cmd_params(int argc, char **argv)
{
    ps_params p;
    ps_derived d;
    const char *config = NULL, *model = NULL;
    char msg[PS_CONFIG_MSG_MAX];
    size_t i;
    int a, kind = -1;

    for (a = 1; a < argc; a++) {
        if (strcmp(argv[a], "--help") == 0 || strcmp(argv[a], "-h") == 0) {
            usage(stdout);
            return PS_EXIT_OK;
        } else if (strcmp(argv[a], "--config") == 0 || strcmp(argv[a], "--model") == 0) {
            if (ps_cli_value("pedalsim params", argv[a], a + 1 < argc ? argv[a + 1] : NULL) != 0) {
                return PS_EXIT_USAGE;
            }
            if (strcmp(argv[a], "--config") == 0) {
                config = argv[++a];
            } else {
                model = argv[++a];
            }
        } else {
            fprintf(stderr, "pedalsim params: unknown option '%s'\n", argv[a]);
            usage(stderr);
            return PS_EXIT_USAGE;
        }
    }
    if (model != NULL) {
        kind = ps_model_kind_from_name(model);
        if (kind < 0) {
            fprintf(stderr, "pedalsim params: --model: unknown model '%s' (ergometer, track, "
                            "trainer)\n",
                    model);
            return PS_EXIT_USAGE;
        }
    }
    ps_params_default(&p);
    if (config != NULL && ps_config_load(config, &p, msg, sizeof msg) != 0) {
        fprintf(stderr, "pedalsim params: %s\n", msg);
        return PS_EXIT_USAGE;
    }
    if (kind >= 0) {
        /* before any output: parameters the model cannot start from are bad
         * input (exit 2, nothing printed), as for `pedalsim sim` */
        const char *reason = "";
        if (ps_sim_init(&sim, &p, (ps_model_kind)kind, 1e-3, PS_RK_RK4) != PS_OK &&
            ps_sim_setup_probe(&p, (ps_model_kind)kind, 1e-3, PS_RK_RK4, &reason) != PS_OK) {
            fprintf(stderr, "pedalsim params: --model %s: cannot set up the model at the "
                            "default step of 1 ms: %s\n",
                    model, reason);
            return PS_EXIT_USAGE;
        }
    }
    printf("# pedalsim parameters (SI units)%s%s\n", config != NULL ? ", config " : "",
           config != NULL ? config : "");
    for (i = 0; i < ps_params_count(); i++) {
        const ps_param_desc *e = ps_params_desc_at(i);
        const char *w = ps_param_models_words(e);
        printf("%s = %.17g %s  # %s%s%s%s\n", e->name, ps_params_get(&p, e), e->unit, e->source,
               w != NULL ? " (acts on " : "", w != NULL ? w : "", w != NULL ? ")" : "");
    }
    ps_params_derive(&p, &d);
    printf("# derived quantities (computed from the parameters above, not settable)\n");
    for (i = 0; i < ps_derived_count(); i++) {
        const ps_derived_desc *e = ps_derived_desc_at(i);
        printf("%s = %.17g %s  # derived: %s\n", e->name, ps_derived_get(&d, e), e->unit, e->note);
    }
    if (kind >= 0) {
        print_state((ps_model_kind)kind, model);
    }
    return PS_EXIT_OK;
}
