/*
 * Variadic fmi2CallbackLogger of the FMI API fuzzer (stable Rust cannot define a C-variadic function).
 * It formats the printf-style message and hands it to the Rust sink `fuzz_log_sink` (src/exec.rs), which
 * checks what the FMU passed (a non-NULL category, a valid status) and counts the message.
 *
 * Not the importer's shim (harness/engine/src/fmi/logger.c), on purpose: that one drops a record whose
 * componentEnvironment is NULL and turns a NULL message into "", which is right for an importer and hides
 * exactly the FMU faults this oracle must see. Here everything reaches the sink as the FMU passed it.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

void fuzz_log_sink(void *env, const char *instance_name, int status, const char *category, const char *message);

void fuzz_fmi2_logger(void *env, const char *instance_name, int status, const char *category,
                      const char *message, ...) {
    char stack_buf[512];
    char *buf = stack_buf;
    va_list ap;
    int n;

    if (message == NULL) {
        fuzz_log_sink(env, instance_name, status, category, NULL);
        return;
    }
    va_start(ap, message);
    n = vsnprintf(stack_buf, sizeof stack_buf, message, ap);
    va_end(ap);
    if (n < 0) {
        fuzz_log_sink(env, instance_name, status, category, message);
        return;
    }
    if ((size_t)n >= sizeof stack_buf) {
        char *heap_buf = (char *)malloc((size_t)n + 1);
        if (heap_buf != NULL) {
            va_start(ap, message);
            vsnprintf(heap_buf, (size_t)n + 1, message, ap);
            va_end(ap);
            buf = heap_buf;
        }
    }
    fuzz_log_sink(env, instance_name, status, category, buf);
    if (buf != stack_buf) {
        free(buf);
    }
}

void *fuzz_fmi2_calloc(size_t nobj, size_t size) {
    return calloc(nobj, size);
}

void fuzz_fmi2_free(void *obj) {
    free(obj);
}
