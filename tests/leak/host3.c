/* The leak check's host (tests/leak/host.c) through the FMI 3.0 interface
 * of the same library: N cycles of instantiate / initialize / step /
 * save-restore / serialize / reset / free, with refused calls, in
 * co-simulation and then in model exchange (event and continuous-time
 * mode, states set and derivatives computed), so that valgrind can show
 * that nothing is lost and no invalid access happens.
 *
 *   gcc -O1 -g -DNX=15 -DVR_X=53 ... -o host3 host3.c -ldl && valgrind ./host3 path/to/AuvTracking.so 1000 '{token}'
 *
 * The instantiation token, the number of states and the value references
 * are the FMI 3.0 model description's: tests/test_fmi3_abuse.py passes the
 * latter as -D options, by name from the committed model description.
 */
#include <dlfcn.h>
#include <math.h>
#include <stdbool.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>

#if !defined(NX) || !defined(VR_X) || !defined(VR_K2) || !defined(VR_TAU_DIS_U) || !defined(VR_CONTROLLER) \
    || !defined(COMPENSATED) || !defined(VR_CURRENT_SPEED) || !defined(VR_CURRENT_DIRECTION) \
    || !defined(VR_K_INT) || !defined(VR_K_CUR)
#error "compile with the model description's -DNX=... -DVR_...=... (see tests/test_fmi3_abuse.py)"
#endif

typedef void *I;
typedef uint32_t VR;
typedef void (*Log)(void *, int, const char *, const char *);

static unsigned long messages;
static void log_message(void *env, int status, const char *cat, const char *msg) {
    (void)env; (void)status; (void)cat; (void)msg;
    messages++;
}

#define FN(ret, name, ...) typedef ret (*name##_t)(__VA_ARGS__); static name##_t name;
FN(I, fmi3InstantiateCoSimulation, const char *, const char *, const char *, bool, bool, bool, bool, const VR *, size_t,
   void *, Log, void *)
FN(I, fmi3InstantiateModelExchange, const char *, const char *, const char *, bool, bool, void *, Log)
FN(void, fmi3FreeInstance, I)
FN(int, fmi3EnterInitializationMode, I, bool, double, double, bool, double)
FN(int, fmi3ExitInitializationMode, I)
FN(int, fmi3Reset, I)
FN(int, fmi3Terminate, I)
FN(int, fmi3SetFloat64, I, const VR *, size_t, const double *, size_t)
FN(int, fmi3SetInt32, I, const VR *, size_t, const int32_t *, size_t)
FN(int, fmi3GetFloat64, I, const VR *, size_t, double *, size_t)
FN(int, fmi3SetDebugLogging, I, bool, size_t, const char *const *)
FN(int, fmi3DoStep, I, double, double, bool, bool *, bool *, bool *, double *)
FN(int, fmi3GetFMUState, I, void **)
FN(int, fmi3SetFMUState, I, void *)
FN(int, fmi3FreeFMUState, I, void **)
FN(int, fmi3SerializedFMUStateSize, I, void *, size_t *)
FN(int, fmi3SerializeFMUState, I, void *, uint8_t *, size_t)
FN(int, fmi3DeserializeFMUState, I, const uint8_t *, size_t, void **)
FN(int, fmi3UpdateDiscreteStates, I, bool *, bool *, bool *, bool *, bool *, double *)
FN(int, fmi3EnterContinuousTimeMode, I)
FN(int, fmi3EnterEventMode, I)
FN(int, fmi3SetTime, I, double)
FN(int, fmi3SetContinuousStates, I, const double *, size_t)
FN(int, fmi3GetContinuousStates, I, double *, size_t)
FN(int, fmi3GetContinuousStateDerivatives, I, double *, size_t)
FN(int, fmi3GetNominalsOfContinuousStates, I, double *, size_t)
FN(int, fmi3GetNumberOfContinuousStates, I, size_t *)
FN(int, fmi3CompletedIntegratorStep, I, bool, bool *, bool *)

#define LOAD(name) do { name = (name##_t)dlsym(lib, #name); if (!name) { fprintf(stderr, "missing %s\n", #name); return 2; } } while (0)
#define CHECK(expr, want) do { int s_ = (expr); if (s_ != (want)) { fprintf(stderr, "cycle %d: %s returned %d, expected %d\n", k, #expr, s_, want); return 1; } } while (0)

