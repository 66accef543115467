/* Platform services used by flight images and target benchmarks (implemented per platform in
 * src/port/). Algorithms never call these: only mains, benchmarks and the platform loop do. */
#ifndef TOPSPIN_PORT_H
#define TOPSPIN_PORT_H

#include <stdint.h>

/* Write a NUL-terminated string to the debug console (semihosting on Cortex-M, stdout on host). */
void tsp_puts(const char *s);
/* Write "key=value\n" with an unsigned or a hexadecimal value (no printf in the flight image). */
void tsp_put_kv_u32(const char *key, uint32_t v);
void tsp_put_kv_hex(const char *key, uint32_t v);
/* Terminate the run with an exit status (QEMU's exit code on Cortex-M). */
void tsp_exit(int status) __attribute__((noreturn));
/* Free-running count of executed instructions since tsp_icount_start(), valid when QEMU runs with
 * -icount shift=0 (SysTick at 25 MHz advances once per 40 instructions: resolution 40). On the
 * host it returns 0. Differences of reads are exact (modulo 2^32) when consecutive reads are less
 * than 2^24 ticks (671 M instructions) apart. */
void tsp_icount_start(void);
uint32_t tsp_icount_read(void);
/* Deepest stack address touched so far, from a painted stack (Cortex-M); 0 on the host. */
uint32_t tsp_stack_used_bytes(void);

#endif
