/* Strict number parsing for the command-line tools (issue 15), one helper for all of them:
 * the whole argument must be a number (strtod/strtol with an end check, no trailing text), finite
 * and inside [lo, hi]; otherwise the message names the option, the text and the allowed range,
 * e.g. "topspin-igrf: --geodetic LAT: 'north' is not a number in [-90, 90] deg".
 * Each tool sets ts_cli_prog to its name before parsing. */
#ifndef TS_CLI_NUM_H
#define TS_CLI_NUM_H

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static const char *ts_cli_prog = "topspin";

/* Number in [lo, hi] (unit: text appended to the message, may be ""). Returns 0 or -1. */
static inline int ts_cli_num(const char *opt, const char *s, double lo, double hi, const char *unit,
                             double *out)
{
    char *end = NULL;
    errno = 0;
    const double v = s ? strtod(s, &end) : 0.0;
    if (!s || end == s || *end != '\0' || errno == ERANGE || !isfinite(v) || v < lo || v > hi) {
        fprintf(stderr, "%s: %s: '%s' is not a number in [%.10g, %.10g]%s%s\n", ts_cli_prog, opt,
                s ? s : "(missing)", lo, hi, unit[0] ? " " : "", unit);
        return -1;
    }
    *out = v;
    return 0;
}

/* Integer (decimal) in [lo, hi]. Returns 0 or -1. */
static inline int ts_cli_int(const char *opt, const char *s, long lo, long hi, long *out)
{
    char *end = NULL;
    errno = 0;
    const long v = s ? strtol(s, &end, 10) : 0;
    if (!s || end == s || *end != '\0' || errno == ERANGE || v < lo || v > hi) {
        fprintf(stderr, "%s: %s: '%s' is not an integer in [%ld, %ld]\n", ts_cli_prog, opt,
                s ? s : "(missing)", lo, hi);
        return -1;
    }
    *out = v;
    return 0;
}

#endif
