/* SCD mission application (SCD1/SCD2, Carrara & Guedes; Lopes et al.): spin rate from the
 * digital sun sensor (meridian crossings and the 16-crossing toggle bit) and from the
 * magnetometer, the SCD2 spin-plane coil electronics with the 28/32 rpm autonomy, and the
 * time-tagged spin-axis coil manoeuvre executor.
 *
 * Actuator mapping (ts_actuators_t): coil 0 = axial coil (dipole along +z, the spin axis),
 * coil 1 = spin-plane main coil (body +x), coil 2 = spin-plane backup coil (body +y).
 * Telemetry: packet TS_TM_SPINCOIL subtype 1 every second (layout in docs/spincoil.md).
 * Parameters ([fsw] section, all optional):
 *   spincoil.on_rpm (28), spincoil.off_rpm (32), spincoil.mode (1 = auto; 0 off, 2 up, 3 down),
 *   spincoil.coil (0 main, 1 backup), spincoil.lead (1), spincoil.m_s_Am2 (4),
 *   spincoil.b_on_mG (120), spincoil.b_off_mG (60), spincoil.m_c_Am2 (12),
 *   spincoil.mag_rate_hz (10: magnetometer sample rate, 1..10; the switch decides at each
 *   sample), spincoil.bias_tau_s (120: spin-plane bias low-pass; 0 = off),
 * spincoil.mag_min_perp_ratio (0.35: magnetometer gyro, smallest spin-plane / total field),
 * spincoil.spin_sign (+1: spin about +z, -1: about -z), and a manoeuvre table: spincoil.plan_id,
 * spincoil.plan_n (<= 160; contiguous segments are queued as block telecommands of up to 10),
 * spincoil.seg<i>_t_s (start, s after t0), spincoil.seg<i>_dur_s, spincoil.seg<i>_u (-1/0/1). */
#ifndef TOPSPIN_APP_SCD_H
#define TOPSPIN_APP_SCD_H

#include "topspin/app.h"
#include "topspin/exec.h"
#include "topspin/refs.h"
#include "topspin/scdad.h"
#include "topspin/spincoil.h"

enum { SCD_COIL_AXIAL = 0, SCD_COIL_PLANE_MAIN = 1, SCD_COIL_PLANE_BACKUP = 2 };
#define SCD_PLAN_MAX 160 /* segments of a parameter table (queued as blocks of 10) */

/* Onboard spin-axis attitude determination (issue 18, docs/scdad.md s6): the scdad set driver on
 * the magnetometer and DSS words, with the model field and Sun of the reference layer at the
 * onboard orbit's position. Off unless scdad.enabled = 1 (then the tasks "scd.orbit" and "scd.ad"
 * run, the telecommands 0x18xx are accepted and the scdad.* fields are in telemetry).
 * Parameters: scdad.enabled, scdad.seed_ra_deg / _dec_deg / _rpm (the attitude prediction: all
 * three or none; else TS_SCDAD_TC_SEED_AXIS), scdad.set_period_s (62), refs.field_degree (10),
 * orbit.r0_x_km .. orbit.v0_z_kmps (the uplinked state at t0, all six). */
typedef struct {
    double sma_km, inc_rad, raan_rad, u0_rad; /* mean elements at t0_us */
    ts_time_us_t t0_us;
} ts_scd_ad_orbit_t;

/* Spin-axis precession closed on the onboard estimate (scdad.mnv_closed = 1; docs/scdad.md s6):
 * every mnv_seg_s, with a valid estimate a, the model field B and the target E, one axial-coil
 * segment of polarity u = sign(E . (a x B)) (the planner's rule, now on the estimate) until
 * angle(a, E) <= mnv_cone_deg; a segment whose predicted sun aspect acos(a' . S) would exceed
 * mnv_saa_max_deg (SCD: 90-180 deg prohibited) is refused, a segment running when the estimated
 * aspect passes it is aborted: the manoeuvre stops, with the event (reason, aspect, error). */
enum {
    TS_SCD_MNV_SEGMENT = 0,     /* a segment commanded */
    TS_SCD_MNV_NO_ESTIMATE = 1, /* no valid estimate: nothing commanded this period */
    TS_SCD_MNV_REACHED = 2,     /* inside the cone: done */
    TS_SCD_MNV_SAA_GUARD = 3,   /* prohibited sun aspect ahead: refused/aborted, stopped */
    TS_SCD_MNV_WEAK = 4,        /* |E . (a x B)| / |E x a| below 0.05: no segment this period */
    TS_SCD_MNV_REFUSED = 5      /* the executor refused the segment */
};
typedef struct {
    bool enabled, stopped;
    double target_ra_deg, target_dec_deg, cone_deg, saa_max_deg, seg_s, start_s;
    ts_time_us_t t_next_us;
    uint8_t reason;
    uint32_t segments, events;
    double saa_est_deg, err_est_deg; /* of the last decision */
} ts_scd_mnv_closed_t;

