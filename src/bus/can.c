/* CAN 2.0B frame set and table-driven signal codec (little-endian bit fields, DBC @1).
 * The table mirrors tools/can/topspin.dbc; test/py/test_bus_dbc.py checks them against each other
 * with cantools as the independent decoder. */
#include <math.h>
#include <string.h>
#include "topspin/bus.h"

#define S(name, start, len, sgn, scale)                                                            \
    {                                                                                              \
        (name), (start), (len), (sgn), (scale)                                                     \
    }
#define U1(name, start) S(name, start, 1, false, 1.0)

/* clang-format off */
const ts_can_msg_t ts_can_msgs[] = {
    {.id = TS_CAN_ID_TIME, .name = "TIME", .dlc = 8, .n_signals = 1, .signals = (const ts_can_signal_t[]){S("TimeUs", 0, 64, true, 1.0)}},
    {.id = TS_CAN_ID_STEP, .name = "STEP", .dlc = 7, .n_signals = 3, .signals =
     (const ts_can_signal_t[]){S("Frame", 0, 32, false, 1.0), S("SensorFrames", 32, 16, false, 1.0), S("Fields", 48, 8, false, 1.0)}},
    {.id = TS_CAN_ID_DONE, .name = "DONE", .dlc = 8, .n_signals = 4, .signals =
     (const ts_can_signal_t[]){S("Frame", 0, 32, false, 1.0), S("Status", 32, 8, false, 1.0), S("Instr", 40, 23, false, 1.0), U1("Idle", 63)}},
    {.id = TS_CAN_ID_END, .name = "END", .dlc = 1, .n_signals = 1, .signals = (const ts_can_signal_t[]){S("Code", 0, 8, false, 1.0)}},
    {.id = TS_CAN_ID_TC, .name = "TC", .dlc = 8, .n_signals = 7, .signals =
     (const ts_can_signal_t[]){S("Opcode", 0, 16, false, 1.0), S("Len", 16, 8, false, 1.0), S("D0", 24, 8, false, 1.0),
      S("D1", 32, 8, false, 1.0), S("D2", 40, 8, false, 1.0), S("D3", 48, 8, false, 1.0),
      S("D4", 56, 8, false, 1.0)}},
    {.id = TS_CAN_ID_SUN2_RAW, .name = "SUN2_RAW", .dlc = 8, .n_signals = 4, .signals =
     (const ts_can_signal_t[]){S("K1", 0, 16, false, 1.0), S("K2", 16, 16, false, 1.0), U1("Valid", 32),
      S("DtUs", 33, 31, true, 1.0)}},
    {.id = TS_CAN_ID_SUN2_ANG, .name = "SUN2_ANG", .dlc = 8, .n_signals = 2, .signals =
     (const ts_can_signal_t[]){S("AlphaRad", 0, 32, true, 1e-9), S("BetaRad", 32, 32, true, 1e-9)}},
    {.id = TS_CAN_ID_SUN2_VEC, .name = "SUN2_VEC", .dlc = 8, .n_signals = 3, .signals =
     (const ts_can_signal_t[]){S("Sx", 0, 21, true, 1e-6), S("Sy", 21, 21, true, 1e-6), S("Sz", 42, 21, true, 1e-6)}},
    {.id = TS_CAN_ID_DSS, .name = "DSS", .dlc = 8, .n_signals = 5, .signals =
     (const ts_can_signal_t[]){U1("Crossing", 0), U1("Valid", 1), U1("Toggle", 2), S("Aspect", 8, 16, false, 1.0),
      S("DtUs", 24, 32, true, 1.0)}},
    {.id = TS_CAN_ID_MAG, .name = "MAG", .dlc = 8, .n_signals = 4, .signals =
     (const ts_can_signal_t[]){U1("Valid", 0), S("BxNT", 1, 21, true, 0.1), S("ByNT", 22, 21, true, 0.1),
      S("BzNT", 43, 21, true, 0.1)}},
#define GYRO(i, nm) {.id = TS_CAN_ID_GYRO0 + (i), .name = (nm), .dlc = 8, .n_signals = 4, .signals = \
     (const ts_can_signal_t[]){U1("Valid", 0), S("N", 1, 3, false, 1.0), S("RateRadps", 4, 40, true, 1e-10), \
      S("DtUs", 44, 20, true, 1.0)}}
    GYRO(0, "GYRO0"), GYRO(1, "GYRO1"), GYRO(2, "GYRO2"), GYRO(3, "GYRO3"),
    {.id = TS_CAN_ID_STAR, .name = "STAR", .dlc = 8, .n_signals = 4, .signals =
     (const ts_can_signal_t[]){U1("Valid", 0), S("Q1", 1, 21, true, 1e-6), S("Q2", 22, 21, true, 1e-6),
      S("Q3", 43, 21, true, 1e-6)}},
