// topspin-truth: the simulator's truth environment at given times and positions, for the
// reference tests (test/py/test_sim_truth_refs.py) and for users who want to check it.
//
// topspin-truth [--ut1-utc S] [--xp ARCSEC] [--yp ARCSEC] [--node S] < requests
// One request per line (t_us = onboard time, TT microseconds since J2000; km, km/s, nT):
//   field DEG YEAR X Y Z        IGRF-14 (GeographicLib) at ITRS position, ITRS components
//   year T_US                   decimal year (UTC, IGRF convention)
//   c2t T_US                    GCRS -> ITRS matrix, 9 numbers row by row (interpolated nodes)
//   c2t_exact T_US              the same from eraC2t06a at T_US
//   sun T_US X Y Z VX VY VZ     apparent Sun direction from a spacecraft at (GCRS) r, v
//   sun_geo T_US                apparent geocentric Sun, km
//   sun_geom T_US               geometric geocentric Sun, km (interpolated; _exact: at T_US)
//   moon T_US                   geometric geocentric Moon, km (interpolated; _exact: at T_US)
// Each answer is one line of numbers (%.17g); a bad request gets "error: ..." and exit status 1
// at the end.
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>

#include "truth.hpp"

using namespace tsim;

namespace
{
void put(const Vec3 &v)
{
    std::printf("%.17g %.17g %.17g\n", v.x(), v.y(), v.z());
}
void put(const Mat3 &m)
{
    for (int i = 0; i < 9; i++)
        std::printf("%.17g%c", m(i / 3, i % 3), i == 8 ? '\n' : ' ');
}
} // namespace

int main(int argc, char **argv)
{
    EopConfig c;
    for (int i = 1; i < argc; i++) {
        double *dst = nullptr;
        if (!std::strcmp(argv[i], "--ut1-utc"))
            dst = &c.ut1_utc_s;
        else if (!std::strcmp(argv[i], "--xp"))
            dst = &c.xp_arcsec;
        else if (!std::strcmp(argv[i], "--yp"))
            dst = &c.yp_arcsec;
        else if (!std::strcmp(argv[i], "--node"))
            dst = &c.node_s;
        if (!dst || i + 1 >= argc) {
            std::fprintf(stderr, "usage: topspin-truth [--ut1-utc S] [--xp ARCSEC] [--yp ARCSEC] "
                                 "[--node S] < requests\n");
            return 2;
        }
        *dst = std::atof(argv[++i]);
    }
    int rc = 0;
    try {
        const EarthOrientation eo(c);
        std::string line;
        while (std::getline(std::cin, line)) {
            std::istringstream in(line);
            std::string op;
            long long t = 0;
            if (!(in >> op))
                continue;
            if (op == "field") {
                int deg;
                double y;
                Vec3 r;
                if (in >> deg >> y >> r.x() >> r.y() >> r.z()) {
                    put(truth_field(deg).itrs_nT(y, r));
                    continue;
                }
            } else if (!(in >> t)) {
            } else if (op == "year") {
                std::printf("%.17g\n", decimal_year_utc(t));
                continue;
            } else if (op == "c2t") {
                put(eo.itrs_from_gcrs(t));
                continue;
            } else if (op == "c2t_exact") {
                put(eo.itrs_from_gcrs_exact(t));
                continue;
            } else if (op == "sun") {
                Vec3 r, v;
                if (in >> r.x() >> r.y() >> r.z() >> v.x() >> v.y() >> v.z()) {
                    put(sun_apparent_unit(t, r, v));
                    continue;
                }
            } else if (op == "sun_geo") {
                put(sun_apparent_geo_km(t));
                continue;
            } else if (op == "sun_geom") {
                put(sun_geo_km(t));
                continue;
            } else if (op == "sun_geom_exact") {
                put(sun_geo_km_exact(t));
                continue;
            } else if (op == "moon") {
                put(moon_geo_km(t));
                continue;
            } else if (op == "moon_exact") {
                put(moon_geo_km_exact(t));
                continue;
            }
            std::printf("error: bad request '%s'\n", line.c_str());
            rc = 1;
        }
    } catch (const ConfigError &e) {
        std::fprintf(stderr, "topspin-truth: %s\n", e.what());
        return 1;
    }
    return rc;
}
