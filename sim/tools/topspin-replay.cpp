// topspin-replay --in sensors.csv --out DIR [--config FILE]
// Feeds a recorded sensor stream to the flight application open-loop (no truth, no dynamics).
// Frames run at the executive's frame period from the first row's time; a frame with no row
// gets an empty (all invalid) data pool. Outputs fsw.csv and summary.json, deterministic.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <filesystem>
#include <vector>

#include "../sensors_csv.hpp"

namespace
{
int usage()
{
    std::fprintf(stderr, "usage: topspin-replay --in sensors.csv --out DIR [--config FILE]\n"
                         "  FILE: INI with [fsw] app = NAME and the application's parameters\n");
    return 2;
}

int replay(const std::string &in, const std::string &out, const std::string &cfg)
{
    tsim::Scenario sc;
    sc.declare("fsw.app", tsim::KeyType::Str, "demo", "flight application");
    sc.declare_free_section("fsw", "application parameters");
    if (!cfg.empty())
        sc.load_file(cfg);
    const ts_app_ops_t *app = ts_app_find(sc.str("fsw.app").c_str());
    if (!app)
        throw tsim::ConfigError("fsw.app: unknown application '" + sc.str("fsw.app") + "'");

    std::ifstream is(in);
    if (!is)
        throw tsim::ConfigError(in + ": cannot open");
    std::string line;
    if (!std::getline(is, line))
        throw tsim::ConfigError(in + ": empty file");
    const auto header = tsim::csv_split(line);
    std::map<ts_time_us_t, ts_sensors_t> rows;
    int lineno = 1;
    while (std::getline(is, line)) {
        lineno++;
        if (line.empty())
            continue;
        ts_time_us_t t;
        ts_sensors_t s;
        tsim::sensors_csv_parse(header, line, t, s, in + ":" + std::to_string(lineno));
        rows[t] = s;
    }
    if (rows.empty())
        throw tsim::ConfigError(in + ": no data rows");

    std::vector<double> mem(app->mem_bytes / sizeof(double) + 1, 0.0);
    std::vector<ts_app_param_t> params;
    auto fe = sc.free_entries("fsw");
    for (const auto &p : fe)
        params.push_back({p.first.c_str(), p.second});
    const ts_time_us_t t0 = rows.begin()->first, t_end = rows.rbegin()->first;
    ts_status_t st =
        app->init(mem.data(), t0, params.empty() ? nullptr : params.data(), params.size());
    if (st != TS_OK)
        throw tsim::ConfigError(std::string("fsw: application refused its parameters: ") +
                                ts_status_name(st));
    ts_exec_t *ex = app->exec(mem.data());
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    FILE *ff = std::fopen((out + "/fsw.csv").c_str(), "w");
    if (!ff)
        throw tsim::ConfigError(out + "/fsw.csv: cannot write");
    std::vector<ts_tm_field_t> fields(256);
    uint8_t pkt[TS_TM_HEADER_BYTES + TS_TM_MAX_PAYLOAD + 2];
    long long frames = 0, used = 0, errors = 0, packets = 0;
    for (ts_time_us_t t = t0; t <= t_end; t += ex->frame_us, frames++) {
        ts_sensors_t *s = app->sensors(mem.data());
        auto it = rows.find(t);
        if (it != rows.end()) {
            *s = it->second;
            used++;
        } else
            std::memset(s, 0, sizeof *s);
        if (app->step(mem.data(), t) != TS_OK)
            errors++;
        size_t len;
        while (ts_tm_pop(&ex->tm, pkt, sizeof pkt, &len) == TS_OK)
            packets++;
        fields.resize(256);
        fields.resize(app->tm_fields(mem.data(), fields.data(), fields.size()));
        if (frames == 0)
            tsim::fsw_csv_header(ff, fields);
        tsim::fsw_csv_row(ff, t, fields, *app->actuators(mem.data()));
    }
    std::fclose(ff);
    tsim::Summary sum;
    sum.str("input", in);
    sum.str("fsw.app", app->name);
    sum.num("frames", static_cast<double>(frames));
    sum.num("rows_used", static_cast<double>(used));
    sum.num("rows_off_grid", static_cast<double>(rows.size()) - static_cast<double>(used));
    sum.num("fsw.step_errors", static_cast<double>(errors));
    sum.num("fsw.tm_packets_drained_by_replay", static_cast<double>(packets));
    FILE *fj = std::fopen((out + "/summary.json").c_str(), "w");
    if (!fj)
        throw tsim::ConfigError(out + "/summary.json: cannot write");
    std::fputs(sum.json().c_str(), fj);
    std::fclose(fj);
    return 0;
}
} // namespace

int main(int argc, char **argv)
{
    std::string in, out, cfg;
    for (int i = 1; i < argc; i++) {
        std::string a = argv[i];
        if (i + 1 >= argc)
            return usage();
        if (a == "--in")
            in = argv[++i];
        else if (a == "--out")
            out = argv[++i];
        else if (a == "--config")
            cfg = argv[++i];
        else
            return usage();
    }
    if (in.empty() || out.empty())
        return usage();
    try {
        return replay(in, out, cfg);
    } catch (const tsim::ConfigError &e) {
        std::fprintf(stderr, "topspin-replay: %s\n", e.what());
        return 1;
    }
}
