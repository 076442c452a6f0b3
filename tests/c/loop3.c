/* The paper's closed loop through the FMI 3.0 FMUs, with the controller's direct
 * feedthrough used legally: at each communication point the controller enters Event Mode,
 * gets the plant's outputs as inputs, and its output u is read in Event Mode (FMI 3.0
 * section 4.2; FMI 2.0 Co-Simulation forbids reading after setting before a step). A
 * plain C importer against the standard's FMI 3.0 headers, the same source on Linux
 * (dlopen) and Windows (LoadLibrary; tested under wine).
 *
 * usage: loop3 <plant lib> <plant token> <ctrl lib> <ctrl token> <stop> <h>
 *              <plant vrs: x1 x2 x3 x4 u> <ctrl vrs: x1 x2 x3 x4 u r>
 * prints: t=... y=... r=... err=... events=... messages=...
 */
#include <math.h>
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

#include "fmi3Functions.h"

static int messages = 0;

static void log_message(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category,
                        fmi3String message) {
    fprintf(stderr, "[%s %d %s] %s\n", (const char *)env, (int)status, category, message);
    messages++;
}

typedef struct {
    lib_t lib;
    fmi3Instance c;
    fmi3InstantiateCoSimulationTYPE *instantiate;
    fmi3EnterInitializationModeTYPE *enter_init;
    fmi3ExitInitializationModeTYPE *exit_init;
    fmi3EnterEventModeTYPE *enter_event;
    fmi3UpdateDiscreteStatesTYPE *update;
    fmi3EnterStepModeTYPE *enter_step;
    fmi3DoStepTYPE *do_step;
    fmi3GetFloat64TYPE *get;
    fmi3SetFloat64TYPE *set;
    fmi3TerminateTYPE *terminate;
    fmi3FreeInstanceTYPE *free_instance;
} fmu_t;

#define SYM(f, name)                                                          \
    if (!(f = lib_sym(m->lib, name))) {                                       \
        fprintf(stderr, "%s: missing symbol %s\n", path, name);               \
        return 0;                                                             \
    }

/* One event iteration: no discrete states here, so one call must settle it. */
static int update(fmu_t *m) {
    fmi3Boolean again, term, nominals, values, next_defined;
    fmi3Float64 next;
    if (m->update(m->c, &again, &term, &nominals, &values, &next_defined, &next) != fmi3OK) return 0;
    return !again && !term;
}

static int load(fmu_t *m, const char *path, const char *name, const char *token) {
    m->lib = lib_open(path);
    if (!m->lib) { fprintf(stderr, "cannot load %s (error %lu)\n", path, lib_error()); return 0; }
    SYM(m->instantiate, "fmi3InstantiateCoSimulation") SYM(m->enter_init, "fmi3EnterInitializationMode")
    SYM(m->exit_init, "fmi3ExitInitializationMode") SYM(m->enter_event, "fmi3EnterEventMode")
    SYM(m->update, "fmi3UpdateDiscreteStates") SYM(m->enter_step, "fmi3EnterStepMode")
    SYM(m->do_step, "fmi3DoStep") SYM(m->get, "fmi3GetFloat64") SYM(m->set, "fmi3SetFloat64")
    SYM(m->terminate, "fmi3Terminate") SYM(m->free_instance, "fmi3FreeInstance")
    m->c = m->instantiate(name, token, NULL, fmi3False, fmi3False, fmi3True /* eventModeUsed */,
                          fmi3False, NULL, 0, (fmi3InstanceEnvironment)name, log_message, NULL);
    if (!m->c) { fprintf(stderr, "%s: fmi3InstantiateCoSimulation returned NULL\n", path); return 0; }
    if (m->enter_init(m->c, fmi3True, 1e-8, 0.0, fmi3False, 0.0) != fmi3OK) return 0;
    if (m->exit_init(m->c) != fmi3OK) return 0; /* now in Event Mode */
    return 1;
}

int main(int argc, char **argv) {
    if (argc != 18) { fprintf(stderr, "usage: see the comment at the top of loop3.c\n"); return 2; }
    double stop = atof(argv[5]), h = atof(argv[6]);
    fmi3ValueReference p_x[4], p_u, c_x[4], c_u, c_r;
    for (int i = 0; i < 4; i++) p_x[i] = (fmi3ValueReference)atoi(argv[7 + i]);
    p_u = (fmi3ValueReference)atoi(argv[11]);
    for (int i = 0; i < 4; i++) c_x[i] = (fmi3ValueReference)atoi(argv[12 + i]);
    c_u = (fmi3ValueReference)atoi(argv[16]);
    c_r = (fmi3ValueReference)atoi(argv[17]);
    fmu_t plant, ctrl;
    if (!load(&plant, argv[1], "plant", argv[2])) return 1;
    if (!load(&ctrl, argv[3], "ctrl", argv[4])) return 1;
    /* The plant has no feedthrough: it leaves Event Mode at once. */
    if (!update(&plant) || plant.enter_step(plant.c) != fmi3OK) return 1;
    long n = lround(stop / h), events = 0;
    double x[4], u, t = 0.0;
    fmi3Boolean event, term, early;
    fmi3Float64 reached;
    for (long k = 0; k < n; k++) {
        if (plant.get(plant.c, p_x, 4, x, 4) != fmi3OK) return 1;
        if (k > 0 && ctrl.enter_event(ctrl.c) != fmi3OK) return 1;
        if (ctrl.set(ctrl.c, c_x, 4, x, 4) != fmi3OK) return 1;
        if (!update(&ctrl)) return 1;
        if (ctrl.get(ctrl.c, &c_u, 1, &u, 1) != fmi3OK) return 1; /* legal in Event Mode */
        if (ctrl.enter_step(ctrl.c) != fmi3OK) return 1;
        events++;
        if (plant.set(plant.c, &p_u, 1, &u, 1) != fmi3OK) return 1;
        if (plant.do_step(plant.c, t, h, fmi3True, &event, &term, &early, &reached) != fmi3OK || event || term) {
            fprintf(stderr, "plant step at %g\n", t);
            return 1;
        }
        if (ctrl.do_step(ctrl.c, t, h, fmi3True, &event, &term, &early, &reached) != fmi3OK || event || term) {
            fprintf(stderr, "ctrl step at %g\n", t);
            return 1;
        }
        t = (double)(k + 1) * h;
    }
    double r;
    if (plant.get(plant.c, p_x, 4, x, 4) != fmi3OK) return 1;
    if (ctrl.get(ctrl.c, &c_r, 1, &r, 1) != fmi3OK) return 1;
    printf("t=%.17g y=%.17g r=%.17g err=%.17g events=%ld messages=%d\n", t, x[2], r, fabs(x[2] - r), events,
           messages);
    plant.terminate(plant.c);
    ctrl.terminate(ctrl.c);
    plant.free_instance(plant.c);
    ctrl.free_instance(ctrl.c);
    lib_close(plant.lib);
    lib_close(ctrl.lib);
    return 0;
}
