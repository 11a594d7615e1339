/* test_model_params.c - the parameter table: full coverage of ps_params,
 * defaults, checked access, the derived segment data against docs/model.md
 * section 7, and agreement with the sub-models' own defaults. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "pedalsim/error.h"
#include "pedalsim/model.h"
#include "pedalsim/muscle.h"
#include "pedalsim/params.h"
#include "pedalsim/tyre.h"
#include "ps_test.h"

static int cmp_size(const void *a, const void *b)
{
    const size_t x = *(const size_t *)a, y = *(const size_t *)b;
    return x < y ? -1 : (x > y ? 1 : 0);
}

static void table_covers_every_field_once(void)
{
    const size_t n = ps_params_count();
    size_t *off = malloc(n * sizeof *off), i, j;
    PS_CHECK(off != NULL);
    if (off == NULL) {
        return;
    }
    for (i = 0; i < n; i++) {
        off[i] = ps_params_desc_at(i)->offset;
        for (j = 0; j < i; j++) {
            PS_CHECK(strcmp(ps_params_desc_at(i)->name, ps_params_desc_at(j)->name) != 0);
        }
    }
    qsort(off, n, sizeof *off, cmp_size);
    for (i = 0; i < n; i++) {
        PS_CHECK_EQ_INT(off[i], i * sizeof(double));
    }
    PS_CHECK_EQ_INT(n * sizeof(double), sizeof(ps_params));
    PS_CHECK(ps_params_desc_at(n) == NULL);
    PS_INFO("%zu parameters", n);
    free(off);
    /* the derived table covers ps_derived the same way */
    {
        const size_t nd = ps_derived_count();
        PS_CHECK_EQ_INT(nd * sizeof(double), sizeof(ps_derived));
        for (i = 0; i < nd; i++) {
            PS_CHECK_EQ_INT(ps_derived_desc_at(i)->offset, i * sizeof(double));
        }
        PS_INFO("%zu derived quantities", nd);
    }
}

static void defaults_are_in_range_and_match_table(void)
{
    ps_params p;
    size_t i, bad = 999;
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_params_check(&p, &bad), PS_OK);
    for (i = 0; i < ps_params_count(); i++) {
        const ps_param_desc *d = ps_params_desc_at(i);
        PS_CHECK(ps_params_get(&p, d) == d->def);
        PS_CHECK(d->def >= d->min && d->def <= d->max);
        PS_CHECK(d->unit != NULL && d->unit[0] != '\0');
        PS_CHECK(d->source != NULL && d->source[0] != '\0');
    }
    PS_CHECK(fabs(p.init_crank_angle_rad - 75.0 * M_PI / 180.0) < 1e-15);
    PS_CHECK(p.strength_scale == 1.5 && p.velocity_scale == 1.0);
    PS_CHECK(p.gear_ratio == 4.0 && p.ergo_inertia_kgm2 == 37.16);
}

static void set_is_checked(void)
{
    ps_params p, q;
    ps_params_default(&p);
    q = p;
    PS_CHECK_EQ_INT(ps_params_set(&p, "rider_mass_kg", 70.0), PS_OK);
    PS_CHECK(p.rider_mass_kg == 70.0);
    PS_CHECK_EQ_INT(ps_params_set(&p, "no_such_param", 1.0), PS_ERR_UNKNOWN);
    PS_CHECK_EQ_INT(ps_params_set(&p, "rider_mass_kg", NAN), PS_ERR_NONFINITE);
    PS_CHECK_EQ_INT(ps_params_set(&p, "rider_mass_kg", INFINITY), PS_ERR_NONFINITE);
    PS_CHECK_EQ_INT(ps_params_set(&p, "rider_mass_kg", 1e6), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_params_set(&p, "muscles_enable", 0.5), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_params_set(&p, "proj_max_iter", 2.5), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_params_set(NULL, "rider_mass_kg", 1.0), PS_ERR_ARG);
    PS_CHECK(p.rider_mass_kg == 70.0);
    p.rider_mass_kg = q.rider_mass_kg;
    PS_CHECK(memcmp(&p, &q, sizeof p) == 0);
    PS_CHECK(ps_params_find("anderson_knee_ext_c3_rad") != NULL);
    PS_CHECK(ps_params_find("exc_ankle_df_off_rad") != NULL);
    PS_CHECK(ps_params_find("thigh_length_m") == NULL); /* derived, not settable */
}

