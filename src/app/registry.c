/* The flight applications built into every image (one line per application). */
#include <string.h>
#include "topspin/app.h"

extern const ts_app_ops_t ts_app_demo_ops;
extern const ts_app_ops_t ts_app_busloop_ops;
extern const ts_app_ops_t ts_app_rosat_ops;
extern const ts_app_ops_t ts_app_scd_ops;
extern const ts_app_ops_t ts_app_interball_ops;
extern const ts_app_ops_t ts_app_ussp_ops;

/* One line per application, so that parallel additions merge cleanly. */
/* clang-format off */
const ts_app_ops_t *const ts_app_registry[] = {
    &ts_app_demo_ops,
    &ts_app_busloop_ops,
    &ts_app_rosat_ops,
    &ts_app_scd_ops,
    &ts_app_interball_ops,
    &ts_app_ussp_ops,
    NULL,
};
/* clang-format on */

const ts_app_ops_t *ts_app_find(const char *name)
{
    if (!name)
        return NULL;
    for (size_t i = 0; ts_app_registry[i]; i++)
        if (strcmp(ts_app_registry[i]->name, name) == 0)
            return ts_app_registry[i];
    return NULL;
}
