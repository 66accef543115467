// USSP simulator tests inside the one simulator test runner (test/sim/test_main.cpp): the
// four-argument CHECK_NEAR names what is checked; a failure is a failure of the TEST case.
#ifndef TOPSPIN_TEST_USSP_CHECK_HPP
#define TOPSPIN_TEST_USSP_CHECK_HPP

#include <cmath>
#include <cstdio>
#include <string>

#include "../check.hpp"

namespace ussp_check
{
inline void near(const char *what, double got, double want, double tol, const char *file, int line)
{
    if (std::fabs(got - want) <= tol)
        return;
    char m[512];
    std::snprintf(m, sizeof m, "%s: %.10g (want %.10g +/- %.3g)", what, got, want, tol);
    tcheck::fail(file, line, m);
}
} // namespace ussp_check

#undef CHECK_NEAR
#define CHECK_NEAR(what, got, want, tol)                                                           \
    ussp_check::near((what), (got), (want), (tol), __FILE__, __LINE__)
#define CHECK_TRUE(what, cond) CHECK_NEAR((what), (cond) ? 1.0 : 0.0, 1.0, 0.0)

#endif
