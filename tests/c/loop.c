/* The paper's closed loop (plant + controller at a fixed communication step, reading u right
 * after setting the controller's inputs: the feedthrough sequence FMI 2.0 Co-Simulation forbids
 * and these FMUs tolerate, kept here as the lenient importer and as the FMI 2.0 twin of the FMI
 * 3.0 Event Mode loop tests/c/loop3.c)
 * run by a plain C importer against the standard's headers, on Linux (dlopen) and on
 * Windows (LoadLibrary; tested under wine). The same source on both platforms, so the
 * two binaries of each FMU can be compared number for number.
 *
 * usage: loop <plant lib> <plant guid> <ctrl lib> <ctrl guid> <resource URI> <stop> <h>
 *             <plant vrs: x1 x2 x3 x4 u> <ctrl vrs: x1 x2 x3 x4 u r>
 * prints: t=... y=... r=... err=... messages=...
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE lib_t;
static lib_t lib_open(const char *p) { return LoadLibraryA(p); }
static void *lib_sym(lib_t l, const char *s) { return (void *)GetProcAddress(l, s); }
static void lib_close(lib_t l) { FreeLibrary(l); }
static unsigned long lib_error(void) { return (unsigned long)GetLastError(); }
#else
#include <dlfcn.h>
typedef void *lib_t;
static lib_t lib_open(const char *p) { return dlopen(p, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(lib_t l, const char *s) { return dlsym(l, s); }
static void lib_close(lib_t l) { dlclose(l); }
static unsigned long lib_error(void) { return 0; }
#endif

#include "fmi2Functions.h"

static int messages = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    va_list ap;
    va_start(ap, message);
    fprintf(stderr, "[%s %d %s] ", name, (int)status, category);
    vfprintf(stderr, message, ap);
    fprintf(stderr, "\n");
    va_end(ap);
    (void)env;
    messages++;
}

typedef struct {
    lib_t lib;
    fmi2Component c;
    fmi2InstantiateTYPE *instantiate;
    fmi2SetupExperimentTYPE *setup;
    fmi2EnterInitializationModeTYPE *enter_init;
    fmi2ExitInitializationModeTYPE *exit_init;
    fmi2DoStepTYPE *do_step;
    fmi2GetRealTYPE *get_real;
    fmi2SetRealTYPE *set_real;
    fmi2TerminateTYPE *terminate;
    fmi2FreeInstanceTYPE *free_instance;
} fmu_t;

#define SYM(f, name)                                                          \
    if (!(f = lib_sym(m->lib, name))) {                                       \
        fprintf(stderr, "%s: missing symbol %s\n", path, name);               \
        return 0;                                                             \
    }

static fmi2CallbackFunctions callbacks = {logger, NULL, NULL, NULL, NULL};

static int load(fmu_t *m, const char *path, const char *name, const char *guid, const char *uri) {
    m->lib = lib_open(path);
    if (!m->lib) { fprintf(stderr, "cannot load %s (error %lu)\n", path, lib_error()); return 0; }
    SYM(m->instantiate, "fmi2Instantiate") SYM(m->setup, "fmi2SetupExperiment")
    SYM(m->enter_init, "fmi2EnterInitializationMode") SYM(m->exit_init, "fmi2ExitInitializationMode")
    SYM(m->do_step, "fmi2DoStep") SYM(m->get_real, "fmi2GetReal") SYM(m->set_real, "fmi2SetReal")
    SYM(m->terminate, "fmi2Terminate") SYM(m->free_instance, "fmi2FreeInstance")
    m->c = m->instantiate(name, fmi2CoSimulation, guid, uri, &callbacks, fmi2False, fmi2False);
    if (!m->c) { fprintf(stderr, "%s: fmi2Instantiate returned NULL\n", path); return 0; }
    if (m->setup(m->c, fmi2True, 1e-8, 0.0, fmi2False, 0.0) != fmi2OK) return 0;
    if (m->enter_init(m->c) != fmi2OK) return 0;
    if (m->exit_init(m->c) != fmi2OK) return 0;
    return 1;
}

int main(int argc, char **argv) {
    if (argc != 19) { fprintf(stderr, "usage: see the comment at the top of loop.c\n"); return 2; }
    const char *uri = argv[5];
    double stop = atof(argv[6]), h = atof(argv[7]);
    fmi2ValueReference p_x[4], p_u, c_x[4], c_u, c_r;
    for (int i = 0; i < 4; i++) p_x[i] = (fmi2ValueReference)atoi(argv[8 + i]);
    p_u = (fmi2ValueReference)atoi(argv[12]);
    for (int i = 0; i < 4; i++) c_x[i] = (fmi2ValueReference)atoi(argv[13 + i]);
    c_u = (fmi2ValueReference)atoi(argv[17]);
    c_r = (fmi2ValueReference)atoi(argv[18]);
    fmu_t plant, ctrl;
    if (!load(&plant, argv[1], "plant", argv[2], uri)) return 1;
    if (!load(&ctrl, argv[3], "ctrl", argv[4], uri)) return 1;
    long n = lround(stop / h);
    double x[4], u, t = 0.0;
    for (long k = 0; k < n; k++) {
        /* Gauss-Seidel: plant outputs -> controller inputs -> u (direct feedthrough) -> plant. */
        if (plant.get_real(plant.c, p_x, 4, x) != fmi2OK) return 1;
        if (ctrl.set_real(ctrl.c, c_x, 4, x) != fmi2OK) return 1;
        if (ctrl.get_real(ctrl.c, &c_u, 1, &u) != fmi2OK) return 1;
        if (plant.set_real(plant.c, &p_u, 1, &u) != fmi2OK) return 1;
        if (plant.do_step(plant.c, t, h, fmi2True) != fmi2OK) { fprintf(stderr, "plant step at %g\n", t); return 1; }
        if (ctrl.do_step(ctrl.c, t, h, fmi2True) != fmi2OK) { fprintf(stderr, "ctrl step at %g\n", t); return 1; }
        t = (double)(k + 1) * h;
    }
    double r;
    if (plant.get_real(plant.c, p_x, 4, x) != fmi2OK) return 1;
    if (ctrl.get_real(ctrl.c, &c_r, 1, &r) != fmi2OK) return 1;
    printf("t=%.17g y=%.17g r=%.17g err=%.17g messages=%d\n", t, x[2], r, fabs(x[2] - r), messages);
    plant.terminate(plant.c);
    ctrl.terminate(ctrl.c);
    plant.free_instance(plant.c);
    ctrl.free_instance(ctrl.c);
    lib_close(plant.lib);
    lib_close(ctrl.lib);
    return 0;
}
