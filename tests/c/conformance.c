/* A representative part of the layer's C-ABI conformance, written from the FMI 2.0 state
 * tables (sections 3.2.3 and 4.2.4) and not from the layer's own table: in every state
 * both interfaces reach, legal calls succeed and illegal ones return fmi2Error; calls
 * from the other interface are refused; a panic inside the model is contained and
 * reported through the logger; NULL callbacks give no instance. Runs on the layer's test
 * model (an oscillator with a "panic" switch) on Linux and, built with MinGW, under wine.
 *
 * usage: conformance <library> <guid> <resource URI>
 * prints one line per failed check, then "checks=N failures=M".
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
#define lib_open(p) LoadLibraryA(p)
#define lib_sym(l, s) ((void *)GetProcAddress(l, s))
typedef HMODULE lib_t;
#else
#include <dlfcn.h>
#define lib_open(p) dlopen(p, RTLD_NOW | RTLD_LOCAL)
#define lib_sym(l, s) dlsym(l, s)
typedef void *lib_t;
#endif

#include "fmi2Functions.h"

static char last_message[1024];
static int n_messages;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    va_list ap;
    va_start(ap, message);
    vsnprintf(last_message, sizeof last_message, message, ap);
    va_end(ap);
    (void)env, (void)name, (void)status, (void)category;
    n_messages++;
}

static fmi2CallbackFunctions cb = {logger, NULL, NULL, NULL, NULL};
static const char *guid, *uri;
static int checks, failures;

static fmi2InstantiateTYPE *Instantiate;
static fmi2FreeInstanceTYPE *FreeInstance;
static fmi2SetupExperimentTYPE *SetupExperiment;
static fmi2EnterInitializationModeTYPE *EnterInit;
static fmi2ExitInitializationModeTYPE *ExitInit;
static fmi2TerminateTYPE *Terminate;
static fmi2ResetTYPE *Reset;
static fmi2GetRealTYPE *GetReal;
static fmi2SetRealTYPE *SetReal;
static fmi2SetBooleanTYPE *SetBoolean;
static fmi2DoStepTYPE *DoStep;
static fmi2SetTimeTYPE *SetTime;
static fmi2EnterContinuousTimeModeTYPE *EnterCT;
static fmi2EnterEventModeTYPE *EnterEvent;
static fmi2NewDiscreteStatesTYPE *NewDiscreteStates;
static fmi2CompletedIntegratorStepTYPE *CompletedIntegratorStep;
static fmi2GetDerivativesTYPE *GetDerivatives;

enum state { INSTANTIATED, INIT, STEP_COMPLETE, EVENT, CONTINUOUS, TERMINATED, ERROR_STATE };
static const char *state_name[] = {"Instantiated", "InitializationMode", "StepComplete", "EventMode",
                                   "ContinuousTimeMode", "Terminated", "Error"};
enum call { SETUP, ENTER_INIT, EXIT_INIT, DO_STEP, TERMINATE, RESET, GET_REAL, SET_INPUT, SET_TIME, ENTER_CT,
            ENTER_EVENT, NEW_DISCRETE, COMPLETED_STEP, GET_DERIVATIVES };
static const char *call_name[] = {"fmi2SetupExperiment", "fmi2EnterInitializationMode",
                                  "fmi2ExitInitializationMode", "fmi2DoStep", "fmi2Terminate", "fmi2Reset",
                                  "fmi2GetReal", "fmi2SetReal(input)", "fmi2SetTime",
                                  "fmi2EnterContinuousTimeMode", "fmi2EnterEventMode", "fmi2NewDiscreteStates",
                                  "fmi2CompletedIntegratorStep", "fmi2GetDerivatives"};

static const fmi2ValueReference VR_X = 0, VR_U = 4, VR_PANIC = 0;

/* A fresh instance driven into state s (NULL if that fails). */
static fmi2Component reach(fmi2Type type, enum state s) {
    fmi2Component c = Instantiate("conf", type, guid, uri, &cb, fmi2False, fmi2False);
    if (!c || s == INSTANTIATED) return c;
    if (s == ERROR_STATE) { /* an illegal call: fmi2ExitInitializationMode before entering */
        ExitInit(c);
        return c;
    }
    if (SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0) != fmi2OK || EnterInit(c) != fmi2OK) return NULL;
    if (s == INIT) return c;
    if (ExitInit(c) != fmi2OK) return NULL;
    if (s == STEP_COMPLETE || s == EVENT) return c;
    if (s == CONTINUOUS) return EnterCT(c) == fmi2OK ? c : NULL;
    if (s == TERMINATED) return Terminate(c) == fmi2OK ? c : NULL;
    return NULL;
}

