// Core helpers: quaternions in the flight convention, summary JSON, the model registry.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>

#include "core.hpp"

namespace tsim
{

Vec4 dcm_to_quat(const Mat3 &A)
{
    // Shepperd's method on the passive DCM; scalar part kept >= 0.
    const double tr = A.trace();
    const double d[4] = {tr, A(0, 0), A(1, 1), A(2, 2)};
    int k = static_cast<int>(std::max_element(d, d + 4) - d);
    Vec4 q;
    if (k == 0) {
        double s = 2.0 * std::sqrt(1.0 + tr);
        q << 0.25 * s, (A(1, 2) - A(2, 1)) / s, (A(2, 0) - A(0, 2)) / s, (A(0, 1) - A(1, 0)) / s;
    } else if (k == 1) {
        double s = 2.0 * std::sqrt(1.0 + 2.0 * A(0, 0) - tr);
        q << (A(1, 2) - A(2, 1)) / s, 0.25 * s, (A(0, 1) + A(1, 0)) / s, (A(2, 0) + A(0, 2)) / s;
    } else if (k == 2) {
        double s = 2.0 * std::sqrt(1.0 + 2.0 * A(1, 1) - tr);
        q << (A(2, 0) - A(0, 2)) / s, (A(0, 1) + A(1, 0)) / s, 0.25 * s, (A(1, 2) + A(2, 1)) / s;
    } else {
        double s = 2.0 * std::sqrt(1.0 + 2.0 * A(2, 2) - tr);
        q << (A(0, 1) - A(1, 0)) / s, (A(2, 0) + A(0, 2)) / s, (A(1, 2) + A(2, 1)) / s, 0.25 * s;
    }
    if (q[0] < 0)
        q = -q;
    return q.normalized();
}

Vec4 quat_conj(const Vec4 &q)
{
    return Vec4(q[0], -q[1], -q[2], -q[3]);
}

double quat_angle_between(const Vec4 &a, const Vec4 &b)
{
    double d = std::fabs(a.normalized().dot(b.normalized()));
    return 2.0 * std::acos(std::min(1.0, d));
}

Mat3 Attitude::A_body_eci() const
{
    return quat_to_dcm(q_body_eci);
}

const double *ObserveCtx::fsw_value(const char *name) const
{
    for (const auto &f : fsw)
        if (std::strcmp(f.name, name) == 0)
            return &f.value;
    return nullptr;
}

namespace
{
std::string json_escape(const std::string &s)
{
    std::string o = "\"";
    for (char c : s) {
        if (c == '"' || c == '\\')
            o += '\\', o += c;
        else if (static_cast<unsigned char>(c) < 0x20) {
            char b[8];
            std::snprintf(b, sizeof b, "\\u%04x", c);
            o += b;
        } else
            o += c;
    }
    return o + "\"";
}
} // namespace

void Summary::num(const std::string &k, double v)
{
    char b[40];
    if (std::isfinite(v))
        std::snprintf(b, sizeof b, "%.10g", v);
    else
        std::snprintf(b, sizeof b, "null");
    for (auto &it : items_)
        if (it.first == k) {
            it.second = b;
            return;
        }
    items_.push_back({k, b});
}

void Summary::sampled(const std::string &k, double v, long long n, const std::string &count_key)
{
    num(k, n > 0 ? v : std::nan(""));
    num(count_key, static_cast<double>(n));
}

void Summary::flag(const std::string &k, bool v)
{
    num(k, 0.0);
    for (auto &it : items_)
        if (it.first == k)
            it.second = v ? "true" : "false";
}

void Summary::str(const std::string &k, const std::string &v)
{
    for (auto &it : items_)
        if (it.first == k) {
            it.second = json_escape(v);
            return;
        }
    items_.push_back({k, json_escape(v)});
}

std::string Summary::json() const
{
    std::string o = "{\n";
    for (size_t i = 0; i < items_.size(); i++)
        o += "  " + json_escape(items_[i].first) + ": " + items_[i].second +
             (i + 1 < items_.size() ? ",\n" : "\n");
    return o + "}\n";
}

std::vector<ModelFactory> &model_registry()
{
    static std::vector<ModelFactory> reg; // filled by static registrars before main()
    return reg;
}

std::vector<std::unique_ptr<SimModel>> make_models()
{
    std::vector<std::unique_ptr<SimModel>> m;
    for (auto f : model_registry())
        m.push_back(f());
    std::sort(m.begin(), m.end(), [](const auto &a, const auto &b) {
        if (a->order() != b->order())
            return a->order() < b->order();
        return std::strcmp(a->name(), b->name()) < 0;
    });
    for (size_t i = 1; i < m.size(); i++)
        if (std::strcmp(m[i - 1]->name(), m[i]->name()) == 0)
            throw std::logic_error(std::string("two simulator models named ") + m[i]->name());
    return m;
}

} // namespace tsim
