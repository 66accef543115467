// Runner: each TEST is one case; a case fails if any CHECK in it fails or it throws.
#include <chrono>
#include <exception>

#include "check.hpp"

namespace tcheck
{
std::vector<Case> &cases()
{
    static std::vector<Case> c;
    return c;
}
int failures_in_case = 0;
void fail(const char *file, int line, const std::string &msg)
{
    std::printf("    %s:%d: %s\n", file, line, msg.c_str());
    failures_in_case++;
}
} // namespace tcheck

int main(int argc, char **argv)
{
    int passed = 0, failed = 0;
    for (const auto &c : tcheck::cases()) {
        if (argc > 1 && std::string(argv[1]) != c.name)
            continue;
        tcheck::failures_in_case = 0;
        auto t0 = std::chrono::steady_clock::now();
        try {
            c.fn();
        } catch (const std::exception &e) {
            tcheck::fail(__FILE__, __LINE__, std::string("exception: ") + e.what());
        }
        double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        bool ok = tcheck::failures_in_case == 0;
        std::printf("  %-40s %s (%.2f s)\n", c.name, ok ? "ok" : "FAILED", dt);
        (ok ? passed : failed)++;
    }
    std::printf("sim: %d passed, %d failed\n", passed, failed);
    return failed ? 1 : 0;
}