static fmi2Status invoke(fmi2Component c, enum call k) {
    double v = 0.0, dx[2];
    fmi2Boolean a = 0, b = 0;
    fmi2EventInfo info;
    switch (k) {
    case SETUP: return SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    case ENTER_INIT: return EnterInit(c);
    case EXIT_INIT: return ExitInit(c);
    case DO_STEP: return DoStep(c, 0.0, 0.01, fmi2True);
    case TERMINATE: return Terminate(c);
    case RESET: return Reset(c);
    case GET_REAL: return GetReal(c, &VR_X, 1, &v);
    case SET_INPUT: return SetReal(c, &VR_U, 1, &v);
    case SET_TIME: return SetTime(c, 0.0);
    case ENTER_CT: return EnterCT(c);
    case ENTER_EVENT: return EnterEvent(c);
    case NEW_DISCRETE: return NewDiscreteStates(c, &info);
    case COMPLETED_STEP: return CompletedIntegratorStep(c, fmi2True, &a, &b);
    case GET_DERIVATIVES: return GetDerivatives(c, dx, 2);
    }
    return fmi2Fatal;
}

static void expect(fmi2Type type, enum state s, enum call k, fmi2Status want) {
    fmi2Component c = reach(type, s);
    checks++;
    if (!c) {
        printf("FAIL %s: cannot reach %s\n", type == fmi2CoSimulation ? "CS" : "ME", state_name[s]);
        failures++;
        return;
    }
    n_messages = 0;
    fmi2Status got = invoke(c, k);
    if (got != want || (want == fmi2Error && n_messages == 0)) {
        printf("FAIL %s %s in %s: status %d, expected %d (%d messages)\n", type == fmi2CoSimulation ? "CS" : "ME",
               call_name[k], state_name[s], (int)got, (int)want, n_messages);
        failures++;
    }
    FreeInstance(c);
}

#define OK fmi2OK
#define ER fmi2Error

