/* Flight applications and the data pool between the platform and the flight code.
 *
 * A flight application (one per mission profile: demo, interball, scd, rosat, ussp, ...) owns
 * an executive (ts_exec_t) and the state of all its modules in one caller-provided block of
 * memory. The platform (simulator, replay, bus process, target main) does, every minor frame:
 *   1. write this frame's sensor samples into ts_sensors_t (each with a valid flag and time tag);
 *   2. call ops->step(mem, t_us);
 *   3. read ts_actuators_t and drain telemetry from the executive.
 * Applications are listed in ts_app_registry (src/app/registry.c) and chosen by name
 * (scenario key fsw.app).
 *
 * Units and frames: body frame "body" = spacecraft mechanical axes; inertial frame "eci" =
 * GCRF/J2000 equatorial. Field in nT, rates in rad/s, angles in rad, time in onboard us.
 */
#ifndef TOPSPIN_APP_H
#define TOPSPIN_APP_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "topspin/base.h" /* TS_MAX_GYROS, TS_MAX_WHEELS, TS_MAX_COILS */
#include "topspin/exec.h"
#include "topspin/refs.h"

typedef struct {
    /* two-axis sun sensor (INTERBALL type): raw K1/K2 codes and the derived unit vector */
    struct {
        bool valid;
        ts_time_us_t t_us;
        uint16_t k1, k2;  /* raw codes, 0.5 arcmin LSB (simulator issue) */
        double alpha_rad; /* INTERBALL alpha, beta (digest s1) */
        double beta_rad;
        double s_body[3]; /* unit sun vector in body axes */
    } sun2;
    /* one-axis digital sun sensor (SCD): a meridian crossing in this frame, with its aspect */
    struct {
        bool crossing;              /* a crossing happened since the previous frame */
        ts_time_us_t t_crossing_us; /* its time */
        uint16_t aspect_code;       /* sun aspect angle code, 1 deg LSB */
        uint8_t toggle_bit;         /* toggles every 16th crossing (SCD1) */
        bool valid;
    } dss;
    /* three-axis magnetometer */
    struct {
        bool valid;
        ts_time_us_t t_us;
        double b_body_nT[3];
    } mag;
    /* single-axis rate gyros: rates only. The sensitive axes are mounting configuration, given to
     * the application that uses them as parameters (rosat.gyro<i>_axis_x/_y/_z), never sampled */
    struct {
        bool valid[TS_MAX_GYROS];
        ts_time_us_t t_us;
        double rate_radps[TS_MAX_GYROS];
        uint8_t n;
    } gyro;
    /* star tracker attitude */
    struct {
        bool valid;
        ts_time_us_t t_us;
        double q_body_eci[4];
    } star;
    /* reaction wheel tachometers */
    struct {
        bool valid;
        double speed_radps[TS_MAX_WHEELS];
        uint8_t n;
    } wheels;
    /* optional reference vectors supplied by a replay or an external simulator; when valid they
     * replace the onboard models (issue 6 replay) */
    struct {
        bool sun_valid, field_valid, pos_valid;
        double sun_eci[3]; /* unit */
        double b_eci_nT[3];
        double r_eci_km[3];
    } ref;
    /* USSP boom deployment end switch (issue 10) */
    struct {
        bool valid, deployed;
    } boom;
} ts_sensors_t;

typedef struct {
    /* magnetic coils: commanded dipole per coil (A m^2, signed), on/off; axes in body */
    double coil_dipole_Am2[TS_MAX_COILS];
    bool coil_on[TS_MAX_COILS];
    /* reaction wheels: commanded torque */
    double wheel_torque_Nm[TS_MAX_WHEELS];
    /* INTERBALL top-of-spin pulse: next instant, armed flag, extrapolation flag */
    bool ts_pulse_armed;
    ts_time_us_t ts_pulse_t_us;
    bool ts_pulse_extrapolating;
    /* USSP devices */
    bool float_caged;
    bool spring_on;
    bool boom_deploy;
} ts_actuators_t;

/* One named scalar for fsw.csv and the summaries ("tos.phase_rad", ...). */
typedef struct {
    const char *name;
    double value;
} ts_tm_field_t;

/* One (key, value) pair of application parameters (scenario section [fsw]). */
typedef struct {
    const char *key;
    double value;
} ts_app_param_t;

