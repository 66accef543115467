/* The flight applications built into every image (one line per application). */
#include <string.h>
#include "topspin/app.h"
#include "topspin/math.h"

extern const ts_app_ops_t ts_app_demo_ops;
extern const ts_app_ops_t ts_app_busloop_ops;
extern const ts_app_ops_t ts_app_rosat_ops;
extern const ts_app_ops_t ts_app_scd_ops;
extern const ts_app_ops_t ts_app_interball_ops;
extern const ts_app_ops_t ts_app_ussp_ops;

/* One line per application, so that parallel additions merge cleanly. */
/* clang-format off */
const ts_app_ops_t *const ts_app_registry[] = {
    &ts_app_demo_ops,
    &ts_app_busloop_ops,
    &ts_app_rosat_ops,
    &ts_app_scd_ops,
    &ts_app_interball_ops,
    &ts_app_ussp_ops,
    NULL,
};
/* clang-format on */

const ts_app_ops_t *ts_app_find(const char *name)
{
    if (!name) {
        return NULL;
    }
    for (size_t i = 0; ts_app_registry[i]; i++) {
        if (strcmp(ts_app_registry[i]->name, name) == 0) {
            return ts_app_registry[i];
        }
    }
    return NULL;
}

void ts_app_refs_input(const ts_sensors_t *s, ts_refs_input_t *in)
{
    (void)memset(in, 0, sizeof *in);
    in->block_pos_valid = s->ref.pos_valid;
    in->block_sun_valid = s->ref.sun_valid;
    in->block_field_valid = s->ref.field_valid;
    ts_v3_copy(in->block_r_eci_km, s->ref.r_eci_km);
    ts_v3_copy(in->block_sun_eci, s->ref.sun_eci);
    ts_v3_copy(in->block_b_eci_nT, s->ref.b_eci_nT);
}

size_t ts_tm_fields_copy(ts_tm_field_t *dst, size_t max, const ts_tm_field_t *src, size_t n)
{
    size_t k = n < max ? n : max;
    for (size_t i = 0; i < k; i++) {
        dst[i] = src[i];
    }
    return k;
}

void ts_app_clear_except(void *mem, size_t size, const ts_app_keep_t *keep, size_t n)
{
    unsigned char *b = (unsigned char *)mem;
    size_t at = 0;
    for (size_t i = 0; i <= n; i++) {
        const size_t end = i < n ? keep[i].from : size;
        if (end > at && end <= size) {
            (void)memset(&b[at], 0, end - at);
        }
        if (i < n && keep[i].to > at) {
            at = keep[i].to;
        }
    }
}

ts_status_t ts_app_tc_dispatch(const ts_app_tc_entry_t *table, size_t n, void *app, ts_exec_t *ex,
                               ts_time_us_t t_us, uint16_t opcode, const uint8_t *d, size_t len)
{
    for (size_t i = 0; i < n; i++) {
        const ts_app_tc_entry_t *e = &table[i];
        if (e->opcode != opcode) {
            continue;
        }
        if (len < e->len_min || len > e->len_max || (len > 0u && d == NULL)) {
            return TS_ERR_ARG;
        }
        if (e->range != NULL) {
            const ts_status_t st = e->range(app, opcode, d, len);
            if (st != TS_OK) {
                return st;
            }
        }
        return e->handler(app, ex, t_us, opcode, d, len);
    }
    return TS_ERR_UNKNOWN_OPCODE;
}
