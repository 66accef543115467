// Flight side of the closed loop: in process, or a flight node on the bus link (docs/bus.md).
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

#include "flight.hpp"
#include "bus_fault.hpp"
#include "uplink.hpp"

extern "C" {
#include "topspin/app_param.h"
#include "topspin/bus.h"
#include "topspin/codec.h"
#include "topspin/port_host.h"
#include "topspin/pus_services.h"
}

namespace tsim
{

namespace
{

constexpr size_t kMaxFields = 256;

// "parameter [fsw] KEY = VALUE" of params[i], or "" when i is not one of them.
std::string refused_param_text(const std::vector<ts_app_param_t> &params, size_t i)
{
    if (i >= params.size() || !params[i].key)
        return "";
    char v[32];
    std::snprintf(v, sizeof v, "%.17g", params[i].value);
    const char *renamed = ts_app_param_renamed(params[i].key); // issue 20: <module>.<key>
    return std::string(" parameter [fsw] ") + params[i].key + " = " + v +
           (renamed ? std::string(": renamed to ") + renamed : std::string());
}

// The telemetry fields as ground decodes them from the application's ST[03,25] fields report
// (docs/ground.md), and the ST[03,31] TC packet that makes that report come every frame.
class DownlinkFields
{
  public:
    explicit DownlinkFields(const ts_app_ops_t *app) : hk_(ts_pus_app_hk(app->name))
    {
        if (!hk_)
            throw ConfigError(std::string("--score-from downlink: application '") + app->name +
                              "' has no fields report in tools/tmtc/packets.yaml");
        // the names (ts_pus_app_attach checked them against the table): the application's own
        std::vector<double> scratch(app->mem_bytes / sizeof(double) + 1, 0.0);
        names_.resize(kMaxFields);
        names_.resize(app->tm_fields(scratch.data(), names_.data(), names_.size()));
        if (names_.size() != hk_->n_fields)
            throw ConfigError(std::string("--score-from downlink: application '") + app->name +
                              "': its fields differ from its report in packets.yaml");
        uint8_t d[4];
        (void)ts_put_u16(d, hk_->sid);
        (void)ts_put_u16(&d[2], 1); // every frame
        interval_tc_.resize(TS_PUS_TC_MAX_BYTES);
        interval_tc_.resize(ts_pus_tc_encode(interval_tc_.data(), interval_tc_.size(),
                                             TS_PUS_APID_TC_00, 0, 3, 31, 0, d, sizeof d));
    }
    const std::vector<uint8_t> &interval_tc() const
    {
        return interval_tc_;
    }
    // A downlinked packet: the fields report's values (f64 after the structure ID) are kept.
    void packet(const uint8_t *p, size_t n)
    {
        packets_.emplace_back(p, p + n);
        if (!ts_tm_is(p, n, hk_->type, hk_->subtype))
            return;
        fields_.resize(hk_->n_fields);
        for (size_t i = 0; i < hk_->n_fields; i++)
            fields_[i] = ts_tm_field_t{names_[i].name, ts_get_f64(&p[TS_TM_HEADER_BYTES + 8 * i])};
        reports_++;
    }
    const std::vector<ts_tm_field_t> &fields() const
    {
        return fields_;
    }
    void new_frame()
    {
        packets_.clear();
    }
    const std::vector<std::vector<uint8_t>> *packets() const
    {
        return &packets_;
    }
    void finish(Summary &sum) const
    {
        sum.str("ground.score_from", "downlink");
        sum.num("ground.fields_reports", static_cast<double>(reports_));
    }

