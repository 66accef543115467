// Scenario telecommands ([uplink] section): sent to the flight side during the run, in process
// or over the bus (docs/sim.md s5b).
#ifndef TSIM_UPLINK_HPP
#define TSIM_UPLINK_HPP

#include <string>
#include <vector>

#include "core.hpp"

extern "C" {
#include "topspin/exec.h"
}

namespace tsim
{

struct Uplink {
    std::string key;     // uplink.KEY
    double send_s = 0.0; // simulation time at which ground sends it
    bool timetag = false;
    ts_tc_t tc{};        // tc.t_us: the time tag (onboard time) when timetag
};

// Parse every [uplink] entry: "SEND_S OPCODE [DATA_HEX|-] [@TAG_S]" (OPCODE decimal or 0x hex,
// DATA_HEX up to TS_TC_MAX_DATA bytes, TAG_S seconds after the epoch t0_us). Sorted by send time
// (file order for equal times). Throws ConfigError "file:line: key 'uplink.K': ...".
std::vector<Uplink> parse_uplinks(const Scenario &sc, ts_time_us_t t0_us);

} // namespace tsim

#endif
