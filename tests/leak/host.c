/* A small FMI 2.0 host for the leak check: loads the FMU's shared library
 * and runs N cycles of instantiate / initialize / step / save-restore /
 * serialize / reset / free, including refused calls, in co-simulation and
 * then in model exchange (event and continuous-time mode, states set and
 * derivatives computed), so that valgrind can show that nothing is lost and
 * no invalid access happens.
 *
 *   gcc -O1 -g -DNX=15 -DVR_X=53 ... -o host host.c -ldl && valgrind ./host path/to/AuvTracking.so 1000 '{guid}'
 *
 * The GUID, the number of states and the value references are the model
 * description's: tests/test_abuse.py passes the latter as -D options, by
 * name from the committed model description.
 *
 * An FMU for co-simulation only (the mission FMU) is built with -DCS_ONLY,
 * -DVR_X (an output read after a restore), -DVR_K2 (a Real parameter a NaN
 * is refused for), -DVR_SCENARIO and -DSCENARIO (the value set): its cycle
 * sets the scenario instead of the vehicle's disturbance, controller and
 * current, and checks that an instance for model exchange is refused.
 */
#include <dlfcn.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>

#if defined(CS_ONLY)
#if !defined(VR_X) || !defined(VR_K2) || !defined(VR_SCENARIO) || !defined(SCENARIO)
#error "compile with the model description's -DVR_X=... -DVR_K2=... -DVR_SCENARIO=... -DSCENARIO=..."
#endif
#elif !defined(NX) || !defined(VR_X) || !defined(VR_K2) || !defined(VR_TAU_DIS_U) || !defined(VR_CONTROLLER) \
    || !defined(COMPENSATED) || !defined(VR_CURRENT_SPEED) || !defined(VR_CURRENT_DIRECTION) \
    || !defined(VR_K_INT) || !defined(VR_K_CUR)
#error "compile with the model description's -DNX=... -DVR_...=... (see tests/test_abuse.py)"
#endif

typedef void *C;
typedef void (*Logger)(void *, const char *, int, const char *, const char *, ...);
typedef struct {
    Logger logger;
    void *(*alloc)(size_t, size_t);
    void (*free)(void *);
    void (*step_finished)(void *, int);
    void *env;
} Callbacks;

static unsigned long messages;
static void logger(void *env, const char *name, int status, const char *cat, const char *msg, ...) {
    (void)env; (void)name; (void)status; (void)cat; (void)msg;
    messages++;
}

#define FN(ret, name, ...) typedef ret (*name##_t)(__VA_ARGS__); static name##_t name;
FN(C, fmi2Instantiate, const char *, int, const char *, const char *, const Callbacks *, int, int)
FN(void, fmi2FreeInstance, C)
FN(int, fmi2SetupExperiment, C, int, double, double, int, double)
FN(int, fmi2EnterInitializationMode, C)
FN(int, fmi2ExitInitializationMode, C)
FN(int, fmi2Reset, C)
FN(int, fmi2Terminate, C)
FN(int, fmi2SetReal, C, const unsigned *, size_t, const double *)
FN(int, fmi2SetInteger, C, const unsigned *, size_t, const int *)
FN(int, fmi2GetReal, C, const unsigned *, size_t, double *)
FN(int, fmi2SetDebugLogging, C, int, size_t, const char *const *)
FN(int, fmi2DoStep, C, double, double, int)
FN(int, fmi2GetFMUstate, C, void **)
FN(int, fmi2SetFMUstate, C, void *)
FN(int, fmi2FreeFMUstate, C, void **)
FN(int, fmi2SerializedFMUstateSize, C, void *, size_t *)
FN(int, fmi2SerializeFMUstate, C, void *, char *, size_t)
FN(int, fmi2DeSerializeFMUstate, C, const char *, size_t, void **)
typedef struct { int needed, terminate, nominals_changed, values_changed, time_defined; double time; } EventInfo;
FN(int, fmi2NewDiscreteStates, C, EventInfo *)
FN(int, fmi2EnterContinuousTimeMode, C)
FN(int, fmi2EnterEventMode, C)
FN(int, fmi2SetTime, C, double)
FN(int, fmi2SetContinuousStates, C, const double *, size_t)
FN(int, fmi2GetContinuousStates, C, double *, size_t)
FN(int, fmi2GetDerivatives, C, double *, size_t)
FN(int, fmi2GetNominalsOfContinuousStates, C, double *, size_t)
FN(int, fmi2CompletedIntegratorStep, C, int, int *, int *)

#define LOAD(name) do { name = (name##_t)dlsym(lib, #name); if (!name) { fprintf(stderr, "missing %s\n", #name); return 2; } } while (0)
#define CHECK(expr, want) do { int s_ = (expr); if (s_ != (want)) { fprintf(stderr, "cycle %d: %s returned %d, expected %d\n", k, #expr, s_, want); return 1; } } while (0)

