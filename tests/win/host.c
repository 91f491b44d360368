/* A minimal FMI 2.0 co-simulation host that runs the same cases on Linux
 * (dlopen) and on Windows (LoadLibrary), so that the two builds of the FMU's
 * library can be compared number for number. It knows nothing of the model:
 * value references, values and outputs come from the command line (the test
 * reads them from modelDescription.xml).
 *
 *   host LIB GUID STOP STEP case SPEC... [case SPEC...]...
 *
 * Each `case` instantiates the FMU anew, applies its SPECs in initialization
 * mode, steps from 0 to STOP with communication step STEP and prints the
 * requested outputs at the end. SPEC is one of
 *
 *   i<vr>=<int>   fmi2SetInteger (also for enumerations)
 *   b<vr>=<0|1>   fmi2SetBoolean
 *   r<vr>=<real>  fmi2SetReal
 *   R<vr>, I<vr>, B<vr>   a Real, Integer or Boolean output to print
 *
 * Output, per case: a line "case N", then one line per output:
 * "R<vr> <value as %.17g> <the 64 bits of the double in hex>" (integers and
 * booleans print their value twice, in decimal and hex).
 *
 * Built with -DFMI3 the host is the same through the FMI 3.0 interface of
 * the library (fmi3InstantiateCoSimulation, fmi3SetFloat64, fmi3DoStep...),
 * instantiationToken in place of GUID, and one more SPEC:
 *
 *   e<vr>=<int>   an Enumeration, through fmi3SetInt64
 *
 * (i and I are then Int32 variables). The run is the same: the two
 * interfaces can be compared number for number too.
 *
 * Linux:   gcc -O2 -o host host.c -ldl              (add -DFMI3 for FMI 3.0)
 * Windows: x86_64-w64-mingw32-gcc -O2 -o host.exe host.c
 */
#define __USE_MINGW_ANSI_STDIO 1 /* mingw's own printf: exact %.17g */
#include <inttypes.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Lib;
static Lib lib_open(const char *path) { return LoadLibraryA(path); }
static void *lib_sym(Lib lib, const char *name) { return (void *)GetProcAddress(lib, name); }
static void lib_error(const char *path) {
    fprintf(stderr, "LoadLibrary(%s) failed: error %lu\n", path, (unsigned long)GetLastError());
}
#else
#include <dlfcn.h>
typedef void *Lib;
static Lib lib_open(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *lib_sym(Lib lib, const char *name) { return dlsym(lib, name); }
static void lib_error(const char *path) { fprintf(stderr, "dlopen(%s) failed: %s\n", path, dlerror()); }
#endif

typedef void *Component;
typedef unsigned int ValueReference;

#ifdef FMI3
#include <stdbool.h>
static void logger(void *env, int status, const char *category, const char *message) {
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", status, category ? category : "?", message ? message : "?");
}

#define FMI_FUNCTIONS(X)                                                                             \
    X(Component, fmi3InstantiateCoSimulation, const char *, const char *, const char *, bool, bool, bool, \
      bool, const ValueReference *, size_t, void *, void (*)(void *, int, const char *, const char *),  \
      void *)                                                                                        \
    X(void, fmi3FreeInstance, Component)                                                             \
    X(int, fmi3EnterInitializationMode, Component, bool, double, double, bool, double)               \
    X(int, fmi3ExitInitializationMode, Component)                                                    \
    X(int, fmi3Terminate, Component)                                                                 \
    X(int, fmi3SetFloat64, Component, const ValueReference *, size_t, const double *, size_t)        \
    X(int, fmi3SetInt32, Component, const ValueReference *, size_t, const int32_t *, size_t)         \
    X(int, fmi3SetInt64, Component, const ValueReference *, size_t, const int64_t *, size_t)         \
    X(int, fmi3SetBoolean, Component, const ValueReference *, size_t, const bool *, size_t)          \
    X(int, fmi3GetFloat64, Component, const ValueReference *, size_t, double *, size_t)              \
    X(int, fmi3GetInt32, Component, const ValueReference *, size_t, int32_t *, size_t)               \
    X(int, fmi3GetBoolean, Component, const ValueReference *, size_t, bool *, size_t)                \
    X(int, fmi3DoStep, Component, double, double, bool, bool *, bool *, bool *, double *)

#define DECLARE(ret, name, ...) static ret (*name)(__VA_ARGS__);
FMI_FUNCTIONS(DECLARE)

/* The calls of a case, the same for both interfaces. */
static Component instantiate(const char *token) {
    return fmi3InstantiateCoSimulation("host", token, NULL, false, false, false, false, NULL, 0, NULL, logger, NULL);
}
static int enter_initialization(Component c, double stop) {
    return fmi3EnterInitializationMode(c, false, 0.0, 0.0, true, stop);
}
static int exit_initialization(Component c) { return fmi3ExitInitializationMode(c); }
static int set_real(Component c, ValueReference vr, double v) { return fmi3SetFloat64(c, &vr, 1, &v, 1); }
static int set_int(Component c, ValueReference vr, int v) {
    int32_t x = v;
    return fmi3SetInt32(c, &vr, 1, &x, 1);
}
static int set_enum(Component c, ValueReference vr, int v) {
    int64_t x = v;
    return fmi3SetInt64(c, &vr, 1, &x, 1);
}
static int set_bool(Component c, ValueReference vr, int v) {
    bool x = v != 0;
    return fmi3SetBoolean(c, &vr, 1, &x, 1);
}
static int get_real(Component c, ValueReference vr, double *v) { return fmi3GetFloat64(c, &vr, 1, v, 1); }
static int get_int(Component c, ValueReference vr, int *v) {
    int32_t x = 0;
    int s = fmi3GetInt32(c, &vr, 1, &x, 1);
    *v = x;
    return s;
}
static int get_bool(Component c, ValueReference vr, int *v) {
    bool x = false;
    int s = fmi3GetBoolean(c, &vr, 1, &x, 1);
    *v = x;
    return s;
}
static int do_step(Component c, double t, double h) {
    bool event = false, terminate = false, early = false;
    double last = 0.0;
    int s = fmi3DoStep(c, t, h, true, &event, &terminate, &early, &last);
    if (s == 0 && (terminate || early || event)) {
        fprintf(stderr, "fmi3DoStep(%.17g, %.17g): terminate %d, early return %d (at %.17g), event %d\n", t, h,
                terminate, early, last, event);
        return -1;
    }
    return s;
}
static int terminate(Component c) { return fmi3Terminate(c); }
static void free_instance(Component c) { fmi3FreeInstance(c); }
#else
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *(*allocate)(size_t, size_t);
    void (*free)(void *);
    void (*step_finished)(void *, int);
    void *environment;
} Callbacks;

