// Scenario telecommands ([uplink] section): sent to the flight side during the run, in process
// or over the bus (docs/sim.md s5b).
#ifndef TSIM_UPLINK_HPP
#define TSIM_UPLINK_HPP

#include <cstdint>
#include <map>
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

// The PUS TC packet of a scenario telecommand (docs/ground.md "Scenario telecommands"), as it
// goes to the flight side in process and over the bus: the mission TC [128, low byte of the
// opcode] on the opcode's APID (an opcode without a definition on APID (opcode >> 8) << 4, 0x010
// for the executive, so the packet layer refuses it at acceptance); a time-tagged one as an
// ST[11,4] insert on the executive's APID with the CUC release time and the mission TC packet.
// Source ID kSourceId; sequence count per APID from 0, +1 for every packet (the inner packet of
// an insert has its own), so no two of them have the same request ID.
class UplinkPackets
{
  public:
    static constexpr uint16_t kSourceId = 1;
    std::vector<uint8_t> packet(const ts_tc_t &tc, bool timetag);

  private:
    std::vector<uint8_t> encode(uint16_t apid, uint8_t service, uint8_t subtype,
                                const uint8_t *data, size_t len);
    std::map<uint16_t, uint16_t> seq_;
};

} // namespace tsim

#endif
