/*
 * run_trainer.h - the simulated smart trainer inside `pedalsim run`
 * (targets/linux): the plant between the trainer controller's brake
 * commands and the trainer model, its command sources and its fallback.
 *
 * What it does
 *   With the trainer model (PS_MODEL_TRAINER), once per simulator step the
 *   brake command in use goes through the control law (pedalsim/
 *   trainer_ctl.h: TORQUE passes through; ERG, SIM and RESISTANCE are
 *   closed by the plant itself, as a smart trainer's firmware would) and the
 *   plant (pedalsim/trainer.h: actuator lag, eddy-current limit) into
 *   ps_inputs.brake_torque_Nm. Other models: nothing is applied (their
 *   BrakeCommand frames are only counted).
 *
 * Command sources, by priority
 *   CAN     accepted BrakeCommand frames (the controller under test); the
 *           last one's mode and target are in use while the message is
 *           fresh;
 *   LOCAL   a scenario's `brake` command (scenario_file.h) - the bench
 *           playing the controller itself; never stale;
 *   DEFAULT before either: the flat road of the trainer parameters (SIM,
 *           grade 0, trainer_rider_mass_kg + trainer_bike_mass_kg, Crr,
 *           CdArho), like a trainer switched on without an application.
 *   AppUser frames (the training application's user data) set the road
 *   masses of the plant's own SIM (BrakeCommand SIM carries no masses),
 *   of the default road and of the fallback: road mass = RiderMass +
 *   BikeMass.
 *
 * Refused frames (counted receive rejections, Status.RxRejects and the
 * RX_REJECT fault flag like the receiver's own, reported at exit)
 *   A BrakeCommand the receiver accepted (its values within the DBC) but
 *   whose command the control law would refuse (ps_brake_cmd_check: e.g.
 *   SimGrade beyond +-100 %, which the DBC's +-200 % allows) is refused
 *   when it arrives: counted in rx_refused_cmd, the previous valid command
 *   stays in use, and it does not count as a command for the fallback
 *   rule (a controller that sends only such frames is silent: fallback
 *   after 50 ms). An AppUser frame whose masses ps-trainer would refuse
 *   too (ps_app_user_ok: a rider of 1..500 kg - RiderMass 0 is "not
 *   given" -, a bike of 0..100 kg), or whose total mass the road check
 *   refuses, is refused and counted in rx_refused_user; the masses in use
 *   stay. BikeMass 0 means no bike mass (the rider's includes it), as
 *   ps-trainer reads it.
 *   Neither kind is counted as accepted (run.h).
 *
 * Fallback (the documented rule)
 *   Once a BrakeCommand has been accepted, the controller is considered
 *   silent when BrakeCommand is stale (no accepted frame for its
 *   PsTimeoutTime, 50 ms: pedalsim/can_stream.h staleness, i.e. from the
 *   51st period after the last good frame at 1 kHz) or when TrainerStatus,
 *   once seen, is stale (500 ms). From the period that detects it, the
 *   plant applies the default flat road (SIM, as above) - a load a rider
 *   can always carry, neither a free-spinning flywheel nor a frozen torque
 *   that may be far too high once the rider slows - through the same
 *   actuator lag. Flywheel.BrakeMode reads FALLBACK (5) and every Status
 *   frame carries FaultFlags BRAKE_FALLBACK (1) while it lasts, so the
 *   fallback begins at most 51 ms after the last command (the flag is in
 *   the next Flywheel frame, <= 10 ms later, and the next Status frame,
 *   <= 100 ms later). The next accepted BrakeCommand ends it at once,
 *   i.e. for the next step (ps_run_trainer_supervise decides, before each
 *   step; the receiver resynchronises a restarted sender's alive counter),
 *   unless TrainerStatus, once seen, is still stale: then it lasts, one
 *   fallback however many commands arrive, until TrainerStatus is back.
 *   The same fallback, with the same BrakeMode and flag, replaces any
 *   command the control law refuses when it is applied (counted in
 *   ctl_errors; e.g. a scenario `brake` command with an impossible road):
 *   the flywheel is never left at 0 N*m behind a mode that claims
 *   otherwise. It lasts until a new command is in use (an accepted
 *   BrakeCommand, or a scenario `brake` command while no controller is in
 *   charge). A measurement the law refuses (trainer_ctl.h ranges, e.g. a
 *   step of more than 1 s) is not the command's fault: that step holds
 *   the law's last output, the command stays in use, counted in
 *   meas_errors.
 *
 * Memory and time
 *   ps_run_trainer is about 1.2 kB, part of ps_run; no allocation. A step
 *   costs the control law and the plant (a few dozen flops).
 */