static void logger(void *env, const char *instance, int status, const char *category, const char *message, ...) {
    va_list args;
    (void)env;
    fprintf(stderr, "[%s %d %s] ", instance ? instance : "?", status, category ? category : "?");
    va_start(args, message);
    vfprintf(stderr, message, args);
    va_end(args);
    fputc('\n', stderr);
}

#define FMI_FUNCTIONS(X)                                                                          \
    X(Component, fmi2Instantiate, const char *, int, const char *, const char *, const Callbacks *, \
      int, int)                                                                                   \
    X(void, fmi2FreeInstance, Component)                                                          \
    X(int, fmi2SetupExperiment, Component, int, double, double, int, double)                      \
    X(int, fmi2EnterInitializationMode, Component)                                                \
    X(int, fmi2ExitInitializationMode, Component)                                                 \
    X(int, fmi2Terminate, Component)                                                              \
    X(int, fmi2SetReal, Component, const ValueReference *, size_t, const double *)                \
    X(int, fmi2SetInteger, Component, const ValueReference *, size_t, const int *)                \
    X(int, fmi2SetBoolean, Component, const ValueReference *, size_t, const int *)                \
    X(int, fmi2GetReal, Component, const ValueReference *, size_t, double *)                      \
    X(int, fmi2GetInteger, Component, const ValueReference *, size_t, int *)                      \
    X(int, fmi2GetBoolean, Component, const ValueReference *, size_t, int *)                      \
    X(int, fmi2DoStep, Component, double, double, int)

#define DECLARE(ret, name, ...) static ret (*name)(__VA_ARGS__);
FMI_FUNCTIONS(DECLARE)

/* The calls of a case, the same for both interfaces. */
static Component instantiate(const char *guid) {
    static const Callbacks callbacks = {logger, calloc, free, NULL, NULL};
    return fmi2Instantiate("host", 1 /* fmi2CoSimulation */, guid, NULL, &callbacks, 0, 0);
}
static int enter_initialization(Component c, double stop) {
    int s = fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, stop);
    return s != 0 ? s : fmi2EnterInitializationMode(c);
}
static int exit_initialization(Component c) { return fmi2ExitInitializationMode(c); }
static int set_real(Component c, ValueReference vr, double v) { return fmi2SetReal(c, &vr, 1, &v); }
static int set_int(Component c, ValueReference vr, int v) { return fmi2SetInteger(c, &vr, 1, &v); }
static int set_enum(Component c, ValueReference vr, int v) { return fmi2SetInteger(c, &vr, 1, &v); }
static int set_bool(Component c, ValueReference vr, int v) { return fmi2SetBoolean(c, &vr, 1, &v); }
static int get_real(Component c, ValueReference vr, double *v) { return fmi2GetReal(c, &vr, 1, v); }
static int get_int(Component c, ValueReference vr, int *v) { return fmi2GetInteger(c, &vr, 1, v); }
static int get_bool(Component c, ValueReference vr, int *v) { return fmi2GetBoolean(c, &vr, 1, v); }
static int do_step(Component c, double t, double h) { return fmi2DoStep(c, t, h, 1); }
static int terminate(Component c) { return fmi2Terminate(c); }
static void free_instance(Component c) { fmi2FreeInstance(c); }
#endif

