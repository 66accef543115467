/* IGRF table upload by telecommand: accepted when complete, CRC-correct and in range; refused
 * otherwise with the old table kept. */
#include <string.h>
#include "topspin/codec.h"
#include "topspin/exec.h"
#include "topspin/igrf.h"
#include "ts_test.h"

static uint8_t g_image[4 * TS_IGRF_TC_WORDS];

/* A distinct valid model: the 2020 epoch of the table. */
static ts_igrf_model_t model_2020(void)
{
    ts_igrf_model_t m;
    CU_ASSERT_EQUAL_FATAL(ts_igrf_model_from_table(&ts_igrf14_table, 2020.0, &m), TS_OK);
    return m;
}

static ts_status_t send_begin(ts_igrf_store_t *s, const ts_igrf_model_t *m, uint32_t crc)
{
    uint8_t d[29];
    size_t o = ts_put_f64(d, m->epoch_yr);
    o += ts_put_f64(d + o, m->valid_from_yr);
    o += ts_put_f64(d + o, m->valid_to_yr);
    d[o++] = m->nmax;
    o += ts_put_u32(d + o, crc);
    return ts_igrf_store_tc(s, TS_TC_ENV_IGRF_BEGIN, d, o);
}

/* Send the whole image in segments of 15 words; returns the first failing status. */
static ts_status_t send_all(ts_igrf_store_t *s, const uint8_t *img)
{
    for (unsigned w = 0; w < TS_IGRF_TC_WORDS; w += TS_IGRF_TC_SEG_MAX_WORDS) {
        unsigned n = TS_IGRF_TC_WORDS - w;
        n = n > TS_IGRF_TC_SEG_MAX_WORDS ? TS_IGRF_TC_SEG_MAX_WORDS : n;
        uint8_t d[2 + 4 * TS_IGRF_TC_SEG_MAX_WORDS];
        ts_put_u16(d, (uint16_t)w);
        memcpy(d + 2, img + 4 * w, 4 * n);
        ts_status_t st = ts_igrf_store_tc(s, TS_TC_ENV_IGRF_SEGMENT, d, 2 + 4 * n);
        if (st != TS_OK)
            return st;
    }
    return TS_OK;
}

static void test_upload_ok(void)
{
    static ts_igrf_store_t s;
    CU_ASSERT_EQUAL_FATAL(ts_igrf_store_init(&s, &ts_igrf14_model), TS_OK);
    ts_igrf_model_t m = model_2020();
    CU_ASSERT_EQUAL_FATAL(ts_igrf_tc_encode(&m, g_image), TS_OK);
    CU_ASSERT_EQUAL(send_begin(&s, &m, ts_crc32(0, g_image, sizeof g_image)), TS_OK);
    CU_ASSERT_EQUAL(send_all(&s, g_image), TS_OK);
    CU_ASSERT_EQUAL(ts_igrf_store_tc(&s, TS_TC_ENV_IGRF_COMMIT, NULL, 0), TS_OK);
    CU_ASSERT_EQUAL(s.loads_ok, 1);
    TS_ASSERT_NEAR(s.active.epoch_yr, 2020.0, 0.0);
    for (int k = 1; k < TS_IGRF_NCOEF; k++) {
        TS_ASSERT_NEAR(s.active.g_nT[k], m.g_nT[k], 1e-9);
        TS_ASSERT_NEAR(s.active.h_nT[k], m.h_nT[k], 1e-9);
        TS_ASSERT_NEAR(s.active.gdot_nTpyr[k], m.gdot_nTpyr[k], 0.005);
    }
    /* through the executive's handler signature too */
    ts_igrf_model_t back = ts_igrf14_model;
    CU_ASSERT_EQUAL(ts_igrf_tc_encode(&back, g_image), TS_OK);
    CU_ASSERT_EQUAL(send_begin(&s, &back, ts_crc32(0, g_image, sizeof g_image)), TS_OK);
    CU_ASSERT_EQUAL(send_all(&s, g_image), TS_OK);
    CU_ASSERT_EQUAL(ts_igrf_tc_handler(&s, NULL, 0, TS_TC_ENV_IGRF_COMMIT, NULL, 0), TS_OK);
    TS_ASSERT_NEAR(s.active.epoch_yr, 2025.0, 0.0);
}

