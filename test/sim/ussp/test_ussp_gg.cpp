// USSP gravity-gradient mode against the paper (Ovchinnikov & Dyachenko, digest s4(b)):
// with the parameter-choice model and the damping torque only, the maximum deviation of the
// boom from the local vertical over one revolution is alpha_max = 3 deg (ours: within +/- 1);
// with the aerodynamic torque at 800 km it stays within the 5-7 deg specification.
#include "ussp_check.hpp"
#include "models/ussp_run.hpp"

static ussp::Result run(const char *path)
{
    ussp::RunOptions o;
    o.scenario_path = path;
    o.quiet = true;
    ussp::Result r = ussp::run_scenario(o);
    if (!r.ok)
        std::printf("  %s: %s\n", path, r.error.c_str());
    return r;
}

TEST(ussp_gg)
{
    const ussp::Result p = run("sim/scenarios/ussp_paper.ini");
    CHECK_TRUE("paper scenario ran", p.ok);
    CHECK_NEAR("ggacs.alpha_max_deg, damping torque only (paper 3 deg)", p.alpha_max_deg, 3.0, 1.0);
    const ussp::Result a = run("sim/scenarios/ussp_aero.ini");
    CHECK_TRUE("aero scenario ran", a.ok);
    CHECK_NEAR("alpha_max with aero torque at 800 km within the 5-7 deg spec (<= 7)",
               a.alpha_max_deg, 3.5, 3.5);
    CHECK_TRUE("aero torque increases the deviation", a.alpha_max_deg > p.alpha_max_deg);
    // a bad scenario value is refused with a message naming the key
    ussp::RunOptions o;
    o.scenario_path = "sim/scenarios/ussp_paper.ini";
    o.sets["field.model"] = "igrf99";
    const ussp::Result bad = ussp::run_scenario(o);
    CHECK_TRUE("bad value refused, naming the key",
               !bad.ok && bad.error.find("field.model") != std::string::npos);
    o.sets.clear();
    o.sets["orbit.no_such_key"] = "1";
    CHECK_TRUE("unknown key refused", !ussp::run_scenario(o).ok);
}