typedef struct {
    const char *name; /* e.g. "interball" */
    size_t mem_bytes; /* size of the application's state block */
    /* Initialise at onboard time t0; params may be NULL/0. Unknown keys: TS_ERR_ARG. */
    ts_status_t (*init)(void *mem, ts_time_us_t t0_us, const ts_app_param_t *params,
                        size_t n_params);
    ts_status_t (*step)(void *mem, ts_time_us_t t_us);
    ts_sensors_t *(*sensors)(void *mem);
    const ts_actuators_t *(*actuators)(const void *mem);
    ts_exec_t *(*exec)(void *mem);
    /* Fill up to max telemetry fields (name, value); returns how many. Names are stable. */
    size_t (*tm_fields)(const void *mem, ts_tm_field_t *fields, size_t max);
    /* Reset an initialised application at onboard time t_us: every module, the executive (modes,
     * queues, telemetry ring and sequence counts), the data pool and the actuators return to
     * their state right after init at t_us with the configuration the application holds (its
     * init parameters and any configuration telecommand since). Without such telecommands,
     * reset then step equals a fresh init at t_us then step, bit for bit (test_app.c). */
    ts_status_t (*reset)(void *mem, ts_time_us_t t_us);
} ts_app_ops_t;

/* Copy up to max of the n fields in src to dst; returns how many were copied (tm_fields helper). */
size_t ts_tm_fields_copy(ts_tm_field_t *dst, size_t max, const ts_tm_field_t *src, size_t n);

/* The three data-pool accessors of ts_app_ops_t for an application struct TYPE that has the
 * members exec, sensors and actuators: defines PREFIX_sensors, PREFIX_actuators, PREFIX_exec. */
#define TS_APP_DEFINE_ACCESSORS(PREFIX, TYPE)                                                      \
    static ts_sensors_t *PREFIX##_sensors(void *mem)                                               \
    {                                                                                              \
        return &((TYPE *)mem)->sensors;                                                            \
    }                                                                                              \
    static const ts_actuators_t *PREFIX##_actuators(const void *mem)                               \
    {                                                                                              \
        return &((const TYPE *)mem)->actuators;                                                    \
    }                                                                                              \
    static ts_exec_t *PREFIX##_exec(void *mem)                                                     \
    {                                                                                              \
        return &((TYPE *)mem)->exec;                                                               \
    }

/* Telecommands of an application (issue 20): one table maps each opcode to the handler of the
 * module that owns it. ts_app_tc_dispatch checks the length against [len_min, len_max]
 * (TS_ERR_ARG), then the values with the entry's range check (TS_ERR_RANGE; NULL when the module's
 * handler validates everything before it changes anything), and only then runs the handler;
 * an opcode not in the table is TS_ERR_UNKNOWN_OPCODE. app is the application's state block. */
typedef ts_status_t (*ts_app_tc_range_fn)(const void *app, uint16_t opcode, const uint8_t *d,
                                          size_t len);
typedef ts_status_t (*ts_app_tc_fn)(void *app, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                                    const uint8_t *d, size_t len);
typedef struct {
    uint16_t opcode;
    uint8_t len_min, len_max;
    ts_app_tc_range_fn range;
    ts_app_tc_fn handler;
} ts_app_tc_entry_t;
ts_status_t ts_app_tc_dispatch(const ts_app_tc_entry_t *table, size_t n, void *app, ts_exec_t *ex,
                               ts_time_us_t t_us, uint16_t opcode, const uint8_t *d, size_t len);

/* Reset helper: zero the application block mem[0, size) except the byte ranges keep[0..n) (its
 * configuration members, ascending and disjoint; TS_APP_KEEP(TYPE, FIRST, LAST) is the range from
 * member FIRST to the end of member LAST). */
typedef struct {
    size_t from, to;
} ts_app_keep_t;
#define TS_APP_KEEP(TYPE, FIRST, LAST)                                                             \
    {                                                                                              \
        offsetof(TYPE, FIRST), offsetof(TYPE, LAST) + sizeof(((TYPE *)0)->LAST)                    \
    }
void ts_app_clear_except(void *mem, size_t size, const ts_app_keep_t *keep, size_t n);

/* The data pool's reference block as the input of the reference layer (refs.h); the onboard
 * position (orbit_*) is left invalid for the caller to fill. */
void ts_app_refs_input(const ts_sensors_t *s, ts_refs_input_t *in);

/* NULL-terminated list of the applications built into this image. */
extern const ts_app_ops_t *const ts_app_registry[];
const ts_app_ops_t *ts_app_find(const char *name);

#endif
