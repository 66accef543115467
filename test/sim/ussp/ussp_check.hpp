// Minimal checker for the USSP simulator tests: each CHECK counts; the binary ends with
// "NAME: N passed, N failed" (counted by tools/run_tests.py) and exits 1 on any failure.
#ifndef TOPSPIN_TEST_USSP_CHECK_HPP
#define TOPSPIN_TEST_USSP_CHECK_HPP

#include <cmath>
#include <cstdio>

namespace ussp_check
{
inline int &passed()
{
    static int n = 0;
    return n;
}
inline int &failed()
{
    static int n = 0;
    return n;
}
inline void near(const char *what, double got, double want, double tol, const char *file, int line)
{
    bool ok = std::fabs(got - want) <= tol;
    (ok ? passed() : failed())++;
    std::printf("  %s %s: %.10g (want %.10g +/- %.3g)%s\n", ok ? "ok  " : "FAIL", what, got, want,
                tol, ok ? "" : "");
    if (!ok)
        std::printf("       at %s:%d\n", file, line);
}
inline int report(const char *name)
{
    std::printf("%s: %d passed, %d failed\n", name, passed(), failed());
    return failed() ? 1 : 0;
}
} // namespace ussp_check

#define CHECK_NEAR(what, got, want, tol)                                                           \
    ussp_check::near((what), (got), (want), (tol), __FILE__, __LINE__)
#define CHECK_TRUE(what, cond) CHECK_NEAR((what), (cond) ? 1.0 : 0.0, 1.0, 0.0)

#endif
