// Minimal test runner for the simulator tests: prints "sim: N passed, N failed".
#ifndef TSIM_TEST_CHECK_HPP
#define TSIM_TEST_CHECK_HPP

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <vector>

namespace tcheck
{
struct Case {
    const char *name;
    std::function<void()> fn;
};
std::vector<Case> &cases();
struct Reg {
    Reg(const char *n, std::function<void()> f)
    {
        cases().push_back({n, std::move(f)});
    }
};
extern int failures_in_case;
void fail(const char *file, int line, const std::string &msg);
} // namespace tcheck

#define TEST(name)                                                                                 \
    static void test_##name();                                                                     \
    static const tcheck::Reg reg_##name(#name, test_##name);                                       \
    static void test_##name()
#define CHECK(cond)                                                                                \
    do {                                                                                           \
        if (!(cond))                                                                               \
            tcheck::fail(__FILE__, __LINE__, "CHECK(" #cond ")");                                  \
    } while (0)
// |a - b| <= tol, printing both values
#define CHECK_NEAR(a, b, tol)                                                                      \
    do {                                                                                           \
        double a_ = (a), b_ = (b), t_ = (tol);                                                     \
        if (!(std::fabs(a_ - b_) <= t_)) {                                                         \
            char m_[256];                                                                          \
            std::snprintf(m_, sizeof m_, "%s = %.12g, %s = %.12g, |diff| %.3g > %.3g", #a, a_, #b, \
                          b_, std::fabs(a_ - b_), t_);                                             \
            tcheck::fail(__FILE__, __LINE__, m_);                                                  \
        }                                                                                          \
    } while (0)
#define CHECK_LT(a, b)                                                                             \
    do {                                                                                           \
        double a_ = (a), b_ = (b);                                                                 \
        if (!(a_ < b_)) {                                                                          \
            char m_[256];                                                                          \
            std::snprintf(m_, sizeof m_, "%s = %.6g not < %s = %.6g", #a, a_, #b, b_);             \
            tcheck::fail(__FILE__, __LINE__, m_);                                                  \
        }                                                                                          \
    } while (0)

#endif
