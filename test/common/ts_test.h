/* Shared helpers for the CUnit suites. */
#ifndef TS_TEST_H
#define TS_TEST_H

#include <CUnit/Basic.h>
#include <math.h>

typedef struct {
    const char *name;
    void (*fn)(void);
} ts_test_case_t;

/* Register one suite with the given cases, run it verbosely, return the number of failures
 * (the process exit status of every suite runner). */
int ts_test_run_suite(const char *suite, const ts_test_case_t *cases, unsigned n);

#define TS_RUN_SUITE(name, cases)                                                                  \
    ts_test_run_suite((name), (cases), sizeof(cases) / sizeof((cases)[0]))

/* Assert |a - b| <= tol, printing the values on failure. */
#define TS_ASSERT_NEAR(a, b, tol)                                                                  \
    do {                                                                                           \
        double ts_a_ = (a), ts_b_ = (b), ts_t_ = (tol);                                            \
        if (!(fabs(ts_a_ - ts_b_) <= ts_t_))                                                       \
            fprintf(stderr, "  %s:%d: %s = %.17g, expected %.17g +/- %.3g\n", __FILE__, __LINE__,  \
                    #a, ts_a_, ts_b_, ts_t_);                                                      \
        CU_ASSERT(fabs(ts_a_ - ts_b_) <= ts_t_);                                                   \
    } while (0)

#endif
