/* The host's fmi2CallbackLogger (FMI 2.0 ch. 2.1.5): a real variadic C
 * function, which stable Rust cannot define. It formats `message` with its
 * arguments through vsnprintf, sized in a first pass so nothing is cut, and
 * hands the finished text to the Rust sink named in the environment. */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

typedef void (*agvsim_fmi2_sink)(void *environment, const char *instance_name, int status,
                                 const char *category, const char *message);

/* What componentEnvironment points to: the Rust side's LogTarget. */
typedef struct {
    agvsim_fmi2_sink sink;
    void *environment;
} agvsim_fmi2_log_target;

void agvsim_fmi2_format_logger(void *component_environment, const char *instance_name,
                               int status, const char *category, const char *message, ...) {
    const agvsim_fmi2_log_target *target = component_environment;
    if (target == NULL || target->sink == NULL) {
        return;
    }
    if (message == NULL) {
        target->sink(target->environment, instance_name, status, category, NULL);
        return;
    }
    va_list args, measure;
    va_start(args, message);
    va_copy(measure, args);
    int length = vsnprintf(NULL, 0, message, measure);
    va_end(measure);
    char *text = length < 0 ? NULL : malloc((size_t)length + 1);
    if (text == NULL) {
        /* An encoding error or no memory: the format is better than nothing. */
        va_end(args);
        target->sink(target->environment, instance_name, status, category, message);
        return;
    }
    vsnprintf(text, (size_t)length + 1, message, args);
    va_end(args);
    target->sink(target->environment, instance_name, status, category, text);
    free(text);
}
