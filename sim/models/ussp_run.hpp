// USSP closed loop: truth dynamics (ussp_dynamics) -> magnetometer and boom switch -> flight
// application "ussp" (linked in) -> device commands. Scenario = INI file (sim/scenarios/ussp*.ini,
// keys in sim/scenarios/README-ussp.md); outputs truth.csv, fsw.csv, events.csv, summary.json.
#ifndef TOPSPIN_SIM_USSP_RUN_HPP
#define TOPSPIN_SIM_USSP_RUN_HPP

#include <map>
#include <string>
#include <vector>
#include "ussp_dynamics.hpp"

namespace ussp
{

struct Event {
    double t_s;
    int from, to, reason;
};

struct RunOptions {
    std::string scenario_path;
    std::string out_dir;                     // empty: no files
    std::map<std::string, std::string> sets; // "sec.key" -> value (--set)
    double duration_s = -1;                  // < 0: scenario value
    long seed = -1;                          // < 0: scenario value
    bool quiet = false;
};

struct Result {
    bool ok = false;
    std::string error;
    double duration_s = 0;
    long seed = 0;
    double alpha_max_deg = -1;  // truth, over the last revolution
    double alpha_mean_deg = -1; // truth, last revolution
    bool unique = false;        // boom ends pointing to the Earth (alpha_max < 30 deg)
    double settle_time_h = -1;  // from separation until alpha stays < settle_deg to the end
    double mag_mode_time_h = -1, deploy_time_h = -1, gg_mode_time_h = -1; // onboard events
    double alpha_at_deploy_deg = -1;
    double onboard_lib_deg = -1; // onboard libration window estimate at the end
    int final_phase = -1;
    bool onboard_earth_pointing = false;
    std::vector<Event> events;
    double wall_s = 0;
};

Result run_scenario(const RunOptions &o);
// Write summary.json for a result (also used by tools).
std::string summary_json(const RunOptions &o, const Result &r);

} // namespace ussp

#endif