static void test_upload_refused(void)
{
    static ts_igrf_store_t s;
    CU_ASSERT_EQUAL_FATAL(ts_igrf_store_init(&s, &ts_igrf14_model), TS_OK);
    ts_igrf_model_t m = model_2020();
    CU_ASSERT_EQUAL_FATAL(ts_igrf_tc_encode(&m, g_image), TS_OK);
    const uint32_t crc = ts_crc32(0, g_image, sizeof g_image);
    /* 1. corrupted word in transit: CRC mismatch */
    CU_ASSERT_EQUAL(send_begin(&s, &m, crc), TS_OK);
    g_image[100] ^= 0x01;
    CU_ASSERT_EQUAL(send_all(&s, g_image), TS_OK);
    g_image[100] ^= 0x01;
    CU_ASSERT_EQUAL(ts_igrf_store_tc(&s, TS_TC_ENV_IGRF_COMMIT, NULL, 0), TS_ERR_CRC);
    /* 2. CRC right but a coefficient out of range (g10 = 0) */
    ts_igrf_model_t bad = m;
    bad.g_nT[1] = 0.0;
    uint8_t img2[sizeof g_image];
    CU_ASSERT_EQUAL(ts_igrf_tc_encode(&bad, img2), TS_OK);
    CU_ASSERT_EQUAL(send_begin(&s, &bad, ts_crc32(0, img2, sizeof img2)), TS_OK);
    CU_ASSERT_EQUAL(send_all(&s, img2), TS_OK);
    CU_ASSERT_EQUAL(ts_igrf_store_tc(&s, TS_TC_ENV_IGRF_COMMIT, NULL, 0), TS_ERR_RANGE);
    /* 3. bad header (nmax 14) */
    bad = m;
    bad.nmax = 14;
    CU_ASSERT_EQUAL(send_begin(&s, &bad, crc), TS_OK);
    CU_ASSERT_EQUAL(send_all(&s, g_image), TS_OK);
    CU_ASSERT_EQUAL(ts_igrf_store_tc(&s, TS_TC_ENV_IGRF_COMMIT, NULL, 0), TS_ERR_RANGE);
    /* 4. incomplete image, out-of-order segment, segment without BEGIN */
    CU_ASSERT_EQUAL(send_begin(&s, &m, crc), TS_OK);
    uint8_t d[6] = {0, 5, 0, 0, 0, 0};
    CU_ASSERT_EQUAL(ts_igrf_store_tc(&s, TS_TC_ENV_IGRF_SEGMENT, d, 6), TS_ERR_STATE);
    CU_ASSERT_EQUAL(ts_igrf_store_tc(&s, TS_TC_ENV_IGRF_COMMIT, NULL, 0), TS_ERR_STATE);
    CU_ASSERT_EQUAL(ts_igrf_store_tc(&s, TS_TC_ENV_IGRF_SEGMENT, d, 6), TS_ERR_STATE);
    CU_ASSERT_EQUAL(ts_igrf_store_tc(&s, TS_TC_ENV_IGRF_SEGMENT, d, 5), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_igrf_store_tc(&s, TS_TC_ENV_IGRF_BEGIN, d, 5), TS_ERR_ARG);
    CU_ASSERT_EQUAL(ts_igrf_store_tc(&s, 0x01ff, NULL, 0), TS_ERR_UNKNOWN_OPCODE);
    /* the original table is still the one in use, bit for bit */
    CU_ASSERT(memcmp(&s.active, &ts_igrf14_model, sizeof s.active) == 0);
    CU_ASSERT_EQUAL(s.loads_ok, 0);
    CU_ASSERT_EQUAL(s.loads_refused, 4);
    CU_ASSERT_EQUAL(s.last_refusal, TS_ERR_STATE);
    /* an invalid initial model is refused */
    bad = m;
    bad.gdot_nTpyr[3] = 1e6;
    CU_ASSERT_EQUAL(ts_igrf_store_init(&s, &bad), TS_ERR_RANGE);
}

int main(void)
{
    static const ts_test_case_t cases[] = {
        {"upload accepted and applied", test_upload_ok},
        {"CRC, range, sequence failures keep the old table", test_upload_refused},
    };
    return TS_RUN_SUITE("igrf_store", cases);
}
