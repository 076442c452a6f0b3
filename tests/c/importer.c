/* A C importer, compiled against the standard's fmi2Functions.h AND the header cbindgen
 * generates from the Rust exports (a declaration that differs is a compile error). It
 * loads an unpacked FMU with dlopen and steps it the way C importers do.
 *
 * usage: importer <unpacked dir> <modelIdentifier> <guid> <output vr> <input vr> <steps> <h>
 * (value references as the caller read them from modelDescription.xml)
 */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "fmi2_exports.h"

static int messages = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    va_list ap;
    va_start(ap, message);
    fprintf(stderr, "[%s %d %s] ", name, (int)status, category);
    vfprintf(stderr, message, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    messages += env == (void *)&messages;
}

#define LOAD(f)                                                         \
    f##TYPE *p_##f = (f##TYPE *)dlsym(lib, #f);                         \
    if (!p_##f) { fprintf(stderr, "missing symbol %s\n", #f); return 2; }

int main(int argc, char **argv) {
    if (argc != 8) { fprintf(stderr, "usage: %s dir id guid output_vr input_vr steps h\n", argv[0]); return 2; }
    const char *dir = argv[1], *id = argv[2], *guid = argv[3], *out = argv[4], *in = argv[5];
    int steps = atoi(argv[6]);
    double h = atof(argv[7]);
    char so[4096], uri[4200];
    snprintf(so, sizeof so, "%s/binaries/linux64/%s.so", dir, id);
    void *lib = dlopen(so, RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "dlopen: %s\n", dlerror()); return 2; }
    LOAD(fmi2GetVersion) LOAD(fmi2Instantiate) LOAD(fmi2SetupExperiment) LOAD(fmi2EnterInitializationMode)
    LOAD(fmi2ExitInitializationMode) LOAD(fmi2DoStep) LOAD(fmi2GetReal) LOAD(fmi2Terminate) LOAD(fmi2FreeInstance)
    LOAD(fmi2SetReal)
    if (strcmp(p_fmi2GetVersion(), fmi2Version) != 0) { fprintf(stderr, "version %s\n", p_fmi2GetVersion()); return 1; }

    /* file:// URI of the resources folder, percent-encoding everything but unreserved bytes. */
    char *u = uri + sprintf(uri, "file://");
    char res[4096];
    snprintf(res, sizeof res, "%s/resources", dir);
    for (const unsigned char *c = (const unsigned char *)res; *c; c++) {
        if ((*c >= 'a' && *c <= 'z') || (*c >= 'A' && *c <= 'Z') || (*c >= '0' && *c <= '9') || strchr("/-_.~", *c))
            *u++ = (char)*c;
        else
            u += sprintf(u, "%%%02X", *c);
    }
    *u = 0;

    fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, &messages};
    fmi2Component c = p_fmi2Instantiate("c-importer", fmi2CoSimulation, guid, uri, &cb, fmi2False, fmi2False);
    if (!c) { fprintf(stderr, "fmi2Instantiate failed\n"); return 1; }
    if (p_fmi2SetupExperiment(c, fmi2True, 1e-8, 0.0, fmi2False, 0.0) != fmi2OK) return 1;
    if (p_fmi2EnterInitializationMode(c) != fmi2OK) return 1;
    if (p_fmi2ExitInitializationMode(c) != fmi2OK) return 1;
    double t = 0.0;
    for (int k = 0; k < steps; k++) {
        if (p_fmi2DoStep(c, t, h, fmi2True) != fmi2OK) { fprintf(stderr, "fmi2DoStep failed at %g\n", t); return 1; }
        t += h;
    }
    /* A NaN input must be refused with a message through the logger's componentEnvironment. */
    fmi2ValueReference vr_u = (fmi2ValueReference)atoi(in);
    double nan = 0.0 / 0.0;
    fmi2Status s = p_fmi2SetReal(c, &vr_u, 1, &nan);
    fmi2ValueReference vr;
    double value;
    vr = (fmi2ValueReference)atoi(out);
    if (p_fmi2GetReal(c, &vr, 1, &value) != fmi2OK) return 1;
    printf("t=%.17g value=%.17g nan_status=%d messages=%d\n", t, value, (int)s, messages);
    p_fmi2Terminate(c);
    p_fmi2FreeInstance(c);
    dlclose(lib);
    return 0;
}
