/*
 * pedalsim/can_db.h - the CAN message set of pedalsim: codec generated from
 * hil/pedalsim.dbc by hil/tools/dbcgen.py, do not edit.
 *
 * Per message (cantools' conventions, with saturating encoders):
 *   struct <msg>_t          raw values as on the wire (fixed-width integers);
 *   struct <msg>_phys       physical values in the DBC's units (double),
 *                           without AliveCounter and Crc;
 *   <msg>_pack(dst, src, size)   raw -> 8 payload bytes; size >= 8; returns 8
 *                           or PS_ERR_ARG / PS_ERR_LENGTH;
 *   <msg>_unpack(dst, src, size) 8 payload bytes -> raw, sign-extended;
 *                           size must be exactly 8; PS_OK / PS_ERR_ARG /
 *                           PS_ERR_LENGTH; for a multiplexed message only the
 *                           signals of the received multiplexer value are set,
 *                           the others are 0;
 *   <msg>_init(raw)         every signal at its GenSigStartValue;
 *   <msg>_encode(raw, phys) physical -> raw, every signal (not AliveCounter or
 *                           Crc); returns the OR of the signals' PS_CAN_ENC_* flags;
 *   <msg>_decode(phys, raw) raw -> physical;
 *   <msg>_is_in_range(raw)  every carried signal within its [min|max];
 *   <msg>_<sig>_encode(value, &raw)  round to nearest (halfway away from zero),
 *                           saturate to the DBC's [min|max] (never wrap); returns 0,
 *                           PS_CAN_ENC_SATURATED (clamped to the nearest limit) or
 *                           PS_CAN_ENC_NONFINITE (NaN: raw = GenSigStartValue);
 *   <msg>_<sig>_decode(raw)  raw * factor + offset;
 *   <msg>_<sig>_is_in_range(raw).
 * Pointers: pack, unpack and the generic ps_can_db_* functions check theirs
 * (PS_ERR_ARG); the per-message and per-signal init, encode and decode
 * functions take pointers that must not be NULL (not checked, as in
 * cantools' generated code: they return flags, not an error code).
 * Macros: PS_CAN_<MSG>_OFFSET (identifier - base), _FRAME_ID (at the default
 * base), _LENGTH, _CYCLE_TIME_MS, _START_DELAY_MS (GenMsgStartDelayTime),
 * _TIMEOUT_MS (PsTimeoutTime), PS_CAN_MSG_<MSG> (index in ps_can_msg_table)
 * and PS_CAN_<MSG>_<SIG>_<NAME>_CHOICE for every VAL_ entry.
 * Generic access by index: ps_can_msg_table, ps_can_db_encode/_decode.
 *
 * Freestanding; no state; uses ps_round from pedalsim/math.h.
 *
 * The database (its general comment):
 *   pedalsim CAN database: the single source of truth of the simulator's CAN
 *   interface. Classic CAN, 8-byte frames, 11-bit identifiers, Intel
 *   (little-endian) signals only. Identifiers are written here for the
 *   default base 0x100; a deployment may move the whole set to another base:
 *   identifier = base + (DBC identifier - 0x100). End-to-end protection:
 *   every frame carries a 4-bit AliveCounter in bits 52..55 (byte 6, high
 *   nibble), incremented by one (modulo 16) at every transmission of that
 *   message; every frame but Joints carries Crc in byte 7: CRC-8 SAE J1850
 *   (polynomial 0x1D, initial value 0xFF, final XOR 0xFF, no reflection;
 *   check value 0x4B for the ASCII string 123456789) computed over the 11-bit
 *   identifier as two bytes (low byte, then high byte) followed by data bytes
 *   0..6. Receivers reject a frame with a length other than 8, a wrong Crc,
 *   or an AliveCounter that repeats or skips the previous frame's (see
 *   pedalsim/can_stream.h), and treat a message as stale when no frame was
 *   accepted for PsTimeoutTime ms. Bus load at 500 kbit/s, worst-case bit
 *   stuffing (135 bits per 8-byte frame): simulator 522.5 frames/s (3 x 100
 *   Hz, 2 x 50 Hz, 20 Hz, 4 x 10 Hz, Joints 62.5 Hz) = 70538 bit/s = 14.1 %;
 *   trainer controller 110 frames/s (BrakeCommand 100 Hz, TrainerStatus 10
 *   Hz) = 2.97 %; application 14 frames/s (Control 10 Hz, four App messages 1
 *   Hz) = 0.38 %; total 646.5 frames/s = 87278 bit/s = 17.5 % (14.4 % without
 *   stuffing, 111 bits per frame). Frame phases (GenMsgStartDelayTime) spread
 *   the simulator's frames over the 1 ms steps so that no step sends more
 *   than 2 frames (tests/test_can_stream.c checks it).
 */
#ifndef PEDALSIM_CAN_DB_H
#define PEDALSIM_CAN_DB_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

/* Encoder result flags (non-negative; OR-ed over a message). */
#define PS_CAN_ENC_SATURATED 1
#define PS_CAN_ENC_NONFINITE 2

#define PS_CAN_DEFAULT_BASE_ID 0x100u /* identifiers of the DBC */
#define PS_CAN_MAX_OFFSET 0x033u /* largest identifier - base */
#define PS_CAN_N_MSG 18u
#define PS_CAN_BITRATE 500000u /* bit/s the cycle times are laid out for */

/* Nodes (BU_), as bits. */
#define PS_CAN_NODE_PEDALSIM (1u << 0)
#define PS_CAN_NODE_TRAINER (1u << 1)
#define PS_CAN_NODE_APP (1u << 2)

/* Messages: index in ps_can_msg_table (ascending identifier). */
#define PS_CAN_MSG_CONTROL 0u
#define PS_CAN_MSG_BRAKE_COMMAND 1u
#define PS_CAN_MSG_CRANK_TORQUE 2u
#define PS_CAN_MSG_CRANK_MOTION 3u
#define PS_CAN_MSG_FLYWHEEL 4u
#define PS_CAN_MSG_CRANK_EVENT 5u
#define PS_CAN_MSG_POWER_ACCUM 6u
#define PS_CAN_MSG_SPEED 7u
#define PS_CAN_MSG_STATUS 8u
#define PS_CAN_MSG_RUN_INFO 9u
#define PS_CAN_MSG_TIMING 10u
#define PS_CAN_MSG_COUNTERS 11u
#define PS_CAN_MSG_JOINTS 12u
#define PS_CAN_MSG_TRAINER_STATUS 13u
#define PS_CAN_MSG_APP_ERG 14u
#define PS_CAN_MSG_APP_SIM 15u
#define PS_CAN_MSG_APP_RESISTANCE 16u
#define PS_CAN_MSG_APP_USER 17u

/* Message masks (bit = index): sent by / received by each node. */
#define PS_CAN_TX_MASK_PEDALSIM 0x01FFCu
#define PS_CAN_RX_MASK_PEDALSIM 0x3E003u
#define PS_CAN_TX_MASK_TRAINER 0x02002u
#define PS_CAN_RX_MASK_TRAINER 0x3CFFCu
#define PS_CAN_TX_MASK_APP 0x3C001u
#define PS_CAN_RX_MASK_APP 0x03FFCu

/* Message flags of ps_can_msg_info.flags. */
#define PS_CAN_MSG_F_CRC 1u /* carries Crc in byte 7 */
#define PS_CAN_MSG_F_MUX 2u /* multiplexed */

typedef struct {
    const char *name;  /* DBC name */
    const char *unit;  /* "" when none */
    uint8_t start;     /* Intel start bit (LSB) */
    uint8_t length;    /* bits, 1..32 */
    bool is_signed;
    int16_t mux;       /* multiplexer value carrying it; -1 = always, -2 = the multiplexer */
    double factor, offset, min, max;
    int64_t raw_min, raw_max, start_value;
} ps_can_signal_info;

typedef struct {
    const char *name;      /* DBC name */
    uint16_t offset;       /* identifier - base */
    uint8_t length;        /* DLC */
    uint8_t flags;         /* PS_CAN_MSG_F_* */
    uint16_t cycle_ms;     /* GenMsgCycleTime */
    uint16_t start_delay_ms; /* GenMsgStartDelayTime */
    uint16_t timeout_ms;   /* PsTimeoutTime, 0 = none */
    uint8_t sender;        /* PS_CAN_NODE_* */
    uint8_t receivers;     /* PS_CAN_NODE_* bits */
    uint8_t n_signals;
    const ps_can_signal_info *signals;
} ps_can_msg_info;

extern const ps_can_msg_info ps_can_msg_table[PS_CAN_N_MSG];

/* ---- Control (0x100, APP -> PEDALSIM, 100 ms) -----------------------------
 * Run control of the simulator. Each accepted frame is executed once (the
 * AliveCounter makes a repeated or late copy of a frame a rejected
 * duplicate). Senders repeat the frame every 100 ms as a keep-alive with
 * Command NONE. Model and Table take effect at the next RESET or START from
 * IDLE; EffortLevel and TargetCadence take effect at once (while a scenario
 * ramp of pedalsim run is running, it sets its value again every period).
 */
#define PS_CAN_CONTROL_OFFSET 0x000u
#define PS_CAN_CONTROL_FRAME_ID 0x100u
#define PS_CAN_CONTROL_LENGTH 8u
#define PS_CAN_CONTROL_CYCLE_TIME_MS 100u
#define PS_CAN_CONTROL_START_DELAY_MS 0u
#define PS_CAN_CONTROL_TIMEOUT_MS 1000u
#define PS_CAN_CONTROL_COMMAND_NONE_CHOICE 0u
#define PS_CAN_CONTROL_COMMAND_START_CHOICE 1u
#define PS_CAN_CONTROL_COMMAND_STOP_CHOICE 2u
#define PS_CAN_CONTROL_COMMAND_RESET_CHOICE 3u
#define PS_CAN_CONTROL_MODEL_ERGOMETER_CHOICE 0u
#define PS_CAN_CONTROL_MODEL_TRACK_CHOICE 1u
#define PS_CAN_CONTROL_MODEL_TRAINER_CHOICE 2u
#define PS_CAN_CONTROL_TABLE_BUILTIN_CHOICE 0u
#define PS_CAN_CONTROL_TABLE_FILE_CHOICE 1u
#define PS_CAN_CONTROL_TABLE_CRUISE_CHOICE 2u
#define PS_CAN_CONTROL_TABLE_PASSIVE_CHOICE 3u

typedef struct {
    uint8_t command; /* 0|4@1+ (1,0) [0|3] "" */
    uint8_t model; /* 4|4@1+ (1,0) [0|2] "" */
    uint8_t table; /* 8|4@1+ (1,0) [0|3] "" */
    uint8_t effort_level; /* 16|8@1+ (0.5,0) [0|100] "%" */
    uint8_t target_cadence; /* 24|8@1+ (1,0) [0|250] "rpm" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_control_t;

typedef struct {
    /*
     * 0 NONE: only apply the settings; 1 START; 2 STOP (hold state, stop
     * integrating); 3 RESET (re-initialise the model with Model and Table).
     */
    double command; /* no unit, [0|3] */
    /*
     * Model to run after the next RESET or START from IDLE (pedalsim/sim.h
     * ps_model_kind).
     */
    double model; /* no unit, [0|2] */
    /*
     * Excitation source: BUILTIN the built-in crank-angle excitation pattern
     * scaled by EffortLevel; FILE an optimal table given on the runner's
     * command line (--table file:PATH or file:builtin; refused when none was
     * given): its rows, then its crank-angle x cadence map, scaled by
     * EffortLevel; CRUISE the crank-angle x cadence optimal-table map under
     * an effort controller for long sessions; PASSIVE none (passive rider).
     */
    double table; /* no unit, [0|3] */
    /* Rider effort: scale of the excitations, 0..100 %. */
    double effort_level; /* %, [0|100] */
    /*
     * Cadence the rider's effort controller holds; 0 = no cadence control
     * (fixed EffortLevel).
     */
    double target_cadence; /* rpm, [0|250] */
} ps_can_control_phys;