/* An integer entry accepts every whole number of its range, however large
 * (the test converted to long: undefined beyond its range, and 1e19 came
 * back as LONG_MIN, so a whole 1e19 was refused; on a 32-bit long so was
 * 3e9). */
static void int_kind_whole_numbers_of_any_size(void)
{
    const ps_param_desc d = {"n", "1", 0.0, -1e20, 1e20, "test", 0, PS_PARAM_INT,
                             PS_PARAM_ALL_MODELS};
    PS_CHECK_EQ_INT(ps_params_check_value(&d, 1e19), PS_OK);
    PS_CHECK_EQ_INT(ps_params_check_value(&d, -1e19), PS_OK);
    PS_CHECK_EQ_INT(ps_params_check_value(&d, 3e9), PS_OK);
    PS_CHECK_EQ_INT(ps_params_check_value(&d, 1e20), PS_OK);
    PS_CHECK_EQ_INT(ps_params_check_value(&d, -0.0), PS_OK);
    PS_CHECK_EQ_INT(ps_params_check_value(&d, 4503599627370495.5), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_params_check_value(&d, -2.5), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_params_check_value(&d, 1e-300), PS_ERR_RANGE);
}

static void relations_are_checked(void)
{
    ps_params p;
    size_t bad = 0;
    ps_params_default(&p);
    p.anderson[2].c5_rad_s = p.anderson[2].c4_rad_s; /* C5 must exceed C4 */
    PS_CHECK_EQ_INT(ps_params_check(&p, &bad), PS_ERR_RANGE);
    PS_CHECK(strcmp(ps_params_desc_at(bad)->name, "anderson_knee_ext_c5_rad_s") == 0);
    ps_params_default(&p);
    p.thigh_mass_frac = 0.3;
    p.shank_mass_frac = 0.2;
    p.foot_mass_frac = 0.1; /* legs heavier than 90 % of the rider */
    PS_CHECK_EQ_INT(ps_params_check(&p, &bad), PS_ERR_RANGE);
    p.rider_mass_kg = NAN;
    PS_CHECK_EQ_INT(ps_params_check(&p, &bad), PS_ERR_NONFINITE);
    PS_CHECK(strcmp(ps_params_desc_at(bad)->name, "rider_mass_kg") == 0);
}

/* Every entry at its min and at its max (the others at their defaults):
 * unless a relation between parameters refuses it, every model kind builds
 * (its sub-models' own checks, tyre.h and muscle.h, accept the table's whole
 * range; tyre_mf_c up to 3 and tyre_mf_d 0 passed the table but not the
 * tyre model). The initial state may still be out of the legs' reach. */
static void every_limit_builds_every_model(void)
{
    static ps_model m; /* large: static storage */
    size_t i, n_ok = 0, n_rel = 0;
    int k, kind;
    for (i = 0; i < ps_params_count(); i++) {
        const ps_param_desc *d = ps_params_desc_at(i);
        for (k = 0; k < 2; k++) {
            const double v = k == 0 ? d->min : d->max;
            ps_params p;
            ps_params_default(&p);
            PS_CHECK_EQ_INT(ps_params_set(&p, d->name, v), PS_OK);
            if (ps_params_check(&p, NULL) != PS_OK) {
                n_rel++;
                continue;
            }
            for (kind = 0; kind < 3; kind++) {
                const int rc = ps_model_init(&m, &p, (ps_model_kind)kind);
                if (kind == PS_MODEL_TRACK && p.wheel_radius_m > p.tyre_free_radius_m) {
                    /* the track model's own relation: a rolling radius
                     * above the unloaded one (model.h ps_model_init) */
                    PS_CHECK_EQ_INT(rc, PS_ERR_RANGE);
                    n_rel++;
                    continue;
                }
                PS_CHECK_EQ_INT(rc, PS_OK);
                if (rc != PS_OK) {
                    printf("       %s = %g: model kind %d: %s\n", d->name, v, kind,
                           ps_strerror(rc));
                }
                n_ok += rc == PS_OK;
            }
        }
    }
    PS_INFO("%zu limit x model builds, %zu limits refused by a relation", n_ok, n_rel);
}

