/* topspin-canlog: the Topspin CAN frame set from the command line.
 *
 *   topspin-canlog decode FILE      decode a candump log with the Topspin frame table:
 *                                   one line per frame, "time iface NAME sig=value ..."
 *   topspin-canlog vectors [SEED]   JSON lines of frames encoded by the C codec from pseudo-random
 *                                   physical values (test/py/test_bus_dbc.py checks them with
 *                                   cantools against tools/can/topspin.dbc)
 *   topspin-canlog pool [SEED]      JSON: a pseudo-random sensor and actuator pool and the
 *                                   frames the data pool encoders make of it */
#include <inttypes.h>
#include <limits.h>
#include <stdbool.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli_num.h"
#include "topspin/port_host.h"

static uint64_t g_rng;

static uint64_t rnd(void)
{
    g_rng = g_rng * UINT64_C(6364136223846793005) + UINT64_C(1442695040888963407);
    return g_rng >> 11; /* 53 bits */
}

static double urand(double lo, double hi)
{
    return lo + (hi - lo) * (double)rnd() / 9007199254740992.0;
}

static void print_frame_json(const ts_can_frame_t *f)
{
    printf("\"id\": %" PRIu32 ", \"dlc\": %u, \"data\": \"", f->id, f->dlc);
    for (unsigned i = 0; i < f->dlc; i++)
        printf("%02x", f->data[i]);
    printf("\"");
}

static int vectors(void)
{
    for (int rep = 0; rep < 20; rep++) {
        for (size_t k = 0; k < ts_can_n_msgs; k++) {
            const ts_can_msg_t *m = &ts_can_msgs[k];
            double phys[TS_CAN_MAX_SIGNALS], dec[TS_CAN_MAX_SIGNALS];
            for (unsigned i = 0; i < m->n_signals; i++) {
                const ts_can_signal_t *s = &m->signals[i];
                unsigned bits = s->len > 52u ? 52u : s->len;
                double span = ldexp(1.0, (int)bits - (s->is_signed ? 1 : 0));
                double lo = s->is_signed ? -span : 0.0, hi = span - 1.0;
                double raw = floor(urand(lo, hi + 1.0));
                if (raw > hi)
                    raw = hi;
                if (rep == 0)
                    raw = lo; /* extremes first */
                if (rep == 1)
                    raw = hi;
                double frac = (rep < 2 || s->scale == 1.0) ? 0.0 : urand(-0.45, 0.45);
                phys[i] = (raw + frac) * s->scale;
                if (raw + frac > hi || raw + frac < lo)
                    phys[i] = raw * s->scale;
            }
            ts_can_frame_t f;
            if (ts_can_pack(m, phys, &f) != TS_OK || ts_can_unpack(m, &f, dec) != TS_OK) {
                fprintf(stderr, "topspin-canlog: %s: pack failed\n", m->name);
                return 1;
            }
            printf("{\"name\": \"%s\", ", m->name);
            print_frame_json(&f);
            printf(", \"phys\": {");
            for (unsigned i = 0; i < m->n_signals; i++)
                printf("%s\"%s\": %.17g", i ? ", " : "", m->signals[i].name, phys[i]);
            printf("}, \"dec\": {");
            for (unsigned i = 0; i < m->n_signals; i++)
                printf("%s\"%s\": %.17g", i ? ", " : "", m->signals[i].name, dec[i]);
            printf("}}\n");
        }
    }
    return 0;
}

static void json_v3(const char *name, const double *v, int last)
{
    printf("\"%s\": [%.17g, %.17g, %.17g]%s", name, v[0], v[1], v[2], last ? "" : ", ");
}

