/* test_can_codec.c - CRC-8 SAE J1850, the frame helpers and the generated
 * codec (pedalsim/can_db.h), checked against references written here from
 * the definitions: a bitwise CRC, a bit-by-bit Intel signal extractor driven
 * by the generated signal table, and directed rounding/saturation cases.
 * Fuzz: random payloads of every length 0..8 for every message. */
#include <math.h>
#include <stdint.h>
#include <string.h>

#include "pedalsim/can.h"
#include "pedalsim/can_db.h"
#include "pedalsim/crc8.h"
#include "pedalsim/error.h"
#include "ps_test.h"

/* splitmix64: deterministic PRNG of the fuzz cases */
static uint64_t rng_state = 0x5EED0F0CA7u;
static uint64_t rng(void)
{
    uint64_t z = (rng_state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
}
static double rng_unit(void) { return (double)(rng() >> 11) * (1.0 / 9007199254740992.0); }

/* Bitwise CRC-8, poly 0x1D, init 0xFF, xorout 0xFF: straight from the definition. */
static uint8_t crc_ref(const uint8_t *d, size_t n)
{
    unsigned c = 0xFF;
    size_t i;
    int b;
    for (i = 0; i < n; i++) {
        c ^= d[i];
        for (b = 0; b < 8; b++) {
            c = (c & 0x80u) ? ((c << 1) ^ 0x1Du) & 0xFFu : (c << 1) & 0xFFu;
        }
    }
    return (uint8_t)(c ^ 0xFFu);
}

/* Raw value of a signal read bit by bit (Intel: bit k of the payload is bit
 * k % 8 of byte k / 8), sign-extended. */
static int64_t ref_raw(const uint8_t *d, const ps_can_signal_info *s)
{
    uint64_t v = 0;
    unsigned k;
    for (k = 0; k < s->length; k++) {
        unsigned bit = s->start + k;
        if (d[bit / 8] & (1u << (bit % 8))) {
            v |= (uint64_t)1 << k;
        }
    }
    if (s->is_signed && (v & ((uint64_t)1 << (s->length - 1)))) {
        return (int64_t)v - ((int64_t)1 << s->length);
    }
    return (int64_t)v;
}

/* Writes raw into the payload bit by bit. */
static void ref_put(uint8_t *d, const ps_can_signal_info *s, int64_t raw)
{
    uint64_t v = (uint64_t)raw;
    unsigned k;
    for (k = 0; k < s->length; k++) {
        unsigned bit = s->start + k;
        if (v & ((uint64_t)1 << k)) {
            d[bit / 8] = (uint8_t)(d[bit / 8] | (1u << (bit % 8)));
        } else {
            d[bit / 8] = (uint8_t)(d[bit / 8] & ~(1u << (bit % 8)));
        }
    }
}

static int mux_of(const ps_can_msg_info *m, const uint8_t *d)
{
    unsigned k;
    for (k = 0; k < m->n_signals; k++) {
        if (m->signals[k].mux == -2) {
            return (int)ref_raw(d, &m->signals[k]);
        }
    }
    return -1;
}

static int carried(const ps_can_signal_info *s, int mux)
{
    return s->mux < 0 || s->mux == mux;
}

static void crc8_check_value(void)
{
    const uint8_t check[9] = {'1', '2', '3', '4', '5', '6', '7', '8', '9'};
    uint8_t buf[64];
    size_t i, n;
    uint8_t c;
    PS_CHECK_EQ_INT(ps_crc8_j1850(check, 9), 0x4B);
    PS_CHECK_EQ_INT(ps_crc8_j1850(check, 9), PS_CRC8_J1850_CHECK);
    PS_CHECK_EQ_INT(crc_ref(check, 9), 0x4B);
    PS_CHECK_EQ_INT(ps_crc8_j1850(NULL, 0), 0x00);
    /* the table agrees with the bitwise definition on random data */
    for (n = 0; n < 2000; n++) {
        size_t len = (size_t)(rng() % sizeof buf);
        for (i = 0; i < len; i++) {
            buf[i] = (uint8_t)rng();
        }
        if (ps_crc8_j1850(buf, len) != crc_ref(buf, len)) {
            PS_CHECK(0);
            break;
        }
        /* incremental = one shot */
        c = ps_crc8_j1850_update(PS_CRC8_J1850_INIT, buf, len / 2);
        c = ps_crc8_j1850_update(c, buf + len / 2, len - len / 2);
        PS_CHECK_EQ_INT(c ^ PS_CRC8_J1850_XOROUT, crc_ref(buf, len));
    }
    PS_INFO("CRC-8 SAE J1850 of \"123456789\" = 0x%02X (table and bitwise agree on %d "
            "random buffers)", ps_crc8_j1850(check, 9), 2000);
}

static void frame_crc_covers_id_and_bytes_0_to_6(void)
{
    ps_can_frame f;
    uint8_t ref[9];
    int i, b, detected = 0, flips = 0;
    PS_CHECK_EQ_INT(ps_can_frame_init(&f, 0x111, 8), PS_OK);
    for (i = 0; i < 8; i++) {
        f.data[i] = (uint8_t)(0x11 * (i + 1));
    }
    ref[0] = 0x11;
    ref[1] = 0x01;
    memcpy(ref + 2, f.data, 7);
    PS_CHECK_EQ_INT(ps_can_frame_crc(&f), crc_ref(ref, 9));
    ps_can_frame_seal(&f);
    PS_CHECK_EQ_INT(f.data[7], crc_ref(ref, 9));
    PS_CHECK(ps_can_frame_crc_ok(&f));
    /* every single-bit error in bytes 0..7 and in the 11 identifier bits is caught */
    for (i = 0; i < 8; i++) {
        for (b = 0; b < 8; b++) {
            ps_can_frame g = f;
            g.data[i] = (uint8_t)(g.data[i] ^ (1u << b));
            flips++;
            detected += !ps_can_frame_crc_ok(&g);
        }
    }
    for (b = 0; b < 11; b++) {
        ps_can_frame g = f;
        g.id ^= 1u << b;
        flips++;
        detected += !ps_can_frame_crc_ok(&g);
    }
    PS_CHECK_EQ_INT(detected, flips);
    PS_INFO("single-bit errors detected: %d of %d (payload and identifier)", detected, flips);
    /* frame helpers reject what is not a classic 11-bit frame */
    PS_CHECK_EQ_INT(ps_can_frame_init(&f, 0x800, 8), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_can_frame_init(&f, 0x100, 9), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_can_frame_init(NULL, 0x100, 8), PS_ERR_ARG);
    f.id = 0x100 | PS_CAN_EFF_FLAG;
    PS_CHECK(!ps_can_frame_is_sff_data(&f));
    f.id = 0x100 | PS_CAN_RTR_FLAG;
    PS_CHECK(!ps_can_frame_is_sff_data(&f));
    f.id = 0x100;
    PS_CHECK(ps_can_frame_is_sff_data(&f));
    /* ... and take every one that is: the highest identifier 0x7FF, length 8,
     * length 0 */
    PS_CHECK_EQ_INT(ps_can_frame_init(&f, PS_CAN_SFF_MASK, 8), PS_OK);
    PS_CHECK_EQ_INT(f.id, PS_CAN_SFF_MASK);
    PS_CHECK(ps_can_frame_is_sff_data(&f));
    PS_CHECK_EQ_INT(ps_can_frame_init(&f, 0, 0), PS_OK);
    PS_CHECK(ps_can_frame_is_sff_data(&f));
    f.id = 0x800;
    PS_CHECK(!ps_can_frame_is_sff_data(&f));
}

static void alive_counter_nibble(void)
{
    ps_can_frame f;
    unsigned a;
    (void)ps_can_frame_init(&f, 0x100, 8);
    f.data[6] = 0x0A; /* low nibble belongs to signals */
    for (a = 0; a < 40; a++) {
        ps_can_frame_set_alive(&f, (uint8_t)a);
        PS_CHECK_EQ_INT(ps_can_frame_alive(&f), a % 16);
        PS_CHECK_EQ_INT(f.data[6] & 0x0F, 0x0A);
    }
    PS_CHECK_EQ_INT(ps_can_alive_delta(15, 0), 1);
    PS_CHECK_EQ_INT(ps_can_alive_delta(3, 3), 0);
    PS_CHECK_EQ_INT(ps_can_alive_delta(14, 2), 4);
    PS_CHECK_EQ_INT(ps_can_alive_delta(2, 1), 15);
}

static void table_matches_macros(void)
{
    size_t i;
    unsigned ncrc = 0;
    PS_CHECK_EQ_INT(ps_can_msg_table[PS_CAN_MSG_CRANK_TORQUE].offset, PS_CAN_CRANK_TORQUE_OFFSET);
    PS_CHECK_EQ_INT(PS_CAN_CRANK_TORQUE_FRAME_ID, 0x110);
    PS_CHECK_EQ_INT(PS_CAN_CRANK_TORQUE_CYCLE_TIME_MS, 10);
    PS_CHECK_EQ_INT(PS_CAN_BRAKE_COMMAND_TIMEOUT_MS, 50);
    PS_CHECK_EQ_INT(PS_CAN_STATUS_CYCLE_TIME_MS, 100);
    for (i = 0; i < PS_CAN_N_MSG; i++) {
        const ps_can_msg_info *m = &ps_can_msg_table[i];
        unsigned k, has_alive = 0;
        PS_CHECK_EQ_INT(m->length, 8);
        PS_CHECK(m->cycle_ms > 0);
        PS_CHECK(m->offset <= PS_CAN_MAX_OFFSET);
        if (i > 0) {
            PS_CHECK(m->offset > ps_can_msg_table[i - 1].offset); /* ascending, unique */
        }
        for (k = 0; k < m->n_signals; k++) {
            const ps_can_signal_info *s = &m->signals[k];
            if (strcmp(s->name, "AliveCounter") == 0) {
                has_alive = s->start == PS_CAN_ALIVE_START_BIT && s->length == PS_CAN_ALIVE_BITS;
            }
            if (strcmp(s->name, "Crc") == 0) {
                PS_CHECK(s->start == 8 * PS_CAN_CRC_BYTE && s->length == 8);
                PS_CHECK((m->flags & PS_CAN_MSG_F_CRC) != 0);
            }
            PS_CHECK(s->start + s->length <= 64);
            PS_CHECK(s->raw_min <= s->start_value && s->start_value <= s->raw_max);
        }
        PS_CHECK(has_alive);
        ncrc += (m->flags & PS_CAN_MSG_F_CRC) != 0;
    }
    PS_CHECK_EQ_INT(ncrc, PS_CAN_N_MSG - 1); /* all but Joints */
    PS_CHECK((PS_CAN_TX_MASK_PEDALSIM & PS_CAN_RX_MASK_PEDALSIM) == 0);
    PS_INFO("%u messages, %u with Crc", (unsigned)PS_CAN_N_MSG, ncrc);
}

static void encode_rounds_and_saturates(void)
{
    uint8_t u8;
    int16_t i16;
    uint16_t u16;
    /* round to nearest, halfway away from zero */
    PS_CHECK_EQ_INT(ps_can_control_effort_level_encode(50.2, &u8), 0);
    PS_CHECK_EQ_INT(u8, 100);
    PS_CHECK_EQ_INT(ps_can_control_effort_level_encode(50.25, &u8), 0);
    PS_CHECK_EQ_INT(u8, 101);
    PS_CHECK_EQ_INT(ps_can_control_effort_level_encode(100.2, &u8), 0); /* within resolution */
    PS_CHECK_EQ_INT(u8, 200);
    /* saturate to [min|max], never wrap: -1.0 is not 255 */
    PS_CHECK_EQ_INT(ps_can_control_effort_level_encode(-1.0, &u8), PS_CAN_ENC_SATURATED);
    PS_CHECK_EQ_INT(u8, 0);
    PS_CHECK_EQ_INT(ps_can_control_effort_level_encode(101.0, &u8), PS_CAN_ENC_SATURATED);
    PS_CHECK_EQ_INT(u8, 200); /* the DBC max, not the 8-bit max */
    PS_CHECK_EQ_INT(ps_can_control_effort_level_encode(INFINITY, &u8), PS_CAN_ENC_SATURATED);
    PS_CHECK_EQ_INT(u8, 200);
    PS_CHECK_EQ_INT(ps_can_control_effort_level_encode(NAN, &u8), PS_CAN_ENC_NONFINITE);
    PS_CHECK_EQ_INT(u8, 200); /* GenSigStartValue 200 (100 %) */
    /* signed: -655.36 .. 655.34 N*m in 0.02 */
    PS_CHECK_EQ_INT(ps_can_crank_torque_torque_total_encode(-0.03, &i16), 0);
    PS_CHECK_EQ_INT(i16, -2); /* -1.5 rounds away from zero */
    PS_CHECK_EQ_INT(ps_can_crank_torque_torque_total_encode(-1000.0, &i16), PS_CAN_ENC_SATURATED);
    PS_CHECK_EQ_INT(i16, -32768);
    PS_CHECK_EQ_INT(ps_can_crank_torque_torque_total_encode(1000.0, &i16), PS_CAN_ENC_SATURATED);
    PS_CHECK_EQ_INT(i16, 32767);
    PS_CHECK_EQ_INT(ps_can_crank_torque_torque_total_encode(-INFINITY, &i16), PS_CAN_ENC_SATURATED);
    PS_CHECK_EQ_INT(i16, -32768);
    PS_CHECK_NEAR(ps_can_crank_torque_torque_total_decode(i16), -655.36, 1e-12);
    /* offset signal: grade 0.01 % offset -200 %, range [-200|200] */
    PS_CHECK_EQ_INT(ps_can_app_sim_grade_encode(8.0, &u16), 0);
    PS_CHECK_EQ_INT(u16, 20800);
    PS_CHECK_NEAR(ps_can_app_sim_grade_decode(u16), 8.0, 1e-12);
    PS_CHECK_EQ_INT(ps_can_app_sim_grade_encode(250.0, &u16), PS_CAN_ENC_SATURATED);
    PS_CHECK_EQ_INT(u16, 40000);
    PS_CHECK(ps_can_app_sim_grade_is_in_range(40000));
    PS_CHECK(!ps_can_app_sim_grade_is_in_range(40001));
    PS_CHECK(!ps_can_control_command_is_in_range(4));
    PS_CHECK(ps_can_control_command_is_in_range(3));
}

static void sign_extension_of_short_signed_fields(void)
{
    ps_can_brake_command_t r, back;
    uint8_t d[8];
    ps_can_brake_command_init(&r);
    r.brake_mode = PS_CAN_BRAKE_COMMAND_BRAKE_MODE_SIM_CHOICE;
    PS_CHECK_EQ_INT(ps_can_brake_command_sim_wind_speed_encode(-0.01, &r.sim_wind_speed), 0);
    PS_CHECK_EQ_INT(ps_can_brake_command_pack(d, &r, sizeof d), 8);
    PS_CHECK_EQ_INT(d[5] | ((d[6] & 0x0F) << 8), 0xFFF); /* 12-bit two's complement of -1 */
    PS_CHECK_EQ_INT(ps_can_brake_command_unpack(&back, d, sizeof d), PS_OK);
    PS_CHECK_EQ_INT(back.sim_wind_speed, -1);
    PS_CHECK_NEAR(ps_can_brake_command_sim_wind_speed_decode(back.sim_wind_speed), -0.01, 1e-15);
    PS_CHECK_EQ_INT(ps_can_brake_command_sim_wind_speed_encode(-20.48, &r.sim_wind_speed), 0);
    (void)ps_can_brake_command_pack(d, &r, sizeof d);
    (void)ps_can_brake_command_unpack(&back, d, sizeof d);
    PS_CHECK_EQ_INT(back.sim_wind_speed, -2048);
    /* a multiplexed-out signal is neither packed nor unpacked */
    r.brake_mode = PS_CAN_BRAKE_COMMAND_BRAKE_MODE_ERG_CHOICE;
    r.erg_target_power = 1000;
    (void)ps_can_brake_command_pack(d, &r, sizeof d);
    (void)ps_can_brake_command_unpack(&back, d, sizeof d);
    PS_CHECK_EQ_INT(back.erg_target_power, 1000);
    PS_CHECK_EQ_INT(back.sim_wind_speed, 0);
    PS_CHECK_EQ_INT(d[5], 0);
}

static void size_checks(void)
{
    ps_can_status_t r;
    uint8_t d[9] = {0};
    ps_can_db_phys p;
    ps_can_status_init(&r);
    PS_CHECK_EQ_INT(ps_can_status_pack(d, &r, 7), PS_ERR_LENGTH);
    PS_CHECK_EQ_INT(ps_can_status_pack(d, &r, 9), 8);
    PS_CHECK_EQ_INT(ps_can_status_pack(NULL, &r, 8), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_can_status_unpack(&r, d, 7), PS_ERR_LENGTH);
    PS_CHECK_EQ_INT(ps_can_status_unpack(&r, d, 9), PS_ERR_LENGTH);
    PS_CHECK_EQ_INT(ps_can_status_unpack(&r, d, 8), PS_OK);
    PS_CHECK_EQ_INT(ps_can_status_unpack(NULL, d, 8), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_can_db_decode(PS_CAN_N_MSG, d, 8, &p), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_can_db_encode(PS_CAN_N_MSG, &p, d, 8), PS_ERR_ARG);
    PS_CHECK_EQ_INT(ps_can_db_encode(0, &p, d, 7), PS_ERR_LENGTH);
    PS_CHECK(ps_can_db_phys_signal(&p, PS_CAN_N_MSG, 0) == NULL);
    PS_CHECK(ps_can_db_phys_signal(&p, PS_CAN_MSG_CONTROL, 99) == NULL);
}

/* Every signal of every message (and every multiplexer value): random
 * physical values inside [min|max] survive encode -> pack -> unpack ->
 * decode within half a resolution step, and the payload bits are where the
 * table says (independent bit-by-bit extractor). Values outside saturate to
 * the limit with the flag. */
static void every_signal_round_trips(void)
{
    size_t i;
    unsigned k, trial;
    double worst = 0.0;
    long n = 0;
    for (i = 0; i < PS_CAN_N_MSG; i++) {
        const ps_can_msg_info *m = &ps_can_msg_table[i];
        int mux_lo = 0, mux_hi = 0, mux;
        for (k = 0; k < m->n_signals; k++) {
            if (m->signals[k].mux == -2) {
                mux_lo = (int)m->signals[k].raw_min;
                mux_hi = (int)m->signals[k].raw_max;
            }
        }
        for (mux = mux_lo; mux <= mux_hi; mux++) {
            for (trial = 0; trial < 200; trial++) {
                ps_can_db_phys p, q;
                double want[64];
                uint8_t d[8];
                int flags, rc;
                memset(&p, 0, sizeof p);
                for (k = 0; k < m->n_signals; k++) {
                    const ps_can_signal_info *s = &m->signals[k];
                    double *v = ps_can_db_phys_signal(&p, i, k);
                    if (v == NULL) {
                        continue;
                    }
                    if (s->mux == -2) {
                        want[k] = (double)mux;
                    } else if (trial == 0) {
                        want[k] = s->min;
                    } else if (trial == 1) {
                        want[k] = s->max;
                    } else {
                        want[k] = s->min + (s->max - s->min) * rng_unit();
                    }
                    *v = want[k];
                }
                flags = ps_can_db_encode(i, &p, d, sizeof d);
                PS_CHECK_EQ_INT(flags, 0);
                rc = ps_can_db_decode(i, d, sizeof d, &q);
                PS_CHECK_EQ_INT(rc, PS_OK);
                for (k = 0; k < m->n_signals; k++) {
                    const ps_can_signal_info *s = &m->signals[k];
                    double *v = ps_can_db_phys_signal(&q, i, k);
                    double ref, err;
                    if (v == NULL) {
                        continue;
                    }
                    if (!carried(s, mux)) {
                        PS_CHECK_EQ_INT(*v, 0);
                        continue;
                    }
                    ref = (double)ref_raw(d, s) * s->factor + s->offset;
                    err = fabs(*v - want[k]) / s->factor;
                    PS_CHECK_NEAR(*v, ref, 1e-9 * (1.0 + fabs(ref)));
                    PS_CHECK_LE(err, 0.5 + 1e-6);
                    if (err > worst) {
                        worst = err;
                    }
                    n++;
                }
            }
            /* out of range: each carried signal alone saturates to its limit */
            for (k = 0; k < m->n_signals; k++) {
                const ps_can_signal_info *s = &m->signals[k];
                ps_can_db_phys p, q;
                uint8_t d[8];
                double *v;
                unsigned j;
                if (s->mux != -1 && s->mux != mux) {
                    continue;
                }
                memset(&p, 0, sizeof p);
                for (j = 0; j < m->n_signals; j++) {
                    double *w = ps_can_db_phys_signal(&p, i, j);
                    if (w != NULL) {
                        *w = m->signals[j].mux == -2 ? (double)mux
                                                      : (m->signals[j].min + m->signals[j].max) / 2;
                    }
                }
                v = ps_can_db_phys_signal(&p, i, k);
                if (v == NULL || s->mux == -2) {
                    continue;
                }
                *v = s->max + 10.0 * s->factor;
                PS_CHECK_EQ_INT(ps_can_db_encode(i, &p, d, sizeof d), PS_CAN_ENC_SATURATED);
                PS_CHECK_EQ_INT(ref_raw(d, s), s->raw_max);
                *v = s->min - 10.0 * s->factor;
                PS_CHECK_EQ_INT(ps_can_db_encode(i, &p, d, sizeof d), PS_CAN_ENC_SATURATED);
                PS_CHECK_EQ_INT(ref_raw(d, s), s->raw_min);
                *v = NAN;
                PS_CHECK_EQ_INT(ps_can_db_encode(i, &p, d, sizeof d), PS_CAN_ENC_NONFINITE);
                PS_CHECK_EQ_INT(ref_raw(d, s), s->start_value);
                PS_CHECK_EQ_INT(ps_can_db_decode(i, d, sizeof d, &q), PS_OK);
            }
        }
    }
    PS_INFO("%ld signal round trips, worst error %.4f of a resolution step", n, worst);
}

/* Fuzz: random payloads of every length for every message; decode never
 * accepts a wrong length, and accepts a full payload exactly when every
 * carried signal (by the independent extractor) is inside its range. */
static void fuzz_decode_every_length(void)
{
    size_t i;
    long ok = 0, range = 0, len = 0, disagree = 0;
    int trial;
    for (trial = 0; trial < 20000; trial++) {
        uint8_t d[8];
        size_t n = (trial % 2) ? 8u : (size_t)(rng() % 9), b;
        ps_can_db_phys p;
        int rc;
        i = (size_t)(rng() % PS_CAN_N_MSG);
        for (b = 0; b < 8; b++) {
            d[b] = (uint8_t)rng();
        }
        if (trial % 3 == 0) {
            /* bias toward valid contents: place in-range values, then corrupt one */
            const ps_can_msg_info *m = &ps_can_msg_table[i];
            unsigned k;
            for (k = 0; k < m->n_signals; k++) {
                const ps_can_signal_info *s = &m->signals[k];
                int64_t span = s->raw_max - s->raw_min + 1;
                ref_put(d, s, s->raw_min + (int64_t)(rng() % (uint64_t)span));
            }
            if (rng() % 2) {
                d[rng() % 8] = (uint8_t)rng();
            }
        }
        rc = ps_can_db_decode(i, d, n, &p);
        if (n != 8) {
            len += rc == PS_ERR_LENGTH;
            disagree += rc != PS_ERR_LENGTH;
            continue;
        }
        {
            const ps_can_msg_info *m = &ps_can_msg_table[i];
            int mux = mux_of(m, d), in = 1;
            unsigned k;
            for (k = 0; k < m->n_signals; k++) {
                const ps_can_signal_info *s = &m->signals[k];
                int64_t r;
                if (!carried(s, mux)) {
                    continue;
                }
                r = ref_raw(d, s);
                if (r < s->raw_min || r > s->raw_max) {
                    in = 0;
                }
            }
            if (in) {
                ok += rc == PS_OK;
                disagree += rc != PS_OK;
            } else {
                range += rc == PS_ERR_RANGE;
                disagree += rc != PS_ERR_RANGE;
            }
        }
    }
    PS_CHECK_EQ_INT(disagree, 0);
    PS_CHECK(ok > 1000 && range > 1000 && len > 5000);
    PS_INFO("20000 random payloads: %ld accepted, %ld out of range, %ld wrong length, "
            "%ld disagreements with the reference", ok, range, len, disagree);
}

int main(void)
{
    PS_RUN(crc8_check_value);
    PS_RUN(frame_crc_covers_id_and_bytes_0_to_6);
    PS_RUN(alive_counter_nibble);
    PS_RUN(table_matches_macros);
    PS_RUN(encode_rounds_and_saturates);
    PS_RUN(sign_extension_of_short_signed_fields);
    PS_RUN(size_checks);
    PS_RUN(every_signal_round_trips);
    PS_RUN(fuzz_decode_every_length);
    return ps_test_summary("can_codec");
}
