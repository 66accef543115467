/* Status codes returned by every Topspin flight function (module contract, ARCHITECTURE.md s2). */
#ifndef TOPSPIN_STATUS_H
#define TOPSPIN_STATUS_H

typedef enum {
    TS_OK = 0,
    TS_ERR_ARG,            /* null pointer or argument outside its documented domain */
    TS_ERR_RANGE,          /* value (config, telecommand parameter) outside its allowed range */
    TS_ERR_STATE,          /* call not allowed in the current state/mode */
    TS_ERR_FULL,           /* fixed-capacity container full: item refused, nothing overwritten */
    TS_ERR_EMPTY,          /* nothing to return */
    TS_ERR_SINGULAR,       /* matrix singular / vectors parallel: result not computed */
    TS_ERR_RANK,           /* least squares: rank deficient */
    TS_ERR_ILLCOND,        /* least squares: solved, but condition estimate above limit */
    TS_ERR_CRC,            /* checksum mismatch */
    TS_ERR_TIME,           /* time tag in the past or otherwise unusable */
    TS_ERR_DUPLICATE,      /* identical item already present */
    TS_ERR_INVALID_INPUT,  /* input flagged invalid or non-finite: previous state kept */
    TS_ERR_NOT_CONVERGED,  /* iteration did not converge */
    TS_ERR_UNKNOWN_OPCODE, /* telecommand opcode has no handler */
    TS_ERR_LIMIT,          /* a run-time monitor exceeded its limit (result still produced) */
    TS_STATUS_COUNT
} ts_status_t;

/* Short constant name for logs and telemetry decoders. */
const char *ts_status_name(ts_status_t s);

#endif
