/* Host implementation of the platform services (stdout console, process exit, no counters). */
#include <inttypes.h>
#include <stdio.h>
#include <stdlib.h>
#include "topspin/port.h"

void tsp_puts(const char *s)
{
    (void)fputs(s, stdout);
}

void tsp_put_kv_u32(const char *key, uint32_t v)
{
    (void)printf("%s=%" PRIu32 "\n", key, v);
}

void tsp_put_kv_hex(const char *key, uint32_t v)
{
    (void)printf("%s=%08" PRIx32 "\n", key, v);
}

void tsp_exit(int status)
{
    (void)fflush(stdout);
    exit(status);
}

void tsp_icount_start(void) {}

uint32_t tsp_icount_read(void)
{
    return 0;
}

uint32_t tsp_stack_used_bytes(void)
{
    return 0;
}