/* The initial posture: the defaults well inside the human range; a hip
 * 0.3 m above the bracket closes the legs only with the thigh folded back
 * through the trunk, and ps_model_initial_state refuses it. */
static void initial_posture_in_human_range(void)
{
    static ps_model m; /* large: static storage */
    static double x[PS_MODEL_MAX_X];
    double ang[PS_N_JOINT];
    const double nan_angles[PS_N_JOINT] = {0.5, 1.0, 0.0, 0.5, NAN, 0.0};
    ps_params p;
    int j;
    ps_params_default(&p);
    PS_CHECK_EQ_INT(ps_model_init(&m, &p, PS_MODEL_TRACK), PS_OK);
    PS_CHECK_EQ_INT(ps_model_initial_posture(&m, ang), PS_OK);
    PS_CHECK_EQ_INT(ps_model_outside_range(ang), -1);
    PS_CHECK_EQ_INT(ps_model_initial_state(&m, x), PS_OK);
    for (j = 0; j < PS_N_JOINT; j += 3) { /* at least 20 deg inside */
        PS_CHECK(ang[j] > PS_MODEL_HIP_MIN_RAD + 0.35 && ang[j] < PS_MODEL_HIP_MAX_RAD - 0.35);
        PS_CHECK(ang[j + 1] > PS_MODEL_KNEE_MIN_RAD + 0.35 &&
                 ang[j + 1] < PS_MODEL_KNEE_MAX_RAD - 0.35);
        PS_CHECK(ang[j + 2] > PS_MODEL_ANKLE_MIN_RAD + 0.35 &&
                 ang[j + 2] < PS_MODEL_ANKLE_MAX_RAD - 0.35);
    }
    PS_INFO("default initial posture (deg): right %.1f %.1f %.1f, left %.1f %.1f %.1f",
            ang[0] * 57.29578, ang[1] * 57.29578, ang[2] * 57.29578, ang[3] * 57.29578,
            ang[4] * 57.29578, ang[5] * 57.29578);
    PS_CHECK_EQ_INT(ps_params_set(&p, "hip_z_m", 0.3), PS_OK);
    PS_CHECK_EQ_INT(ps_model_init(&m, &p, PS_MODEL_TRACK), PS_OK);
    PS_CHECK_EQ_INT(ps_model_initial_posture(&m, ang), PS_OK);
    PS_CHECK_EQ_INT(ps_model_outside_range(ang), 0); /* the right hip */
    PS_CHECK(ang[0] < PS_MODEL_HIP_MIN_RAD);
    PS_CHECK_EQ_INT(ps_model_initial_state(&m, x), PS_ERR_RANGE);
    PS_CHECK_EQ_INT(ps_model_outside_range(nan_angles), 4);
    /* out of reach: the posture cannot be formed at all */
    PS_CHECK_EQ_INT(ps_params_set(&p, "hip_z_m", 1.2), PS_OK);
    PS_CHECK_EQ_INT(ps_model_init(&m, &p, PS_MODEL_ERGOMETER), PS_OK);
    PS_CHECK_EQ_INT(ps_model_initial_posture(&m, ang), PS_ERR_RANGE);
}