#define CHECK(call)                                                                 \
    do {                                                                            \
        int status_ = (call);                                                       \
        if (status_ != 0) {                                                         \
            fprintf(stderr, "case %d: %s returned %d\n", case_no, #call, status_); \
            return 1;                                                               \
        }                                                                           \
    } while (0)

static int parse_vr(const char *text, ValueReference *vr, const char **rest) {
    char *end;
    unsigned long value = strtoul(text, &end, 10);
    if (end == text || value > 0xffffffffUL) return 0;
    *vr = (ValueReference)value;
    *rest = end;
    return 1;
}

/* Runs one case from its SPECs; prints its outputs. */
static int run_case(int case_no, const char *guid, double stop, double step, char **specs, int n) {
    Component c = instantiate(guid);
    if (!c) {
        fprintf(stderr, "case %d: instantiation failed\n", case_no);
        return 1;
    }
    CHECK(enter_initialization(c, stop));
    for (int k = 0; k < n; k++) {
        ValueReference vr;
        const char *rest;
        char kind = specs[k][0];
        if (kind != 'i' && kind != 'e' && kind != 'b' && kind != 'r') continue;
        if (!parse_vr(specs[k] + 1, &vr, &rest) || *rest != '=') {
            fprintf(stderr, "bad spec %s\n", specs[k]);
            return 2;
        }
        if (kind == 'r') {
            double value = strtod(rest + 1, NULL);
            CHECK(set_real(c, vr, value));
        } else {
            int value = atoi(rest + 1);
            if (kind == 'i') CHECK(set_int(c, vr, value));
            else if (kind == 'e') CHECK(set_enum(c, vr, value));
            else CHECK(set_bool(c, vr, value));
        }
    }
    CHECK(exit_initialization(c));
    /* The communication points are k * step, not a running sum. */
    long steps = (long)(stop / step + 0.5);
    for (long k = 0; k < steps; k++) CHECK(do_step(c, (double)k * step, step));
    printf("case %d\n", case_no);
    for (int k = 0; k < n; k++) {
        ValueReference vr;
        const char *rest;
        char kind = specs[k][0];
        if (kind != 'R' && kind != 'I' && kind != 'B') continue;
        if (!parse_vr(specs[k] + 1, &vr, &rest) || *rest != '\0') {
            fprintf(stderr, "bad spec %s\n", specs[k]);
            return 2;
        }
        if (kind == 'R') {
            double value;
            uint64_t bits;
            CHECK(get_real(c, vr, &value));
            memcpy(&bits, &value, sizeof bits);
            printf("R%u %.17g %016" PRIx64 "\n", vr, value, bits);
        } else {
            int value;
            if (kind == 'I') CHECK(get_int(c, vr, &value));
            else CHECK(get_bool(c, vr, &value));
            printf("%c%u %d %08x\n", kind, vr, value, (unsigned)value);
        }
    }
    CHECK(terminate(c));
    free_instance(c);
    return 0;
}

int main(int argc, char **argv) {
    if (argc < 6 || strcmp(argv[5], "case") != 0) {
        fprintf(stderr, "usage: host LIB GUID STOP STEP case SPEC... [case SPEC...]...\n");
        return 2;
    }
    Lib lib = lib_open(argv[1]);
    if (!lib) {
        lib_error(argv[1]);
        return 2;
    }
#define LOAD(ret, name, ...)                                  \
    name = (ret(*)(__VA_ARGS__))lib_sym(lib, #name);          \
    if (!name) {                                              \
        fprintf(stderr, "%s: no symbol %s\n", argv[1], #name); \
        return 2;                                             \
    }
    FMI_FUNCTIONS(LOAD)
    double stop = strtod(argv[3], NULL), step = strtod(argv[4], NULL);
    if (!(stop > 0.0) || !(step > 0.0)) {
        fprintf(stderr, "STOP and STEP must be positive\n");
        return 2;
    }
    int case_no = 0;
    for (int k = 5; k < argc;) {
        int end = k + 1;
        while (end < argc && strcmp(argv[end], "case") != 0) end++;
        int status = run_case(++case_no, argv[2], stop, step, argv + k + 1, end - k - 1);
        if (status) return status;
        k = end;
    }
    fflush(stdout);
    return 0;
}
