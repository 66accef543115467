// The flight side of the closed loop, as the simulator sees it: an application called in this
// process, or a flight node on the CAN bus link (docs/bus.md): over the in-process loopback
// ("loop", SIL through the bus codec), SocketCAN ("can:IFACE") or SLCAN ("slcan:PATH") to a
// topspin-fsw process or the PIL image on QEMU.
#ifndef TSIM_FLIGHT_HPP
#define TSIM_FLIGHT_HPP

#include <memory>
#include <string>
#include <vector>

#include "core.hpp"
#include "downlink.hpp"

extern "C" {
#include "topspin/exec.h"
}

namespace tsim
{

// The link to the flight side failed during a run (silent or refusing peer).
struct RunError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct FlightOptions {
    std::string bus;                 // "" = in process; "loop", "can:IFACE", "slcan:PATH"
    long timeout_ms = 5000;          // per lockstep frame on the bus
    std::string log_path;            // candump log of the bus traffic ("" = none)
    std::string out_dir;             // bus.csv goes here (bus modes)
    long fields_every = 1;           // bus: telemetry fields with every Nth frame (and every row)
    bool send_params = true;         // bus: the scenario's [fsw] parameters go to the flight node
                                     // (false: the node keeps its own, only fsw.app is checked)
    std::string downlink;            // "udp:HOST:PORT": TM packets also as UDP datagrams
    std::string uplink;              // "udp:HOST:PORT" or "file:PATH": TC packets (downlink.hpp)
    std::string bus_fault;           // "--bus-fault" spec (loop only; sim/bus_fault.hpp)
    double pace = 0;                 // > 0: at most this many simulated seconds per wall second
    // --score-from downlink: the telemetry fields (fsw.csv, every model's scoring) are the values
    // ground decodes from the application's ST[03,25] fields report, which is switched to every
    // frame by an ST[03,31] TC packet at frame 0 (in process and on the bus); false: read from
    // the flight software's memory by field name (in process) or its SEG_FIELDS (bus)
    bool score_from_downlink = false;
};

class Flight
{
  public:
    virtual ~Flight() = default;
    // The data pool the models fill for the next step (cleared by the caller).
    virtual ts_sensors_t &sensors() = 0;
    // One minor frame at t_us; want_fields: the telemetry fields are needed with this frame
    // (on the bus they are otherwise not sent and fields() keeps the previous values).
    // Returns the application's step status; throws RunError when the link fails.
    virtual ts_status_t step(ts_time_us_t t_us, bool want_fields) = 0;
    virtual const ts_actuators_t &actuators() const = 0;
    virtual const std::vector<ts_tm_field_t> &fields() const = 0;
    virtual ts_time_us_t frame_us() const = 0;
    // --score-from downlink: the TM packets of the last step (ObserveCtx::downlink); else null.
    virtual const std::vector<std::vector<uint8_t>> *downlink_packets() const
    {
        return nullptr;
    }
    // Uplink a telecommand before the next step (immediate, or time-tagged for tc.t_us) as a
    // PUS TC packet (uplink.hpp UplinkPackets): in process to the packet layer, on the bus as a
    // SEG_TC_PKT message, so both see the same bytes (sequence count, CRC).
    // The flight side's verdict is its own (telemetry, counters), not returned here.
    virtual void send_tc(const ts_tc_t &tc, bool timetag) = 0;
    // End of run (on the bus: END and its acknowledgement); adds its metrics to the summary.
    virtual void finish(Summary &sum) = 0;
};

// Initialises the application app (registry entry) with params at t0_us, in this process or on
// the bus. Throws ConfigError for refused parameters or a link that cannot be opened.
std::unique_ptr<Flight> make_flight(const FlightOptions &opt, const ts_app_ops_t *app,
                                    ts_time_us_t t0_us, const std::vector<ts_app_param_t> &params);

} // namespace tsim

#endif
