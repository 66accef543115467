// topspin-sim SCENARIO.ini --out DIR [--duration S] [--seed N] [--set sec.key=value ...]
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "../simulation.hpp"

namespace
{
int usage()
{
    std::fprintf(stderr, "usage: topspin-sim SCENARIO.ini --out DIR [--duration S] [--seed N] "
                         "[--set sec.key=value ...] [--quiet] [--list-keys]\n");
    return 2;
}

void list_keys(const tsim::Scenario &sc)
{
    for (const auto &kv : sc.keys())
        std::printf("%-40s default '%s'  %s\n", kv.first.c_str(), kv.second.def.c_str(),
                    kv.second.doc.c_str());
}
} // namespace

int main(int argc, char **argv)
{
    std::string scen, out;
    std::vector<std::string> sets;
    bool quiet = false, keys = false;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        auto next = [&](std::string &dst) {
            if (i + 1 >= argc)
                return false;
            dst = argv[++i];
            return true;
        };
        std::string v;
        if (a == "--out") {
            if (!next(out))
                return usage();
        } else if (a == "--duration") {
            if (!next(v))
                return usage();
            sets.push_back("sim.duration_s=" + v);
        } else if (a == "--seed") {
            if (!next(v))
                return usage();
            sets.push_back("sim.seed=" + v);
        } else if (a == "--set") {
            if (!next(v))
                return usage();
            sets.push_back(v);
        } else if (a == "--quiet")
            quiet = true;
        else if (a == "--list-keys")
            keys = true;
        else if (!a.empty() && a[0] == '-')
            return usage();
        else if (scen.empty())
            scen = a;
        else
            return usage();
    }
    try {
        tsim::Simulation sim;
        if (keys) {
            list_keys(sim.scenario());
            return 0;
        }
        if (scen.empty() || out.empty())
            return usage();
        sim.scenario().load_file(scen);
        for (const auto &s : sets)
            sim.scenario().set(s);
        sim.scenario_name = scen;
        sim.configure();
        sim.run(out, !quiet);
        const auto &items = sim.summary().items();
        for (const auto &it : items)
            if (it.first == "sim.speed_x_realtime" || it.first == "run_time_s")
                std::fprintf(stderr, "topspin-sim: %s = %s\n", it.first.c_str(), it.second.c_str());
    } catch (const tsim::ConfigError &e) {
        std::fprintf(stderr, "topspin-sim: %s\n", e.what());
        return 1;
    }
    return 0;
}
