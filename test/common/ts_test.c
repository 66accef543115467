/* CUnit suite runner shared by all unit test programs. */
#include <stdio.h>
#include "ts_test.h"

int ts_test_run_suite(const char *suite, const ts_test_case_t *cases, unsigned n)
{
    if (CU_initialize_registry() != CUE_SUCCESS)
        return 1;
    CU_pSuite s = CU_add_suite(suite, NULL, NULL);
    if (!s) {
        CU_cleanup_registry();
        return 1;
    }
    for (unsigned i = 0; i < n; i++)
        if (!CU_add_test(s, cases[i].name, cases[i].fn)) {
            CU_cleanup_registry();
            return 1;
        }
    CU_basic_set_mode(CU_BRM_VERBOSE);
    CU_basic_run_tests();
    unsigned failures = CU_get_number_of_failures();
    CU_cleanup_registry();
    return failures > 255 ? 255 : (int)failures;
}
