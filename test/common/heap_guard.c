/* Linked into every flight unit test with
 * -Wl,--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=free: any heap call from the statically
 * linked flight code lands here and aborts the suite. (Shared libraries such as CUnit and libc keep
 * their own, unwrapped, allocator.) */
#include <stdio.h>
#include <stdlib.h>

void *__wrap_malloc(size_t n);
void *__wrap_calloc(size_t n, size_t m);
void *__wrap_realloc(void *p, size_t n);
void __wrap_free(void *p);

static void heap_violation(const char *fn)
{
    fprintf(stderr, "FATAL: flight code called %s(): the flight code must not use the heap\n", fn);
    abort();
}

void *__wrap_malloc(size_t n)
{
    (void)n;
    heap_violation("malloc");
    return NULL;
}

void *__wrap_calloc(size_t n, size_t m)
{
    (void)n;
    (void)m;
    heap_violation("calloc");
    return NULL;
}

void *__wrap_realloc(void *p, size_t n)
{
    (void)p;
    (void)n;
    heap_violation("realloc");
    return NULL;
}

void __wrap_free(void *p)
{
    (void)p;
    heap_violation("free");
}