int ps_can_control_pack(uint8_t *dst, const ps_can_control_t *src, size_t size);
int ps_can_control_unpack(ps_can_control_t *dst, const uint8_t *src, size_t size);
void ps_can_control_init(ps_can_control_t *msg);
int ps_can_control_encode(ps_can_control_t *raw, const ps_can_control_phys *phys);
void ps_can_control_decode(ps_can_control_phys *phys, const ps_can_control_t *raw);
bool ps_can_control_is_in_range(const ps_can_control_t *raw);
int ps_can_control_command_encode(double value, uint8_t *raw);
double ps_can_control_command_decode(uint8_t raw);
bool ps_can_control_command_is_in_range(uint8_t raw);
int ps_can_control_model_encode(double value, uint8_t *raw);
double ps_can_control_model_decode(uint8_t raw);
bool ps_can_control_model_is_in_range(uint8_t raw);
int ps_can_control_table_encode(double value, uint8_t *raw);
double ps_can_control_table_decode(uint8_t raw);
bool ps_can_control_table_is_in_range(uint8_t raw);
int ps_can_control_effort_level_encode(double value, uint8_t *raw);
double ps_can_control_effort_level_decode(uint8_t raw);
bool ps_can_control_effort_level_is_in_range(uint8_t raw);
int ps_can_control_target_cadence_encode(double value, uint8_t *raw);
double ps_can_control_target_cadence_decode(uint8_t raw);
bool ps_can_control_target_cadence_is_in_range(uint8_t raw);
int ps_can_control_alive_counter_encode(double value, uint8_t *raw);
double ps_can_control_alive_counter_decode(uint8_t raw);
bool ps_can_control_alive_counter_is_in_range(uint8_t raw);
int ps_can_control_crc_encode(double value, uint8_t *raw);
double ps_can_control_crc_decode(uint8_t raw);
bool ps_can_control_crc_is_in_range(uint8_t raw);

/* ---- BrakeCommand (0x101, TRAINER -> PEDALSIM, 10 ms) ---------------------
 * Brake command from the trainer controller to the simulated trainer plant,
 * multiplexed by BrakeMode: TORQUE applies BrakeTorque (with the plant's
 * actuator lag and speed-dependent limit); ERG, SIM and RESISTANCE ask the
 * plant to close that loop itself with the given target. Stale after 50 ms:
 * the simulator then applies its documented fallback (flagged in
 * Status.FaultFlags and Flywheel.BrakeMode).
 */
#define PS_CAN_BRAKE_COMMAND_OFFSET 0x001u
#define PS_CAN_BRAKE_COMMAND_FRAME_ID 0x101u
#define PS_CAN_BRAKE_COMMAND_LENGTH 8u
#define PS_CAN_BRAKE_COMMAND_CYCLE_TIME_MS 10u
#define PS_CAN_BRAKE_COMMAND_START_DELAY_MS 0u
#define PS_CAN_BRAKE_COMMAND_TIMEOUT_MS 50u
#define PS_CAN_BRAKE_COMMAND_BRAKE_MODE_OFF_CHOICE 0u
#define PS_CAN_BRAKE_COMMAND_BRAKE_MODE_TORQUE_CHOICE 1u
#define PS_CAN_BRAKE_COMMAND_BRAKE_MODE_ERG_CHOICE 2u
#define PS_CAN_BRAKE_COMMAND_BRAKE_MODE_SIM_CHOICE 3u
#define PS_CAN_BRAKE_COMMAND_BRAKE_MODE_RESISTANCE_CHOICE 4u