  private:
    const ts_pus_app_hk_t *hk_;
    std::vector<ts_tm_field_t> names_;
    std::vector<uint8_t> interval_tc_;
    std::vector<ts_tm_field_t> fields_;
    std::vector<std::vector<uint8_t>> packets_; // of the current frame
    long long reports_ = 0;
};

// The application called directly: step, drain telemetry, read the fields every frame.
class InProcessFlight : public Flight
{
  public:
    InProcessFlight(const ts_app_ops_t *app, ts_time_us_t t0_us,
                    const std::vector<ts_app_param_t> &params)
        : t0_us_(t0_us), app_(app), mem_(app->mem_bytes / sizeof(double) + 1, 0.0)
    {
        const ts_status_t st =
            app_->init(mem(), t0_us, params.empty() ? nullptr : params.data(), params.size());
        if (st != TS_OK) {
            std::vector<ts_app_param_t> search(params); // reordered during the search
            const size_t k = search.empty() ? 0u
                                            : ts_app_param_refused(app_, mem(), t0_us,
                                                                   search.data(), search.size());
            const std::string what = refused_param_text(params, k);
            throw ConfigError(std::string("fsw: application '") + app_->name + "' refused" +
                              (what.empty() ? std::string(" its parameters") : what) + ": " +
                              ts_status_name(st));
        }
        ex_ = app_->exec(mem());
        (void)ts_pus_app_attach(ex_, app_, mem()); // ST[03] fields report, where defined
    }
    void set_ground(std::unique_ptr<GroundDownlink> down, std::unique_ptr<GroundUplink> up,
                    double pace)
    {
        down_ = std::move(down);
        up_ = std::move(up);
        pace_ = pace;
    }
    void score_from_downlink()
    {
        dl_ = std::make_unique<DownlinkFields>(app_);
    }
    ts_sensors_t &sensors() override
    {
        return *app_->sensors(mem());
    }
    ts_status_t step(ts_time_us_t t_us, bool) override
    {
        pace_wait(t_us);
        if (dl_ && !interval_sent_) {
            interval_sent_ = true;
            const auto &p = dl_->interval_tc();
            tc_packets_status_[ts_pus_tc_accept(ex_, p.data(), p.size()) == TS_OK]++;
        }
        if (up_)
            for (const auto &tc : up_->poll(static_cast<double>(t_us - t0_us_) * 1e-6))
                tc_packets_status_[ts_pus_tc_accept(ex_, tc.data(), tc.size()) == TS_OK]++;
        const ts_status_t st = app_->step(mem(), t_us);
        if (dl_)
            dl_->new_frame();
        uint8_t pkt[TS_TM_HEADER_BYTES + TS_TM_MAX_PAYLOAD + 2];
        size_t len;
        while (ts_tm_pop(&ex_->tm, pkt, sizeof pkt, &len) == TS_OK) {
            ts_tm_sink_feed(&tm_, pkt, len);
            if (down_)
                down_->packet(pkt, len);
            if (dl_)
                dl_->packet(pkt, len);
        }
        if (dl_) {
            fields_ = dl_->fields(); // what ground decoded, not the memory
            return st;
        }
        // read into a buffer made once (resizing fields_ to 256 zeroed entries every frame
        // was 2 % of the spinner's frame), then copy the fields the application wrote
        buf_.resize(kMaxFields);
        const size_t n = app_->tm_fields(mem(), buf_.data(), buf_.size());
        fields_.assign(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(n));
        return st;
    }
    const ts_actuators_t &actuators() const override
    {
        return *app_->actuators(mem_.data());
    }
    const std::vector<ts_tm_field_t> &fields() const override
    {
        return fields_;
    }
    ts_time_us_t frame_us() const override
    {
        return ex_->frame_us;
    }
    const std::vector<std::vector<uint8_t>> *downlink_packets() const override
    {
        return dl_ ? dl_->packets() : nullptr;
    }
    void send_tc(const ts_tc_t &tc, bool timetag) override
    {
        const std::vector<uint8_t> p = tc_packets_.packet(tc, timetag); // as on the bus
        (void)ts_pus_tc_accept(ex_, p.data(), p.size());
    }
    void finish(Summary &sum) override
    {
        sum.num("fsw.tm_packets_drained_by_sim", static_cast<double>(tm_.packets));
        sum.num("fsw.tm_crc32", static_cast<double>(tm_.crc32));
        sum.num("fsw.tm_bad", static_cast<double>(tm_.bad));
        sum.num("fsw.tm_seq_gaps", static_cast<double>(tm_.seq_gaps));
        sum.num("fsw.tc_accepted", static_cast<double>(ex_->tc_accepted)); // executive counters
        sum.num("fsw.tc_rejected", static_cast<double>(ex_->tc_rejected));
        sum.num("fsw.ttq_executed", static_cast<double>(ex_->ttq.executed));
        sum.num("fsw.ttq_rejected_past", static_cast<double>(ex_->ttq.rejected_past));
        if (down_) {
            sum.num("ground.tm_packets", static_cast<double>(down_->packets()));
            sum.num("ground.udp_send_errors", static_cast<double>(down_->udp_errors()));
        }
        if (up_)
            sum.num("ground.tc_packets_received", static_cast<double>(up_->received()));
        if (up_ || dl_) {
            sum.num("ground.tc_packets_completed", static_cast<double>(tc_packets_status_[1]));
            sum.num("ground.tc_packets_refused", static_cast<double>(tc_packets_status_[0]));
        }
        if (dl_)
            dl_->finish(sum);
    }

