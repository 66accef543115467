/* Shared pieces of the libFuzzer targets (docs/fuzz.md): an input reader, property checks that
 * abort (libFuzzer then saves the input as a crash reproducer), and the application helpers. */
#ifndef TS_FUZZ_COMMON_H
#define TS_FUZZ_COMMON_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include "topspin/app.h"
#include "topspin/bus.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

/* The fuzz input, read front to back; past its end every read returns zeros. */
typedef struct {
    const uint8_t *p;
    size_t n, k;
} fz_in_t;

bool fz_more(const fz_in_t *in);
uint8_t fz_u8(fz_in_t *in);
uint16_t fz_u16(fz_in_t *in);
uint32_t fz_u32(fz_in_t *in);
uint64_t fz_u64(fz_in_t *in);
double fz_f64(fz_in_t *in); /* any bit pattern: NaN, inf, subnormals included */
void fz_bytes(fz_in_t *in, uint8_t *dst, size_t n);

/* A property failed: print it and abort (a crash for libFuzzer). */
void fz_fail(const char *what, const char *file, int line);
#define FZ_CHECK(cond)                                                                             \
    do {                                                                                           \
        if (!(cond))                                                                               \
            fz_fail(#cond, __FILE__, __LINE__);                                                    \
    } while (0)

/* Application state block big enough for every registered application (checked). */
#define FZ_APP_MEM (1u << 20)
extern unsigned char *const fz_app_mem;
/* The application picked by one input byte. */
const ts_app_ops_t *fz_pick_app(fz_in_t *in);
/* A sensor frame of any sensor message in the table with arbitrary signal bits. */
void fz_sensor_frame(fz_in_t *in, ts_can_frame_t *f);
/* Actuator commands of the application are finite (property). */
void fz_check_actuators(const ts_app_ops_t *app, const void *mem);
/* Parameters from the input: keys are short strings taken from it (libFuzzer learns the keys
 * from the comparisons), 1..key_mod characters (a length byte modulo key_mod, plus 1), values any
 * f64. Returns how many (<= max), keys stored in text. app_tc reads keys up to 32 characters (the
 * longest application key, rosat.unload_inhibit_shadow, has 27; its corpus was rewritten for it
 * by tools/fuzz_seeds_app_tc.py); fsw_node keeps 24, the length its corpus was written with. */
#define FZ_APP_TC_KEY_MOD 32
#define FZ_FSW_NODE_KEY_MOD 24
size_t fz_params(fz_in_t *in, ts_app_param_t *p, size_t max, char *text, size_t text_cap,
                 size_t key_mod);
/* One telecommand with an opcode in or near the ranges the executive and applications use. */
void fz_tc(fz_in_t *in, ts_tc_t *tc);

#endif
