/* The IGRF-14 tables, generated at build time by tools/igrf_gen.py from data/igrf/IGRF14.shc into
 * build/gen/igrf_table.c (mk/env.mk), compiled here so that the flight libraries pick them up. */
#include "igrf_internal.h"
#include "igrf_table.c" /* NOLINT(bugprone-suspicious-include): generated table */
