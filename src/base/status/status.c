/* Names of status codes, for logs and telemetry decoders. */
#include "topspin/status.h"

const char *ts_status_name(ts_status_t s)
{
    static const char *const names[TS_STATUS_COUNT] = {"OK",
                                                       "ERR_ARG",
                                                       "ERR_RANGE",
                                                       "ERR_STATE",
                                                       "ERR_FULL",
                                                       "ERR_EMPTY",
                                                       "ERR_SINGULAR",
                                                       "ERR_RANK",
                                                       "ERR_ILLCOND",
                                                       "ERR_CRC",
                                                       "ERR_TIME",
                                                       "ERR_DUPLICATE",
                                                       "ERR_INVALID_INPUT",
                                                       "ERR_NOT_CONVERGED",
                                                       "ERR_UNKNOWN_OPCODE",
                                                       "ERR_LIMIT"};
    return ((unsigned)s < (unsigned)TS_STATUS_COUNT) ? names[s] : "UNKNOWN";
}
