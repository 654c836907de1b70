/*
 * Variadic fmi2CallbackLogger for the Rust FMI 2.0 importer (harness/src/fmi).
 *
 * Stable Rust can call a C-variadic function but cannot define one, so the logger that
 * is handed to fmi2Instantiate lives here. It formats the printf-style message with
 * vsnprintf and forwards the result to the Rust sink whose address is stored in the
 * first field of the per-instance environment struct (`LogEnv` in instance.rs, which is
 * #[repr(C)] and boxed, so its address is stable for the life of the instance).
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*harness_fmi2_sink_t)(void *env, const char *instance_name, int status,
                                    const char *category, const char *message);

/* Layout of the head of the Rust `LogEnv` struct. */
typedef struct {
    harness_fmi2_sink_t sink;
} harness_fmi2_env_head;

void harness_fmi2_logger(void *env, const char *instance_name, int status, const char *category,
                         const char *message, ...) {
    char stack_buf[1024];
    char *buf = stack_buf;
    va_list ap;
    int n;

    if (env == NULL) {
        return;
    }
    harness_fmi2_sink_t sink = ((harness_fmi2_env_head *)env)->sink;
    if (sink == NULL) {
        return;
    }
    if (message == NULL) {
        sink(env, instance_name, status, category, "");
        return;
    }

    va_start(ap, message);
    n = vsnprintf(stack_buf, sizeof stack_buf, message, ap);
    va_end(ap);
    if (n < 0) {
        /* Formatting failed: pass the raw format string on rather than losing the record. */
        sink(env, instance_name, status, category, message);
        return;
    }
    if ((size_t)n >= sizeof stack_buf) {
        char *heap_buf = (char *)malloc((size_t)n + 1);
        if (heap_buf != NULL) {
            va_start(ap, message);
            vsnprintf(heap_buf, (size_t)n + 1, message, ap);
            va_end(ap);
            buf = heap_buf;
        } /* else: keep the truncated stack copy */
    }
    sink(env, instance_name, status, category, buf);
    if (buf != stack_buf) {
        free(buf);
    }
}

/* Memory callbacks (FMI 2.0 requires calloc semantics for allocateMemory). */
void *harness_fmi2_calloc(size_t nobj, size_t size) {
    return calloc(nobj, size);
}

void harness_fmi2_free(void *obj) {
    free(obj);
}
