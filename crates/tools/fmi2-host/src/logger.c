/* The importer's fmi2CallbackLogger: formats printf-style and forwards to Rust. */
#include <stdarg.h>
#include <stdio.h>

extern void fmi2_host_log(void *env, const char *instance, int status, const char *category, const char *message);

/* A logger that prints the format string as it is, as some importers' default loggers do
   (FMI.jl's): what an FMU passes as the message is what such a user reads. */
void fmi2_host_raw_logger(void *env, const char *instance, int status, const char *category, const char *fmt, ...) {
    fmi2_host_log(env, instance, status, category, fmt ? fmt : "(null format)");
}

void fmi2_host_logger(void *env, const char *instance, int status, const char *category, const char *fmt, ...) {
    char buf[8192];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt ? fmt : "(null format)", ap);
    va_end(ap);
    fmi2_host_log(env, instance, status, category, buf);
}