int main(int argc, char **argv) {
    if (argc != 4) { fprintf(stderr, "usage: host LIB CYCLES GUID\n"); return 2; }
    const char *GUID = argv[3];
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    LOAD(fmi2Instantiate); LOAD(fmi2FreeInstance); LOAD(fmi2SetupExperiment);
    LOAD(fmi2EnterInitializationMode); LOAD(fmi2ExitInitializationMode); LOAD(fmi2Reset);
    LOAD(fmi2Terminate); LOAD(fmi2SetReal); LOAD(fmi2SetInteger); LOAD(fmi2GetReal); LOAD(fmi2SetDebugLogging);
    LOAD(fmi2DoStep); LOAD(fmi2GetFMUstate); LOAD(fmi2SetFMUstate); LOAD(fmi2FreeFMUstate);
    LOAD(fmi2SerializedFMUstateSize); LOAD(fmi2SerializeFMUstate); LOAD(fmi2DeSerializeFMUstate);
    LOAD(fmi2NewDiscreteStates); LOAD(fmi2EnterContinuousTimeMode); LOAD(fmi2EnterEventMode);
    LOAD(fmi2SetTime); LOAD(fmi2SetContinuousStates); LOAD(fmi2GetContinuousStates);
    LOAD(fmi2GetDerivatives); LOAD(fmi2GetNominalsOfContinuousStates); LOAD(fmi2CompletedIntegratorStep);
    int cycles = atoi(argv[2]);
    Callbacks cb = {logger, NULL, NULL, NULL, NULL};
    const unsigned vr_k2 = VR_K2, vr_x = VR_X;
    const double nan_value = NAN;
#ifdef CS_ONLY
    const unsigned vr_scenario = VR_SCENARIO;
    const int scenario = SCENARIO;
#else
    const unsigned vr_dis[3] = {VR_TAU_DIS_U, VR_TAU_DIS_U + 1, VR_TAU_DIS_U + 2};
    const unsigned vr_controller = VR_CONTROLLER, vr_current[2] = {VR_CURRENT_SPEED, VR_CURRENT_DIRECTION};
    const unsigned vr_rates[2] = {VR_K_INT, VR_K_CUR};
    const int compensated = COMPENSATED;
    const double dis[3] = {5.0, 5.0, 2.0};
    const double current[2] = {0.2, 1.0}, turned[2] = {0.3, -2.0}, too_fast = 2.5, rates[2] = {0.03, 0.06};
#endif
    const char *cats[] = {"logCalls"};
    double x0 = 0.0;
    for (int k = 0; k < cycles; k++) {
        C c = fmi2Instantiate("leak", 1, GUID, NULL, &cb, 0, k % 2);
        if (!c) { fprintf(stderr, "cycle %d: instantiate failed\n", k); return 1; }
        CHECK(fmi2SetDebugLogging(c, k % 3 == 0, 1, cats), 0);
        CHECK(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        CHECK(fmi2EnterInitializationMode(c), 0);
        CHECK(fmi2SetReal(c, &vr_k2, 1, &nan_value), 3);        /* refused */
#ifdef CS_ONLY
        CHECK(fmi2SetInteger(c, &vr_scenario, 1, &scenario), 0);
#else
        CHECK(fmi2SetReal(c, vr_dis, 3, dis), 0);
        CHECK(fmi2SetInteger(c, &vr_controller, 1, &compensated), 0);
        CHECK(fmi2SetReal(c, vr_current, 2, current), 0);
        CHECK(fmi2SetReal(c, vr_current, 1, &too_fast), 3);     /* refused */
#endif
        CHECK(fmi2ExitInitializationMode(c), 0);
        CHECK(fmi2DoStep(c, 0.0, -1.0, 0), 3);                  /* refused */
        double t = 0.0;
        for (int i = 0; i < 3; i++, t += 1.0) CHECK(fmi2DoStep(c, t, 1.0, 0), 0);
#ifdef CS_ONLY
        /* Between steps: a fixed parameter refused. */
        CHECK(fmi2SetReal(c, &vr_k2, 1, &nan_value), 3);
#else
        /* Between steps: a new current and new rates of the extension
         * (tunable), and a current refused. */
        CHECK(fmi2SetReal(c, vr_current, 2, turned), 0);
        CHECK(fmi2SetReal(c, vr_rates, 2, rates), 0);
        CHECK(fmi2SetReal(c, vr_current + 1, 1, &nan_value), 3); /* refused */
#endif
        void *s = NULL, *s2 = NULL;
        CHECK(fmi2GetFMUstate(c, &s), 0);
        CHECK(fmi2GetFMUstate(c, &s), 0);                       /* overwrite in place */
        size_t n = 0;
        CHECK(fmi2SerializedFMUstateSize(c, s, &n), 0);
        char *buf = malloc(n);
        CHECK(fmi2SerializeFMUstate(c, s, buf, n), 0);
        CHECK(fmi2DeSerializeFMUstate(c, buf, n - 1, &s2), 3);  /* truncated */
        CHECK(fmi2DeSerializeFMUstate(c, buf, n, &s2), 0);
        free(buf);
        CHECK(fmi2DoStep(c, t, 1.0, 0), 0);
        CHECK(fmi2SetFMUstate(c, s2), 0);
        double x = 0.0;
        CHECK(fmi2GetReal(c, &vr_x, 1, &x), 0);
        if (k == 0) x0 = x;
        else if (x != x0) { fprintf(stderr, "cycle %d: x = %.17g, first cycle %.17g\n", k, x, x0); return 1; }
        CHECK(fmi2FreeFMUstate(c, &s), 0);
        CHECK(fmi2FreeFMUstate(c, &s2), 0);
        CHECK(fmi2Terminate(c), 0);
        CHECK(fmi2Reset(c), 0);
        CHECK(fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0), 0);
        CHECK(fmi2EnterInitializationMode(c), 0);
        CHECK(fmi2ExitInitializationMode(c), 0);
        CHECK(fmi2DoStep(c, 0.0, 0.5, 0), 0);
        /* every third instance is freed with a saved state still alive */
        if (k % 3 == 1) {
            void *s3 = NULL;
            CHECK(fmi2GetFMUstate(c, &s3), 0);
            CHECK(fmi2FreeFMUstate(c, &s3), 0);
        }
        fmi2FreeInstance(c);

#ifdef CS_ONLY
        /* No model exchange: the instance is refused (and logged). */
        if (fmi2Instantiate("leak-me", 0, GUID, NULL, &cb, 0, k % 2)) {
            fprintf(stderr, "cycle %d: an instance for model exchange\n", k);
            return 1;
        }
#else
        /* Model exchange: explicit Euler by the host, a saved state
         * serialized and restored, refusals of bad sizes and values. */
        C m = fmi2Instantiate("leak-me", 0, GUID, NULL, &cb, 0, k % 2);
        if (!m) { fprintf(stderr, "cycle %d: instantiate (model exchange) failed\n", k); return 1; }
        CHECK(fmi2SetupExperiment(m, 0, 0.0, 0.0, 0, 0.0), 0);
        CHECK(fmi2EnterInitializationMode(m), 0);
        CHECK(fmi2SetReal(m, vr_dis, 3, dis), 0);
        CHECK(fmi2SetInteger(m, &vr_controller, 1, &compensated), 0);
        CHECK(fmi2SetReal(m, vr_current, 2, current), 0);
        CHECK(fmi2ExitInitializationMode(m), 0);
        EventInfo info;
        CHECK(fmi2NewDiscreteStates(m, &info), 0);
        if (!info.time_defined || info.time != 50.0) { fprintf(stderr, "cycle %d: no time event at 50 s\n", k); return 1; }
        CHECK(fmi2EnterContinuousTimeMode(m), 0);
        double xs[NX], dx[NX], nom[NX], bad[NX];
        int enter = 0, stop = 0;
        CHECK(fmi2GetContinuousStates(m, xs, NX), 0);
        CHECK(fmi2GetNominalsOfContinuousStates(m, nom, NX), 0);
        CHECK(fmi2GetDerivatives(m, dx, NX - 1), 3);              /* refused: nx */
        for (int i = 0; i < NX; i++) bad[i] = nan_value;
        CHECK(fmi2SetContinuousStates(m, bad, NX), 3);            /* refused: NaN */
        for (int i = 0; i < 20; i++) {
            /* The current is a continuous input: it changes at any time. */
            if (i == 10) CHECK(fmi2SetReal(m, vr_current, 2, turned), 0);
            if (i == 11) CHECK(fmi2SetReal(m, vr_current, 1, &too_fast), 3); /* refused */
            CHECK(fmi2GetDerivatives(m, dx, NX), 0);
            for (int j = 0; j < NX; j++) xs[j] += 0.05 * dx[j];
            CHECK(fmi2SetTime(m, 0.05 * (i + 1)), 0);
            CHECK(fmi2SetContinuousStates(m, xs, NX), 0);
            CHECK(fmi2CompletedIntegratorStep(m, 1, &enter, &stop), 0);
        }
        void *ms = NULL, *ms2 = NULL;
        CHECK(fmi2GetFMUstate(m, &ms), 0);
        CHECK(fmi2SerializedFMUstateSize(m, ms, &n), 0);
        buf = malloc(n);
        CHECK(fmi2SerializeFMUstate(m, ms, buf, n), 0);
        CHECK(fmi2DeSerializeFMUstate(m, buf, n, &ms2), 0);
        free(buf);
        CHECK(fmi2EnterEventMode(m), 0);
        CHECK(fmi2SetFMUstate(m, ms2), 0);
        CHECK(fmi2SetContinuousStates(m, xs, NX), 0);              /* continuous-time mode again */
        CHECK(fmi2FreeFMUstate(m, &ms), 0);
        if (k % 3 != 2) CHECK(fmi2FreeFMUstate(m, &ms2), 0);       /* else freed with the instance */
        CHECK(fmi2Terminate(m), 0);
        fmi2FreeInstance(m);
#endif
    }
    dlclose(lib);
    printf("cycles=%d x_after_restore=%.17g log_messages=%lu\n", cycles, x0, messages);
    return 0;
}