  private:
    void *mem()
    {
        return mem_.data();
    }
    void pace_wait(ts_time_us_t t_us)
    {
        if (pace_ <= 0)
            return;
        using clk = std::chrono::steady_clock;
        if (!paced_) {
            paced_ = true;
            pace_t0_ = t_us;
            pace_w0_ = clk::now();
        }
        const double due_s = static_cast<double>(t_us - pace_t0_) * 1e-6 / pace_;
        std::this_thread::sleep_until(pace_w0_ + std::chrono::duration_cast<clk::duration>(
                                                     std::chrono::duration<double>(due_s)));
    }
    ts_time_us_t t0_us_;
    std::unique_ptr<GroundDownlink> down_;
    std::unique_ptr<GroundUplink> up_;
    std::unique_ptr<DownlinkFields> dl_;
    bool interval_sent_ = false;
    double pace_ = 0;
    bool paced_ = false;
    ts_time_us_t pace_t0_ = 0;
    std::chrono::steady_clock::time_point pace_w0_;
    long long tc_packets_status_[2] = {0, 0};
    UplinkPackets tc_packets_; // the scenario's [uplink] telecommands as PUS TC packets
    const ts_app_ops_t *app_;
    std::vector<double> mem_; // 8-byte aligned storage for the application state
    ts_exec_t *ex_ = nullptr;
    std::vector<ts_tm_field_t> fields_, buf_;
    ts_tm_sink_t tm_{};
};

// The flight node of "--bus loop": the same application behind ts_bus_fsw in this process,
// run by the loopback's pump whenever the simulator end waits for an answer.
struct LoopNode {
    ts_loop_t loop;
    ts_bus_fsw_t fsw;
    ts_bus_fsw_config_t cfg;
    std::vector<double> mem;
};

void pump_loop_node(void *ctx, unsigned end)
{
    auto *n = static_cast<LoopNode *>(ctx);
    if (end != 1u)
        return;
    ts_can_frame_t f;
    while (n->cfg.tp.recv(n->cfg.tp.ctx, &f, 0) == TS_OK)
        (void)ts_bus_fsw_on_frame(&n->fsw, &n->cfg, &f);
}

std::string status_text(ts_status_t st)
{
    return std::string(ts_status_name(st));
}

class BusFlight : public Flight
{
  public:
    BusFlight(const FlightOptions &opt, const ts_app_ops_t *app, ts_time_us_t t0_us,
              ts_time_us_t frame_us, const std::vector<ts_app_param_t> &params)
        : opt_(opt), t0_us_(t0_us), frame_us_(frame_us), params_(params)
    {
        std::memset(&sens_, 0, sizeof sens_);
        std::memset(&link_, 0, sizeof link_);
        ts_bus_sim_init(&bus_);
        open_transport(app);
        cfg_ = ts_bus_sim_config_t{tp_, opt.timeout_ms * 1000, on_tm, this,
                                   static_cast<uint8_t>(TS_BUS_FIELDS_SEND)};
        const ts_status_t st = ts_bus_sim_send_params(&bus_, &cfg_, app->name,
                                                      opt.send_params ? params.data() : nullptr,
                                                      opt.send_params ? params.size() : 0u);
        if (st != TS_OK)
            throw ConfigError("--bus: the " + std::to_string(params.size()) +
                              " [fsw] parameters do not fit the PARAMS message (at most " +
                              std::to_string(TS_BUS_MAX_PARAMS) + ", " +
                              std::to_string(TS_BUS_PARAMS_TEXT) +
                              " bytes of keys): start the flight side with its parameters and "
                              "use --bus-params node");
        const std::string p = opt.out_dir + "/bus.csv";
        csv_ = std::fopen(p.c_str(), "w");
        if (!csv_)
            throw ConfigError(p + ": cannot write: " + std::strerror(errno));
        std::fprintf(csv_, "frame,t_us,status,instr\n");
    }
    void set_ground(std::unique_ptr<GroundDownlink> down, std::unique_ptr<GroundUplink> up)
    {
        down_ = std::move(down);
        up_ = std::move(up);
    }
    void score_from_downlink(const ts_app_ops_t *app)
    {
        dl_ = std::make_unique<DownlinkFields>(app);
    }
    static void on_tm(void *ctx, const uint8_t *msg, size_t len)
    {
        auto *self = static_cast<BusFlight *>(ctx);
        if (self->down_)
            self->down_->packet(msg, len);
        if (self->dl_)
            self->dl_->packet(msg, len);
    }
    ~BusFlight() override
    {
        if (csv_)
            std::fclose(csv_);
        if (have_link_)
            ts_host_link_close(&link_);
    }
    ts_sensors_t &sensors() override
    {
        return sens_;
    }
    ts_status_t step(ts_time_us_t t_us, bool want_fields) override
    {
        cfg_.fields = static_cast<uint8_t>(want_fields ? TS_BUS_FIELDS_SEND : TS_BUS_FIELDS_SKIP);
        const uint32_t frame = bus_.frame;
        // TC packets go to the node unchanged (SEG_TC_PKT), after this frame's TIME: the
        // scenario's [uplink] telecommands first (as in process), then the ground's
        std::vector<std::vector<uint8_t>> up = std::move(pending_tc_);
        pending_tc_.clear();
        if (dl_ && bus_.frame == 0)
            up.push_back(dl_->interval_tc());
        if (up_)
            for (auto &p : up_->poll(static_cast<double>(t_us - t0_us_) * 1e-6))
                up.push_back(std::move(p));
        if (dl_)
            dl_->new_frame();
        std::vector<ts_bus_tc_packet_t> pkts;
        for (const auto &p : up)
            pkts.push_back(ts_bus_tc_packet_t{p.data(), p.size()});
        const ts_status_t st =
            ts_bus_sim_exchange_pkts(&bus_, &cfg_, t_us, &sens_, nullptr, 0, pkts.data(),
                                     pkts.size());
        if (st != TS_OK && st != TS_ERR_TIME)
            throw RunError("bus " + opt_.bus + ": the transport refused a frame of frame " +
                           std::to_string(frame) + " (" + status_text(st) + ")");
        if (st != TS_OK)
            throw RunError("bus " + opt_.bus + ": no DONE for frame " + std::to_string(frame) +
                           " within " + std::to_string(opt_.timeout_ms) +
                           " ms: the flight side is silent (not started, hung or crashed)");
        if (bus_.done_idle) {
            const ts_status_t why = bus_.done_status;
            const uint32_t k = bus_.done_refused_param; // 1 + index of the PARAMS entry, 0: none
            (void)ts_bus_sim_send_end(&bus_, &cfg_, 1); // let the flight process exit
            if (k > 0u && opt_.send_params && k <= params_.size())
                throw RunError("bus " + opt_.bus + ": the flight side refused" +
                               refused_param_text(params_, k - 1u) + " (" + status_text(why) +
                               "): it is not running the application");
            throw RunError("bus " + opt_.bus + ": the flight side is not running the application " +
                           "(" + status_text(why) +
                           "): it refused the configuration (another fsw.app, a parameter "
                           "it does not know, or a PARAMS message damaged on the link)" +
                           (k > 0u ? " (its own parameter #" + std::to_string(k - 1u) + ")" : ""));
        }
        std::fprintf(csv_, "%u,%lld,%d,%u\n", frame, static_cast<long long>(t_us),
                     static_cast<int>(bus_.done_status), bus_.done_instr);
        instr_sum_ += bus_.done_instr;
        instr_max_ = std::max(instr_max_, bus_.done_instr);
        if (dl_)
            fields_ = dl_->fields(); // what ground decoded from SEG_TM, not SEG_FIELDS
        else if (want_fields)
            update_fields();
        return bus_.done_status;
    }
    const ts_actuators_t &actuators() const override
    {
        return bus_.act;
    }
    const std::vector<ts_tm_field_t> &fields() const override
    {
        return fields_;
    }
    ts_time_us_t frame_us() const override
    {
        return frame_us_;
    }
    const std::vector<std::vector<uint8_t>> *downlink_packets() const override
    {
        return dl_ ? dl_->packets() : nullptr;
    }
    void send_tc(const ts_tc_t &tc, bool timetag) override
    {
        pending_tc_.push_back(tc_packets_.packet(tc, timetag)); // with the next frame's TIME
    }
    void finish(Summary &sum) override
    {
        if (ts_bus_sim_send_end(&bus_, &cfg_, 0) != TS_OK)
            throw RunError("bus " + opt_.bus + ": the flight side did not acknowledge END");
        const double n = static_cast<double>(bus_.frame);
        sum.num("fsw.tm_packets_drained_by_sim", static_cast<double>(bus_.tm.packets));
        sum.num("fsw.tm_crc32", static_cast<double>(bus_.tm.crc32));
        sum.num("fsw.tm_bad", static_cast<double>(bus_.tm.bad));
        sum.num("fsw.tm_seq_gaps", static_cast<double>(bus_.tm.seq_gaps));
        if (down_) {
            sum.num("ground.tm_packets", static_cast<double>(down_->packets()));
            sum.num("ground.udp_send_errors", static_cast<double>(down_->udp_errors()));
        }
        if (up_) // the node's verdicts are in the downlink (ST[01]); here what was sent
            sum.num("ground.tc_packets_received", static_cast<double>(up_->received()));
        if (dl_)
            dl_->finish(sum);
        sum.str("bus.transport", opt_.bus);
        sum.num("bus.frames", n);
        sum.num("bus.frames_sent", bus_.frames_sent);
        sum.num("bus.timeouts", bus_.timeouts);
        sum.num("bus.tm_packets", bus_.tm.packets);
        sum.num("bus.tm_bad", bus_.tm.bad);
        sum.num("bus.tm_crc32", static_cast<double>(bus_.tm.crc32));
        sum.num("bus.decode_errors", bus_.decode_errors);
        sum.num("bus.unknown_ids", bus_.unknown_ids);
        sum.num("bus.instr_mean", n > 0 ? static_cast<double>(instr_sum_) / n : 0.0);
        sum.num("bus.instr_max", instr_max_);
        if (const ts_can_stats_t *st = tp_.stats) {
            sum.num("can.tx_frames", st->tx_frames);
            sum.num("can.rx_frames", st->rx_frames);
            sum.num("can.error_frames", st->error_frames);
            sum.num("can.enobufs", st->enobufs);
            sum.num("can.dropped", st->dropped);
            sum.num("can.rx_errors", st->rx_errors);
        }
        if (node_) {
            sum.num("bus.node_missing_sensor_frames", node_->fsw.missing_sensor_frames);
            sum.num("bus.node_decode_errors", node_->fsw.decode_errors);
            sum.num("bus.node_tx_errors", node_->fsw.tx_errors);
            sum.num("bus.node_seq_errors", node_->fsw.seq_errors);
            // telecommands the node ran / refused (segment CRC, packet layer), and uplink
            // messages (TC, PARAMS) damaged on the link: CRC failed, malformed segments, never
            // completed (dropped, or still incomplete at the end of the run)
            const ts_seg_rx_t &rx = node_->fsw.tc_rx;
            double open = 0;
            for (const ts_seg_slot_t &sl : rx.slots)
                open += sl.used ? 1 : 0;
            sum.num("bus.node_tc_accepted", node_->fsw.tc_accepted);
            sum.num("bus.node_tc_rejected", node_->fsw.tc_rejected);
            sum.num("bus.node_uplink_damaged",
                    rx.crc_errors + rx.bad_segments + rx.dropped_incomplete + open);
        }
        if (fault_)
            fault_->summary(sum);
    }

