/* Status codes (include/topspin/status.h): every code has its own printable name, the names are
 * those the telemetry decoders and the simulator's messages print, and an unknown code is named
 * as such (never an out-of-bounds read). */
#include <string.h>
#include "topspin/status.h"
#include "ts_test.h"

static void test_names(void)
{
    CU_ASSERT_STRING_EQUAL(ts_status_name(TS_OK), "OK");
    CU_ASSERT_STRING_EQUAL(ts_status_name(TS_ERR_ARG), "ERR_ARG");
    CU_ASSERT_STRING_EQUAL(ts_status_name(TS_ERR_LIMIT), "ERR_LIMIT");
    for (int i = 0; i < (int)TS_STATUS_COUNT; i++) {
        const char *a = ts_status_name((ts_status_t)i);
        CU_ASSERT(a != NULL && strcmp(a, "UNKNOWN") != 0);
        for (int j = 0; j < i; j++)
            CU_ASSERT(strcmp(a, ts_status_name((ts_status_t)j)) != 0);
    }
    CU_ASSERT_STRING_EQUAL(ts_status_name(TS_STATUS_COUNT), "UNKNOWN");
    CU_ASSERT_STRING_EQUAL(ts_status_name((ts_status_t)-1), "UNKNOWN");
}

int main(void)
{
    const ts_test_case_t cases[] = {{"one name per status code", test_names}};
    return TS_RUN_SUITE("status", cases);
}
