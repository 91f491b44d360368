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
 * Linux:   gcc -O2 -o host host.c -ldl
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
    static const Callbacks callbacks = {logger, calloc, free, NULL, NULL};
    Component c = fmi2Instantiate("host", 1 /* fmi2CoSimulation */, guid, NULL, &callbacks, 0, 0);
    if (!c) {
        fprintf(stderr, "case %d: fmi2Instantiate failed\n", case_no);
        return 1;
    }
    CHECK(fmi2SetupExperiment(c, 0, 0.0, 0.0, 1, stop));
    CHECK(fmi2EnterInitializationMode(c));
    for (int k = 0; k < n; k++) {
        ValueReference vr;
        const char *rest;
        char kind = specs[k][0];
        if (kind != 'i' && kind != 'b' && kind != 'r') continue;
        if (!parse_vr(specs[k] + 1, &vr, &rest) || *rest != '=') {
            fprintf(stderr, "bad spec %s\n", specs[k]);
            return 2;
        }
        if (kind == 'r') {
            double value = strtod(rest + 1, NULL);
            CHECK(fmi2SetReal(c, &vr, 1, &value));
        } else {
            int value = atoi(rest + 1);
            if (kind == 'i') CHECK(fmi2SetInteger(c, &vr, 1, &value));
            else CHECK(fmi2SetBoolean(c, &vr, 1, &value));
        }
    }
    CHECK(fmi2ExitInitializationMode(c));
    /* The communication points are k * step, not a running sum. */
    long steps = (long)(stop / step + 0.5);
    for (long k = 0; k < steps; k++) CHECK(fmi2DoStep(c, (double)k * step, step, 1));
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
            CHECK(fmi2GetReal(c, &vr, 1, &value));
            memcpy(&bits, &value, sizeof bits);
            printf("R%u %.17g %016" PRIx64 "\n", vr, value, bits);
        } else {
            int value;
            if (kind == 'I') CHECK(fmi2GetInteger(c, &vr, 1, &value));
            else CHECK(fmi2GetBoolean(c, &vr, 1, &value));
            printf("%c%u %d %08x\n", kind, vr, value, (unsigned)value);
        }
    }
    CHECK(fmi2Terminate(c));
    fmi2FreeInstance(c);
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
