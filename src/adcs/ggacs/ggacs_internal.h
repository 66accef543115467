/* Internal interface between the GGACS sequencer and its monitors (not a public API). */
#ifndef TOPSPIN_GGACS_INTERNAL_H
#define TOPSPIN_GGACS_INTERNAL_H

#include "topspin/ggacs.h"

bool ggacs_mag_ok(const ggacs_input_t *in);
bool ggacs_model_ok(const ggacs_input_t *in);
void ggacs_filters_reset(ggacs_state_t *s);
void ggacs_filters_update(ggacs_state_t *s, const ggacs_config_t *c, ts_time_us_t t_us,
                          const double b_body_nT[3]);
void ggacs_window_reset(ggacs_state_t *s);
void ggacs_window_add(ggacs_state_t *s, const ggacs_config_t *c, ts_time_us_t t_us, double v);
double ggacs_window_max(const ggacs_state_t *s);

#endif
