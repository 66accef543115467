/* IGRF table upload by telecommand with CRC and range checks (include/topspin/igrf.h). */
#include <math.h>
#include <string.h>
#include "topspin/codec.h"
#include "topspin/codec.h"
#include "topspin/igrf.h"

#define BEGIN_LEN 29 /* 3 f64 + u8 + u32 */
#define SCALE 100.0  /* words are 0.01 nT (or nT/yr) */

ts_status_t ts_igrf_store_init(ts_igrf_store_t *s, const ts_igrf_model_t *initial)
{
    if (!s || !initial) {
        return TS_ERR_ARG;
    }
    if (ts_igrf_model_check(initial) != TS_OK) {
        return TS_ERR_RANGE;
    }
    (void)memset(s, 0, sizeof *s);
    s->active = *initial;
    s->last_refusal = TS_OK;
    return TS_OK;
}

/* Coefficient array and index of word w of the image (block order g, h, gdot, hdot). */
static double *word_slot(ts_igrf_model_t *m, unsigned w)
{
    double *blocks[4] = {m->g_nT, m->h_nT, m->gdot_nTpyr, m->hdot_nTpyr};
    const unsigned i = w % TS_IGRF_TC_BLOCK;
    return &blocks[w / TS_IGRF_TC_BLOCK][i + 1U]; /* image entry i is coefficient index i+1 */
}

static ts_status_t refuse(ts_igrf_store_t *s, ts_status_t st)
{
    s->staging = 0;
    s->loads_refused++;
    s->last_refusal = st;
    return st;
}

static ts_status_t on_begin(ts_igrf_store_t *s, const uint8_t *d, size_t len)
{
    if (len != BEGIN_LEN) {
        return TS_ERR_ARG;
    }
    (void)memset(&s->staged, 0, sizeof s->staged);
    s->staged.epoch_yr = ts_get_f64(d);
    s->staged.valid_from_yr = ts_get_f64(d + 8);
    s->staged.valid_to_yr = ts_get_f64(d + 16);
    s->staged.nmax = d[24];
    s->crc_expected = ts_get_u32(d + 25);
    s->crc_running = 0;
    s->words_received = 0;
    s->staging = 1;
    return TS_OK;
}

static ts_status_t on_segment(ts_igrf_store_t *s, const uint8_t *d, size_t len)
{
    if (len < 6u || (len - 2U) % 4U != 0u || (len - 2U) / 4U > TS_IGRF_TC_SEG_MAX_WORDS) {
        return TS_ERR_ARG;
    }
    if (!s->staging) {
        return TS_ERR_STATE;
    }
    const unsigned first = ts_get_u16(d), n = (unsigned)((len - 2U) / 4U);
    if (first != s->words_received || first + n > TS_IGRF_TC_WORDS) {
        return TS_ERR_STATE;
    }
    for (unsigned k = 0; k < n; k++) {
        const int32_t v = (int32_t)ts_get_u32(&d[2u + (4u * (size_t)k)]);
        *word_slot(&s->staged, first + k) = (double)v / SCALE;
    }
    s->crc_running = ts_crc32(s->crc_running, d + 2, len - 2U);
    s->words_received = (uint16_t)(first + n);
    return TS_OK;
}

static ts_status_t on_commit(ts_igrf_store_t *s, size_t len)
{
    if (len != 0u) {
        return TS_ERR_ARG;
    }
    if (!s->staging || s->words_received != TS_IGRF_TC_WORDS) {
        return refuse(s, TS_ERR_STATE);
    }
    if (s->crc_running != s->crc_expected) {
        return refuse(s, TS_ERR_CRC);
    }
    if (ts_igrf_model_check(&s->staged) != TS_OK) {
        return refuse(s, TS_ERR_RANGE);
    }
    s->active = s->staged;
    s->staging = 0;
    s->loads_ok++;
    return TS_OK;
}

ts_status_t ts_igrf_store_tc(ts_igrf_store_t *s, uint16_t opcode, const uint8_t *data, size_t len)
{
    if (!s || (len > 0u && !data)) {
        return TS_ERR_ARG;
    }
    switch (opcode) {
    case TS_TC_ENV_IGRF_BEGIN:
        return on_begin(s, data, len);
    case TS_TC_ENV_IGRF_SEGMENT:
        return on_segment(s, data, len);
    case TS_TC_ENV_IGRF_COMMIT:
        return on_commit(s, len);
    default:
        return TS_ERR_UNKNOWN_OPCODE;
    }
}

ts_status_t ts_igrf_tc_handler(void *ctx, struct ts_exec *ex, ts_time_us_t t_us, uint16_t opcode,
                               const uint8_t *data, size_t len)
{
    (void)ex;
    (void)t_us;
    return ts_igrf_store_tc((ts_igrf_store_t *)ctx, opcode, data, len);
}

ts_status_t ts_igrf_tc_encode(const ts_igrf_model_t *m, uint8_t image[4 * TS_IGRF_TC_WORDS])
{
    if (!m || !image) {
        return TS_ERR_ARG;
    }
    ts_igrf_model_t tmp = *m; /* word_slot wants a mutable model */
    for (unsigned w = 0; w < TS_IGRF_TC_WORDS; w++) {
        const double v = *word_slot(&tmp, w) * SCALE;
        if (!(fabs(v) < 2.0e9)) {
            return TS_ERR_RANGE;
        }
        (void)ts_put_u32(image + (size_t)4 * w, (uint32_t)(int32_t)lround(v));
    }
    return TS_OK;
}