int main(int argc, char **argv) {
    if (argc != 4) { fprintf(stderr, "usage: host3 LIB CYCLES TOKEN\n"); return 2; }
    const char *TOKEN = argv[3];
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    LOAD(fmi3InstantiateCoSimulation); LOAD(fmi3InstantiateModelExchange); LOAD(fmi3FreeInstance);
    LOAD(fmi3EnterInitializationMode); LOAD(fmi3ExitInitializationMode); LOAD(fmi3Reset); LOAD(fmi3Terminate);
    LOAD(fmi3SetFloat64); LOAD(fmi3SetInt32); LOAD(fmi3GetFloat64); LOAD(fmi3SetDebugLogging); LOAD(fmi3DoStep);
    LOAD(fmi3GetFMUState); LOAD(fmi3SetFMUState); LOAD(fmi3FreeFMUState); LOAD(fmi3SerializedFMUStateSize);
    LOAD(fmi3SerializeFMUState); LOAD(fmi3DeserializeFMUState); LOAD(fmi3UpdateDiscreteStates);
    LOAD(fmi3EnterContinuousTimeMode); LOAD(fmi3EnterEventMode); LOAD(fmi3SetTime); LOAD(fmi3SetContinuousStates);
    LOAD(fmi3GetContinuousStates); LOAD(fmi3GetContinuousStateDerivatives); LOAD(fmi3GetNominalsOfContinuousStates);
    LOAD(fmi3GetNumberOfContinuousStates); LOAD(fmi3CompletedIntegratorStep);
    int cycles = atoi(argv[2]);
    const VR vr_k2 = VR_K2, vr_dis[3] = {VR_TAU_DIS_U, VR_TAU_DIS_U + 1, VR_TAU_DIS_U + 2}, vr_x = VR_X;
    const VR vr_controller = VR_CONTROLLER, vr_current[2] = {VR_CURRENT_SPEED, VR_CURRENT_DIRECTION};
    const VR vr_rates[2] = {VR_K_INT, VR_K_CUR};
    const int32_t compensated = COMPENSATED;
    const double dis[3] = {5.0, 5.0, 2.0}, nan_value = NAN;
    const double current[2] = {0.2, 1.0}, turned[2] = {0.3, -2.0}, too_fast = 2.5, rates[2] = {0.03, 0.06};
    const char *cats[] = {"logCalls"};
    double x0 = 0.0, event0 = 0.0;
    bool event, terminate, early;
    double last;
    int k = 0;
    for (k = 0; k < cycles; k++) {
        I c = fmi3InstantiateCoSimulation("leak", TOKEN, NULL, false, k % 2, false, false, NULL, 0, NULL, log_message, NULL);
        if (!c) { fprintf(stderr, "cycle %d: instantiate failed\n", k); return 1; }
        CHECK(fmi3SetDebugLogging(c, k % 3 == 0, 1, cats), 0);
        CHECK(fmi3DoStep(c, 0.0, 1.0, true, &event, &terminate, &early, &last), 3); /* refused: not initialized */
        CHECK(fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0), 0);
        CHECK(fmi3SetFloat64(c, vr_dis, 3, dis, 3), 0);
        CHECK(fmi3SetFloat64(c, vr_dis, 3, dis, 2), 3);               /* refused: nValues */
        CHECK(fmi3SetFloat64(c, &vr_k2, 1, &nan_value, 1), 3);        /* refused */
        CHECK(fmi3SetInt32(c, &vr_controller, 1, &compensated, 1), 0);
        CHECK(fmi3SetFloat64(c, vr_current, 2, current, 2), 0);
        CHECK(fmi3SetFloat64(c, vr_current, 1, &too_fast, 1), 3);     /* refused */
        CHECK(fmi3ExitInitializationMode(c), 0);
        CHECK(fmi3DoStep(c, 0.0, -1.0, true, &event, &terminate, &early, &last), 3); /* refused */
        double t = 0.0;
        for (int i = 0; i < 3; i++, t += 1.0) CHECK(fmi3DoStep(c, t, 1.0, false, &event, &terminate, &early, &last), 0);
        if (last != t || event || terminate || early) { fprintf(stderr, "cycle %d: lastSuccessfulTime %g\n", k, last); return 1; }
        /* Between steps: a new current and new rates of the extension
         * (tunable), and a current refused. */
        CHECK(fmi3SetFloat64(c, vr_current, 2, turned, 2), 0);
        CHECK(fmi3SetFloat64(c, vr_rates, 2, rates, 2), 0);
        CHECK(fmi3SetFloat64(c, vr_current + 1, 1, &nan_value, 1), 3); /* refused */
        void *s = NULL, *s2 = NULL;
        CHECK(fmi3GetFMUState(c, &s), 0);
        CHECK(fmi3GetFMUState(c, &s), 0);                       /* overwrite in place */
        size_t n = 0;
        CHECK(fmi3SerializedFMUStateSize(c, s, &n), 0);
        uint8_t *buf = malloc(n);
        CHECK(fmi3SerializeFMUState(c, s, buf, n), 0);
        CHECK(fmi3DeserializeFMUState(c, buf, n - 1, &s2), 3);  /* truncated */
        buf[n / 2] ^= 0x10;
        CHECK(fmi3DeserializeFMUState(c, buf, n, &s2), 3);      /* corrupted */
        buf[n / 2] ^= 0x10;
        CHECK(fmi3DeserializeFMUState(c, buf, n, &s2), 0);
        free(buf);
        CHECK(fmi3DoStep(c, t, 1.0, false, &event, &terminate, &early, &last), 0);
        CHECK(fmi3SetFMUState(c, s2), 0);
        double x = 0.0;
        CHECK(fmi3GetFloat64(c, &vr_x, 1, &x, 1), 0);
        if (k == 0) x0 = x;
        else if (x != x0) { fprintf(stderr, "cycle %d: x = %.17g, first cycle %.17g\n", k, x, x0); return 1; }
        CHECK(fmi3FreeFMUState(c, &s), 0);
        CHECK(fmi3FreeFMUState(c, &s2), 0);
        CHECK(fmi3Terminate(c), 0);
        CHECK(fmi3Reset(c), 0);
        CHECK(fmi3EnterInitializationMode(c, false, 0.0, 0.0, false, 0.0), 0);
        CHECK(fmi3ExitInitializationMode(c), 0);
        CHECK(fmi3DoStep(c, 0.0, 0.5, false, &event, &terminate, &early, &last), 0);
        /* every third instance is freed with a saved state still alive */
        if (k % 3 == 1) {
            void *s3 = NULL;
            CHECK(fmi3GetFMUState(c, &s3), 0);
        }
        fmi3FreeInstance(c);

        /* Model exchange: explicit Euler by the host, a saved state
         * serialized and restored, refusals of bad sizes and values. */
        I m = fmi3InstantiateModelExchange("leak-me", TOKEN, NULL, false, k % 2, NULL, log_message);
        if (!m) { fprintf(stderr, "cycle %d: instantiate (model exchange) failed\n", k); return 1; }
        CHECK(fmi3EnterInitializationMode(m, false, 0.0, 0.0, false, 0.0), 0);
        CHECK(fmi3SetFloat64(m, vr_dis, 3, dis, 3), 0);
        CHECK(fmi3SetInt32(m, &vr_controller, 1, &compensated, 1), 0);
        CHECK(fmi3SetFloat64(m, vr_current, 2, current, 2), 0);
        CHECK(fmi3ExitInitializationMode(m), 0);
        bool update, nominals, values, defined;
        double next = 0.0;
        CHECK(fmi3UpdateDiscreteStates(m, &update, &terminate, &nominals, &values, &defined, &next), 0);
        if (k == 0) event0 = next;
        if (!defined || !(next > 0.0) || next != event0) { fprintf(stderr, "cycle %d: next time event %g s, first cycle %g s\n", k, next, event0); return 1; }
        CHECK(fmi3EnterContinuousTimeMode(m), 0);
        size_t nx = 0;
        CHECK(fmi3GetNumberOfContinuousStates(m, &nx), 0);
        if (nx != NX) { fprintf(stderr, "cycle %d: %zu continuous states\n", k, nx); return 1; }
        double xs[NX], dx[NX], nom[NX], bad[NX];
        bool enter = false, stop = false;
        CHECK(fmi3GetContinuousStates(m, xs, NX), 0);
        CHECK(fmi3GetNominalsOfContinuousStates(m, nom, NX), 0);
        CHECK(fmi3GetContinuousStateDerivatives(m, dx, NX - 1), 3);   /* refused: nx */
        for (int i = 0; i < NX; i++) bad[i] = nan_value;
        CHECK(fmi3SetContinuousStates(m, bad, NX), 3);                /* refused: NaN */
        for (int i = 0; i < 20; i++) {
            /* The current is a continuous input: it changes at any time. */
            if (i == 10) CHECK(fmi3SetFloat64(m, vr_current, 2, turned, 2), 0);
            if (i == 11) CHECK(fmi3SetFloat64(m, vr_current, 1, &too_fast, 1), 3); /* refused */
            CHECK(fmi3GetContinuousStateDerivatives(m, dx, NX), 0);
            for (int j = 0; j < NX; j++) xs[j] += 0.05 * dx[j];
            CHECK(fmi3SetTime(m, 0.05 * (i + 1)), 0);
            CHECK(fmi3SetContinuousStates(m, xs, NX), 0);
            CHECK(fmi3CompletedIntegratorStep(m, true, &enter, &stop), 0);
        }
        void *ms = NULL, *ms2 = NULL;
        CHECK(fmi3GetFMUState(m, &ms), 0);
        CHECK(fmi3SerializedFMUStateSize(m, ms, &n), 0);
        buf = malloc(n);
        CHECK(fmi3SerializeFMUState(m, ms, buf, n), 0);
        CHECK(fmi3DeserializeFMUState(m, buf, n, &ms2), 0);
        free(buf);
        CHECK(fmi3EnterEventMode(m), 0);
        CHECK(fmi3SetFMUState(m, ms2), 0);
        CHECK(fmi3SetContinuousStates(m, xs, NX), 0);              /* continuous-time mode again */
        CHECK(fmi3FreeFMUState(m, &ms), 0);
        if (k % 3 != 2) CHECK(fmi3FreeFMUState(m, &ms2), 0);       /* else freed with the instance */
        CHECK(fmi3Terminate(m), 0);
        fmi3FreeInstance(m);
    }
    dlclose(lib);
    printf("cycles=%d x_after_restore=%.17g first_event=%.17g log_messages=%lu\n", cycles, x0, event0, messages);
    return 0;
}
