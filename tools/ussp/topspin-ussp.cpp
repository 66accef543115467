// topspin-ussp SCENARIO.ini [--out DIR] [--duration S] [--seed N] [--set sec.key=value ...]
//              [--quiet]
// USSP closed loop (sim/models/ussp_run.hpp): truth dynamics, magnetometer, the "ussp" flight
// application. Writes truth.csv, fsw.csv, events.csv and summary.json in DIR (created), prints
// the summary on stdout. Exit 0 on success, 2 on a usage or scenario error.
#include <sys/stat.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "ussp_run.hpp"

static int usage()
{
    std::fprintf(stderr, "usage: topspin-ussp SCENARIO.ini [--out DIR] [--duration S] "
                         "[--seed N] [--set sec.key=value ...] [--quiet]\n");
    return 2;
}

int main(int argc, char **argv)
{
    ussp::RunOptions o;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        bool more = i + 1 < argc;
        if (a == "--out" && more) {
            o.out_dir = argv[++i];
        } else if (a == "--duration" && more) {
            o.duration_s = std::atof(argv[++i]);
        } else if (a == "--seed" && more) {
            o.seed = std::atol(argv[++i]);
        } else if (a == "--set" && more) {
            std::string kv = argv[++i];
            auto eq = kv.find('=');
            if (eq == std::string::npos || kv.find('.') > eq)
                return usage();
            o.sets[kv.substr(0, eq)] = kv.substr(eq + 1);
        } else if (a == "--quiet") {
            o.quiet = true;
        } else if (a[0] != '-' && o.scenario_path.empty()) {
            o.scenario_path = a;
        } else {
            return usage();
        }
    }
    if (o.scenario_path.empty())
        return usage();
    if (!o.out_dir.empty())
        mkdir(o.out_dir.c_str(), 0755);
    ussp::Result r = ussp::run_scenario(o);
    if (!r.ok) {
        std::fprintf(stderr, "topspin-ussp: %s\n", r.error.c_str());
        return 2;
    }
    std::string js = ussp::summary_json(o, r);
    if (!o.out_dir.empty())
        std::ofstream(o.out_dir + "/summary.json") << js;
    std::fputs(js.c_str(), stdout);
    return 0;
}
