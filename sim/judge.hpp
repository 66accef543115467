// Scoring of the flight environment models against the truth (issue 14): the simulator's truth
// does not use them (mk/truth.mk checks that with nm); this code, and only this code, evaluates
// them for comparison, the way the flight application uses them, at the truth position and time.
#ifndef TSIM_JUDGE_HPP
#define TSIM_JUDGE_HPP

#include <string>
#include <utility>
#include <vector>

#include "core.hpp"

namespace tsim
{

class FlightEnvJudge
{
  public:
    // app: fsw.app; params: the [fsw] entries; degree: env.flight_field_degree (0: the
    // application's own, see flight_field_degree()); interval_s: sampling (0: off).
    void configure(const std::string &app, const std::vector<std::pair<std::string, double>> &params,
                   int degree, double interval_s);
    void observe(const Env &e); // call every frame; samples every interval_s
    void summary(Summary &out) const;
    // The onboard IGRF degree the application uses (INTERBALL tos.field_degree, default 8;
    // ROSAT field_degree, default 8, 0 = none); 13 (the flight library's full model) for the
    // others, which carry no field model of their own (SCD, demo) or another one (USSP: the
    // GGACS dipole, not judged here).
    static int flight_field_degree(const std::string &app,
                                   const std::vector<std::pair<std::string, double>> &params);

  private:
    int degree_ = 13;
    bool geocentric_sun_ = false; // ROSAT: the geocentric ts_sun_eci direction as spacecraft->Sun
    long long every_us_ = 0, next_us_ = 0;
    bool started_ = false;
    long long n_field_ = 0, n_sun_ = 0;
    double field_nT_ = 0, field_deg_ = 0, field_rms_acc_ = 0, sun_deg_ = 0;
};

} // namespace tsim

#endif
