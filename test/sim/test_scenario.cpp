// Scenario parser: declared keys, strict errors naming file, line and key; --set overrides.
#include <cstdio>
#include <fstream>
#include <string>

#include "check.hpp"
#include "simulation.hpp"

namespace
{
std::string write_tmp(const char *name, const std::string &text)
{
    std::string p = std::string("/tmp/tsim_test_") + name + ".ini";
    std::ofstream(p) << text;
    return p;
}

std::string load_error(const std::string &path)
{
    tsim::Simulation s;
    try {
        s.scenario().load_file(path);
    } catch (const tsim::ConfigError &e) {
        return e.what();
    }
    return "";
}
} // namespace

TEST(scenario_unknown_key_names_file_line_key)
{
    auto p = write_tmp("unk", "[orbit]\ninc_deg = 51\n\n[spacecraft]\nspin_rte_rpm = 3\n");
    std::string e = load_error(p);
    CHECK(e.find(p + ":5:") == 0);
    CHECK(e.find("unknown key 'spacecraft.spin_rte_rpm'") != std::string::npos);
}

TEST(scenario_bad_value_names_file_line_key)
{
    auto p = write_tmp("bad", "[orbit]\n; comment\ninc_deg = fifty\n");
    std::string e = load_error(p);
    CHECK(e.find(p + ":3: key 'orbit.inc_deg': bad value 'fifty'") == 0);
    auto p2 = write_tmp("vec", "[spacecraft]\ninertia_kgm2 = 1 2\n");
    CHECK(load_error(p2).find(p2 + ":2: key 'spacecraft.inertia_kgm2'") == 0);
    auto p3 = write_tmp("time", "[orbit]\nepoch = 2026-13-01T00:00:00Z\n");
    CHECK(load_error(p3).find(p3 + ":2: key 'orbit.epoch'") == 0);
    auto p4 = write_tmp("dup", "[sim]\nseed = 1\nseed = 2\n");
    CHECK(load_error(p4).find(p4 + ":3: key 'sim.seed' given twice") == 0);
    auto p5 = write_tmp("syn", "[sim]\nthis line has no equals sign\n");
    CHECK(load_error(p5).find(p5 + ":2: syntax error") == 0);
}

TEST(scenario_values_and_set_override)
{
    auto p = write_tmp("ok", "[orbit]\ninc_deg = 97.5\nepoch = 2026-03-20T12:00:00Z\n"
                             "[spacecraft]\ninertia_kgm2 = 3 2 1\n[fsw]\napp = demo\n");
    tsim::Simulation s;
    s.scenario().load_file(p);
    CHECK_NEAR(s.scenario().num("orbit.inc_deg"), 97.5, 0);
    CHECK_NEAR(s.scenario().vec3("spacecraft.inertia_kgm2")[2], 1.0, 0);
    s.scenario().set("orbit.inc_deg=10");
    CHECK_NEAR(s.scenario().num("orbit.inc_deg"), 10.0, 0);
    CHECK(s.scenario().str("fsw.app") == "demo");
    bool threw = false;
    try {
        s.scenario().set("orbit.nope=1");
    } catch (const tsim::ConfigError &e) {
        threw = std::string(e.what()).find("--set orbit.nope: unknown key 'orbit.nope'") == 0;
    }
    CHECK(threw);
    // the default of the epoch equals an independent conversion: 2026-03-20T12:00:00 UTC is
    // JD 2461120.0 UTC; TT = UTC + 69.184 s
    double days = (2461120.0 - 2451545.0) + 69.184 / 86400.0;
    CHECK_NEAR(static_cast<double>(s.scenario().time_us("orbit.epoch")) / 86400e6, days, 1e-11);
}

TEST(scenario_fsw_parameters_are_free_numbers)
{
    auto p = write_tmp("fsw", "[fsw]\napp = demo\ngain = 2.5\n");
    tsim::Simulation s;
    s.scenario().load_file(p);
    auto f = s.scenario().free_entries("fsw");
    CHECK(f.size() == 1 && f[0].first == "gain" && f[0].second == 2.5);
    auto p2 = write_tmp("fsw2", "[fsw]\ngain = high\n");
    CHECK(load_error(p2).find(p2 + ":2: key 'fsw.gain': bad value 'high'") == 0);
}