  private:
    std::unique_ptr<GroundDownlink> down_;
    std::unique_ptr<GroundUplink> up_;
    std::unique_ptr<DownlinkFields> dl_;
    void open_transport(const ts_app_ops_t *app)
    {
        if (opt_.bus == "loop") {
            node_ = std::make_unique<LoopNode>();
            node_->mem.assign(app->mem_bytes / sizeof(double) + 1, 0.0);
            ts_loop_init(&node_->loop);
            tp_ = ts_loop_transport(&node_->loop, 0);
            node_->cfg = ts_bus_fsw_config_t{
                app, node_->mem.data(), ts_loop_transport(&node_->loop, 1), 0, nullptr, nullptr, 0};
            node_->loop.pump = pump_loop_node;
            node_->loop.pump_ctx = node_.get();
            if (!opt_.bus_fault.empty()) { // frame loss / corruption (sim/bus_fault.hpp)
                fault_ = std::make_unique<BusFault>(parse_bus_fault(opt_.bus_fault));
                tp_ = fault_->wrap(tp_, 0);
                node_->cfg.tp = fault_->wrap(node_->cfg.tp, 1);
            }
            if (ts_bus_fsw_init(&node_->fsw, &node_->cfg) != TS_OK)
                throw ConfigError("--bus loop: cannot start the flight node");
            return;
        }
        if (!opt_.bus_fault.empty())
            throw ConfigError("--bus-fault: needs --bus loop (got --bus " + opt_.bus + ")");
        ts_host_link_args_t a{nullptr, nullptr,
                              opt_.log_path.empty() ? nullptr : opt_.log_path.c_str()};
        const auto colon = opt_.bus.find(':');
        const std::string kind = opt_.bus.substr(0, colon),
                          where = colon == std::string::npos ? "" : opt_.bus.substr(colon + 1);
        if (kind == "can" && !where.empty())
            a.can_iface = where.c_str();
        else if (kind == "slcan" && !where.empty())
            a.slcan_path = where.c_str();
        else
            throw ConfigError("--bus: expected loop, can:IFACE or slcan:PATH, got '" + opt_.bus +
                              "'");
        if (ts_host_link_open(&link_, &a, false, "topspin-sim") != TS_OK)
            throw ConfigError("--bus " + opt_.bus + ": cannot open the link (see above)");
        have_link_ = true;
        tp_ = link_.tp;
    }

