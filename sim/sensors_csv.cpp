// sensors.csv writer and reader, driven by one column table so both stay in step.
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstdio>
#include <cstring>

#include "sensors_csv.hpp"

namespace tsim
{

namespace
{

enum class K { B, I64, U16, U8, D };
struct Col {
    std::string name;
    K kind;
    size_t off;
};

#define C_(name, kind, member)                                                                     \
    Col                                                                                            \
    {                                                                                              \
        name, kind, offsetof(ts_sensors_t, member)                                                 \
    }

std::vector<Col> make_cols()
{
    std::vector<Col> c = {
        C_("sun2.valid", K::B, sun2.valid),
        C_("sun2.t_us", K::I64, sun2.t_us),
        C_("sun2.k1", K::U16, sun2.k1),
        C_("sun2.k2", K::U16, sun2.k2),
        C_("sun2.alpha_rad", K::D, sun2.alpha_rad),
        C_("sun2.beta_rad", K::D, sun2.beta_rad),
        C_("sun2.s_body_x", K::D, sun2.s_body[0]),
        C_("sun2.s_body_y", K::D, sun2.s_body[1]),
        C_("sun2.s_body_z", K::D, sun2.s_body[2]),
        C_("dss.valid", K::B, dss.valid),
        C_("dss.crossing", K::B, dss.crossing),
        C_("dss.t_crossing_us", K::I64, dss.t_crossing_us),
        C_("dss.aspect_code", K::U16, dss.aspect_code),
        C_("dss.toggle_bit", K::U8, dss.toggle_bit),
        C_("mag.valid", K::B, mag.valid),
        C_("mag.t_us", K::I64, mag.t_us),
        C_("mag.b_body_x_nT", K::D, mag.b_body_nT[0]),
        C_("mag.b_body_y_nT", K::D, mag.b_body_nT[1]),
        C_("mag.b_body_z_nT", K::D, mag.b_body_nT[2]),
        C_("gyro.n", K::U8, gyro.n),
        C_("gyro.t_us", K::I64, gyro.t_us),
    };
    static const char *const xyz[3] = {"x", "y", "z"};
    for (size_t i = 0; i < TS_MAX_GYROS; i++) {
        std::string p = "gyro" + std::to_string(i);
        c.push_back({p + ".valid", K::B, offsetof(ts_sensors_t, gyro.valid) + i * sizeof(bool)});
        c.push_back({p + ".rate_radps", K::D,
                     offsetof(ts_sensors_t, gyro.rate_radps) + i * sizeof(double)});
    }
    for (const Col &x :
         {C_("star.valid", K::B, star.valid), C_("star.t_us", K::I64, star.t_us),
          C_("star.q0", K::D, star.q_body_eci[0]), C_("star.q1", K::D, star.q_body_eci[1]),
          C_("star.q2", K::D, star.q_body_eci[2]), C_("star.q3", K::D, star.q_body_eci[3]),
          C_("wheels.valid", K::B, wheels.valid), C_("wheels.n", K::U8, wheels.n)})
        c.push_back(x);
    for (size_t i = 0; i < TS_MAX_WHEELS; i++)
        c.push_back({"wheel" + std::to_string(i) + ".speed_radps", K::D,
                     offsetof(ts_sensors_t, wheels.speed_radps) + i * sizeof(double)});
    for (const Col &x :
         {C_("ref.sun_valid", K::B, ref.sun_valid), C_("ref.field_valid", K::B, ref.field_valid),
          C_("ref.pos_valid", K::B, ref.pos_valid)})
        c.push_back(x);
    for (size_t j = 0; j < 3; j++) {
        c.push_back({std::string("ref.sun_eci_") + xyz[j], K::D,
                     offsetof(ts_sensors_t, ref.sun_eci) + j * sizeof(double)});
        c.push_back({std::string("ref.b_eci_") + xyz[j] + "_nT", K::D,
                     offsetof(ts_sensors_t, ref.b_eci_nT) + j * sizeof(double)});
        c.push_back({std::string("ref.r_eci_") + xyz[j] + "_km", K::D,
                     offsetof(ts_sensors_t, ref.r_eci_km) + j * sizeof(double)});
    }
    return c;
}
#undef C_

const std::vector<Col> &cols()
{
    static const std::vector<Col> c = make_cols();
    return c;
}

std::string fmt(const ts_sensors_t &s, const Col &c)
{
    const auto *p = reinterpret_cast<const unsigned char *>(&s) + c.off;
    char b[40];
    switch (c.kind) {
    case K::B: {
        bool v;
        std::memcpy(&v, p, sizeof v);
        return v ? "1" : "0";
    }
    case K::I64: {
        int64_t v;
        std::memcpy(&v, p, sizeof v);
        std::snprintf(b, sizeof b, "%lld", static_cast<long long>(v));
        return b;
    }
    case K::U16: {
        uint16_t v;
        std::memcpy(&v, p, sizeof v);
        return std::to_string(v);
    }
    case K::U8: {
        uint8_t v;
        std::memcpy(&v, p, sizeof v);
        return std::to_string(v);
    }
    case K::D: {
        double v;
        std::memcpy(&v, p, sizeof v);
        std::snprintf(b, sizeof b, "%.17g", v);
        return b;
    }
    }
    return "";
}

bool put(ts_sensors_t &s, const Col &c, const std::string &v)
{
    auto *p = reinterpret_cast<unsigned char *>(&s) + c.off;
    char *end = nullptr;
    errno = 0;
    if (c.kind == K::D) {
        double d = std::strtod(v.c_str(), &end);
        if (errno || *end || !std::isfinite(d))
            return false;
        std::memcpy(p, &d, sizeof d);
        return true;
    }
    long long i = std::strtoll(v.c_str(), &end, 10);
    if (errno || *end)
        return false;
    switch (c.kind) {
    case K::B: {
        if (i != 0 && i != 1)
            return false;
        bool b = i != 0;
        std::memcpy(p, &b, sizeof b);
        return true;
    }
    case K::I64: {
        int64_t x = i;
        std::memcpy(p, &x, sizeof x);
        return true;
    }
    case K::U16: {
        if (i < 0 || i > 65535)
            return false;
        auto x = static_cast<uint16_t>(i);
        std::memcpy(p, &x, sizeof x);
        return true;
    }
    case K::U8: {
        if (i < 0 || i > 255)
            return false;
        auto x = static_cast<uint8_t>(i);
        std::memcpy(p, &x, sizeof x);
        return true;
    }
    case K::D:
        break;
    }
    return false;
}

// Columns written by older simulators and no longer part of the sample: read and ignored, so a
// recorded stream still replays. gyro<i>.axis_x/_y/_z: the gyro mounting axes (configuration,
// out of ts_sensors_t since issue 20; the application takes them as parameters).
bool retired_column(const std::string &h)
{
    for (size_t i = 0; i < TS_MAX_GYROS; i++)
        for (const char *ax : {"x", "y", "z"})
            if (h == "gyro" + std::to_string(i) + ".axis_" + ax)
                return true;
    return false;
}

} // namespace

std::vector<std::string> csv_split(const std::string &line)
{
    std::vector<std::string> out;
    std::string cur;
    for (char ch : line) {
        if (ch == ',') {
            out.push_back(cur);
            cur.clear();
        } else if (ch != '\r' && ch != '\n')
            cur += ch;
    }
    out.push_back(cur);
    return out;
}

std::string sensors_csv_header()
{
    std::string h = "t_us";
    for (const auto &c : cols())
        h += "," + c.name;
    return h;
}

std::string sensors_csv_row(ts_time_us_t t_us, const ts_sensors_t &s)
{
    std::string r = std::to_string(static_cast<long long>(t_us));
    for (const auto &c : cols())
        r += "," + fmt(s, c);
    return r;
}

void sensors_csv_parse(const std::vector<std::string> &header, const std::string &row,
                       ts_time_us_t &t_us, ts_sensors_t &s, const std::string &where)
{
    std::memset(&s, 0, sizeof s);
    auto cells = csv_split(row);
    if (cells.size() != header.size())
        throw ConfigError(where + ": " + std::to_string(cells.size()) + " cells, header has " +
                          std::to_string(header.size()));
    bool have_t = false;
    for (size_t i = 0; i < header.size(); i++) {
        const std::string &h = header[i], &v = cells[i];
        if (h == "t_us") {
            char *end = nullptr;
            t_us = std::strtoll(v.c_str(), &end, 10);
            if (v.empty() || *end)
                throw ConfigError(where + ": bad t_us '" + v + "'");
            have_t = true;
            continue;
        }
        const Col *c = nullptr;
        for (const auto &x : cols())
            if (x.name == h)
                c = &x;
        if (!c && retired_column(h))
            continue;
        if (!c)
            throw ConfigError(where + ": unknown column '" + h + "'");
        if (!v.empty() && !put(s, *c, v))
            throw ConfigError(where + ": column '" + h + "': bad value '" + v + "'");
    }
    if (!have_t)
        throw ConfigError(where + ": no t_us column");
}

void fsw_csv_header(FILE *f, const std::vector<ts_tm_field_t> &fields)
{
    std::fprintf(f, "t_us");
    for (const auto &x : fields)
        std::fprintf(f, ",%s", x.name);
    for (int i = 0; i < TS_MAX_COILS; i++)
        std::fprintf(f, ",act.coil%d_dipole_Am2,act.coil%d_on", i, i);
    for (int i = 0; i < TS_MAX_WHEELS; i++)
        std::fprintf(f, ",act.wheel%d_torque_Nm", i);
    std::fprintf(f, ",act.ts_pulse_armed,act.ts_pulse_t_us,act.ts_pulse_extrapolating,"
                    "act.float_caged,act.spring_on,act.boom_deploy\n");
}

namespace
{
// ",%.17g" of v: std::to_chars with chars_format::general and precision 17 is defined as printf's
// %.17g in the "C" locale (the same characters, issue 14: the fields row was 5 % of the spinner's
// instructions in glibc's printf); not-finite values keep printf's spelling.
void put_g17(FILE *f, double v)
{
    if (!std::isfinite(v)) {
        std::fprintf(f, ",%.17g", v);
        return;
    }
    char b[40];
    b[0] = ',';
    const auto r = std::to_chars(b + 1, b + sizeof b, v, std::chars_format::general, 17);
    std::fwrite(b, 1, static_cast<size_t>(r.ptr - b), f);
}
} // namespace

void fsw_csv_row(FILE *f, ts_time_us_t t_us, const std::vector<ts_tm_field_t> &fields,
                 const ts_actuators_t &act)
{
    std::fprintf(f, "%lld", static_cast<long long>(t_us));
    for (const auto &x : fields)
        put_g17(f, x.value);
    for (int i = 0; i < TS_MAX_COILS; i++) {
        put_g17(f, act.coil_dipole_Am2[i]);
        std::fputs(act.coil_on[i] ? ",1" : ",0", f);
    }
    for (int i = 0; i < TS_MAX_WHEELS; i++)
        put_g17(f, act.wheel_torque_Nm[i]);
    std::fprintf(f, ",%d,%lld,%d,%d,%d,%d\n", act.ts_pulse_armed ? 1 : 0,
                 static_cast<long long>(act.ts_pulse_t_us), act.ts_pulse_extrapolating ? 1 : 0,
                 act.float_caged ? 1 : 0, act.spring_on ? 1 : 0, act.boom_deploy ? 1 : 0);
}

} // namespace tsim
