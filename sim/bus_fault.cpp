// Bus frame loss / corruption / duplication on the in-process loopback (bus_fault.hpp).
#include "bus_fault.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace tsim
{
namespace
{

struct IdClass {
    const char *name;
    uint32_t id, mask;
};
// frame classes of --bus-fault ids= (include/topspin/bus.h identifiers)
const IdClass kClasses[] = {
    {"time", TS_CAN_ID_TIME, TS_CAN_EFF_MASK},
    {"step", TS_CAN_ID_STEP, TS_CAN_EFF_MASK},
    {"done", TS_CAN_ID_DONE, TS_CAN_EFF_MASK},
    {"end", TS_CAN_ID_END, TS_CAN_EFF_MASK},
    {"tc", TS_CAN_ID_TC, TS_CAN_EFF_MASK},
    {"tc", TS_CAN_ID_SEG_TC, TS_CAN_EFF_MASK},
    {"tc", TS_CAN_ID_SEG_TC_PKT, TS_CAN_EFF_MASK},
    {"sensor", 0x04000000u, 0x1F000000u},
    {"act", 0x05000000u, 0x1F000000u},
    {"seg", TS_CAN_ID_SEG_TM, TS_CAN_EFF_MASK},
    {"seg", TS_CAN_ID_SEG_FIELDS, TS_CAN_EFF_MASK},
    {"seg", TS_CAN_ID_SEG_NAMES, TS_CAN_EFF_MASK},
    {"params", TS_CAN_ID_SEG_PARAMS, TS_CAN_EFF_MASK},
};
const char *kIdNames = "time, step, done, end, tc, sensor, act, seg, params or a hex identifier";

[[noreturn]] void bad(const std::string &key, const std::string &v, const std::string &allowed)
{
    throw ConfigError("--bus-fault: " + key + " = '" + v + "': expected " + allowed);
}

double number(const std::string &key, const std::string &v, double lo, double hi,
              const std::string &allowed)
{
    char *end = nullptr;
    errno = 0;
    const double x = std::strtod(v.c_str(), &end);
    if (v.empty() || *end != '\0' || errno != 0 || !std::isfinite(x) || x < lo || x > hi)
        bad(key, v, allowed);
    return x;
}

uint64_t integer(const std::string &key, const std::string &v, double hi,
                 const std::string &allowed)
{
    const double x = number(key, v, 0, hi, allowed);
    if (x != std::floor(x))
        bad(key, v, allowed);
    return static_cast<uint64_t>(x);
}

void add_ids(BusFaultSpec &s, const std::string &v)
{
    size_t a = 0;
    for (;;) {
        const size_t b = v.find('/', a);
        const std::string c = v.substr(a, b == std::string::npos ? std::string::npos : b - a);
        bool found = false;
        for (const IdClass &k : kClasses)
            if (c == k.name) {
                s.ids.push_back(k.id);
                s.id_masks.push_back(k.mask);
                found = true;
            }
        if (!found) {
            char *end = nullptr;
            const unsigned long id = std::strtoul(c.c_str(), &end, 16);
            if (c.size() < 3 || c.compare(0, 2, "0x") != 0 || *end != '\0' || id > TS_CAN_EFF_MASK)
                bad("ids", c, kIdNames);
            s.ids.push_back(static_cast<uint32_t>(id));
            s.id_masks.push_back(TS_CAN_EFF_MASK);
        }
        if (b == std::string::npos)
            break;
        a = b + 1;
    }
}

} // namespace

BusFaultSpec parse_bus_fault(const std::string &spec)
{
    BusFaultSpec s;
    const std::string p01 = "a probability in [0, 1]";
    size_t a = 0;
    while (a <= spec.size()) {
        const size_t b = spec.find(',', a);
        const std::string item = spec.substr(a, b == std::string::npos ? std::string::npos : b - a);
        const size_t eq = item.find('=');
        const std::string k = item.substr(0, eq),
                          v = eq == std::string::npos ? "" : item.substr(eq + 1);
        if (eq == std::string::npos)
            throw ConfigError("--bus-fault: '" + item +
                              "': expected KEY=VALUE with KEY drop, corrupt, dup, seed, dir, ids "
                              "or from");
        if (k == "drop")
            s.drop = number(k, v, 0, 1, p01);
        else if (k == "corrupt")
            s.corrupt = number(k, v, 0, 1, p01);
        else if (k == "dup")
            s.dup = number(k, v, 0, 1, p01);
        else if (k == "seed")
            s.seed = integer(k, v, 4294967295.0, "an integer in [0, 4294967295]");
        else if (k == "from")
            s.from_frame = integer(k, v, 1e9, "a frame number in [0, 1000000000]");
        else if (k == "dir") {
            if (v != "sim" && v != "fsw" && v != "both")
                bad(k, v, "sim, fsw or both");
            s.from_sim = v != "fsw";
            s.from_fsw = v != "sim";
        } else if (k == "ids")
            add_ids(s, v);
        else
            throw ConfigError("--bus-fault: unknown key '" + k +
                              "' (drop, corrupt, dup, seed, dir, ids, from)");
        if (b == std::string::npos)
            break;
        a = b + 1;
    }
    return s;
}

BusFault::BusFault(const BusFaultSpec &spec)
    : spec_(spec), rng_drop_(spec.seed ^ 0x9E3779B97F4A7C15u),
      rng_corrupt_(spec.seed ^ 0x3C6EF372FE94F82Au), rng_dup_(spec.seed ^ 0xDAA66D2C7DDF743Fu)
{
}

ts_can_transport_t BusFault::wrap(const ts_can_transport_t &inner, unsigned end)
{
    End &e = ends_[end & 1u];
    e.self = this;
    e.end = end & 1u;
    e.inner = inner;
    return ts_can_transport_t{&e, &BusFault::send, &BusFault::recv, inner.stats};
}

bool BusFault::selected(const End &e, const ts_can_frame_t &f) const
{
    if (!(e.end == 0 ? spec_.from_sim : spec_.from_fsw) || frame_ < spec_.from_frame)
        return false;
    if (spec_.ids.empty())
        return true;
    for (size_t i = 0; i < spec_.ids.size(); i++)
        if ((f.id & spec_.id_masks[i]) == spec_.ids[i])
            return true;
    return false;
}

ts_status_t BusFault::send(void *ctx, const ts_can_frame_t *f)
{
    End &e = *static_cast<End *>(ctx);
    BusFault &b = *e.self;
    if (e.end == 0 && f->id == TS_CAN_ID_TIME) { // the simulator opens lockstep frame b.frame_
        b.frame_ += b.started_ ? 1 : 0;
        b.started_ = true;
    }
    if (!b.selected(e, *f))
        return e.inner.send(e.inner.ctx, f);
    e.seen++;
    // one draw per stream and judged frame, whatever the outcome: reproducible per fault
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const double r_drop = u(b.rng_drop_), r_corrupt = u(b.rng_corrupt_), r_dup = u(b.rng_dup_);
    const uint64_t bit = b.rng_corrupt_();
    if (r_drop < b.spec_.drop) {
        e.dropped++;
        return TS_OK; // lost on the wire: the sender cannot know
    }
    if (r_corrupt < b.spec_.corrupt && f->dlc > 0) {
        ts_can_frame_t g = *f;
        const unsigned k = static_cast<unsigned>(bit % (8u * f->dlc));
        g.data[k / 8u] = static_cast<uint8_t>(g.data[k / 8u] ^ (1u << (k % 8u)));
        e.corrupted++;
        return e.inner.send(e.inner.ctx, &g);
    }
    const ts_status_t st = e.inner.send(e.inner.ctx, f);
    if (st == TS_OK && r_dup < b.spec_.dup) {
        e.duplicated++;
        return e.inner.send(e.inner.ctx, f);
    }
    return st;
}

ts_status_t BusFault::recv(void *ctx, ts_can_frame_t *f, int64_t timeout_us)
{
    End &e = *static_cast<End *>(ctx);
    return e.inner.recv(e.inner.ctx, f, timeout_us);
}

void BusFault::summary(Summary &sum) const
{
    const char *who[2] = {"sim", "fsw"};
    for (unsigned i = 0; i < 2u; i++) {
        const std::string p = std::string("bus_fault.") + who[i] + "_";
        sum.num(p + "frames_judged", ends_[i].seen);
        sum.num(p + "dropped", ends_[i].dropped);
        sum.num(p + "corrupted", ends_[i].corrupted);
        sum.num(p + "duplicated", ends_[i].duplicated);
    }
    sum.num("bus_fault.seed", static_cast<double>(spec_.seed));
}

} // namespace tsim
