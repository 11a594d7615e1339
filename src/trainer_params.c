/*
 * trainer_params.c - the trainer plant's parameter table (pedalsim/trainer.h):
 * every number with its unit, default, valid range and source. The
 * defaults here ARE the defaults.
 *
 * Sources
 *   [Wouterse91] Wouterse, IEE Proc. B 138(4) (1991) 153: eddy-current brake
 *                torque-speed law T = T_pk 2x / (1 + x^2).
 *   [FE-C]       ANT+ Device Profile Fitness Equipment (FE-C): defaults of
 *                the user-configuration and resistance pages (as the DBC's
 *                GenSigStartValue of AppUser / AppSim).
 *   [docs/model.md]   the project's model reference, section 7.
 *   est.         engineering estimate, override by --param.
 */
#include <stddef.h>

#include "pedalsim/error.h"
#include "pedalsim/trainer.h"

#define R PS_PARAM_REAL
#define SW PS_PARAM_SWITCH
#define P(field, unit, def, lo, hi, kind, src) \
    {#field, unit, def, lo, hi, src, offsetof(ps_trainer_params, field), kind, PS_PARAM_ALL_MODELS}

static const ps_trainer_param_desc table[] = {
    P(trainer_flywheel_ratio, "1", 1.0, 0.1, 50.0, R,
      "est.: direct-drive trainer, flywheel on the rear axle"),
    P(trainer_brake_max_Nm, "N*m", 60.0, 0.0, 1000.0, R,
      "est.: ~2000-2200 W at 40 km/h quoted for direct-drive trainers / 33 rad/s"),
    P(trainer_brake_crit_rpm, "rpm", 300.0, 1.0, 100000.0, R,
      "est.: critical speed of the [Wouterse91] law near the top of the speed range"),
    P(trainer_brake_tau_s, "s", 0.05, 1.0e-4, 10.0, R,
      "est.: coil L/R and current-driver lag of an eddy-current brake"),
    P(trainer_wheel_radius_m, "m", 0.334, 0.05, 2.0, R,
      "[docs/model.md] 700c x 22 mm tubular, as ps_params wheel_radius_m"),
    P(trainer_rider_mass_kg, "kg", 75.0, 1.0, 500.0, R, "[FE-C] default user weight"),
    P(trainer_bike_mass_kg, "kg", 10.0, 0.0, 100.0, R, "[FE-C] default bike weight"),
    P(trainer_crr, "1", 0.004, 0.0, 0.1, R, "[FE-C] default rolling resistance"),
    P(trainer_cda_rho_kg_m, "kg/m", 0.51, 0.0, 10.0, R,
      "[FE-C] default wind resistance coefficient"),
    P(trainer_wheels_inertia_kgm2, "kg*m^2", 0.18, 0.0, 10.0, R,
      "[docs/model.md] front 0.08 + rear 0.10 (road m_eff)"),
    P(trainer_inertia_emulation, "1", 1.0, 0.0, 1.0, SW,
      "switch: SIM adds (m_eff r^2 - I_flywheel) * acceleration"),
    P(trainer_accel_tau_s, "s", 1.0, 1.0e-3, 10.0, R,
      "est.: acceleration low-pass; filters the pedal-stroke ripple (see trainer.h)"),
};

#define N_TABLE (sizeof table / sizeof table[0])

static void store(ps_trainer_params *tp, const ps_trainer_param_desc *d, double v)
{
    ((double *)(void *)tp)[d->offset / sizeof(double)] = v;
}

double ps_trainer_params_get(const ps_trainer_params *tp, const ps_trainer_param_desc *d)
{
    return ((const double *)(const void *)tp)[d->offset / sizeof(double)];
}

static int str_eq(const char *a, const char *b)
{
    while (*a != '\0' && *a == *b) {
        a++;
        b++;
    }
    return *a == *b;
}

void ps_trainer_params_default(ps_trainer_params *tp)
{
    size_t i;
    if (tp == NULL) {
        return;
    }
    for (i = 0; i < N_TABLE; i++) {
        store(tp, &table[i], table[i].def);
    }
}

size_t ps_trainer_params_count(void)
{
    return N_TABLE;
}

const ps_trainer_param_desc *ps_trainer_params_desc_at(size_t i)
{
    return i < N_TABLE ? &table[i] : NULL;
}

const ps_trainer_param_desc *ps_trainer_params_find(const char *name)
{
    size_t i;
    if (name == NULL) {
        return NULL;
    }
    for (i = 0; i < N_TABLE; i++) {
        if (str_eq(table[i].name, name)) {
            return &table[i];
        }
    }
    return NULL;
}

int ps_trainer_params_set(ps_trainer_params *tp, const char *name, double value)
{
    const ps_trainer_param_desc *d;
    int rc;
    if (tp == NULL || name == NULL) {
        return PS_ERR_ARG;
    }
    d = ps_trainer_params_find(name);
    if (d == NULL) {
        return PS_ERR_UNKNOWN;
    }
    rc = ps_params_check_value(d, value);
    if (rc != PS_OK) {
        return rc;
    }
    store(tp, d, value);
    return PS_OK;
}

int ps_trainer_params_check(const ps_trainer_params *tp, size_t *bad_index)
{
    size_t i;
    if (tp == NULL) {
        return PS_ERR_ARG;
    }
    for (i = 0; i < N_TABLE; i++) {
        const int rc = ps_params_check_value(&table[i], ps_trainer_params_get(tp, &table[i]));
        if (rc != PS_OK) {
            if (bad_index != NULL) {
                *bad_index = i;
            }
            return rc;
        }
    }
    return PS_OK;
}