#define WHEEL(i, nm) {.id = TS_CAN_ID_WHEEL0 + (i), .name = (nm), .dlc = 8, .n_signals = 3, .signals = \
     (const ts_can_signal_t[]){U1("Valid", 0), S("N", 1, 3, false, 1.0), S("SpeedRadps", 8, 40, true, 1e-7)}}
    WHEEL(0, "WHEEL0"), WHEEL(1, "WHEEL1"), WHEEL(2, "WHEEL2"), WHEEL(3, "WHEEL3"),
    {.id = TS_CAN_ID_REF_SUN, .name = "REF_SUN", .dlc = 8, .n_signals = 4, .signals =
     (const ts_can_signal_t[]){U1("Valid", 0), S("Sx", 1, 21, true, 1e-6), S("Sy", 22, 21, true, 1e-6),
      S("Sz", 43, 21, true, 1e-6)}},
    {.id = TS_CAN_ID_REF_B, .name = "REF_B", .dlc = 8, .n_signals = 4, .signals =
     (const ts_can_signal_t[]){U1("Valid", 0), S("BxNT", 1, 21, true, 0.1), S("ByNT", 22, 21, true, 0.1),
      S("BzNT", 43, 21, true, 0.1)}},
    {.id = TS_CAN_ID_REF_R_XY, .name = "REF_R_XY", .dlc = 8, .n_signals = 2, .signals =
     (const ts_can_signal_t[]){S("RxKm", 0, 32, true, 1e-3), S("RyKm", 32, 32, true, 1e-3)}},
    {.id = TS_CAN_ID_REF_R_Z, .name = "REF_R_Z", .dlc = 5, .n_signals = 2, .signals = (const ts_can_signal_t[]){U1("Valid", 0), S("RzKm", 8, 32, true, 1e-3)}},
    {.id = TS_CAN_ID_COIL01, .name = "COIL01", .dlc = 8, .n_signals = 4, .signals =
     (const ts_can_signal_t[]){S("Dipole0Am2", 0, 31, true, 1e-6), U1("On0", 31), S("Dipole1Am2", 32, 31, true, 1e-6),
      U1("On1", 63)}},
    {.id = TS_CAN_ID_COIL23, .name = "COIL23", .dlc = 8, .n_signals = 4, .signals =
     (const ts_can_signal_t[]){S("Dipole2Am2", 0, 31, true, 1e-6), U1("On2", 31), S("Dipole3Am2", 32, 31, true, 1e-6),
      U1("On3", 63)}},
    {.id = TS_CAN_ID_WHEEL_TQ01, .name = "WHEEL_TQ01", .dlc = 8, .n_signals = 2, .signals =
     (const ts_can_signal_t[]){S("Torque0Nm", 0, 32, true, 1e-9), S("Torque1Nm", 32, 32, true, 1e-9)}},
    {.id = TS_CAN_ID_WHEEL_TQ23, .name = "WHEEL_TQ23", .dlc = 8, .n_signals = 2, .signals =
     (const ts_can_signal_t[]){S("Torque2Nm", 0, 32, true, 1e-9), S("Torque3Nm", 32, 32, true, 1e-9)}},
    {.id = TS_CAN_ID_ACT_FLAGS, .name = "ACT_FLAGS", .dlc = 8, .n_signals = 6, .signals =
     (const ts_can_signal_t[]){U1("PulseArmed", 0), U1("PulseExtrap", 1), U1("FloatCaged", 2), U1("SpringOn", 3),
      U1("BoomDeploy", 4), S("PulseDtUs", 8, 48, true, 1.0)}},
#define SEG(seg_id, nm) {.id = (seg_id), .name = (nm), .dlc = 8, .n_signals = 3, .signals = \
     (const ts_can_signal_t[]){S("Seq", 0, 8, false, 1.0), S("Index", 8, 8, false, 1.0), S("Payload", 16, 48, false, 1.0)}}
    SEG(TS_CAN_ID_SEG_TM, "SEG_TM"), SEG(TS_CAN_ID_SEG_TC, "SEG_TC"),
    SEG(TS_CAN_ID_SEG_FIELDS, "SEG_FIELDS"), SEG(TS_CAN_ID_SEG_NAMES, "SEG_NAMES"),
    SEG(TS_CAN_ID_SEG_PARAMS, "SEG_PARAMS"), SEG(TS_CAN_ID_SEG_TC_PKT, "SEG_TC_PKT"),
};
/* clang-format on */
const size_t ts_can_n_msgs = sizeof ts_can_msgs / sizeof ts_can_msgs[0];

ts_status_t ts_can_frame_check(const ts_can_frame_t *f)
{
    if (!f || f->dlc > 8u) {
        return TS_ERR_ARG;
    }
    uint32_t mask = (f->flags & TS_CAN_FLAG_EFF) ? TS_CAN_EFF_MASK : TS_CAN_SFF_MASK;
    return (f->id & ~mask) ? TS_ERR_RANGE : TS_OK;
}

const ts_can_msg_t *ts_can_msg_find(uint32_t id)
{
    for (size_t i = 0; i < ts_can_n_msgs; i++) {
        if (ts_can_msgs[i].id == id) {
            return &ts_can_msgs[i];
        }
    }
    return NULL;
}