static void derived_matches_model_md(void)
{
    ps_params p;
    ps_derived d;
    ps_params_default(&p);
    ps_params_derive(&p, &d);
    /* docs/model.md section 7 (rounded there to the digits given) */
    PS_CHECK_NEAR(d.scale, 1.0339, 5e-5);
    PS_CHECK_NEAR(d.thigh_length_m, 0.4365, 5e-5);
    PS_CHECK_NEAR(d.thigh_mass_kg, 12.21, 5e-3);
    PS_CHECK_NEAR(d.thigh_com_m, 0.179, 5e-4);
    PS_CHECK_NEAR(d.thigh_inertia_kgm2, 0.252, 5e-4);
    PS_CHECK_NEAR(d.shank_length_m, 0.4552, 5e-5);
    PS_CHECK_NEAR(d.shank_mass_kg, 3.73, 5e-3);
    PS_CHECK_NEAR(d.shank_com_m, 0.200, 5e-4);
    PS_CHECK_NEAR(d.shank_inertia_kgm2, 0.047, 5e-4);
    PS_CHECK_NEAR(d.foot_mass_kg, 1.18, 5e-3);
    PS_CHECK_NEAR(d.foot_inertia_kgm2, 0.0051, 1e-4); /* 0.00505 rounded */
    PS_CHECK_NEAR(d.hat_mass_kg, 52.0, 0.1);
    PS_CHECK_NEAR(d.hat_com_x_m, -0.17 + 0.30 * cos(M_PI / 4), 1e-15);
    PS_CHECK_NEAR(d.total_mass_kg, 86.2 + 4.7 + 1.2 + 0.9, 1e-12);
    /* docs/model.md section 8: crank-equivalent inertia on 4:1 about 170-180 */
    PS_CHECK(d.crank_equiv_inertia_kgm2 > 160.0 && d.crank_equiv_inertia_kgm2 < 185.0);
    PS_INFO("thigh %.4f m %.3f kg COM %.4f m I %.4f; shank %.4f m %.3f kg COM %.4f m I %.4f; "
            "foot %.3f kg I %.5f; HAT %.2f kg; crank-equivalent %.1f kg m^2",
            d.thigh_length_m, d.thigh_mass_kg, d.thigh_com_m, d.thigh_inertia_kgm2,
            d.shank_length_m, d.shank_mass_kg, d.shank_com_m, d.shank_inertia_kgm2,
            d.foot_mass_kg, d.foot_inertia_kgm2, d.hat_mass_kg, d.crank_equiv_inertia_kgm2);
}

static void defaults_agree_with_sub_models(void)
{
    ps_params p;
    ps_tyre_params t;
    int i;
    ps_params_default(&p);
    for (i = 0; i < PS_N_EXERTION; i++) {
        PS_CHECK(p.anderson[i].c1 == ps_anderson_young_male[i].c1);
        PS_CHECK(p.anderson[i].c2 == ps_anderson_young_male[i].c2);
        PS_CHECK(p.anderson[i].c3_rad == ps_anderson_young_male[i].c3);
        PS_CHECK(p.anderson[i].c4_rad_s == ps_anderson_young_male[i].c4);
        PS_CHECK(p.anderson[i].c5_rad_s == ps_anderson_young_male[i].c5);
        PS_CHECK(p.anderson[i].c6_s_rad == ps_anderson_young_male[i].c6);
    }
    PS_CHECK(p.strength_scale == PS_ANDERSON_STRENGTH_DEFAULT);
    PS_CHECK(p.velocity_scale == PS_ANDERSON_VELOCITY_DEFAULT);
    PS_CHECK(p.tau_act_s == PS_ACT_TAU_ACT_DEFAULT_S);
    PS_CHECK(p.tau_deact_s == PS_ACT_TAU_DEACT_DEFAULT_S);
    ps_tyre_params_default(&t);
    PS_CHECK(p.tyre_kz_N_m == t.k_N_m && p.tyre_cz_Ns_m == t.c_Ns_m);
    PS_CHECK(p.tyre_damp_ramp_m == t.damping_ramp_m);
    PS_CHECK(p.tyre_mf_b == t.B && p.tyre_mf_c == t.C && p.tyre_mf_d == t.D && p.tyre_mf_e == t.E);
    PS_CHECK(p.tyre_kappa_max == t.kappa_max && p.tyre_relax_m == t.sigma_m);
    PS_CHECK(p.tyre_v_low_m_s == t.v_low_m_s);
    /* deliberately half of tyre.h's value (params_table.c: RK4 stability of the
     * front wheel's spin mode under dynamic loads) */
    PS_CHECK(p.tyre_vlow_damping_s_m == 0.5 * t.vlow_damping_s_m);
}

int main(void)
{
    PS_RUN(table_covers_every_field_once);
    PS_RUN(defaults_are_in_range_and_match_table);
    PS_RUN(set_is_checked);
    PS_RUN(int_kind_whole_numbers_of_any_size);
    PS_RUN(relations_are_checked);
    PS_RUN(every_limit_builds_every_model);
    PS_RUN(initial_posture_in_human_range);
    PS_RUN(derived_matches_model_md);
    PS_RUN(defaults_agree_with_sub_models);
    return ps_test_summary("model_params");
}
