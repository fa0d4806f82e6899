/*
 * The FMI 2.0 logger callback of uavtrack-master (src/fmu/ffi.rs).
 *
 * fmi2CallbackLogger is C-variadic (a printf format and its arguments), and stable Rust
 * cannot define a variadic function. This function formats the message with vsnprintf
 * and hands the finished string to the Rust sink whose pointer is the first member of the
 * component environment the master gave to fmi2Instantiate.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

/* The head of the master's (Rust, #[repr(C)]) environment: the sink comes first. */
typedef struct {
    void (*sink)(void *env, const char *instance_name, unsigned int status,
                 const char *category, const char *message);
} uavtrack_fmi2_env;

void uavtrack_fmi2_logger(void *component_environment, const char *instance_name,
                          unsigned int status, const char *category, const char *format,
                          ...) {
    uavtrack_fmi2_env *env = (uavtrack_fmi2_env *)component_environment;
    if (env == NULL || env->sink == NULL) {
        return;
    }
    if (format == NULL) {
        env->sink(env, instance_name, status, category, "");
        return;
    }
    char small[512];
    va_list args;
    va_start(args, format);
    int n = vsnprintf(small, sizeof small, format, args);
    va_end(args);
    if (n < 0) {
        /* An encoding error: keep the unformatted text rather than lose the message. */
        env->sink(env, instance_name, status, category, format);
        return;
    }
    if ((size_t)n < sizeof small) {
        env->sink(env, instance_name, status, category, small);
        return;
    }
    char *large = malloc((size_t)n + 1);
    if (large == NULL) {
        /* Out of memory: the truncated text is better than nothing. */
        env->sink(env, instance_name, status, category, small);
        return;
    }
    va_start(args, format);
    vsnprintf(large, (size_t)n + 1, format, args);
    va_end(args);
    env->sink(env, instance_name, status, category, large);
    free(large);
}
