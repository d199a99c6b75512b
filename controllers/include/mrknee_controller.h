/* mrknee_controller.h: the C interface of a controller plugin (issue 26).
 *
 * A plugin is a shared library, in C (C99) or anything with C linkage, that the
 * simulator calls at every controller sample, as a knee's firmware is called by
 * its timer interrupt: software in the loop. Select it in a scenario with
 *     controller.type: plugin
 *     controller.plugin.path: path/to/libmy_controller.so
 *     controller.plugin.params: "kp=30;kd=1"
 * (README, "Bring your own controller"; examples/plugin/sosmc.c is the seed's
 * SOSMC against this header).
 *
 * Lifetime: the simulator opens the library and checks its symbols and version
 * before anything runs (a missing file, symbol or version is bad input, exit 2),
 * then makes one instance per run with mrknee_controller_init: every run of a
 * sweep or a compare, each job on a thread of its own. So a plugin must keep all
 * its state in its handle (no globals): instances of one library run at the same
 * time on different threads, though one instance is only ever called from one
 * thread at a time. A plugin that keeps globals is not re-entrant: run it with
 * --jobs 1. Before the first sample of a run, mrknee_controller_reset; at its
 * end, mrknee_controller_destroy.
 *
 * Units are SI; angles in radians. The plugin's command is clamped to the coil's
 * [0, damper.i_max_a] and recorded like every built-in law's. With
 * controller.actuator ideal-torque (no damper) only its torque commands act; a
 * current gives that actuator no torque.
 */
#ifndef MRKNEE_CONTROLLER_H
#define MRKNEE_CONTROLLER_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Raised whenever a struct below changes; the simulator refuses any other.
 * Version 2 added mrknee_measurement.damper_state at the struct's end. */
#define MRKNEE_CONTROLLER_API_VERSION 2

/* The nominal model a model-based law believes in (the scenario's nominal.*
 * factors applied): MODEL.md's shank equation M22 th2'' + M21 th1'' + C2 + G2 = Q2. */
typedef struct mrknee_nominal_model {
  double thigh_length_m;     /* l1 */
  double shank_mass_kg;      /* m2 */
  double shank_com_m;        /* r2, from the knee */
  double shank_inertia_kgm2; /* I2 about the shank's centre of mass */
  double gravity_m_s2;
} mrknee_nominal_model;

/* What init is given. params holds controller.plugin.params as n_params pairs,
 * in the order written; the strings live only during the call. */
typedef struct mrknee_controller_setup {
  int api_version; /* MRKNEE_CONTROLLER_API_VERSION of the simulator */
  double period_s; /* 1 / controller.rate_hz */
  double i_max_a;  /* the coil's largest current */
  mrknee_nominal_model nominal;
  size_t n_params;
  const char* const* param_keys;
  const char* const* param_values;
} mrknee_controller_setup;

/* The damper's internal states for damper.model bouc-wen, zero for the other
 * laws: actuators::BoucWenState (actuators/bouc_wen.h), Spencer et al.'s
 * internal displacement y and evolutionary variable z, both in mm. A law with
 * memory has no force at a point without them: the built-in torque laws'
 * inverse reads them, and an own inverse would too. */
typedef struct mrknee_damper_state {
  double y_mm, z_mm;
} mrknee_damper_state;

/* What the controller knows at one sample: controllers::Measurement
 * (controllers/laws.h), field by field under the same names. */
typedef struct mrknee_measurement {
  double t_s, dt_s;
  double gait_percent;                     /* from the gait clock */
  double thigh_rad, thigh_d, thigh_dd;     /* theta1 and its derivatives, as sensed */
  double knee_rad, knee_d;                 /* knee flexion and its filtered rate */
  double shank_ref_rad, shank_ref_d, shank_ref_dd; /* the shank's reference theta2d */
  double shank_rad, shank_d;               /* thigh - knee, as the built-in laws derive them */
  double hip_ax, hip_ay;                   /* walking: the hip's acceleration (0 on the bench) */
  int has_load;                            /* walking: the pylon load sensor below is read */
  double pylon_axial_n, pylon_moment_nm;   /* compression +; moment flexing the knee + */
  double body_weight_n;
  int gait_event;                          /* controllers::GaitEvent of this sample (0: none) */
  mrknee_damper_state damper_state;        /* version 2 */
} mrknee_measurement;

enum mrknee_command_kind {
  MRKNEE_COMMAND_CURRENT = 0, /* value: the coil current (A) */
  MRKNEE_COMMAND_TORQUE = 1   /* value: a wanted torque on the shank (N m, + extending), which the
                                 scenario's inverse model turns into a current as for the built-in torque laws */
};

typedef struct mrknee_command {
  int kind;               /* enum mrknee_command_kind */
  double value;
  double sliding_surface; /* optional, recorded in timeseries.csv; the simulator sets NaN before step */
} mrknee_command;

/* The symbols a plugin exports, under these names. */
int mrknee_controller_api_version(void); /* returns MRKNEE_CONTROLLER_API_VERSION */
/* A new instance, or NULL with a message (at most error_size bytes, NUL ended) saying which parameter is wrong. */
void* mrknee_controller_init(const mrknee_controller_setup* setup, char* error, size_t error_size);
/* One sample: fills *out; a nonzero return ends the run as a simulation failure. */
int mrknee_controller_step(void* handle, const mrknee_measurement* m, mrknee_command* out);
void mrknee_controller_reset(void* handle);
void mrknee_controller_destroy(void* handle);

#ifdef __cplusplus
}
#endif

#endif /* MRKNEE_CONTROLLER_H */
