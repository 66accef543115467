/* Bus loop application ("busloop"): a B-dot magnetic detumbling law (Stickler & Alfriend,
 * "Elementary magnetic attitude control system", J. Spacecraft Rockets 13(5), 1976):
 *     m_body = -k dB_body/dt,   each axis saturated to +/- m_max,
 * with dB/dt the backward difference of two consecutive valid magnetometer samples. Coils 0, 1, 2
 * are the body x, y, z coils. It is small on purpose: it closes a real loop through sensors and
 * actuators over every transport of the bus link (loopback, SocketCAN, SLCAN, PIL), so that those
 * runs can be compared value by value. Modes: 0 DETUMBLE (coils on), 1 IDLE (coils off).
 * Parameters ([fsw] keys): busloop.gain (A m^2 per nT/s, default 2e-2),
 * busloop.m_max_Am2 (default 1). */
#ifndef TOPSPIN_APP_BUSLOOP_H
#define TOPSPIN_APP_BUSLOOP_H

#include "topspin/app.h"
#include "topspin/exec.h"

enum { TS_BUSLOOP_MODE_DETUMBLE, TS_BUSLOOP_MODE_IDLE, TS_BUSLOOP_MODE_COUNT };

typedef struct {
    double gain;      /* A m^2 / (nT/s) */
    double m_max_Am2; /* per-axis dipole limit */
} ts_busloop_config_t;

typedef struct {
    double b_prev_nT[3];
    ts_time_us_t t_prev_us;
    bool have_prev;
    double bdot_nTps[3];
    double m_Am2[3];
    uint32_t steps, mag_invalid;
} ts_busloop_state_t;

typedef struct {
    ts_exec_t exec;
    ts_sensors_t sensors;
    ts_actuators_t actuators;
    ts_busloop_config_t cfg;
    ts_busloop_state_t st;
} ts_busloop_app_t;

extern const ts_app_ops_t ts_app_busloop_ops;

#endif
