// Scoring of the flight environment models against the truth (issue 14): the simulator's truth
// does not use them (mk/truth.mk checks that with nm); this code, and only this code, evaluates
// them for comparison, through the flight's own reference layer (refs.h: IGRF degree, update
// period and extrapolation, Sun series, parallax, aberration) configured as the application
// configures it, at the truth position and time.
#ifndef TSIM_JUDGE_HPP
#define TSIM_JUDGE_HPP

#include <string>
#include <utility>
#include <vector>

#include "core.hpp"

extern "C" {
#include "topspin/refs.h"
}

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
    // The reference-layer configuration the application uses: INTERBALL (tos.field_degree,
    // default 8, every step; Sun series from the spacecraft, geometric), ROSAT (field_degree,
    // default 8, every 1 s extrapolated; apparent geocentric Sun every 10 s), USSP
    // (refs.field_degree, default 10; 0 = its tilted dipole, not judged); the others carry no
    // onboard model (SCD, demo): the flight library's best, degree 13 and the apparent Sun from
    // the spacecraft, every step.
    static ts_refs_config_t flight_refs_config(
        const std::string &app, const std::vector<std::pair<std::string, double>> &params);

  private:
    ts_refs_config_t cfg_{};
    ts_refs_state_t st_{};
    bool every_frame_ = false; // periods > 0: the layer is stepped every frame, as onboard
    long long every_us_ = 0, next_us_ = 0;
    bool started_ = false;
    long long n_field_ = 0, n_sun_ = 0;
    double field_nT_ = 0, field_deg_ = 0, field_rms_acc_ = 0, sun_deg_ = 0;
};

} // namespace tsim

#endif