#ifndef PS_RUN_TRAINER_H
#define PS_RUN_TRAINER_H

#include <stdint.h>

#include "pedalsim/can_db.h"
#include "pedalsim/can_stream.h"
#include "pedalsim/trainer.h"
#include "pedalsim/trainer_ctl.h"

#define PS_RUN_BRAKE_DEFAULT 0
#define PS_RUN_BRAKE_LOCAL 1
#define PS_RUN_BRAKE_CAN 2

typedef struct ps_run_trainer {
    ps_trainer_params tp;
    ps_erg_params ep;
    ps_params p;               /* model parameters (gear, gravity, inertias)   */
    ps_trainer plant;
    ps_brake_ctl ctl;
    ps_rev_meter meter;
    double dt_s;
    int active;                /* the model in use is the trainer              */
    int source;                /* PS_RUN_BRAKE_*                               */
    ps_brake_cmd can_cmd;      /* last accepted BrakeCommand                   */
    ps_brake_cmd local_cmd;    /* last scenario `brake` command                */
    ps_brake_cmd flat;         /* default road = fallback                      */
    double mass_kg;            /* road mass (AppUser, else the parameters)      */
    int fallback;              /* 1 while the fallback is applied              */
    int refused;               /* the command in use was refused by the law   */
    int tstatus_seen;          /* a TrainerStatus frame was accepted           */
    int have_cmd;              /* a BrakeCommand was applied (cmd_tick valid)  */
    uint64_t cmd_tick;         /* receiver tick of the last one applied        */
    uint64_t fallbacks;        /* times the fallback began                     */
    uint64_t brake_frames;     /* BrakeCommand frames applied                  */
    uint64_t ctl_errors;       /* control-law refusals at run time (steps)     */
    uint64_t meas_errors;      /* steps whose measurement the law refused      */
    uint64_t rx_refused_cmd;   /* BrakeCommand frames refused on arrival       */
    uint64_t rx_refused_user;  /* AppUser frames refused (zero / bad mass)     */
} ps_run_trainer;

/* Sets parameters and the default road, source DEFAULT, no fallback.
 * PS_OK or the parameter error (ps_trainer_init, ps_brake_ctl_init;
 * PS_ERR_RANGE when the default road fails ps_brake_cmd_check). */
int ps_run_trainer_init(ps_run_trainer *t, const ps_trainer_params *tp,
                        const ps_erg_params *ep, const ps_params *p, double dt_s);

/* At every simulator (re)initialisation with `model` and parameters p (a
 * scenario may have changed the gear or the inertias): the plant takes p's
 * gear and inertias, actuator, control law and meter back to rest (command
 * sources kept). */
void ps_run_trainer_reset(ps_run_trainer *t, ps_model_kind model, const ps_params *p);

/* A frame of message index msg accepted by the receiver at its tick `tick`
 * (BrakeCommand, AppUser, TrainerStatus; others are ignored). Returns PS_OK
 * (applied or ignored) or PS_ERR_RANGE: refused and counted as described
 * under "Refused frames" (nothing else changes). */
int ps_run_trainer_frame(ps_run_trainer *t, size_t msg, const ps_can_db_phys *phys,
                         uint64_t tick);

/* A scenario `brake` command (its road masses are replaced by the plant's). */
void ps_run_trainer_local(ps_run_trainer *t, const ps_brake_cmd *cmd);

/* Once per period, after receiving and before the step: the fallback rule
 * at tick: BrakeCommand silent when no command was applied for the
 * receiver's BrakeCommand timeout (rx->timeout, so refused frames do not
 * count), TrainerStatus by the receiver's staleness. */
void ps_run_trainer_supervise(ps_run_trainer *t, const ps_can_rx *rx, uint64_t tick);

/* The brake torque for the next step from the outputs it starts from (0
 * when not active). A command the control law refuses starts the fallback
 * at once (above). */
double ps_run_trainer_brake(ps_run_trainer *t, const ps_outputs *now, double dt_s);

/* The command the plant follows now (fallback included). */
const ps_brake_cmd *ps_run_trainer_cmd(const ps_run_trainer *t);

/* Flywheel.BrakeMode now: the mode in use, PS_BRAKE_FALLBACK (silent
 * controller or refused command), or OFF when not active. */
int ps_run_trainer_mode(const ps_run_trainer *t);

/* Fills the trainer fields of the CAN status from the outputs of the step
 * just taken: brake mode, flywheel speed (end of the step), the brake
 * torque applied over the step and the limit at the flywheel speed; ORs
 * BRAKE_FALLBACK into fault_flags. */
void ps_run_trainer_status(const ps_run_trainer *t, const ps_outputs *out, ps_can_status *st);

#endif /* PS_RUN_TRAINER_H */
