/* Base layer: what every layer may use (status codes, onboard time, the byte codec and CRCs)
 * and the fixed capacities of the data pool, so that an algorithm sizes its arrays without
 * including the executive or the application that composes it. */
#ifndef TOPSPIN_BASE_H
#define TOPSPIN_BASE_H

#include "topspin/codec.h"
#include "topspin/status.h"
#include "topspin/time.h"

#define TS_MAX_GYROS 4  /* single-axis rate gyros in the data pool */
#define TS_MAX_WHEELS 4 /* reaction wheels */
#define TS_MAX_COILS 4  /* magnetic coils */

#endif
