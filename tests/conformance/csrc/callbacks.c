/* The master's callbacks of the conformance suite, in C because FMI 2.0's
 * logger is variadic and stable Rust cannot define a variadic function.
 *
 * conformance_logger is a real `void logger(env, name, status, category,
 * message, ...)`: it formats with vsnprintf exactly as a C master does (so a
 * message passed with a format that does not match its arguments is
 * formatted wrongly here too, and valgrind sees the va_list reads), then hands
 * the formatted text and the raw format string to the Rust sink named in the
 * componentEnvironment.
 *
 * The memory callbacks count their calls: an FMU that declares
 * canNotUseMemoryManagementFunctions="true" must never call them. */

#include <stdarg.h>
#include <stdatomic.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*conformance_sink)(void *ctx, const char *instance, int status,
                                 const char *category, const char *format,
                                 const char *text);

/* What the suite passes as fmi2ComponentEnvironment. */
typedef struct {
    conformance_sink sink;
    void *ctx;
} conformance_env;

void conformance_logger(void *env, const char *instance, int status,
                        const char *category, const char *message, ...) {
    char stack[2048];
    char *heap = NULL;
    const char *text = stack;
    va_list ap, again;
    va_start(ap, message);
    va_copy(again, ap);
    int n = message ? vsnprintf(stack, sizeof stack, message, ap) : -1;
    if (n < 0) {
        text = "(conformance_logger: no format or vsnprintf failed)";
    } else if ((size_t)n >= sizeof stack) {
        heap = malloc((size_t)n + 1);
        if (heap) {
            vsnprintf(heap, (size_t)n + 1, message, again);
            text = heap;
        }
    }
    va_end(again);
    va_end(ap);
    const conformance_env *e = env;
    if (e && e->sink) {
        e->sink(e->ctx, instance, status, category, message, text);
    }
    free(heap);
}

static atomic_long allocate_calls;
static atomic_long free_calls;
static atomic_long step_finished_calls;

void *conformance_allocate(size_t n, size_t size) {
    atomic_fetch_add(&allocate_calls, 1);
    return calloc(n, size);
}

void conformance_free(void *p) {
    atomic_fetch_add(&free_calls, 1);
    free(p);
}

void conformance_step_finished(void *env, int status) {
    (void)env;
    (void)status;
    atomic_fetch_add(&step_finished_calls, 1);
}

long conformance_allocate_calls(void) { return atomic_load(&allocate_calls); }
long conformance_free_calls(void) { return atomic_load(&free_calls); }
long conformance_step_finished_calls(void) { return atomic_load(&step_finished_calls); }