static uint64_t load_le64(const uint8_t d[8])
{
    uint64_t v = 0;
    for (unsigned k = 0; k < 8u; k++) {
        const unsigned i = 7u - k;
        v = (v << 8) | d[i];
    }
    return v;
}

static void store_le64(uint8_t d[8], uint64_t v)
{
    for (unsigned i = 0; i < 8u; i++, v >>= 8) {
        d[i] = (uint8_t)(v & 0xFFu);
    }
}

static uint64_t field_mask(unsigned len)
{
    return len >= 64u ? UINT64_MAX : ((UINT64_C(1) << len) - 1u);
}

void ts_can_put_bits(uint8_t data[8], unsigned start, unsigned len, uint64_t raw)
{
    if (len == 0u || len > 64u || start + len > 64u) {
        return;
    }
    uint64_t m = field_mask(len) << start;
    store_le64(data, (load_le64(data) & ~m) | ((raw << start) & m));
}

uint64_t ts_can_get_bits(const uint8_t data[8], unsigned start, unsigned len)
{
    if (len == 0u || len > 64u || start + len > 64u) {
        return 0;
    }
    return (load_le64(data) >> start) & field_mask(len);
}

static void signal_range(const ts_can_signal_t *sig, int64_t *lo, int64_t *hi)
{
    if (sig->len >= 64u) {
        *lo = sig->is_signed ? INT64_MIN : 0u;
        *hi = INT64_MAX;
    } else if (sig->is_signed) {
        *hi = (int64_t)((UINT64_C(1) << (sig->len - 1u)) - 1u);
        *lo = -*hi - 1;
    } else {
        *lo = 0;
        *hi = (int64_t)field_mask(sig->len);
    }
}

ts_status_t ts_can_phys_to_raw(const ts_can_signal_t *sig, double v, int64_t *raw)
{
    if (!sig || !raw) {
        return TS_ERR_ARG;
    }
    if (!isfinite(v)) {
        return TS_ERR_INVALID_INPUT;
    }
    double r = v / sig->scale;
    r = r < 0.0 ? -floor(-r + 0.5) : floor(r + 0.5); /* nearest, halves away from zero */
    int64_t lo, hi;
    signal_range(sig, &lo, &hi);
    /* 2^63 bounds are exact doubles; anything at or beyond them is out of range */
    if (r < (double)lo || r >= 9.2233720368547758e18 || r > (double)hi) {
        return TS_ERR_RANGE;
    }
    *raw = (int64_t)r;
    return TS_OK;
}

ts_status_t ts_can_pack_raw(const ts_can_msg_t *m, const int64_t *raw, ts_can_frame_t *f)
{
    if (!m || !raw || !f) {
        return TS_ERR_ARG;
    }
    (void)memset(f, 0, sizeof *f);
    f->id = m->id;
    f->dlc = m->dlc;
    f->flags = TS_CAN_FLAG_EFF;
    for (unsigned i = 0; i < m->n_signals; i++) {
        const ts_can_signal_t *sig = &m->signals[i];
        ts_can_put_bits(f->data, sig->start, sig->len, (uint64_t)raw[i]);
    }
    return TS_OK;
}

ts_status_t ts_can_pack(const ts_can_msg_t *m, const double *phys, ts_can_frame_t *f)
{
    if (!m || !phys || !f) {
        return TS_ERR_ARG;
    }
    int64_t raw[TS_CAN_MAX_SIGNALS];
    for (unsigned i = 0; i < m->n_signals; i++) {
        ts_status_t st = ts_can_phys_to_raw(&m->signals[i], phys[i], &raw[i]);
        if (st != TS_OK) {
            return st;
        }
    }
    return ts_can_pack_raw(m, raw, f);
}

ts_status_t ts_can_unpack_raw(const ts_can_msg_t *m, const ts_can_frame_t *f, int64_t *raw)
{
    if (!m || !f || !raw || f->id != m->id || f->dlc != m->dlc) {
        return TS_ERR_ARG;
    }
    for (unsigned i = 0; i < m->n_signals; i++) {
        const ts_can_signal_t *sig = &m->signals[i];
        uint64_t u = ts_can_get_bits(f->data, sig->start, sig->len);
        if (sig->is_signed && sig->len >= 1u && sig->len < 64u && (u >> (sig->len - 1u)) & 1u) {
            u |= ~field_mask(sig->len); /* sign extension */
        }
        raw[i] = (int64_t)u;
    }
    return TS_OK;
}

ts_status_t ts_can_unpack(const ts_can_msg_t *m, const ts_can_frame_t *f, double *phys)
{
    int64_t raw[TS_CAN_MAX_SIGNALS];
    ts_status_t st = ts_can_unpack_raw(m, f, raw);
    if (st != TS_OK || !phys) {
        return st == TS_OK ? TS_ERR_ARG : st;
    }
    for (unsigned i = 0; i < m->n_signals; i++) {
        phys[i] = (double)raw[i] * m->signals[i].scale;
    }
    return TS_OK;
}