typedef struct {
    bool enabled;
    uint8_t orbit_given, seed_given;
    double seed[3];
    ts_scd_ad_orbit_t orbit;
    ts_scdad_drv_config_t cfg;
    ts_scdad_drv_state_t drv;
    ts_refs_config_t refs_cfg;
    ts_refs_state_t refs;
    bool ref_valid;
    double b_ref_nT[3], sun_r[3]; /* of this frame */
    ts_scd_mnv_closed_t mnv;
    /* the task's working inputs and outputs (here, not on the stack: the 4 KiB budget) */
    ts_refs_input_t ri;
    ts_refs_output_t ro;
    ts_scdad_drv_input_t in;
    ts_scdad_drv_output_t out;
} ts_scd_ad_t;

typedef struct {
    ts_exec_t exec;
    ts_sensors_t sensors;
    ts_actuators_t actuators;
    ts_spincoil_pulse_config_t dss_cfg;
    ts_spincoil_toggle_config_t toggle_cfg;
    ts_spincoil_maggyro_config_t gyro_cfg;
    ts_spincoil_switch_config_t sw_cfg;
    ts_spincoil_auto_config_t auto_cfg;
    ts_spincoil_mnv_config_t mnv_cfg;
    ts_spincoil_bias_config_t bias_cfg;
    double bias_tau_s; /* 0: no spin-plane bias correction */
    ts_spincoil_bias_state_t bias;
    double b_corr_nT[3]; /* last magnetometer sample, bias corrected */
    ts_time_us_t mag_last_us;
    bool mag_seen, mag_new;
    ts_spincoil_pulse_state_t dss;
    ts_spincoil_toggle_state_t toggle;
    ts_spincoil_maggyro_state_t gyro;
    ts_spincoil_switch_state_t sw;
    ts_spincoil_auto_state_t autonomy;
    ts_spincoil_mnv_state_t mnv;
    ts_spincoil_pulse_output_t dss_out;
    ts_spincoil_toggle_output_t toggle_out;
    ts_spincoil_maggyro_output_t gyro_out;
    ts_spincoil_switch_output_t sw_out;
    ts_spincoil_auto_output_t auto_out;
    ts_spincoil_mnv_output_t mnv_out;
    /* manoeuvre table given as parameters (spincoil.plan_id, spincoil.plan_n,
     * spincoil.seg<i>_t_s / _dur_s / _u): queued as time-tagged segments at init, as a ground
     * upload would (topspin-plan-precession --ini writes them) */
    struct {
        int32_t t_s, dur_s;
        int8_t u;
        uint8_t given; /* bit 0 t, bit 1 dur, bit 2 u */
    } plan[SCD_PLAN_MAX];
    double plan_id, plan_n;
    uint8_t mode0, coil0; /* initial autonomy mode and coil (spincoil.mode, spincoil.coil) */
    double sun_aspect_rad;
    bool sun_aspect_valid;
    ts_scd_ad_t ad;
} ts_scd_app_t;

ts_status_t ts_scd_app_init(ts_scd_app_t *app, ts_time_us_t t0_us, const ts_app_param_t *params,
                            size_t n_params);
ts_status_t ts_scd_app_step(ts_scd_app_t *app, ts_time_us_t t_us);
/* scdad hooks (src/app/scd_ad.c): defaults, one [fsw] parameter (TS_ERR_UNKNOWN_OPCODE: not an
 * attitude-determination key), init after the executive (tasks, TC handler), telemetry fields. */
void ts_scd_ad_defaults(ts_scd_ad_t *ad);
ts_status_t ts_scd_ad_param(ts_scd_ad_t *ad, const char *key, double v);
ts_status_t ts_scd_ad_init(ts_scd_app_t *app, ts_time_us_t t0_us);
/* The scdad module's telecommands (0x18xx) for the application's table: ts_scdad_tc, which checks
 * every value before it changes anything. */
ts_status_t ts_scd_ad_tc(void *ctx, ts_exec_t *ex, ts_time_us_t t_us, uint16_t opcode,
                         const uint8_t *d, size_t len);
size_t ts_scd_ad_tm_fields(const ts_scd_app_t *app, ts_tm_field_t *f, size_t max);
/* The rate the autonomy uses: DSS meridian crossings, else the toggle bit. */
/* Queued manoeuvre segment and block telecommands in the executive's time-tag queue (a manoeuvre
 * is in progress when this, the executor's active flag or its remaining entries are not zero);
 * the application's view of the queue (the spincoil module knows nothing of the executive). */
uint16_t ts_scd_mnv_pending(const ts_ttq_t *q);
bool ts_scd_sun_rate(const ts_scd_app_t *app, double *rate_radps);

#endif