typedef struct {
    uint8_t brake_mode; /* 0|4@1+ (1,0) [0|4] "" (multiplexer) */
    uint16_t brake_torque; /* 8|16@1+ (0.01,0) [0|655.35] "N*m" (m1) */
    uint16_t erg_target_power; /* 8|16@1+ (0.25,0) [0|4000] "W" (m2) */
    uint16_t sim_grade; /* 8|16@1+ (0.01,-200) [-200|200] "%" (m3) */
    uint8_t sim_crr; /* 24|8@1+ (0.00005,0) [0|0.01275] "" (m3) */
    uint8_t sim_cd_a_rho; /* 32|8@1+ (0.01,0) [0|2.55] "kg/m" (m3) */
    int16_t sim_wind_speed; /* 40|12@1- (0.01,0) [-20.48|20.47] "m/s" (m3) */
    uint8_t resistance_level; /* 8|8@1+ (0.5,0) [0|100] "%" (m4) */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_brake_command_t;

typedef struct {
    /* Multiplexer: which brake target this frame carries. */
    double brake_mode; /* no unit, [0|4] */
    /* Commanded brake torque at the trainer flywheel. */
    double brake_torque; /* N*m, [0|655.35], multiplexer value 1 */
    /* ERG target power, ANT+ FE-C page 49 resolution (0.25 W, 0..4000 W). */
    double erg_target_power; /* W, [0|4000], multiplexer value 2 */
    /*
     * SIM grade, ANT+ FE-C page 51 resolution (0.01 %, offset -200 %). The
     * simulated plant's road model takes -100..100 %: a frame beyond that is
     * refused and counted (the previous command stays in use).
     */
    double sim_grade; /* %, [-200|200], multiplexer value 3 */
    /*
     * SIM rolling resistance coefficient, ANT+ FE-C page 51 resolution
     * (5e-5).
     */
    double sim_crr; /* no unit, [0|0.01275], multiplexer value 3 */
    /*
     * SIM wind resistance coefficient Cd*A*rho, ANT+ FE-C page 50 resolution
     * (0.01 kg/m).
     */
    double sim_cd_a_rho; /* kg/m, [0|2.55], multiplexer value 3 */
    /* SIM head-wind speed (+ against the rider). */
    double sim_wind_speed; /* m/s, [-20.48|20.47], multiplexer value 3 */
    /*
     * Basic resistance, ANT+ FE-C page 48 resolution (0.5 %) of the plant's
     * maximum brake torque.
     */
    double resistance_level; /* %, [0|100], multiplexer value 4 */
} ps_can_brake_command_phys;

int ps_can_brake_command_pack(uint8_t *dst, const ps_can_brake_command_t *src, size_t size);
int ps_can_brake_command_unpack(ps_can_brake_command_t *dst, const uint8_t *src, size_t size);
void ps_can_brake_command_init(ps_can_brake_command_t *msg);
int ps_can_brake_command_encode(ps_can_brake_command_t *raw, const ps_can_brake_command_phys *phys);
void ps_can_brake_command_decode(ps_can_brake_command_phys *phys, const ps_can_brake_command_t *raw);
bool ps_can_brake_command_is_in_range(const ps_can_brake_command_t *raw);
int ps_can_brake_command_brake_mode_encode(double value, uint8_t *raw);
double ps_can_brake_command_brake_mode_decode(uint8_t raw);
bool ps_can_brake_command_brake_mode_is_in_range(uint8_t raw);
int ps_can_brake_command_brake_torque_encode(double value, uint16_t *raw);
double ps_can_brake_command_brake_torque_decode(uint16_t raw);
bool ps_can_brake_command_brake_torque_is_in_range(uint16_t raw);
int ps_can_brake_command_erg_target_power_encode(double value, uint16_t *raw);
double ps_can_brake_command_erg_target_power_decode(uint16_t raw);
bool ps_can_brake_command_erg_target_power_is_in_range(uint16_t raw);
int ps_can_brake_command_sim_grade_encode(double value, uint16_t *raw);
double ps_can_brake_command_sim_grade_decode(uint16_t raw);
bool ps_can_brake_command_sim_grade_is_in_range(uint16_t raw);
int ps_can_brake_command_sim_crr_encode(double value, uint8_t *raw);
double ps_can_brake_command_sim_crr_decode(uint8_t raw);
bool ps_can_brake_command_sim_crr_is_in_range(uint8_t raw);
int ps_can_brake_command_sim_cd_a_rho_encode(double value, uint8_t *raw);
double ps_can_brake_command_sim_cd_a_rho_decode(uint8_t raw);
bool ps_can_brake_command_sim_cd_a_rho_is_in_range(uint8_t raw);
int ps_can_brake_command_sim_wind_speed_encode(double value, int16_t *raw);
double ps_can_brake_command_sim_wind_speed_decode(int16_t raw);
bool ps_can_brake_command_sim_wind_speed_is_in_range(int16_t raw);
int ps_can_brake_command_resistance_level_encode(double value, uint8_t *raw);
double ps_can_brake_command_resistance_level_decode(uint8_t raw);
bool ps_can_brake_command_resistance_level_is_in_range(uint8_t raw);
int ps_can_brake_command_alive_counter_encode(double value, uint8_t *raw);
double ps_can_brake_command_alive_counter_decode(uint8_t raw);
bool ps_can_brake_command_alive_counter_is_in_range(uint8_t raw);
int ps_can_brake_command_crc_encode(double value, uint8_t *raw);
double ps_can_brake_command_crc_decode(uint8_t raw);
bool ps_can_brake_command_crc_is_in_range(uint8_t raw);

/* ---- CrankTorque (0x110, PEDALSIM -> TRAINER,APP, 10 ms) ------------------
 * Crank torque applied by the legs, at the end of a simulator step. Sent with
 * CrankMotion from the same step.
 */
#define PS_CAN_CRANK_TORQUE_OFFSET 0x010u
#define PS_CAN_CRANK_TORQUE_FRAME_ID 0x110u
#define PS_CAN_CRANK_TORQUE_LENGTH 8u
#define PS_CAN_CRANK_TORQUE_CYCLE_TIME_MS 10u
#define PS_CAN_CRANK_TORQUE_START_DELAY_MS 0u
#define PS_CAN_CRANK_TORQUE_TIMEOUT_MS 50u

typedef struct {
    int16_t torque_total; /* 0|16@1- (0.02,0) [-655.36|655.34] "N*m" */
    int16_t torque_right; /* 16|16@1- (0.02,0) [-655.36|655.34] "N*m" */
    int16_t torque_left; /* 32|16@1- (0.02,0) [-655.36|655.34] "N*m" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_crank_torque_t;

typedef struct {
    /* Total crank torque of both legs, + driving the crank forward. */
    double torque_total; /* N*m, [-655.36|655.34] */
    /* Torque the right leg applies to the crank. */
    double torque_right; /* N*m, [-655.36|655.34] */
    /* Torque the left leg applies to the crank. */
    double torque_left; /* N*m, [-655.36|655.34] */
} ps_can_crank_torque_phys;

int ps_can_crank_torque_pack(uint8_t *dst, const ps_can_crank_torque_t *src, size_t size);
int ps_can_crank_torque_unpack(ps_can_crank_torque_t *dst, const uint8_t *src, size_t size);
void ps_can_crank_torque_init(ps_can_crank_torque_t *msg);
int ps_can_crank_torque_encode(ps_can_crank_torque_t *raw, const ps_can_crank_torque_phys *phys);
void ps_can_crank_torque_decode(ps_can_crank_torque_phys *phys, const ps_can_crank_torque_t *raw);
bool ps_can_crank_torque_is_in_range(const ps_can_crank_torque_t *raw);
int ps_can_crank_torque_torque_total_encode(double value, int16_t *raw);
double ps_can_crank_torque_torque_total_decode(int16_t raw);
bool ps_can_crank_torque_torque_total_is_in_range(int16_t raw);
int ps_can_crank_torque_torque_right_encode(double value, int16_t *raw);
double ps_can_crank_torque_torque_right_decode(int16_t raw);
bool ps_can_crank_torque_torque_right_is_in_range(int16_t raw);
int ps_can_crank_torque_torque_left_encode(double value, int16_t *raw);
double ps_can_crank_torque_torque_left_decode(int16_t raw);
bool ps_can_crank_torque_torque_left_is_in_range(int16_t raw);
int ps_can_crank_torque_alive_counter_encode(double value, uint8_t *raw);
double ps_can_crank_torque_alive_counter_decode(uint8_t raw);
bool ps_can_crank_torque_alive_counter_is_in_range(uint8_t raw);
int ps_can_crank_torque_crc_encode(double value, uint8_t *raw);
double ps_can_crank_torque_crc_decode(uint8_t raw);
bool ps_can_crank_torque_crc_is_in_range(uint8_t raw);

/* ---- CrankMotion (0x111, PEDALSIM -> TRAINER,APP, 10 ms) ------------------
 * Crank kinematics and power, at the end of the same simulator step as
 * CrankTorque.
 */
#define PS_CAN_CRANK_MOTION_OFFSET 0x011u
#define PS_CAN_CRANK_MOTION_FRAME_ID 0x111u
#define PS_CAN_CRANK_MOTION_LENGTH 8u
#define PS_CAN_CRANK_MOTION_CYCLE_TIME_MS 10u
#define PS_CAN_CRANK_MOTION_START_DELAY_MS 0u
#define PS_CAN_CRANK_MOTION_TIMEOUT_MS 50u

typedef struct {
    int16_t cadence; /* 0|16@1- (0.01,0) [-327.68|327.67] "rpm" */
    int16_t crank_power; /* 16|16@1- (0.25,0) [-8192|8191.75] "W" */
    uint16_t crank_angle; /* 32|16@1+ (0.01,0) [0|359.99] "deg" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_crank_motion_t;

typedef struct {
    /* Crank angular velocity. */
    double cadence; /* rpm, [-327.68|327.67] */
    /* Total crank torque times crank angular velocity. */
    double crank_power; /* W, [-8192|8191.75] */
    /*
     * Right crank angle, 0 = top dead centre, + in the pedalling direction,
     * wrapped to 0..360 deg.
     */
    double crank_angle; /* deg, [0|359.99] */
} ps_can_crank_motion_phys;

int ps_can_crank_motion_pack(uint8_t *dst, const ps_can_crank_motion_t *src, size_t size);
int ps_can_crank_motion_unpack(ps_can_crank_motion_t *dst, const uint8_t *src, size_t size);
void ps_can_crank_motion_init(ps_can_crank_motion_t *msg);
int ps_can_crank_motion_encode(ps_can_crank_motion_t *raw, const ps_can_crank_motion_phys *phys);
void ps_can_crank_motion_decode(ps_can_crank_motion_phys *phys, const ps_can_crank_motion_t *raw);
bool ps_can_crank_motion_is_in_range(const ps_can_crank_motion_t *raw);
int ps_can_crank_motion_cadence_encode(double value, int16_t *raw);
double ps_can_crank_motion_cadence_decode(int16_t raw);
bool ps_can_crank_motion_cadence_is_in_range(int16_t raw);
int ps_can_crank_motion_crank_power_encode(double value, int16_t *raw);
double ps_can_crank_motion_crank_power_decode(int16_t raw);
bool ps_can_crank_motion_crank_power_is_in_range(int16_t raw);
int ps_can_crank_motion_crank_angle_encode(double value, uint16_t *raw);
double ps_can_crank_motion_crank_angle_decode(uint16_t raw);
bool ps_can_crank_motion_crank_angle_is_in_range(uint16_t raw);
int ps_can_crank_motion_alive_counter_encode(double value, uint8_t *raw);
double ps_can_crank_motion_alive_counter_decode(uint8_t raw);
bool ps_can_crank_motion_alive_counter_is_in_range(uint8_t raw);
int ps_can_crank_motion_crc_encode(double value, uint8_t *raw);
double ps_can_crank_motion_crc_decode(uint8_t raw);
bool ps_can_crank_motion_crc_is_in_range(uint8_t raw);

/* ---- Flywheel (0x112, PEDALSIM -> TRAINER,APP, 10 ms) ---------------------
 * Trainer plant: flywheel speed and the brake as applied.
 */
#define PS_CAN_FLYWHEEL_OFFSET 0x012u
#define PS_CAN_FLYWHEEL_FRAME_ID 0x112u
#define PS_CAN_FLYWHEEL_LENGTH 8u
#define PS_CAN_FLYWHEEL_CYCLE_TIME_MS 10u
#define PS_CAN_FLYWHEEL_START_DELAY_MS 5u
#define PS_CAN_FLYWHEEL_TIMEOUT_MS 50u
#define PS_CAN_FLYWHEEL_BRAKE_MODE_OFF_CHOICE 0u
#define PS_CAN_FLYWHEEL_BRAKE_MODE_TORQUE_CHOICE 1u
#define PS_CAN_FLYWHEEL_BRAKE_MODE_ERG_CHOICE 2u
#define PS_CAN_FLYWHEEL_BRAKE_MODE_SIM_CHOICE 3u
#define PS_CAN_FLYWHEEL_BRAKE_MODE_RESISTANCE_CHOICE 4u
#define PS_CAN_FLYWHEEL_BRAKE_MODE_FALLBACK_CHOICE 5u

typedef struct {
    uint16_t flywheel_speed; /* 0|16@1+ (0.1,0) [0|6553.5] "rpm" */
    uint16_t brake_torque_actual; /* 16|16@1+ (0.01,0) [0|655.35] "N*m" */
    uint16_t brake_torque_limit; /* 32|16@1+ (0.01,0) [0|655.35] "N*m" */
    uint8_t brake_mode; /* 48|4@1+ (1,0) [0|5] "" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_flywheel_t;

typedef struct {
    /* Trainer or ergometer flywheel speed (0 when the model has none). */
    double flywheel_speed; /* rpm, [0|6553.5] */
    /* Brake torque the plant applies now (after actuator lag and limit). */
    double brake_torque_actual; /* N*m, [0|655.35] */
    /*
     * Largest brake torque the plant can apply at the present flywheel speed.
     */
    double brake_torque_limit; /* N*m, [0|655.35] */
    /*
     * Brake source in use: the last accepted BrakeCommand mode, or 5 FALLBACK
     * while the simulator's fallback is applied (BrakeCommand stale,
     * TrainerStatus stale once seen, or a command the plant's control law
     * refuses).
     */
    double brake_mode; /* no unit, [0|5] */
} ps_can_flywheel_phys;

int ps_can_flywheel_pack(uint8_t *dst, const ps_can_flywheel_t *src, size_t size);
int ps_can_flywheel_unpack(ps_can_flywheel_t *dst, const uint8_t *src, size_t size);
void ps_can_flywheel_init(ps_can_flywheel_t *msg);
int ps_can_flywheel_encode(ps_can_flywheel_t *raw, const ps_can_flywheel_phys *phys);
void ps_can_flywheel_decode(ps_can_flywheel_phys *phys, const ps_can_flywheel_t *raw);
bool ps_can_flywheel_is_in_range(const ps_can_flywheel_t *raw);
int ps_can_flywheel_flywheel_speed_encode(double value, uint16_t *raw);
double ps_can_flywheel_flywheel_speed_decode(uint16_t raw);
bool ps_can_flywheel_flywheel_speed_is_in_range(uint16_t raw);
int ps_can_flywheel_brake_torque_actual_encode(double value, uint16_t *raw);
double ps_can_flywheel_brake_torque_actual_decode(uint16_t raw);
bool ps_can_flywheel_brake_torque_actual_is_in_range(uint16_t raw);
int ps_can_flywheel_brake_torque_limit_encode(double value, uint16_t *raw);
double ps_can_flywheel_brake_torque_limit_decode(uint16_t raw);
bool ps_can_flywheel_brake_torque_limit_is_in_range(uint16_t raw);
int ps_can_flywheel_brake_mode_encode(double value, uint8_t *raw);
double ps_can_flywheel_brake_mode_decode(uint8_t raw);
bool ps_can_flywheel_brake_mode_is_in_range(uint8_t raw);
int ps_can_flywheel_alive_counter_encode(double value, uint8_t *raw);
double ps_can_flywheel_alive_counter_decode(uint8_t raw);
bool ps_can_flywheel_alive_counter_is_in_range(uint8_t raw);
int ps_can_flywheel_crc_encode(double value, uint8_t *raw);
double ps_can_flywheel_crc_decode(uint8_t raw);
bool ps_can_flywheel_crc_is_in_range(uint8_t raw);

/* ---- CrankEvent (0x113, PEDALSIM -> TRAINER,APP, 20 ms) -------------------
 * Crank-revolution accumulators in the style of Bluetooth Cycling Power
 * Measurement and ANT+ crank torque page 0x12, latched at the last crank
 * event (the right crank passing top dead centre going forward). Dropped
 * frames lose nothing: cadence = 60 * dRevolutions / dLastCrankEventTime,
 * mean torque = dAccumTorque / dRevolutions, differences taken modulo the
 * roll-over (unsigned: the accumulators never decrease).
 */
#define PS_CAN_CRANK_EVENT_OFFSET 0x013u
#define PS_CAN_CRANK_EVENT_FRAME_ID 0x113u
#define PS_CAN_CRANK_EVENT_LENGTH 8u
#define PS_CAN_CRANK_EVENT_CYCLE_TIME_MS 20u
#define PS_CAN_CRANK_EVENT_START_DELAY_MS 2u
#define PS_CAN_CRANK_EVENT_TIMEOUT_MS 100u

typedef struct {
    uint16_t crank_revolutions; /* 0|16@1+ (1,0) [0|65535] "" */
    uint16_t last_crank_event_time; /* 16|16@1+ (0.0009765625,0) [0|63.9990234375] "s" */
    uint16_t accum_torque; /* 32|16@1+ (0.03125,0) [0|2047.96875] "N*m" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_crank_event_t;

typedef struct {
    /* Completed forward crank revolutions; rolls over at 65536. */
    double crank_revolutions; /* no unit, [0|65535] */
    /*
     * Time of the last crank event in 1/1024 s: the simulation time,
     * continued across a RESET so that it never goes back
     * (pedalsim/can_stream.h); rolls over at 64 s.
     */
    double last_crank_event_time; /* s, [0|63.9990234375] */
    /*
     * Sum over completed revolutions of the revolution's mean crank torque
     * (work / 2 pi), a revolution of negative net work counted as 0 (as a
     * power meter's: never decreases), 1/32 N*m; rolls over at 2048 N*m.
     */
    double accum_torque; /* N*m, [0|2047.96875] */
} ps_can_crank_event_phys;

int ps_can_crank_event_pack(uint8_t *dst, const ps_can_crank_event_t *src, size_t size);
int ps_can_crank_event_unpack(ps_can_crank_event_t *dst, const uint8_t *src, size_t size);
void ps_can_crank_event_init(ps_can_crank_event_t *msg);
int ps_can_crank_event_encode(ps_can_crank_event_t *raw, const ps_can_crank_event_phys *phys);
void ps_can_crank_event_decode(ps_can_crank_event_phys *phys, const ps_can_crank_event_t *raw);
bool ps_can_crank_event_is_in_range(const ps_can_crank_event_t *raw);
int ps_can_crank_event_crank_revolutions_encode(double value, uint16_t *raw);
double ps_can_crank_event_crank_revolutions_decode(uint16_t raw);
bool ps_can_crank_event_crank_revolutions_is_in_range(uint16_t raw);
int ps_can_crank_event_last_crank_event_time_encode(double value, uint16_t *raw);
double ps_can_crank_event_last_crank_event_time_decode(uint16_t raw);
bool ps_can_crank_event_last_crank_event_time_is_in_range(uint16_t raw);
int ps_can_crank_event_accum_torque_encode(double value, uint16_t *raw);
double ps_can_crank_event_accum_torque_decode(uint16_t raw);
bool ps_can_crank_event_accum_torque_is_in_range(uint16_t raw);
int ps_can_crank_event_alive_counter_encode(double value, uint8_t *raw);
double ps_can_crank_event_alive_counter_decode(uint8_t raw);
bool ps_can_crank_event_alive_counter_is_in_range(uint8_t raw);
int ps_can_crank_event_crc_encode(double value, uint8_t *raw);
double ps_can_crank_event_crc_decode(uint8_t raw);
bool ps_can_crank_event_crc_is_in_range(uint8_t raw);

/* ---- PowerAccum (0x114, PEDALSIM -> TRAINER,APP, 20 ms) -------------------
 * Power and energy accumulators in the style of ANT+ power page 0x10: a power
 * event every 20 ms of simulation time (each scheduled frame of this message
 * is one event, sent or dropped). Mean power over n events = dAccumPower /
 * dPowerEventCount.
 */
#define PS_CAN_POWER_ACCUM_OFFSET 0x014u
#define PS_CAN_POWER_ACCUM_FRAME_ID 0x114u
#define PS_CAN_POWER_ACCUM_LENGTH 8u
#define PS_CAN_POWER_ACCUM_CYCLE_TIME_MS 20u
#define PS_CAN_POWER_ACCUM_START_DELAY_MS 12u
#define PS_CAN_POWER_ACCUM_TIMEOUT_MS 100u

typedef struct {
    uint8_t power_event_count; /* 0|8@1+ (1,0) [0|255] "" */
    uint16_t accum_power; /* 8|16@1+ (1,0) [0|65535] "W" */
    uint32_t accum_energy; /* 24|24@1+ (1,0) [0|16777215] "J" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_power_accum_t;

typedef struct {
    /* Power events since start; rolls over at 256. */
    double power_event_count; /* no unit, [0|255] */
    /*
     * Sum of each power event's mean power (its crank work divided by the 20
     * ms event period), an event of negative net work counted as 0 (as a
     * power meter's: never decreases); rolls over at 65536 W.
     */
    double accum_power; /* W, [0|65535] */
    /*
     * Sum of each power event's crank work since start, an event of negative
     * net work counted as 0 (never decreases), floor, in J; rolls over at
     * 2^24 J.
     */
    double accum_energy; /* J, [0|16777215] */
} ps_can_power_accum_phys;

int ps_can_power_accum_pack(uint8_t *dst, const ps_can_power_accum_t *src, size_t size);
int ps_can_power_accum_unpack(ps_can_power_accum_t *dst, const uint8_t *src, size_t size);
void ps_can_power_accum_init(ps_can_power_accum_t *msg);
int ps_can_power_accum_encode(ps_can_power_accum_t *raw, const ps_can_power_accum_phys *phys);
void ps_can_power_accum_decode(ps_can_power_accum_phys *phys, const ps_can_power_accum_t *raw);
bool ps_can_power_accum_is_in_range(const ps_can_power_accum_t *raw);
int ps_can_power_accum_power_event_count_encode(double value, uint8_t *raw);
double ps_can_power_accum_power_event_count_decode(uint8_t raw);
bool ps_can_power_accum_power_event_count_is_in_range(uint8_t raw);
int ps_can_power_accum_accum_power_encode(double value, uint16_t *raw);
double ps_can_power_accum_accum_power_decode(uint16_t raw);
bool ps_can_power_accum_accum_power_is_in_range(uint16_t raw);
int ps_can_power_accum_accum_energy_encode(double value, uint32_t *raw);
double ps_can_power_accum_accum_energy_decode(uint32_t raw);
bool ps_can_power_accum_accum_energy_is_in_range(uint32_t raw);
int ps_can_power_accum_alive_counter_encode(double value, uint8_t *raw);
double ps_can_power_accum_alive_counter_decode(uint8_t raw);
bool ps_can_power_accum_alive_counter_is_in_range(uint8_t raw);
int ps_can_power_accum_crc_encode(double value, uint8_t *raw);
double ps_can_power_accum_crc_decode(uint8_t raw);
bool ps_can_power_accum_crc_is_in_range(uint8_t raw);

/* ---- Speed (0x115, PEDALSIM -> TRAINER,APP, 50 ms) ------------------------
 * Speed and distance: bike speed on the track model, the virtual speed of the
 * ergometer or trainer model.
 */
#define PS_CAN_SPEED_OFFSET 0x015u
#define PS_CAN_SPEED_FRAME_ID 0x115u
#define PS_CAN_SPEED_LENGTH 8u
#define PS_CAN_SPEED_CYCLE_TIME_MS 50u
#define PS_CAN_SPEED_START_DELAY_MS 7u
#define PS_CAN_SPEED_TIMEOUT_MS 250u

typedef struct {
    uint16_t bike_speed; /* 0|16@1+ (0.001,0) [0|65.535] "m/s" */
    uint32_t distance; /* 16|32@1+ (0.001,0) [0|4294967.295] "m" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_speed_t;

typedef struct {
    /* Bike speed (ANT+ FE-C page 16 resolution). */
    double bike_speed; /* m/s, [0|65.535] */
    /* Distance since start, 1 mm; rolls over at 2^32 mm (4295 km). */
    double distance; /* m, [0|4294967.295] */
} ps_can_speed_phys;

int ps_can_speed_pack(uint8_t *dst, const ps_can_speed_t *src, size_t size);
int ps_can_speed_unpack(ps_can_speed_t *dst, const uint8_t *src, size_t size);
void ps_can_speed_init(ps_can_speed_t *msg);
int ps_can_speed_encode(ps_can_speed_t *raw, const ps_can_speed_phys *phys);
void ps_can_speed_decode(ps_can_speed_phys *phys, const ps_can_speed_t *raw);
bool ps_can_speed_is_in_range(const ps_can_speed_t *raw);
int ps_can_speed_bike_speed_encode(double value, uint16_t *raw);
double ps_can_speed_bike_speed_decode(uint16_t raw);
bool ps_can_speed_bike_speed_is_in_range(uint16_t raw);
int ps_can_speed_distance_encode(double value, uint32_t *raw);
double ps_can_speed_distance_decode(uint32_t raw);
bool ps_can_speed_distance_is_in_range(uint32_t raw);
int ps_can_speed_alive_counter_encode(double value, uint8_t *raw);
double ps_can_speed_alive_counter_decode(uint8_t raw);
bool ps_can_speed_alive_counter_is_in_range(uint8_t raw);
int ps_can_speed_crc_encode(double value, uint8_t *raw);
double ps_can_speed_crc_decode(uint8_t raw);
bool ps_can_speed_crc_is_in_range(uint8_t raw);

/* ---- Status (0x118, PEDALSIM -> TRAINER,APP, 100 ms) ----------------------
 * Simulator heartbeat: state, model, faults. Receivers supervising the
 * simulator use this message's staleness (500 ms). When the simulator stops
 * for good (end of its run, SIGINT or SIGTERM, a fault) it sends one last
 * Status out of schedule with State STOPPED or FAULT, its AliveCounter
 * continuing the sequence.
 */
#define PS_CAN_STATUS_OFFSET 0x018u
#define PS_CAN_STATUS_FRAME_ID 0x118u
#define PS_CAN_STATUS_LENGTH 8u
#define PS_CAN_STATUS_CYCLE_TIME_MS 100u
#define PS_CAN_STATUS_START_DELAY_MS 1u
#define PS_CAN_STATUS_TIMEOUT_MS 500u
#define PS_CAN_STATUS_STATE_INIT_CHOICE 0u
#define PS_CAN_STATUS_STATE_IDLE_CHOICE 1u
#define PS_CAN_STATUS_STATE_RUNNING_CHOICE 2u
#define PS_CAN_STATUS_STATE_STOPPED_CHOICE 3u
#define PS_CAN_STATUS_STATE_FAULT_CHOICE 4u
#define PS_CAN_STATUS_MODEL_ERGOMETER_CHOICE 0u
#define PS_CAN_STATUS_MODEL_TRACK_CHOICE 1u
#define PS_CAN_STATUS_MODEL_TRAINER_CHOICE 2u
#define PS_CAN_STATUS_FAULT_FLAGS_BRAKE_FALLBACK_CHOICE 1u
#define PS_CAN_STATUS_FAULT_FLAGS_OVERRUN_CHOICE 2u
#define PS_CAN_STATUS_FAULT_FLAGS_TX_DROP_CHOICE 4u
#define PS_CAN_STATUS_FAULT_FLAGS_RX_REJECT_CHOICE 8u
#define PS_CAN_STATUS_FAULT_FLAGS_CONTROL_STALE_CHOICE 16u
#define PS_CAN_STATUS_FAULT_FLAGS_APP_STALE_CHOICE 32u
#define PS_CAN_STATUS_FAULT_FLAGS_SIM_FAULT_CHOICE 64u
#define PS_CAN_STATUS_FAULT_FLAGS_CONSTRAINT_CHOICE 128u
#define PS_CAN_STATUS_FAULT_FLAGS_SATURATED_CHOICE 256u
#define PS_CAN_STATUS_FAULT_FLAGS_BUS_ERROR_CHOICE 512u
#define PS_CAN_STATUS_FAULT_FLAGS_SINGULAR_CHOICE 1024u

typedef struct {
    uint32_t sim_time; /* 0|32@1+ (0.001,0) [0|4294967.295] "s" */
    uint8_t state; /* 32|4@1+ (1,0) [0|4] "" */
    uint8_t model; /* 36|4@1+ (1,0) [0|2] "" */
    uint16_t fault_flags; /* 40|12@1+ (1,0) [0|4095] "" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_status_t;

typedef struct {
    /*
     * Simulation time = step counter * step period (not wall-clock);
     * saturates at 4294967.295 s (49.7 days), each such frame counted as a
     * saturation (SATURATED in the next FaultFlags).
     */
    double sim_time; /* s, [0|4294967.295] */
    /* Run state of the simulator. */
    double state; /* no unit, [0|4] */
    /* Model being simulated (ps_model_kind). */
    double model; /* no unit, [0|2] */
    /*
     * Fault bits: 1 brake fallback active (Flywheel.BrakeMode FALLBACK: a
     * controller timeout or a refused command); 2 step overrun since the
     * previous Status; 4 transmit drop since the previous Status; 8 rejected
     * received frame since the previous Status; 16 Control stale; 32 App
     * targets stale (every App message received so far stale; never before
     * the first); 64 simulation fault (step error, non-finite state); 128
     * constraint error above tolerance; 256 a transmitted value saturated
     * since the previous Status; 512 CAN error frames received since the
     * previous Status, or the controller error-passive or bus-off (while it
     * lasts); 1024 kinematic singularity (straight knee).
     */
    double fault_flags; /* no unit, [0|4095] */
} ps_can_status_phys;

int ps_can_status_pack(uint8_t *dst, const ps_can_status_t *src, size_t size);
int ps_can_status_unpack(ps_can_status_t *dst, const uint8_t *src, size_t size);
void ps_can_status_init(ps_can_status_t *msg);
int ps_can_status_encode(ps_can_status_t *raw, const ps_can_status_phys *phys);
void ps_can_status_decode(ps_can_status_phys *phys, const ps_can_status_t *raw);
bool ps_can_status_is_in_range(const ps_can_status_t *raw);
int ps_can_status_sim_time_encode(double value, uint32_t *raw);
double ps_can_status_sim_time_decode(uint32_t raw);
bool ps_can_status_sim_time_is_in_range(uint32_t raw);
int ps_can_status_state_encode(double value, uint8_t *raw);
double ps_can_status_state_decode(uint8_t raw);
bool ps_can_status_state_is_in_range(uint8_t raw);
int ps_can_status_model_encode(double value, uint8_t *raw);
double ps_can_status_model_decode(uint8_t raw);
bool ps_can_status_model_is_in_range(uint8_t raw);
int ps_can_status_fault_flags_encode(double value, uint16_t *raw);
double ps_can_status_fault_flags_decode(uint16_t raw);
bool ps_can_status_fault_flags_is_in_range(uint16_t raw);
int ps_can_status_alive_counter_encode(double value, uint8_t *raw);
double ps_can_status_alive_counter_decode(uint8_t raw);
bool ps_can_status_alive_counter_is_in_range(uint8_t raw);
int ps_can_status_crc_encode(double value, uint8_t *raw);
double ps_can_status_crc_decode(uint8_t raw);
bool ps_can_status_crc_is_in_range(uint8_t raw);

/* ---- RunInfo (0x119, PEDALSIM -> TRAINER,APP, 100 ms) ---------------------
 * Run information: step counter and the rider settings in use.
 */
#define PS_CAN_RUN_INFO_OFFSET 0x019u
#define PS_CAN_RUN_INFO_FRAME_ID 0x119u
#define PS_CAN_RUN_INFO_LENGTH 8u
#define PS_CAN_RUN_INFO_CYCLE_TIME_MS 100u
#define PS_CAN_RUN_INFO_START_DELAY_MS 4u
#define PS_CAN_RUN_INFO_TIMEOUT_MS 500u
#define PS_CAN_RUN_INFO_TABLE_BUILTIN_CHOICE 0u
#define PS_CAN_RUN_INFO_TABLE_FILE_CHOICE 1u
#define PS_CAN_RUN_INFO_TABLE_CRUISE_CHOICE 2u
#define PS_CAN_RUN_INFO_TABLE_PASSIVE_CHOICE 3u

typedef struct {
    uint32_t step_counter; /* 0|32@1+ (1,0) [0|4294967295] "" */
    uint8_t effort_level; /* 32|8@1+ (0.5,0) [0|100] "%" */
    uint8_t table; /* 40|4@1+ (1,0) [0|3] "" */
    uint8_t target_cadence; /* 44|8@1+ (1,0) [0|250] "rpm" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_run_info_t;

typedef struct {
    /* Steps since the last RESET; rolls over at 2^32. */
    double step_counter; /* no unit, [0|4294967295] */
    double effort_level; /* %, [0|100] */
    double table; /* no unit, [0|3] */
    double target_cadence; /* rpm, [0|250] */
} ps_can_run_info_phys;

int ps_can_run_info_pack(uint8_t *dst, const ps_can_run_info_t *src, size_t size);
int ps_can_run_info_unpack(ps_can_run_info_t *dst, const uint8_t *src, size_t size);
void ps_can_run_info_init(ps_can_run_info_t *msg);
int ps_can_run_info_encode(ps_can_run_info_t *raw, const ps_can_run_info_phys *phys);
void ps_can_run_info_decode(ps_can_run_info_phys *phys, const ps_can_run_info_t *raw);
bool ps_can_run_info_is_in_range(const ps_can_run_info_t *raw);
int ps_can_run_info_step_counter_encode(double value, uint32_t *raw);
double ps_can_run_info_step_counter_decode(uint32_t raw);
bool ps_can_run_info_step_counter_is_in_range(uint32_t raw);
int ps_can_run_info_effort_level_encode(double value, uint8_t *raw);
double ps_can_run_info_effort_level_decode(uint8_t raw);
bool ps_can_run_info_effort_level_is_in_range(uint8_t raw);
int ps_can_run_info_table_encode(double value, uint8_t *raw);
double ps_can_run_info_table_decode(uint8_t raw);
bool ps_can_run_info_table_is_in_range(uint8_t raw);
int ps_can_run_info_target_cadence_encode(double value, uint8_t *raw);
double ps_can_run_info_target_cadence_decode(uint8_t raw);
bool ps_can_run_info_target_cadence_is_in_range(uint8_t raw);
int ps_can_run_info_alive_counter_encode(double value, uint8_t *raw);
double ps_can_run_info_alive_counter_decode(uint8_t raw);
bool ps_can_run_info_alive_counter_is_in_range(uint8_t raw);
int ps_can_run_info_crc_encode(double value, uint8_t *raw);
double ps_can_run_info_crc_decode(uint8_t raw);
bool ps_can_run_info_crc_is_in_range(uint8_t raw);

/* ---- Timing (0x11A, PEDALSIM -> TRAINER,APP, 100 ms) ----------------------
 * Real-time figures of the runner over the 100 ms since the previous Timing
 * frame (0 in batch mode). Each saturates at 8191 us: a longer time is sent
 * as 8191 and counted as a saturation (SATURATED in Status.FaultFlags).
 */
#define PS_CAN_TIMING_OFFSET 0x01Au
#define PS_CAN_TIMING_FRAME_ID 0x11Au
#define PS_CAN_TIMING_LENGTH 8u
#define PS_CAN_TIMING_CYCLE_TIME_MS 100u
#define PS_CAN_TIMING_START_DELAY_MS 6u
#define PS_CAN_TIMING_TIMEOUT_MS 500u

typedef struct {
    uint16_t step_compute_mean; /* 0|13@1+ (1,0) [0|8191] "us" */
    uint16_t step_compute_max; /* 13|13@1+ (1,0) [0|8191] "us" */
    uint16_t wake_latency_mean; /* 26|13@1+ (1,0) [0|8191] "us" */
    uint16_t wake_latency_max; /* 39|13@1+ (1,0) [0|8191] "us" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_timing_t;

typedef struct {
    /* Mean compute time of one step. */
    double step_compute_mean; /* us, [0|8191] */
    /* Largest compute time of one step. */
    double step_compute_max; /* us, [0|8191] */
    /* Mean lateness of the loop's wake-up against its absolute deadline. */
    double wake_latency_mean; /* us, [0|8191] */
    /* Largest wake-up lateness. */
    double wake_latency_max; /* us, [0|8191] */
} ps_can_timing_phys;

int ps_can_timing_pack(uint8_t *dst, const ps_can_timing_t *src, size_t size);
int ps_can_timing_unpack(ps_can_timing_t *dst, const uint8_t *src, size_t size);
void ps_can_timing_init(ps_can_timing_t *msg);
int ps_can_timing_encode(ps_can_timing_t *raw, const ps_can_timing_phys *phys);
void ps_can_timing_decode(ps_can_timing_phys *phys, const ps_can_timing_t *raw);
bool ps_can_timing_is_in_range(const ps_can_timing_t *raw);
int ps_can_timing_step_compute_mean_encode(double value, uint16_t *raw);
double ps_can_timing_step_compute_mean_decode(uint16_t raw);
bool ps_can_timing_step_compute_mean_is_in_range(uint16_t raw);
int ps_can_timing_step_compute_max_encode(double value, uint16_t *raw);
double ps_can_timing_step_compute_max_decode(uint16_t raw);
bool ps_can_timing_step_compute_max_is_in_range(uint16_t raw);
int ps_can_timing_wake_latency_mean_encode(double value, uint16_t *raw);
double ps_can_timing_wake_latency_mean_decode(uint16_t raw);
bool ps_can_timing_wake_latency_mean_is_in_range(uint16_t raw);
int ps_can_timing_wake_latency_max_encode(double value, uint16_t *raw);
double ps_can_timing_wake_latency_max_decode(uint16_t raw);
bool ps_can_timing_wake_latency_max_is_in_range(uint16_t raw);
int ps_can_timing_alive_counter_encode(double value, uint8_t *raw);
double ps_can_timing_alive_counter_decode(uint8_t raw);
bool ps_can_timing_alive_counter_is_in_range(uint8_t raw);
int ps_can_timing_crc_encode(double value, uint8_t *raw);
double ps_can_timing_crc_decode(uint8_t raw);
bool ps_can_timing_crc_is_in_range(uint8_t raw);

/* ---- Counters (0x11B, PEDALSIM -> TRAINER,APP, 100 ms) --------------------
 * Event counters since start; each rolls over at 65536.
 */
#define PS_CAN_COUNTERS_OFFSET 0x01Bu
#define PS_CAN_COUNTERS_FRAME_ID 0x11Bu
#define PS_CAN_COUNTERS_LENGTH 8u
#define PS_CAN_COUNTERS_CYCLE_TIME_MS 100u
#define PS_CAN_COUNTERS_START_DELAY_MS 8u
#define PS_CAN_COUNTERS_TIMEOUT_MS 500u

typedef struct {
    uint16_t overrun_count; /* 0|16@1+ (1,0) [0|65535] "" */
    uint16_t tx_drop_count; /* 16|16@1+ (1,0) [0|65535] "" */
    uint16_t rx_reject_count; /* 32|16@1+ (1,0) [0|65535] "" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_counters_t;

typedef struct {
    /* Steps that started after their deadline period had passed. */
    double overrun_count; /* no unit, [0|65535] */
    /* Frames the bus refused (transmit queue full) and that were dropped. */
    double tx_drop_count; /* no unit, [0|65535] */
    /*
     * Received frames rejected (wrong length, bad Crc, repeated or skipped
     * AliveCounter, unknown identifier).
     */
    double rx_reject_count; /* no unit, [0|65535] */
} ps_can_counters_phys;

int ps_can_counters_pack(uint8_t *dst, const ps_can_counters_t *src, size_t size);
int ps_can_counters_unpack(ps_can_counters_t *dst, const uint8_t *src, size_t size);
void ps_can_counters_init(ps_can_counters_t *msg);
int ps_can_counters_encode(ps_can_counters_t *raw, const ps_can_counters_phys *phys);
void ps_can_counters_decode(ps_can_counters_phys *phys, const ps_can_counters_t *raw);
bool ps_can_counters_is_in_range(const ps_can_counters_t *raw);
int ps_can_counters_overrun_count_encode(double value, uint16_t *raw);
double ps_can_counters_overrun_count_decode(uint16_t raw);
bool ps_can_counters_overrun_count_is_in_range(uint16_t raw);
int ps_can_counters_tx_drop_count_encode(double value, uint16_t *raw);
double ps_can_counters_tx_drop_count_decode(uint16_t raw);
bool ps_can_counters_tx_drop_count_is_in_range(uint16_t raw);
int ps_can_counters_rx_reject_count_encode(double value, uint16_t *raw);
double ps_can_counters_rx_reject_count_decode(uint16_t raw);
bool ps_can_counters_rx_reject_count_is_in_range(uint16_t raw);
int ps_can_counters_alive_counter_encode(double value, uint8_t *raw);
double ps_can_counters_alive_counter_decode(uint8_t raw);
bool ps_can_counters_alive_counter_is_in_range(uint8_t raw);
int ps_can_counters_crc_encode(double value, uint8_t *raw);
double ps_can_counters_crc_decode(uint8_t raw);
bool ps_can_counters_crc_is_in_range(uint8_t raw);

/* ---- Joints (0x11F, PEDALSIM -> APP, 16 ms) -------------------------------
 * Joint angles and torques for analysis, one joint per frame, multiplexed by
 * JointIndex (side * 3 + joint: right hip, knee, ankle, left hip, knee,
 * ankle), round robin: each joint every 96 ms. Not Crc protected (not used
 * for control).
 */
#define PS_CAN_JOINTS_OFFSET 0x01Fu
#define PS_CAN_JOINTS_FRAME_ID 0x11Fu
#define PS_CAN_JOINTS_LENGTH 8u
#define PS_CAN_JOINTS_CYCLE_TIME_MS 16u
#define PS_CAN_JOINTS_START_DELAY_MS 3u
#define PS_CAN_JOINTS_TIMEOUT_MS 0u
#define PS_CAN_JOINTS_JOINT_INDEX_HIP_RIGHT_CHOICE 0u
#define PS_CAN_JOINTS_JOINT_INDEX_KNEE_RIGHT_CHOICE 1u
#define PS_CAN_JOINTS_JOINT_INDEX_ANKLE_RIGHT_CHOICE 2u
#define PS_CAN_JOINTS_JOINT_INDEX_HIP_LEFT_CHOICE 3u
#define PS_CAN_JOINTS_JOINT_INDEX_KNEE_LEFT_CHOICE 4u
#define PS_CAN_JOINTS_JOINT_INDEX_ANKLE_LEFT_CHOICE 5u

typedef struct {
    uint8_t joint_index; /* 48|4@1+ (1,0) [0|5] "" (multiplexer) */
    int16_t hip_right_angle; /* 0|16@1- (0.0001,0) [-3.2768|3.2767] "rad" (m0) */
    int16_t hip_right_rate; /* 16|16@1- (0.001,0) [-32.768|32.767] "rad/s" (m0) */
    int16_t hip_right_active_torque; /* 32|16@1- (0.02,0) [-655.36|655.34] "N*m" (m0) */
    int8_t hip_right_passive_torque; /* 56|8@1- (0.5,0) [-64|63.5] "N*m" (m0) */
    int16_t knee_right_angle; /* 0|16@1- (0.0001,0) [-3.2768|3.2767] "rad" (m1) */
    int16_t knee_right_rate; /* 16|16@1- (0.001,0) [-32.768|32.767] "rad/s" (m1) */
    int16_t knee_right_active_torque; /* 32|16@1- (0.02,0) [-655.36|655.34] "N*m" (m1) */
    int8_t knee_right_passive_torque; /* 56|8@1- (0.5,0) [-64|63.5] "N*m" (m1) */
    int16_t ankle_right_angle; /* 0|16@1- (0.0001,0) [-3.2768|3.2767] "rad" (m2) */
    int16_t ankle_right_rate; /* 16|16@1- (0.001,0) [-32.768|32.767] "rad/s" (m2) */
    int16_t ankle_right_active_torque; /* 32|16@1- (0.02,0) [-655.36|655.34] "N*m" (m2) */
    int8_t ankle_right_passive_torque; /* 56|8@1- (0.5,0) [-64|63.5] "N*m" (m2) */
    int16_t hip_left_angle; /* 0|16@1- (0.0001,0) [-3.2768|3.2767] "rad" (m3) */
    int16_t hip_left_rate; /* 16|16@1- (0.001,0) [-32.768|32.767] "rad/s" (m3) */
    int16_t hip_left_active_torque; /* 32|16@1- (0.02,0) [-655.36|655.34] "N*m" (m3) */
    int8_t hip_left_passive_torque; /* 56|8@1- (0.5,0) [-64|63.5] "N*m" (m3) */
    int16_t knee_left_angle; /* 0|16@1- (0.0001,0) [-3.2768|3.2767] "rad" (m4) */
    int16_t knee_left_rate; /* 16|16@1- (0.001,0) [-32.768|32.767] "rad/s" (m4) */
    int16_t knee_left_active_torque; /* 32|16@1- (0.02,0) [-655.36|655.34] "N*m" (m4) */
    int8_t knee_left_passive_torque; /* 56|8@1- (0.5,0) [-64|63.5] "N*m" (m4) */
    int16_t ankle_left_angle; /* 0|16@1- (0.0001,0) [-3.2768|3.2767] "rad" (m5) */
    int16_t ankle_left_rate; /* 16|16@1- (0.001,0) [-32.768|32.767] "rad/s" (m5) */
    int16_t ankle_left_active_torque; /* 32|16@1- (0.02,0) [-655.36|655.34] "N*m" (m5) */
    int8_t ankle_left_passive_torque; /* 56|8@1- (0.5,0) [-64|63.5] "N*m" (m5) */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
} ps_can_joints_t;

typedef struct {
    /* Multiplexer: joint carried by this frame, side * 3 + joint. */
    double joint_index; /* no unit, [0|5] */
    double hip_right_angle; /* rad, [-3.2768|3.2767], multiplexer value 0 */
    double hip_right_rate; /* rad/s, [-32.768|32.767], multiplexer value 0 */
    double hip_right_active_torque; /* N*m, [-655.36|655.34], multiplexer value 0 */
    double hip_right_passive_torque; /* N*m, [-64|63.5], multiplexer value 0 */
    double knee_right_angle; /* rad, [-3.2768|3.2767], multiplexer value 1 */
    double knee_right_rate; /* rad/s, [-32.768|32.767], multiplexer value 1 */
    double knee_right_active_torque; /* N*m, [-655.36|655.34], multiplexer value 1 */
    double knee_right_passive_torque; /* N*m, [-64|63.5], multiplexer value 1 */
    double ankle_right_angle; /* rad, [-3.2768|3.2767], multiplexer value 2 */
    double ankle_right_rate; /* rad/s, [-32.768|32.767], multiplexer value 2 */
    double ankle_right_active_torque; /* N*m, [-655.36|655.34], multiplexer value 2 */
    double ankle_right_passive_torque; /* N*m, [-64|63.5], multiplexer value 2 */
    double hip_left_angle; /* rad, [-3.2768|3.2767], multiplexer value 3 */
    double hip_left_rate; /* rad/s, [-32.768|32.767], multiplexer value 3 */
    double hip_left_active_torque; /* N*m, [-655.36|655.34], multiplexer value 3 */
    double hip_left_passive_torque; /* N*m, [-64|63.5], multiplexer value 3 */
    double knee_left_angle; /* rad, [-3.2768|3.2767], multiplexer value 4 */
    double knee_left_rate; /* rad/s, [-32.768|32.767], multiplexer value 4 */
    double knee_left_active_torque; /* N*m, [-655.36|655.34], multiplexer value 4 */
    double knee_left_passive_torque; /* N*m, [-64|63.5], multiplexer value 4 */
    double ankle_left_angle; /* rad, [-3.2768|3.2767], multiplexer value 5 */
    double ankle_left_rate; /* rad/s, [-32.768|32.767], multiplexer value 5 */
    double ankle_left_active_torque; /* N*m, [-655.36|655.34], multiplexer value 5 */
    double ankle_left_passive_torque; /* N*m, [-64|63.5], multiplexer value 5 */
} ps_can_joints_phys;

int ps_can_joints_pack(uint8_t *dst, const ps_can_joints_t *src, size_t size);
int ps_can_joints_unpack(ps_can_joints_t *dst, const uint8_t *src, size_t size);
void ps_can_joints_init(ps_can_joints_t *msg);
int ps_can_joints_encode(ps_can_joints_t *raw, const ps_can_joints_phys *phys);
void ps_can_joints_decode(ps_can_joints_phys *phys, const ps_can_joints_t *raw);
bool ps_can_joints_is_in_range(const ps_can_joints_t *raw);
int ps_can_joints_joint_index_encode(double value, uint8_t *raw);
double ps_can_joints_joint_index_decode(uint8_t raw);
bool ps_can_joints_joint_index_is_in_range(uint8_t raw);
int ps_can_joints_hip_right_angle_encode(double value, int16_t *raw);
double ps_can_joints_hip_right_angle_decode(int16_t raw);
bool ps_can_joints_hip_right_angle_is_in_range(int16_t raw);
int ps_can_joints_hip_right_rate_encode(double value, int16_t *raw);
double ps_can_joints_hip_right_rate_decode(int16_t raw);
bool ps_can_joints_hip_right_rate_is_in_range(int16_t raw);
int ps_can_joints_hip_right_active_torque_encode(double value, int16_t *raw);
double ps_can_joints_hip_right_active_torque_decode(int16_t raw);
bool ps_can_joints_hip_right_active_torque_is_in_range(int16_t raw);
int ps_can_joints_hip_right_passive_torque_encode(double value, int8_t *raw);
double ps_can_joints_hip_right_passive_torque_decode(int8_t raw);
bool ps_can_joints_hip_right_passive_torque_is_in_range(int8_t raw);
int ps_can_joints_knee_right_angle_encode(double value, int16_t *raw);
double ps_can_joints_knee_right_angle_decode(int16_t raw);
bool ps_can_joints_knee_right_angle_is_in_range(int16_t raw);
int ps_can_joints_knee_right_rate_encode(double value, int16_t *raw);
double ps_can_joints_knee_right_rate_decode(int16_t raw);
bool ps_can_joints_knee_right_rate_is_in_range(int16_t raw);
int ps_can_joints_knee_right_active_torque_encode(double value, int16_t *raw);
double ps_can_joints_knee_right_active_torque_decode(int16_t raw);
bool ps_can_joints_knee_right_active_torque_is_in_range(int16_t raw);
int ps_can_joints_knee_right_passive_torque_encode(double value, int8_t *raw);
double ps_can_joints_knee_right_passive_torque_decode(int8_t raw);
bool ps_can_joints_knee_right_passive_torque_is_in_range(int8_t raw);
int ps_can_joints_ankle_right_angle_encode(double value, int16_t *raw);
double ps_can_joints_ankle_right_angle_decode(int16_t raw);
bool ps_can_joints_ankle_right_angle_is_in_range(int16_t raw);
int ps_can_joints_ankle_right_rate_encode(double value, int16_t *raw);
double ps_can_joints_ankle_right_rate_decode(int16_t raw);
bool ps_can_joints_ankle_right_rate_is_in_range(int16_t raw);
int ps_can_joints_ankle_right_active_torque_encode(double value, int16_t *raw);
double ps_can_joints_ankle_right_active_torque_decode(int16_t raw);
bool ps_can_joints_ankle_right_active_torque_is_in_range(int16_t raw);
int ps_can_joints_ankle_right_passive_torque_encode(double value, int8_t *raw);
double ps_can_joints_ankle_right_passive_torque_decode(int8_t raw);
bool ps_can_joints_ankle_right_passive_torque_is_in_range(int8_t raw);
int ps_can_joints_hip_left_angle_encode(double value, int16_t *raw);
double ps_can_joints_hip_left_angle_decode(int16_t raw);
bool ps_can_joints_hip_left_angle_is_in_range(int16_t raw);
int ps_can_joints_hip_left_rate_encode(double value, int16_t *raw);
double ps_can_joints_hip_left_rate_decode(int16_t raw);
bool ps_can_joints_hip_left_rate_is_in_range(int16_t raw);
int ps_can_joints_hip_left_active_torque_encode(double value, int16_t *raw);
double ps_can_joints_hip_left_active_torque_decode(int16_t raw);
bool ps_can_joints_hip_left_active_torque_is_in_range(int16_t raw);
int ps_can_joints_hip_left_passive_torque_encode(double value, int8_t *raw);
double ps_can_joints_hip_left_passive_torque_decode(int8_t raw);
bool ps_can_joints_hip_left_passive_torque_is_in_range(int8_t raw);
int ps_can_joints_knee_left_angle_encode(double value, int16_t *raw);
double ps_can_joints_knee_left_angle_decode(int16_t raw);
bool ps_can_joints_knee_left_angle_is_in_range(int16_t raw);
int ps_can_joints_knee_left_rate_encode(double value, int16_t *raw);
double ps_can_joints_knee_left_rate_decode(int16_t raw);
bool ps_can_joints_knee_left_rate_is_in_range(int16_t raw);
int ps_can_joints_knee_left_active_torque_encode(double value, int16_t *raw);
double ps_can_joints_knee_left_active_torque_decode(int16_t raw);
bool ps_can_joints_knee_left_active_torque_is_in_range(int16_t raw);
int ps_can_joints_knee_left_passive_torque_encode(double value, int8_t *raw);
double ps_can_joints_knee_left_passive_torque_decode(int8_t raw);
bool ps_can_joints_knee_left_passive_torque_is_in_range(int8_t raw);
int ps_can_joints_ankle_left_angle_encode(double value, int16_t *raw);
double ps_can_joints_ankle_left_angle_decode(int16_t raw);
bool ps_can_joints_ankle_left_angle_is_in_range(int16_t raw);
int ps_can_joints_ankle_left_rate_encode(double value, int16_t *raw);
double ps_can_joints_ankle_left_rate_decode(int16_t raw);
bool ps_can_joints_ankle_left_rate_is_in_range(int16_t raw);
int ps_can_joints_ankle_left_active_torque_encode(double value, int16_t *raw);
double ps_can_joints_ankle_left_active_torque_decode(int16_t raw);
bool ps_can_joints_ankle_left_active_torque_is_in_range(int16_t raw);
int ps_can_joints_ankle_left_passive_torque_encode(double value, int8_t *raw);
double ps_can_joints_ankle_left_passive_torque_decode(int8_t raw);
bool ps_can_joints_ankle_left_passive_torque_is_in_range(int8_t raw);
int ps_can_joints_alive_counter_encode(double value, uint8_t *raw);
double ps_can_joints_alive_counter_decode(uint8_t raw);
bool ps_can_joints_alive_counter_is_in_range(uint8_t raw);

/* ---- TrainerStatus (0x120, TRAINER -> PEDALSIM,APP, 100 ms) ---------------
 * Trainer controller heartbeat. The simulator uses its staleness (500 ms) as
 * a second controller-timeout criterion.
 */
#define PS_CAN_TRAINER_STATUS_OFFSET 0x020u
#define PS_CAN_TRAINER_STATUS_FRAME_ID 0x120u
#define PS_CAN_TRAINER_STATUS_LENGTH 8u
#define PS_CAN_TRAINER_STATUS_CYCLE_TIME_MS 100u
#define PS_CAN_TRAINER_STATUS_START_DELAY_MS 0u
#define PS_CAN_TRAINER_STATUS_TIMEOUT_MS 500u
#define PS_CAN_TRAINER_STATUS_TRAINER_MODE_OFF_CHOICE 0u
#define PS_CAN_TRAINER_STATUS_TRAINER_MODE_TORQUE_CHOICE 1u
#define PS_CAN_TRAINER_STATUS_TRAINER_MODE_ERG_CHOICE 2u
#define PS_CAN_TRAINER_STATUS_TRAINER_MODE_SIM_CHOICE 3u
#define PS_CAN_TRAINER_STATUS_TRAINER_MODE_RESISTANCE_CHOICE 4u

typedef struct {
    uint8_t trainer_mode; /* 0|4@1+ (1,0) [0|4] "" */
    uint8_t fail_safe; /* 4|1@1+ (1,0) [0|1] "" */
    uint8_t spiral_guard; /* 5|1@1+ (1,0) [0|1] "" */
    uint8_t sim_stale; /* 6|1@1+ (1,0) [0|1] "" */
    uint8_t app_stale; /* 7|1@1+ (1,0) [0|1] "" */
    int16_t measured_power; /* 8|16@1- (0.25,0) [-8192|8191.75] "W" */
    uint16_t target_power; /* 24|16@1+ (0.25,0) [0|4000] "W" */
    uint8_t measured_cadence; /* 40|8@1+ (1,0) [0|250] "rpm" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_trainer_status_t;

typedef struct {
    /* Control mode of the trainer controller. */
    double trainer_mode; /* no unit, [0|4] */
    /*
     * 1 = the controller is in its fail-safe state (the simulator's frames
     * went stale, or its Status reports STOPPED or FAULT; SimStale tells the
     * two apart).
     */
    double fail_safe; /* no unit, [0|1] */
    /*
     * 1 = the ERG low-cadence protection (spiral-of-death rule) is engaged.
     */
    double spiral_guard; /* no unit, [0|1] */
    /* 1 = the simulator's frames are stale. */
    double sim_stale; /* no unit, [0|1] */
    /*
     * 1 = the App targets are stale (the controller holds its last target).
     */
    double app_stale; /* no unit, [0|1] */
    /* Power the controller measures (its own filter). */
    double measured_power; /* W, [-8192|8191.75] */
    /* Effective target power in ERG (after ramping), 0 otherwise. */
    double target_power; /* W, [0|4000] */
    double measured_cadence; /* rpm, [0|250] */
} ps_can_trainer_status_phys;

int ps_can_trainer_status_pack(uint8_t *dst, const ps_can_trainer_status_t *src, size_t size);
int ps_can_trainer_status_unpack(ps_can_trainer_status_t *dst, const uint8_t *src, size_t size);
void ps_can_trainer_status_init(ps_can_trainer_status_t *msg);
int ps_can_trainer_status_encode(ps_can_trainer_status_t *raw, const ps_can_trainer_status_phys *phys);
void ps_can_trainer_status_decode(ps_can_trainer_status_phys *phys, const ps_can_trainer_status_t *raw);
bool ps_can_trainer_status_is_in_range(const ps_can_trainer_status_t *raw);
int ps_can_trainer_status_trainer_mode_encode(double value, uint8_t *raw);
double ps_can_trainer_status_trainer_mode_decode(uint8_t raw);
bool ps_can_trainer_status_trainer_mode_is_in_range(uint8_t raw);
int ps_can_trainer_status_fail_safe_encode(double value, uint8_t *raw);
double ps_can_trainer_status_fail_safe_decode(uint8_t raw);
bool ps_can_trainer_status_fail_safe_is_in_range(uint8_t raw);
int ps_can_trainer_status_spiral_guard_encode(double value, uint8_t *raw);
double ps_can_trainer_status_spiral_guard_decode(uint8_t raw);
bool ps_can_trainer_status_spiral_guard_is_in_range(uint8_t raw);
int ps_can_trainer_status_sim_stale_encode(double value, uint8_t *raw);
double ps_can_trainer_status_sim_stale_decode(uint8_t raw);
bool ps_can_trainer_status_sim_stale_is_in_range(uint8_t raw);
int ps_can_trainer_status_app_stale_encode(double value, uint8_t *raw);
double ps_can_trainer_status_app_stale_decode(uint8_t raw);
bool ps_can_trainer_status_app_stale_is_in_range(uint8_t raw);
int ps_can_trainer_status_measured_power_encode(double value, int16_t *raw);
double ps_can_trainer_status_measured_power_decode(int16_t raw);
bool ps_can_trainer_status_measured_power_is_in_range(int16_t raw);
int ps_can_trainer_status_target_power_encode(double value, uint16_t *raw);
double ps_can_trainer_status_target_power_decode(uint16_t raw);
bool ps_can_trainer_status_target_power_is_in_range(uint16_t raw);
int ps_can_trainer_status_measured_cadence_encode(double value, uint8_t *raw);
double ps_can_trainer_status_measured_cadence_decode(uint8_t raw);
bool ps_can_trainer_status_measured_cadence_is_in_range(uint8_t raw);
int ps_can_trainer_status_alive_counter_encode(double value, uint8_t *raw);
double ps_can_trainer_status_alive_counter_decode(uint8_t raw);
bool ps_can_trainer_status_alive_counter_is_in_range(uint8_t raw);
int ps_can_trainer_status_crc_encode(double value, uint8_t *raw);
double ps_can_trainer_status_crc_decode(uint8_t raw);
bool ps_can_trainer_status_crc_is_in_range(uint8_t raw);

/* ---- AppErg (0x130, APP -> PEDALSIM,TRAINER, 1000 ms) ---------------------
 * Training application: ERG target power (ANT+ FE-C page 49, FTMS opcode
 * 0x05). Receiving it selects ERG. Applications repeat targets every 1..2 s.
 */
#define PS_CAN_APP_ERG_OFFSET 0x030u
#define PS_CAN_APP_ERG_FRAME_ID 0x130u
#define PS_CAN_APP_ERG_LENGTH 8u
#define PS_CAN_APP_ERG_CYCLE_TIME_MS 1000u
#define PS_CAN_APP_ERG_START_DELAY_MS 0u
#define PS_CAN_APP_ERG_TIMEOUT_MS 5000u

typedef struct {
    uint16_t target_power; /* 0|16@1+ (0.25,0) [0|4000] "W" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_app_erg_t;

typedef struct {
    /* ERG target power. */
    double target_power; /* W, [0|4000] */
} ps_can_app_erg_phys;

int ps_can_app_erg_pack(uint8_t *dst, const ps_can_app_erg_t *src, size_t size);
int ps_can_app_erg_unpack(ps_can_app_erg_t *dst, const uint8_t *src, size_t size);
void ps_can_app_erg_init(ps_can_app_erg_t *msg);
int ps_can_app_erg_encode(ps_can_app_erg_t *raw, const ps_can_app_erg_phys *phys);
void ps_can_app_erg_decode(ps_can_app_erg_phys *phys, const ps_can_app_erg_t *raw);
bool ps_can_app_erg_is_in_range(const ps_can_app_erg_t *raw);
int ps_can_app_erg_target_power_encode(double value, uint16_t *raw);
double ps_can_app_erg_target_power_decode(uint16_t raw);
bool ps_can_app_erg_target_power_is_in_range(uint16_t raw);
int ps_can_app_erg_alive_counter_encode(double value, uint8_t *raw);
double ps_can_app_erg_alive_counter_decode(uint8_t raw);
bool ps_can_app_erg_alive_counter_is_in_range(uint8_t raw);
int ps_can_app_erg_crc_encode(double value, uint8_t *raw);
double ps_can_app_erg_crc_decode(uint8_t raw);
bool ps_can_app_erg_crc_is_in_range(uint8_t raw);

/* ---- AppSim (0x131, APP -> PEDALSIM,TRAINER, 1000 ms) ---------------------
 * Training application: SIM parameters (ANT+ FE-C pages 50 and 51, FTMS
 * opcode 0x11). Receiving it selects SIM.
 */
#define PS_CAN_APP_SIM_OFFSET 0x031u
#define PS_CAN_APP_SIM_FRAME_ID 0x131u
#define PS_CAN_APP_SIM_LENGTH 8u
#define PS_CAN_APP_SIM_CYCLE_TIME_MS 1000u
#define PS_CAN_APP_SIM_START_DELAY_MS 0u
#define PS_CAN_APP_SIM_TIMEOUT_MS 5000u

typedef struct {
    uint16_t grade; /* 0|16@1+ (0.01,-200) [-200|200] "%" */
    uint8_t crr; /* 16|8@1+ (0.00005,0) [0|0.01275] "" */
    uint8_t cd_a_rho; /* 24|8@1+ (0.01,0) [0|2.55] "kg/m" */
    int16_t wind_speed; /* 32|16@1- (0.001,0) [-32.768|32.767] "m/s" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_app_sim_t;

typedef struct {
    /* Road grade. */
    double grade; /* %, [-200|200] */
    /* Rolling resistance coefficient. */
    double crr; /* no unit, [0|0.01275] */
    /* Wind resistance coefficient Cd*A*rho. */
    double cd_a_rho; /* kg/m, [0|2.55] */
    /* Head-wind speed (FTMS resolution 0.001 m/s, + against the rider). */
    double wind_speed; /* m/s, [-32.768|32.767] */
} ps_can_app_sim_phys;

int ps_can_app_sim_pack(uint8_t *dst, const ps_can_app_sim_t *src, size_t size);
int ps_can_app_sim_unpack(ps_can_app_sim_t *dst, const uint8_t *src, size_t size);
void ps_can_app_sim_init(ps_can_app_sim_t *msg);
int ps_can_app_sim_encode(ps_can_app_sim_t *raw, const ps_can_app_sim_phys *phys);
void ps_can_app_sim_decode(ps_can_app_sim_phys *phys, const ps_can_app_sim_t *raw);
bool ps_can_app_sim_is_in_range(const ps_can_app_sim_t *raw);
int ps_can_app_sim_grade_encode(double value, uint16_t *raw);
double ps_can_app_sim_grade_decode(uint16_t raw);
bool ps_can_app_sim_grade_is_in_range(uint16_t raw);
int ps_can_app_sim_crr_encode(double value, uint8_t *raw);
double ps_can_app_sim_crr_decode(uint8_t raw);
bool ps_can_app_sim_crr_is_in_range(uint8_t raw);
int ps_can_app_sim_cd_a_rho_encode(double value, uint8_t *raw);
double ps_can_app_sim_cd_a_rho_decode(uint8_t raw);
bool ps_can_app_sim_cd_a_rho_is_in_range(uint8_t raw);
int ps_can_app_sim_wind_speed_encode(double value, int16_t *raw);
double ps_can_app_sim_wind_speed_decode(int16_t raw);
bool ps_can_app_sim_wind_speed_is_in_range(int16_t raw);
int ps_can_app_sim_alive_counter_encode(double value, uint8_t *raw);
double ps_can_app_sim_alive_counter_decode(uint8_t raw);
bool ps_can_app_sim_alive_counter_is_in_range(uint8_t raw);
int ps_can_app_sim_crc_encode(double value, uint8_t *raw);
double ps_can_app_sim_crc_decode(uint8_t raw);
bool ps_can_app_sim_crc_is_in_range(uint8_t raw);

/* ---- AppResistance (0x132, APP -> PEDALSIM,TRAINER, 1000 ms) --------------
 * Training application: basic resistance (ANT+ FE-C page 48, FTMS opcode
 * 0x04). Receiving it selects RESISTANCE.
 */
#define PS_CAN_APP_RESISTANCE_OFFSET 0x032u
#define PS_CAN_APP_RESISTANCE_FRAME_ID 0x132u
#define PS_CAN_APP_RESISTANCE_LENGTH 8u
#define PS_CAN_APP_RESISTANCE_CYCLE_TIME_MS 1000u
#define PS_CAN_APP_RESISTANCE_START_DELAY_MS 0u
#define PS_CAN_APP_RESISTANCE_TIMEOUT_MS 5000u

typedef struct {
    uint8_t resistance_level; /* 0|8@1+ (0.5,0) [0|100] "%" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_app_resistance_t;

typedef struct {
    /* Resistance as a fraction of the trainer's maximum brake torque. */
    double resistance_level; /* %, [0|100] */
} ps_can_app_resistance_phys;

int ps_can_app_resistance_pack(uint8_t *dst, const ps_can_app_resistance_t *src, size_t size);
int ps_can_app_resistance_unpack(ps_can_app_resistance_t *dst, const uint8_t *src, size_t size);
void ps_can_app_resistance_init(ps_can_app_resistance_t *msg);
int ps_can_app_resistance_encode(ps_can_app_resistance_t *raw, const ps_can_app_resistance_phys *phys);
void ps_can_app_resistance_decode(ps_can_app_resistance_phys *phys, const ps_can_app_resistance_t *raw);
bool ps_can_app_resistance_is_in_range(const ps_can_app_resistance_t *raw);
int ps_can_app_resistance_resistance_level_encode(double value, uint8_t *raw);
double ps_can_app_resistance_resistance_level_decode(uint8_t raw);
bool ps_can_app_resistance_resistance_level_is_in_range(uint8_t raw);
int ps_can_app_resistance_alive_counter_encode(double value, uint8_t *raw);
double ps_can_app_resistance_alive_counter_decode(uint8_t raw);
bool ps_can_app_resistance_alive_counter_is_in_range(uint8_t raw);
int ps_can_app_resistance_crc_encode(double value, uint8_t *raw);
double ps_can_app_resistance_crc_decode(uint8_t raw);
bool ps_can_app_resistance_crc_is_in_range(uint8_t raw);

/* ---- AppUser (0x133, APP -> PEDALSIM,TRAINER, 1000 ms) --------------------
 * Training application: user configuration (ANT+ FE-C page 55) for the SIM
 * physics. RiderMass 0 means not given: the frame is refused and counted, the
 * masses in use stay; BikeMass 0 means no bike mass (the rider mass includes
 * it).
 */
#define PS_CAN_APP_USER_OFFSET 0x033u
#define PS_CAN_APP_USER_FRAME_ID 0x133u
#define PS_CAN_APP_USER_LENGTH 8u
#define PS_CAN_APP_USER_CYCLE_TIME_MS 1000u
#define PS_CAN_APP_USER_START_DELAY_MS 0u
#define PS_CAN_APP_USER_TIMEOUT_MS 5000u

typedef struct {
    uint16_t rider_mass; /* 0|16@1+ (0.01,0) [0|655.34] "kg" */
    uint16_t bike_mass; /* 16|12@1+ (0.05,0) [0|50] "kg" */
    uint8_t alive_counter; /* 52|4@1+ (1,0) [0|15] "" */
    uint8_t crc; /* 56|8@1+ (1,0) [0|255] "" */
} ps_can_app_user_t;

typedef struct {
    /* Rider mass. */
    double rider_mass; /* kg, [0|655.34] */
    /* Bike mass. */
    double bike_mass; /* kg, [0|50] */
} ps_can_app_user_phys;

int ps_can_app_user_pack(uint8_t *dst, const ps_can_app_user_t *src, size_t size);
int ps_can_app_user_unpack(ps_can_app_user_t *dst, const uint8_t *src, size_t size);
void ps_can_app_user_init(ps_can_app_user_t *msg);
int ps_can_app_user_encode(ps_can_app_user_t *raw, const ps_can_app_user_phys *phys);
void ps_can_app_user_decode(ps_can_app_user_phys *phys, const ps_can_app_user_t *raw);
bool ps_can_app_user_is_in_range(const ps_can_app_user_t *raw);
int ps_can_app_user_rider_mass_encode(double value, uint16_t *raw);
double ps_can_app_user_rider_mass_decode(uint16_t raw);
bool ps_can_app_user_rider_mass_is_in_range(uint16_t raw);
int ps_can_app_user_bike_mass_encode(double value, uint16_t *raw);
double ps_can_app_user_bike_mass_decode(uint16_t raw);
bool ps_can_app_user_bike_mass_is_in_range(uint16_t raw);
int ps_can_app_user_alive_counter_encode(double value, uint8_t *raw);
double ps_can_app_user_alive_counter_decode(uint8_t raw);
bool ps_can_app_user_alive_counter_is_in_range(uint8_t raw);
int ps_can_app_user_crc_encode(double value, uint8_t *raw);
double ps_can_app_user_crc_decode(uint8_t raw);
bool ps_can_app_user_crc_is_in_range(uint8_t raw);

/* Physical values of any message (the member named after the message). */
typedef union {
    ps_can_control_phys control;
    ps_can_brake_command_phys brake_command;
    ps_can_crank_torque_phys crank_torque;
    ps_can_crank_motion_phys crank_motion;
    ps_can_flywheel_phys flywheel;
    ps_can_crank_event_phys crank_event;
    ps_can_power_accum_phys power_accum;
    ps_can_speed_phys speed;
    ps_can_status_phys status;
    ps_can_run_info_phys run_info;
    ps_can_timing_phys timing;
    ps_can_counters_phys counters;
    ps_can_joints_phys joints;
    ps_can_trainer_status_phys trainer_status;
    ps_can_app_erg_phys app_erg;
    ps_can_app_sim_phys app_sim;
    ps_can_app_resistance_phys app_resistance;
    ps_can_app_user_phys app_user;
} ps_can_db_phys;

/* Encodes message index msg from phys into dst[0..7] (AliveCounter and Crc
 * 0). Returns the PS_CAN_ENC_* flags (>= 0), or PS_ERR_ARG (NULL, bad index)
 * / PS_ERR_LENGTH (size < 8). */
int ps_can_db_encode(size_t msg, const ps_can_db_phys *phys, uint8_t *dst, size_t size);

/* Decodes src[0..size-1] as message index msg into phys (the member of that
 * message; the union is zeroed first). Returns PS_OK, PS_ERR_ARG (NULL, bad
 * index), PS_ERR_LENGTH (size != 8) or PS_ERR_RANGE (decoded, but a carried
 * signal is outside its [min|max]).
 */
int ps_can_db_decode(size_t msg, const uint8_t *src, size_t size, ps_can_db_phys *phys);

/* The physical value of signal sig (index in ps_can_msg_table[msg].signals)
 * inside phys, for tools that address signals by table; NULL for
 * AliveCounter, Crc or a bad index. */
double *ps_can_db_phys_signal(ps_can_db_phys *phys, size_t msg, size_t sig);

#endif /* PEDALSIM_CAN_DB_H */
