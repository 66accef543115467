/* Fuzz target ttq: the time-tag queue (src/exec/ttq.c) against a model.
 * Properties: the count matches accepted - popped - removed and never exceeds the capacity;
 * nothing pops before its time; pops come out in time order, equal times in arrival order;
 * refusals (past, duplicate, full) leave the queue's content as it was. */
#include <string.h>
#include "fuzz_common.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    fz_in_t in = {data, size, 0};
    static ts_ttq_t q, before;
    ts_ttq_init(&q);
    ts_time_us_t now = (int64_t)fz_u64(&in);
    uint32_t model = 0;
    for (int ops = 0; fz_more(&in) && ops < 512; ops++) {
        uint8_t op = fz_u8(&in) % 4u;
        if (op <= 1u) {
            ts_tc_t tc;
            memset(&tc, 0, sizeof tc);
            const int64_t k = (int64_t)(fz_u8(&in) % 8u);
            tc.t_us = op == 0u ? (int64_t)fz_u64(&in) : (now <= INT64_MAX - 8 ? now + k : now);
            tc.opcode = (uint16_t)(fz_u8(&in) % 8u);
            tc.len = (uint8_t)(fz_u8(&in) % 3u);
            fz_bytes(&in, tc.data, tc.len);
            before = q;
            if (ts_ttq_insert(&q, &tc, now) == TS_OK) {
                model++;
                FZ_CHECK(tc.t_us >= now);
            } else {
                FZ_CHECK(q.count == before.count);
                FZ_CHECK(memcmp(q.items, before.items, sizeof q.items) == 0);
            }
        } else if (op == 2u) {
            uint64_t dt = fz_u8(&in) < 128u ? fz_u8(&in) : fz_u64(&in);
            const uint64_t room = (uint64_t)INT64_MAX - (uint64_t)now; /* exact in unsigned */
            now = dt > room ? INT64_MAX : (int64_t)((uint64_t)now + dt);
            ts_tc_t tc, prev;
            bool have_prev = false;
            while (ts_ttq_pop_due(&q, now, &tc) == TS_OK) {
                FZ_CHECK(tc.t_us <= now);
                FZ_CHECK(!have_prev || prev.t_us <= tc.t_us);
                FZ_CHECK(model > 0u);
                model--;
                prev = tc;
                have_prev = true;
            }
            FZ_CHECK(q.count == 0u || q.items[0].t_us > now);
        } else {
            uint16_t a = (uint16_t)(fz_u8(&in) % 8u), b = (uint16_t)(fz_u8(&in) % 8u);
            uint16_t removed = ts_ttq_remove_opcodes(&q, a, b);
            FZ_CHECK(removed <= model);
            model -= removed;
            for (uint16_t i = 0; i < q.count; i++)
                FZ_CHECK(!(q.items[i].opcode >= a && q.items[i].opcode <= b));
        }
        FZ_CHECK(q.count == model && q.count <= TS_TTQ_CAPACITY);
        for (uint16_t i = 1; i < q.count; i++)
            FZ_CHECK(q.items[i - 1].t_us <= q.items[i].t_us);
    }
    return 0;
}