static int pool(void)
{
    ts_sensors_t s;
    ts_actuators_t a;
    memset(&s, 0, sizeof s);
    memset(&a, 0, sizeof a);
    const ts_time_us_t t0 = INT64_C(820497600000000);
    s.mag.valid = true;
    for (int i = 0; i < 3; i++) {
        s.mag.b_body_nT[i] = urand(-60000, 60000);
        s.sun2.s_body[i] = urand(-1, 1);
        s.ref.b_eci_nT[i] = urand(-60000, 60000);
        s.ref.r_eci_km[i] = urand(-50000, 50000);
        a.coil_dipole_Am2[i] = urand(-30, 30);
        a.coil_on[i] = i != 1;
        a.wheel_torque_Nm[i] = urand(-0.1, 0.1);
    }
    s.sun2.valid = true;
    s.sun2.t_us = t0 - 20000;
    s.sun2.alpha_rad = urand(-1, 1);
    s.sun2.beta_rad = urand(-1, 1);
    s.sun2.k1 = 1234;
    s.sun2.k2 = 4321;
    s.gyro.n = 2;
    s.gyro.valid[0] = s.gyro.valid[1] = true;
    s.gyro.t_us = t0 - 5000;
    s.gyro.rate_radps[0] = urand(-3, 3);
    s.gyro.rate_radps[1] = urand(-3, 3);
    s.ref.field_valid = s.ref.pos_valid = true;
    a.ts_pulse_armed = true;
    a.ts_pulse_t_us = t0 + 61234567;
    a.boom_deploy = true;
    ts_can_frame_t f[TS_BUS_MAX_SENSOR_FRAMES + TS_BUS_MAX_ACT_FRAMES];
    size_t n = ts_bus_encode_sensors(&s, t0, f, TS_BUS_MAX_SENSOR_FRAMES, NULL);
    n += ts_bus_encode_actuators(&a, t0, &f[n], TS_BUS_MAX_ACT_FRAMES, NULL);
    printf("{\"t0_us\": %" PRId64 ", ", t0);
    json_v3("mag", s.mag.b_body_nT, 0);
    json_v3("sun_body", s.sun2.s_body, 0);
    json_v3("ref_b", s.ref.b_eci_nT, 0);
    json_v3("ref_r", s.ref.r_eci_km, 0);
    json_v3("dipole", a.coil_dipole_Am2, 0);
    json_v3("wheel_tq", a.wheel_torque_Nm, 0);
    printf("\"alpha\": %.17g, \"beta\": %.17g, \"gyro\": [%.17g, %.17g], ", s.sun2.alpha_rad,
           s.sun2.beta_rad, s.gyro.rate_radps[0], s.gyro.rate_radps[1]);
    printf("\"pulse_dt_us\": %" PRId64 ", \"frames\": [", a.ts_pulse_t_us - t0);
    for (size_t i = 0; i < n; i++) {
        printf("%s{", i ? ", " : "");
        print_frame_json(&f[i]);
        printf("}");
    }
    printf("]}\n");
    return 0;
}

static int decode(const char *path)
{
    FILE *fp = fopen(path, "r");
    if (!fp) {
        perror(path);
        return 1;
    }
    char line[256], ifn[32];
    int bad = 0;
    while (fgets(line, sizeof line, fp)) {
        int64_t t;
        ts_can_frame_t f;
        if (ts_canlog_parse(line, &t, ifn, sizeof ifn, &f) != TS_OK) {
            bad++;
            continue;
        }
        const ts_can_msg_t *m = ts_can_msg_find(f.id);
        double v[TS_CAN_MAX_SIGNALS];
        printf("%" PRId64 ".%06" PRId64 " %s ", t / 1000000, t % 1000000, ifn);
        if (!m || ts_can_unpack(m, &f, v) != TS_OK) {
            printf("UNKNOWN %08" PRIX32 "\n", f.id);
            continue;
        }
        printf("%s", m->name);
        for (unsigned i = 0; i < m->n_signals; i++)
            printf(" %s=%.17g", m->signals[i].name, v[i]);
        printf("\n");
    }
    fclose(fp);
    if (bad)
        fprintf(stderr, "topspin-canlog: %d malformed lines skipped\n", bad);
    return bad ? 1 : 0;
}

int main(int argc, char **argv)
{
    ts_cli_prog = "topspin-canlog";
    const bool seeded =
        argc >= 2 && (strcmp(argv[1], "vectors") == 0 || strcmp(argv[1], "pool") == 0);
    g_rng = 1u;
    if (seeded && argc > 2) { /* strict: 'abc' was seed 0 through strtoull */
        long seed = 0;
        if (argc > 3 || ts_cli_int("SEED", argv[2], 0, LONG_MAX, &seed) != 0)
            return 2;
        g_rng = (uint64_t)seed;
    }
    if (argc >= 2 && strcmp(argv[1], "vectors") == 0)
        return vectors();
    if (argc >= 2 && strcmp(argv[1], "pool") == 0)
        return pool();
    if (argc == 3 && strcmp(argv[1], "decode") == 0)
        return decode(argv[2]);
    fprintf(stderr, "usage: topspin-canlog (decode FILE | vectors [SEED] | pool [SEED])\n");
    return 2;
}
