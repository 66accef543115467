// topspin-replay --in sensors.csv --out DIR [--config FILE]
// Feeds a recorded sensor stream to the flight application open-loop (no truth, no dynamics).
// Frames run at the executive's frame period from the first row's time. A row applies to the
// frame at or after its time and is held (the same data pool) until the next row or until it is
// older than replay.hold_max_s; frames with no row in that age get an empty (all invalid) pool.
// Times must increase strictly; a gap between rows above replay.max_gap_s is refused. An
// [uplink] section sends telecommands as in topspin-sim. When the application never locks, the
// replay says so on stderr and in summary.json (replay.locked, decoded reasons). Outputs fsw.csv
// and summary.json, deterministic. Guide: docs/replay.md.
// Exit status: 0 done, 1 configuration or input error, 2 usage.
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "../flight.hpp"
#include "../sensors_csv.hpp"
#include "../uplink.hpp"

namespace
{
using tsim::ConfigError;
using tsim::KeyType;
using tsim::Range;

// Row times beyond +/- 4e17 us (+/- 12,700 years from J2000) are refused: far from any mission,
// and frame arithmetic on them stays far from int64 overflow.
constexpr double kMaxAbsTimeUs = 4e17;

int usage()
{
    std::fprintf(stderr, "usage: topspin-replay --in sensors.csv --out DIR [--config FILE]\n"
                         "  FILE: INI with [fsw] app = NAME and the application's parameters,\n"
                         "        [replay] hold_max_s, max_gap_s, gap_output_s and [uplink] "
                         "telecommands (docs/replay.md)\n");
    return 2;
}

struct Row {
    ts_time_us_t t;
    ts_sensors_t s;
    int line;
};

// TOS flags (include/topspin/tos.h) in words, for the never-locked message.
struct FlagText {
    unsigned bit;
    const char *text;
};
const FlagText kTosFlags[] = {
    {1u << 2, "flag 4 POOR_GEOM: windows refused, the Sun-field (or Sun-L) angle is too small"},
    {1u << 3, "flag 8 AMBIGUOUS: the phase unwrapping is ambiguous, the spin-period prior "
              "tos.period_min_s..tos.period_max_s (default 25..250 s) is too wide for the sample "
              "step tos.sample_step_s: narrow the prior around the known period or shorten the "
              "step"},
    {1u << 4, "flag 16 REACQ: re-acquisitions after jumps, gaps or outliers"},
    {1u << 5, "flag 32 ILLCOND: the windows' normal equations are ill-conditioned"},
    {1u << 6, "flag 64 RESIDUAL: the windows' residual is above tos.max_resid_deg (noise, "
              "wrong quaternion/frame convention, or torque model: tos.gg_ratio)"},
    {1u << 9, "flag 512 OMEGA_CLAMPED: the Algorithm II rate is outside its trial bracket"},
};

// Which sun input an interball stream carries (issue 21): the K1/K2 codes if those columns are
// present and filled, else the s_body unit vector.
struct Columns {
    bool codes = false, s_body = false;
};

void invalidate_empty(const std::vector<std::string> &header, const std::string &line,
                      const Columns &use, ts_sensors_t &s, long long &invalidated)
{
    // An empty cell is never a valid measurement: a group flagged valid whose cells of the
    // chosen input are empty (or absent) is made invalid.
    const auto cells = tsim::csv_split(line);
    auto filled = [&](const char *name) {
        for (size_t i = 0; i < header.size() && i < cells.size(); i++)
            if (header[i] == name)
                return !cells[i].empty();
        return false;
    };
    if (s.sun2.valid) {
        const bool ok = use.codes ? filled("sun2.k1") && filled("sun2.k2")
                                  : filled("sun2.s_body_x") && filled("sun2.s_body_y") &&
                                        filled("sun2.s_body_z");
        if (!ok) {
            s.sun2.valid = false;
            invalidated++;
        }
    }
    if (s.mag.valid &&
        !(filled("mag.b_body_x_nT") && filled("mag.b_body_y_nT") && filled("mag.b_body_z_nT"))) {
        s.mag.valid = false;
        invalidated++;
    }
}

std::string g(double v)
{
    char b[32];
    std::snprintf(b, sizeof b, "%.10g", v);
    return b;
}

const double *field(const std::vector<ts_tm_field_t> &f, const char *name)
{
    for (const auto &x : f)
        if (std::strcmp(x.name, name) == 0)
            return &x.value;
    return nullptr;
}

int replay(const std::string &in, const std::string &out, const std::string &cfg)
{
    tsim::Scenario sc;
    sc.declare("fsw.app", KeyType::Str, "demo", "flight application");
    sc.declare_free_section("fsw", "application parameters");
    sc.declare_text_section("uplink", "telecommands: KEY = SEND_S OPCODE [DATA_HEX|-] [@TAG_S]");
    sc.declare("replay.hold_max_s", KeyType::Num, "1",
               "a row is held (same data pool) for frames up to this age, s (0: exact frame only)",
               Range::in(0, 3600));
    sc.declare("replay.max_gap_s", KeyType::Num, "3600",
               "largest gap between consecutive rows, s (a larger one is refused)",
               Range::gt(0, 86400));
    sc.declare("replay.gap_output_s", KeyType::Num, "10",
               "fsw.csv row spacing over frames with no data (rows with data: every frame)",
               Range::gt(0, 86400));
    if (!cfg.empty())
        sc.load_file(cfg);
    const ts_app_ops_t *app = ts_app_find(sc.str("fsw.app").c_str());
    if (!app)
        throw sc.error("fsw.app", "unknown application '" + sc.str("fsw.app") + "'");
    const double hold_s = sc.num("replay.hold_max_s"), max_gap_s = sc.num("replay.max_gap_s");

    std::ifstream is(in);
    if (!is || std::filesystem::is_directory(in))
        throw ConfigError(in + ": cannot open");
    std::string line;
    if (!std::getline(is, line))
        throw ConfigError(in + ": empty file");
    const auto header = tsim::csv_split(line);
    Columns cols;
    for (const auto &h : header) {
        cols.codes |= h == "sun2.k1";
        cols.s_body |= h == "sun2.s_body_x";
    }
    bool codes_filled = false;
    std::vector<Row> rows;
    std::vector<std::string> lines;
    int lineno = 1;
    while (std::getline(is, line)) {
        lineno++;
        if (line.empty())
            continue;
        Row r;
        r.line = lineno;
        const std::string where = in + ":" + std::to_string(lineno);
        tsim::sensors_csv_parse(header, line, r.t, r.s, where);
        if (!(std::fabs(static_cast<double>(r.t)) <= kMaxAbsTimeUs))
            throw ConfigError(where + ": t_us " + std::to_string(r.t) +
                              " outside [-4e17, 4e17] us (+/- 12,700 years from J2000)");
        if (!rows.empty()) {
            const Row &p = rows.back();
            if (r.t <= p.t)
                throw ConfigError(where + ": t_us " + std::to_string(r.t) +
                                  (r.t == p.t ? " repeats" : " goes back from") + " row " +
                                  std::to_string(p.line) + " (" + std::to_string(p.t) +
                                  "): times must increase strictly");
            const double gap = static_cast<double>(r.t - p.t) * 1e-6;
            if (gap > max_gap_s)
                throw ConfigError(where + ": gap of " + g(gap) + " s after row " +
                                  std::to_string(p.line) + " exceeds replay.max_gap_s = " +
                                  g(max_gap_s) + " s (raise it in [replay], at most 86400)");
        }
        if (cols.codes && r.s.sun2.valid) {
            const auto cells = tsim::csv_split(line);
            for (size_t i = 0; i < header.size(); i++)
                codes_filled |= header[i] == "sun2.k1" && !cells[i].empty();
        }
        rows.push_back(r);
        lines.push_back(line);
    }
    if (rows.empty())
        throw ConfigError(in + ": no data rows");

    // the sun input from the columns present (interball: tos.use_codes), unless configured
    std::vector<ts_app_param_t> params;
    auto fe = sc.free_entries("fsw");
    bool use_codes_set = false;
    for (const auto &p : fe) {
        params.push_back({p.first.c_str(), p.second});
        if (p.first == "tos.use_codes") {
            use_codes_set = true;
            cols.codes = p.second != 0.0;
        }
    }
    const bool interball = std::strcmp(app->name, "interball") == 0;
    if (!use_codes_set)
        cols.codes = cols.codes && (codes_filled || !cols.s_body);
    if (interball && !use_codes_set)
        params.push_back({"tos.use_codes", cols.codes ? 1.0 : 0.0});
    long long invalidated = 0, n_sun = 0, n_mag = 0, n_ref = 0;
    for (size_t i = 0; i < rows.size(); i++) {
        invalidate_empty(header, lines[i], cols, rows[i].s, invalidated);
        n_sun += rows[i].s.sun2.valid;
        n_mag += rows[i].s.mag.valid;
        n_ref += rows[i].s.ref.pos_valid || rows[i].s.ref.sun_valid || rows[i].s.ref.field_valid;
    }
    lines.clear();

    const ts_time_us_t t0 = rows.front().t, t_end = rows.back().t;
    auto uplinks = tsim::parse_uplinks(sc, t0);
    tsim::FlightOptions fo;
    std::unique_ptr<tsim::Flight> fl = tsim::make_flight(fo, app, t0, params);
    const ts_time_us_t frame_us = fl->frame_us();
    const auto hold_us = static_cast<ts_time_us_t>(std::llround(hold_s * 1e6));
    const auto gap_every =
        std::max(1LL, static_cast<long long>(std::llround(sc.num("replay.gap_output_s") * 1e6 /
                                                          static_cast<double>(frame_us))));
    std::error_code ec;
    std::filesystem::create_directories(out, ec);
    FILE *ff = std::fopen((out + "/fsw.csv").c_str(), "w");
    if (!ff)
        throw ConfigError(out + "/fsw.csv: cannot write");
    long long frames = 0, used = 0, held = 0, empty = 0, errors = 0, off_grid = 0, unused = 0;
    long long locked_frames = 0, flag_frames[16] = {};
    unsigned flags_seen = 0;
    double lock_time = std::nan("");
    bool has_lock = false;
    size_t next = 0, next_uplink = 0;
    // bounded: t_end - t0 <= rows x replay.max_gap_s, so the frame count is too
    const long long n_frames = (t_end - t0) / frame_us + 1;
    for (long long k = 0; k < n_frames; k++, frames++) {
        const ts_time_us_t t = t0 + k * frame_us;
        ts_sensors_t *s = &fl->sensors();
        // the newest row at or before t
        size_t cur = next;
        bool fresh = false;
        while (next < rows.size() && rows[next].t <= t) {
            if (fresh)
                unused++; // two rows within one frame: the earlier one is never seen
            fresh = true;
            off_grid += (rows[next].t - t0) % frame_us != 0;
            cur = next++;
        }
        const bool have = fresh || (next > 0 && t - rows[next - 1].t <= hold_us);
        if (!fresh && next > 0)
            cur = next - 1;
        if (have) {
            *s = rows[cur].s;
            (fresh ? used : held)++;
        } else {
            std::memset(s, 0, sizeof *s);
            empty++;
        }
        const double t_s = static_cast<double>(t - t0) * 1e-6;
        while (next_uplink < uplinks.size() && uplinks[next_uplink].send_s <= t_s + 1e-9) {
            const tsim::Uplink &u = uplinks[next_uplink++];
            fl->send_tc(u.tc, u.timetag);
        }
        if (fl->step(t, true) != TS_OK)
            errors++;
        const auto &fields = fl->fields();
        if (const double *lk = field(fields, "tos.locked")) {
            has_lock = true;
            if (*lk > 0.5) {
                locked_frames++;
                if (std::isnan(lock_time))
                    lock_time = t_s;
            }
        }
        if (const double *fg = field(fields, "tos.flags")) {
            const auto f = static_cast<unsigned>(*fg);
            flags_seen |= f;
            for (int b = 0; b < 16; b++)
                flag_frames[b] += (f >> b) & 1u;
        }
        if (frames == 0)
            tsim::fsw_csv_header(ff, fields);
        if (have || k % gap_every == 0 || k + 1 == n_frames)
            tsim::fsw_csv_row(ff, t, fields, fl->actuators());
    }
    std::fclose(ff);
    tsim::Summary sum;
    sum.str("input", in);
    sum.str("fsw.app", app->name);
    sum.num("frames", static_cast<double>(frames));
    sum.num("rows", static_cast<double>(rows.size()));
    sum.num("rows_used", static_cast<double>(used));
    sum.num("rows_off_grid", static_cast<double>(off_grid));
    sum.num("replay.rows_unused", static_cast<double>(unused));
    sum.num("replay.frames_held", static_cast<double>(held));
    sum.num("replay.frames_empty", static_cast<double>(empty));
    sum.num("replay.hold_max_s", hold_s);
    sum.num("replay.cells_empty_invalidated", static_cast<double>(invalidated));
    sum.num("replay.rows_sun_valid", static_cast<double>(n_sun));
    sum.num("replay.rows_mag_valid", static_cast<double>(n_mag));
    sum.num("replay.rows_ref_valid", static_cast<double>(n_ref));
    if (interball)
        sum.num("replay.tos_use_codes", cols.codes ? 1.0 : 0.0);
    sum.num("uplink.sent", static_cast<double>(next_uplink));
    sum.num("fsw.step_errors", static_cast<double>(errors));
    fl->finish(sum);
    if (has_lock) {
        sum.flag("replay.locked", locked_frames > 0);
        sum.num("replay.lock_time_s", lock_time); // null: never locked
        sum.num("replay.locked_frames", static_cast<double>(locked_frames));
        sum.num("replay.flags_seen", static_cast<double>(flags_seen));
        if (locked_frames == 0) {
            std::string why;
            if (empty > 0)
                why += std::to_string(empty) + " of " + std::to_string(frames) +
                       " frames had no row within replay.hold_max_s = " + g(hold_s) +
                       " s (an empty data pool: no sun, field or reference block); ";
            if (n_sun == 0)
                why += "no valid sun sample in the stream; ";
            if (n_mag == 0)
                why += "no valid magnetometer sample in the stream; ";
            for (const auto &f : kTosFlags)
                if (flags_seen & f.bit) {
                    int b = 0;
                    while ((1u << b) != f.bit)
                        b++;
                    why +=
                        std::string(f.text) + " (" + std::to_string(flag_frames[b]) + " frames); ";
                }
            if (why.empty())
                why = "no window completed with a solution (stream too short for tos.window_s?); ";
            why.resize(why.size() - 2);
            sum.str("replay.not_locked_reasons", why);
            std::fprintf(stderr, "topspin-replay: the application never locked: %s\n", why.c_str());
        }
    }
    FILE *fj = std::fopen((out + "/summary.json").c_str(), "w");
    if (!fj)
        throw ConfigError(out + "/summary.json: cannot write");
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
        if (a == "--help" || a == "-h") {
            usage();
            return 0;
        }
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
    } catch (const ConfigError &e) {
        std::fprintf(stderr, "topspin-replay: %s\n", e.what());
        return 1;
    }
}