    // Field names come once (NAMES, with the first FIELDS); values with every requested frame.
    void update_fields()
    {
        if (names_.size() != bus_.n_fields) {
            names_.clear();
            char name[TS_BUS_MAX_KEY + 1];
            for (size_t i = 0; i < bus_.n_fields; i++)
                names_.push_back(ts_bus_sim_field_name(&bus_, i, name, sizeof name) == TS_OK
                                     ? std::string(name)
                                     : "field" + std::to_string(i));
        }
        fields_.resize(bus_.n_fields);
        for (size_t i = 0; i < bus_.n_fields; i++)
            fields_[i] = ts_tm_field_t{names_[i].c_str(), bus_.fields[i]};
    }

    FlightOptions opt_;
    ts_time_us_t t0_us_;
    ts_time_us_t frame_us_;
    std::vector<ts_app_param_t> params_; // as sent in PARAMS (keys owned by the scenario)
    std::unique_ptr<LoopNode> node_;
    std::unique_ptr<BusFault> fault_;
    ts_host_link_t link_;
    bool have_link_ = false;
    ts_can_transport_t tp_{};
    ts_bus_sim_t bus_;
    ts_bus_sim_config_t cfg_{};
    ts_sensors_t sens_;
    std::vector<std::string> names_;
    std::vector<ts_tm_field_t> fields_;
    FILE *csv_ = nullptr;
    UplinkPackets tc_packets_;                   // the scenario's [uplink] telecommands
    std::vector<std::vector<uint8_t>> pending_tc_; // their packets, for the next frame
    uint64_t instr_sum_ = 0;
    uint32_t instr_max_ = 0;
};

} // namespace

std::unique_ptr<Flight> make_flight(const FlightOptions &opt, const ts_app_ops_t *app,
                                    ts_time_us_t t0_us, const std::vector<ts_app_param_t> &params)
{
    // The in-process instance also checks the parameters and gives the frame period before
    // anything goes on a bus.
    auto local = std::make_unique<InProcessFlight>(app, t0_us, params);
    std::unique_ptr<GroundDownlink> down;
    if (!opt.out_dir.empty())
        down = std::make_unique<GroundDownlink>(opt.out_dir, opt.downlink);
    if (opt.bus.empty() && !opt.bus_fault.empty())
        throw ConfigError("--bus-fault: needs --bus loop");
    if (opt.bus.empty()) {
        local->set_ground(std::move(down),
                          opt.uplink.empty() ? nullptr : std::make_unique<GroundUplink>(opt.uplink),
                          opt.pace);
        if (opt.score_from_downlink)
            local->score_from_downlink();
        return local;
    }
    auto bus = std::make_unique<BusFlight>(opt, app, t0_us, local->frame_us(), params);
    bus->set_ground(std::move(down),
                    opt.uplink.empty() ? nullptr : std::make_unique<GroundUplink>(opt.uplink));
    if (opt.score_from_downlink)
        bus->score_from_downlink(app);
    return bus;
}

} // namespace tsim
