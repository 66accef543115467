/* Internal interface between the GGACS sequencer and its monitors (not a public API). */
#ifndef TOPSPIN_GGACS_INTERNAL_H
#define TOPSPIN_GGACS_INTERNAL_H

#include "topspin/ggacs.h"

bool ts_ggacs_mag_ok(const ts_ggacs_input_t *in);
bool ts_ggacs_model_ok(const ts_ggacs_input_t *in);
void ts_ggacs_filters_reset(ts_ggacs_state_t *s);
void ts_ggacs_filters_update(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                             const double b_body_nT[3]);
void ts_ggacs_window_reset(ts_ggacs_state_t *s);
void ts_ggacs_window_add(ts_ggacs_state_t *s, const ts_ggacs_config_t *c, ts_time_us_t t_us,
                         double v);
double ts_ggacs_window_max(const ts_ggacs_state_t *s);

#endif
