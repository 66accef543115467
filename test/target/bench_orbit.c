/* Orbit benchmark image (QEMU -icount): instructions per integration step with J2 + Sun + Moon
 * (third-body table filled once, as between refreshes onboard), per DP5(4) and regularised step,
 * per Hermite output and per third-body refresh; then a 1-hour ts_orbit_propagate run whose final
 * state (IEEE-754 bits) tools/bench_orbit.py compares with the host CLI. */
#include <stdint.h>
#include <string.h>
#include "topspin/orbit.h"
#include "topspin/port.h"

#define N_STEPS 64u
static ts_orbit_state_t g_s;
static ts_orbit_work_t g_w;

/* SCD-like 750 km, 25 deg orbit at 2026-01-01T12:00:00 TT (9497 days after J2000.0) */
static const ts_time_us_t EPOCH_US = INT64_C(820540800000000);
static const ts_orbit_uplink_t U0 = {
    INT64_C(820540800000000), {7128.137, 0.0, 0.0}, {0.0, 6.777297971613233, 3.160305945761589}};

static void put_double(const char *key_hi, const char *key_lo, double x)
{
    uint64_t b;
    memcpy(&b, &x, sizeof b);
    tsp_put_kv_hex(key_hi, (uint32_t)(b >> 32));
    tsp_put_kv_hex(key_lo, (uint32_t)b);
}

typedef enum { B_RK4, B_DP54, B_RK4_REG } bench_kind_t;

static uint32_t time_steps(const ts_orbit_rhs_t *rhs, bench_kind_t kind, double h)
{
    double y[TS_ORBIT_NY] = {U0.r_eci_km[0],
                             U0.r_eci_km[1],
                             U0.r_eci_km[2],
                             U0.v_eci_kmps[0],
                             U0.v_eci_kmps[1],
                             U0.v_eci_kmps[2],
                             0.0};
    g_w.f0_valid = false;
    ts_orbit_rk4_step(rhs, y, h, &g_w); /* warm the derivative cache */
    const uint32_t i0 = tsp_icount_read();
    for (uint32_t k = 0; k < N_STEPS; k++) {
        if (kind == B_DP54)
            (void)ts_orbit_dp54_step(rhs, y, h, &g_w);
        else
            ts_orbit_rk4_step(rhs, y, h, &g_w);
    }
    return (tsp_icount_read() - i0) / N_STEPS;
}

int main(void)
{
    ts_orbit_config_t c;
    ts_orbit_config_default(&c); /* RK4 10 s, J2 + Sun + Moon, mean provider */
    tsp_icount_start();
    uint32_t i0 = tsp_icount_read();
    ts_orbit_bodies_t b;
    if (ts_orbit_bodies_fill(&b, c.ephem, NULL, EPOCH_US, 0.0, 1200.0) != TS_OK)
        return 2;
    tsp_put_kv_u32("bodies_refresh_instr", tsp_icount_read() - i0);

    ts_orbit_rhs_t rhs = {&c.forces, &b, false, 7128.137, c.sundman};
    tsp_put_kv_u32("rk4_step_instr", time_steps(&rhs, B_RK4, 10.0));
    tsp_put_kv_u32("dp54_step_instr", time_steps(&rhs, B_DP54, 10.0));
    rhs.regularized = true;
    tsp_put_kv_u32("rk4_reg_step_instr", time_steps(&rhs, B_RK4_REG, 10.0));
    ts_orbit_forces_t fj2 = c.forces;
    fj2.flags = TS_ORBIT_F_J2;
    const ts_orbit_rhs_t rhs_j2 = {&fj2, NULL, false, 7128.137, c.sundman};
    tsp_put_kv_u32("rk4_j2_step_instr", time_steps(&rhs_j2, B_RK4, 10.0));

    /* Hermite output between two nodes */
    ts_orbit_node_t n0 = {0.0, {7000, 0, 0}, {0, 7.5, 0}, {-8e-3, 0, 0}};
    ts_orbit_node_t n1 = {10.0, {6999.6, 75, 0}, {-0.08, 7.5, 0}, {-8e-3, -8e-5, 0}};
    double r[3], v[3];
    i0 = tsp_icount_read();
    for (uint32_t k = 0; k < N_STEPS; k++)
        (void)ts_orbit_hermite(&n0, &n1, 0.1 * (double)(k % 100u), r, v);
    tsp_put_kv_u32("hermite_instr", (tsp_icount_read() - i0) / N_STEPS);

    /* onboard use: ts_orbit_step at 1 Hz with a 10 s step over 20 minutes (refreshes included) */
    if (ts_orbit_init(&g_s, &c) != TS_OK)
        return 3;
    ts_orbit_input_t in = {true, U0};
    ts_orbit_output_t out;
    uint32_t worst = 0, sum = 0;
    for (uint32_t k = 0; k <= 1200u; k++) {
        i0 = tsp_icount_read();
        (void)ts_orbit_step(&g_s, &c, EPOCH_US + (ts_time_us_t)k * TS_US_PER_S, &in, &out);
        const uint32_t di = tsp_icount_read() - i0;
        in.uplink_valid = false;
        sum += di;
        worst = di > worst ? di : worst;
        if (!out.valid)
            return 4;
    }
    tsp_put_kv_u32("step_1hz_mean_instr", sum / 1201u);
    tsp_put_kv_u32("step_1hz_max_instr", worst);

    /* cross-check run: 1 h, 360 RK4 steps */
    uint32_t steps = 0;
    if (ts_orbit_propagate(&g_s, &c, &U0, 3600.0, 360u, r, v, &steps, NULL) != TS_OK)
        return 5;
    put_double("x_hi", "x_lo", r[0]);
    put_double("y_hi", "y_lo", r[1]);
    put_double("z_hi", "z_lo", r[2]);
    tsp_put_kv_u32("xcheck_steps", steps);
    tsp_put_kv_u32("state_bytes", (uint32_t)sizeof(ts_orbit_state_t));
    tsp_put_kv_u32("config_bytes", (uint32_t)sizeof(ts_orbit_config_t));
    tsp_put_kv_u32("stack_bytes", tsp_stack_used_bytes());
    return 0;
}