int main(int argc, char **argv) {
    if (argc != 4) { fprintf(stderr, "usage: conformance <library> <guid> <resource URI>\n"); return 2; }
    guid = argv[2], uri = argv[3];
    lib_t lib = lib_open(argv[1]);
    if (!lib) { fprintf(stderr, "cannot load %s\n", argv[1]); return 2; }
#define LOAD(v, n) if (!(*(void **)&v = lib_sym(lib, n))) { fprintf(stderr, "missing %s\n", n); return 2; }
    LOAD(Instantiate, "fmi2Instantiate") LOAD(FreeInstance, "fmi2FreeInstance")
    LOAD(SetupExperiment, "fmi2SetupExperiment") LOAD(EnterInit, "fmi2EnterInitializationMode")
    LOAD(ExitInit, "fmi2ExitInitializationMode") LOAD(Terminate, "fmi2Terminate") LOAD(Reset, "fmi2Reset")
    LOAD(GetReal, "fmi2GetReal") LOAD(SetReal, "fmi2SetReal") LOAD(SetBoolean, "fmi2SetBoolean")
    LOAD(DoStep, "fmi2DoStep") LOAD(SetTime, "fmi2SetTime") LOAD(EnterCT, "fmi2EnterContinuousTimeMode")
    LOAD(EnterEvent, "fmi2EnterEventMode") LOAD(NewDiscreteStates, "fmi2NewDiscreteStates")
    LOAD(CompletedIntegratorStep, "fmi2CompletedIntegratorStep") LOAD(GetDerivatives, "fmi2GetDerivatives")

    /* Co-Simulation, FMI 2.0 section 4.2.4. */
    const fmi2Type CS = fmi2CoSimulation, ME = fmi2ModelExchange;
    expect(CS, INSTANTIATED, SETUP, OK);        expect(CS, INIT, SETUP, ER);
    expect(CS, STEP_COMPLETE, SETUP, ER);       expect(CS, TERMINATED, SETUP, ER);
    expect(CS, INSTANTIATED, ENTER_INIT, OK);   expect(CS, INIT, ENTER_INIT, ER);
    expect(CS, STEP_COMPLETE, ENTER_INIT, ER);
    expect(CS, INSTANTIATED, EXIT_INIT, ER);    expect(CS, INIT, EXIT_INIT, OK);
    expect(CS, STEP_COMPLETE, EXIT_INIT, ER);
    expect(CS, INSTANTIATED, DO_STEP, ER);      expect(CS, INIT, DO_STEP, ER);
    expect(CS, STEP_COMPLETE, DO_STEP, OK);     expect(CS, TERMINATED, DO_STEP, ER);
    expect(CS, ERROR_STATE, DO_STEP, ER);
    expect(CS, INSTANTIATED, TERMINATE, ER);    expect(CS, STEP_COMPLETE, TERMINATE, OK);
    expect(CS, TERMINATED, TERMINATE, ER);
    expect(CS, INSTANTIATED, GET_REAL, ER);     expect(CS, INIT, GET_REAL, OK);
    expect(CS, STEP_COMPLETE, GET_REAL, OK);    expect(CS, TERMINATED, GET_REAL, OK);
    expect(CS, ERROR_STATE, GET_REAL, OK);
    expect(CS, INSTANTIATED, SET_INPUT, OK);    expect(CS, INIT, SET_INPUT, OK);
    expect(CS, STEP_COMPLETE, SET_INPUT, OK);   expect(CS, TERMINATED, SET_INPUT, ER);
    expect(CS, ERROR_STATE, SET_INPUT, ER);
    for (int s = INSTANTIATED; s <= ERROR_STATE; s++)
        if (s != EVENT && s != CONTINUOUS) expect(CS, (enum state)s, RESET, OK);
    /* Model Exchange functions are not part of a Co-Simulation instance. */
    expect(CS, STEP_COMPLETE, SET_TIME, ER);    expect(CS, STEP_COMPLETE, GET_DERIVATIVES, ER);

    /* Model Exchange, FMI 2.0 section 3.2.3. */
    expect(ME, INSTANTIATED, SETUP, OK);        expect(ME, EVENT, SETUP, ER);
    expect(ME, INIT, EXIT_INIT, OK);            expect(ME, EVENT, EXIT_INIT, ER);
    expect(ME, EVENT, NEW_DISCRETE, OK);        expect(ME, CONTINUOUS, NEW_DISCRETE, ER);
    expect(ME, EVENT, ENTER_CT, OK);            expect(ME, CONTINUOUS, ENTER_CT, ER);
    expect(ME, INSTANTIATED, ENTER_CT, ER);
    expect(ME, CONTINUOUS, ENTER_EVENT, OK);    expect(ME, INIT, ENTER_EVENT, ER);
    expect(ME, CONTINUOUS, COMPLETED_STEP, OK); expect(ME, EVENT, COMPLETED_STEP, ER);
    expect(ME, EVENT, SET_TIME, OK);            expect(ME, CONTINUOUS, SET_TIME, OK);
    expect(ME, INSTANTIATED, SET_TIME, ER);     expect(ME, TERMINATED, SET_TIME, ER);
    expect(ME, CONTINUOUS, GET_DERIVATIVES, OK); expect(ME, EVENT, GET_DERIVATIVES, OK);
    expect(ME, INSTANTIATED, GET_DERIVATIVES, ER);
    expect(ME, EVENT, TERMINATE, OK);           expect(ME, CONTINUOUS, TERMINATE, OK);
    expect(ME, INSTANTIATED, TERMINATE, ER);
    expect(ME, CONTINUOUS, DO_STEP, ER);        expect(ME, ERROR_STATE, RESET, OK);

    /* A panic in the model's derivatives: fmi2Error with a message, the host lives on, and
     * the instance can be reset and used again. */
    checks++;
    fmi2Component c = reach(CS, STEP_COMPLETE);
    fmi2Boolean on = fmi2True;
    n_messages = 0;
    last_message[0] = 0;
    if (!c || SetBoolean(c, &VR_PANIC, 1, &on) != fmi2OK || DoStep(c, 0.0, 0.1, fmi2True) != fmi2Error ||
        !strstr(last_message, "injected panic")) {
        printf("FAIL panic: not contained as fmi2Error with its message (last message: %s)\n", last_message);
        failures++;
    } else if (Reset(c) != fmi2OK || SetupExperiment(c, fmi2False, 0, 0, fmi2False, 0) != fmi2OK ||
               EnterInit(c) != fmi2OK || ExitInit(c) != fmi2OK || DoStep(c, 0.0, 0.1, fmi2True) != fmi2OK) {
        printf("FAIL panic: the instance is not usable after fmi2Reset\n");
        failures++;
    }
    if (c) FreeInstance(c);

    /* No callbacks: no instance, and no crash. */
    checks++;
    if (Instantiate("conf", CS, guid, uri, NULL, fmi2False, fmi2False) != NULL) {
        printf("FAIL NULL callbacks gave an instance\n");
        failures++;
    }
    printf("checks=%d failures=%d\n", checks, failures);
    return failures != 0;
}
