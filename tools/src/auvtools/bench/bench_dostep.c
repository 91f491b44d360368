/* Cost of fmi2DoStep called from C in a loop: the 500 s default circle at
 * h = 0.01 s (50 000 calls, no outputs read), best of 15 runs, printed as
 * `dostep_ns=<ns per call>`. Given the FMI 3.0 instantiation token too, it
 * times fmi3DoStep of the same library the same way, the runs of the two
 * interfaces alternating so that both see the same machine, and prints
 * `dostep3_ns=<ns per call> ratio=<fmi3 / fmi2>`. auvtools.bench.fmu builds
 * and runs it beside the core's own step rate.
 *
 *   cc -O2 -o bench_dostep tools/src/auvtools/bench/bench_dostep.c -ldl
 *   ./bench_dostep dist/fmu/binaries/linux64/AuvTracking.so '{guid}' ['{token}' [RUNS]]
 *
 * RUNS (default 15) of 1 suits callgrind, whose instruction counts per
 * call do not depend on the load of the machine:
 *
 *   valgrind --tool=callgrind ./bench_dostep LIB '{guid}' '{token}' 1
 *   callgrind_annotate --inclusive=yes callgrind.out.* | grep DoStep
 */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <time.h>

typedef void *Component;
typedef struct {
    void (*logger)(void *, const char *, int, const char *, const char *, ...);
    void *allocate, *free, *step_finished, *env;
} Callbacks;

static void logger(void *env, const char *name, int status, const char *cat, const char *msg, ...)
{
    (void)env;
    if (status >= 3) fprintf(stderr, "%s [%s] %s\n", name, cat, msg);
}

static void log_message(void *env, int status, const char *cat, const char *msg)
{
    (void)env;
    if (status >= 3) fprintf(stderr, "[%s] %s\n", cat, msg);
}

static void *sym(void *lib, const char *name)
{
    void *p = dlsym(lib, name);
    if (!p) { fprintf(stderr, "missing %s\n", name); exit(2); }
    return p;
}

static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

enum { N = 50000 };
static const double H = 0.01;

/* FMI 2.0: one run of N steps, its wall time (s). */
static double run2(void *lib, const char *guid)
{
    Component (*instantiate)(const char *, int, const char *, const char *, const Callbacks *, int, int) =
        sym(lib, "fmi2Instantiate");
    int (*setup)(Component, int, double, double, int, double) = sym(lib, "fmi2SetupExperiment");
    int (*enter)(Component) = sym(lib, "fmi2EnterInitializationMode");
    int (*exit_init)(Component) = sym(lib, "fmi2ExitInitializationMode");
    int (*do_step)(Component, double, double, int) = sym(lib, "fmi2DoStep");
    void (*free_instance)(Component) = sym(lib, "fmi2FreeInstance");
    static Callbacks cb = {logger, 0, 0, 0, 0};
    Component c = instantiate("bench", 1, guid, "", &cb, 0, 0);
    if (!c || setup(c, 0, 0.0, 0.0, 0, 0.0) || enter(c) || exit_init(c)) {
        fprintf(stderr, "FMI 2.0 initialization failed\n");
        exit(1);
    }
    double t0 = now();
    for (int i = 0; i < N; i++) {
        if (do_step(c, i * H, H, 1) != 0) { fprintf(stderr, "fmi2DoStep %d failed\n", i); exit(1); }
    }
    double wall = now() - t0;
    free_instance(c);
    return wall;
}

/* FMI 3.0: the same run through fmi3InstantiateCoSimulation and fmi3DoStep. */
static double run3(void *lib, const char *token)
{
    Component (*instantiate)(const char *, const char *, const char *, bool, bool, bool, bool,
                             const unsigned *, size_t, void *,
                             void (*)(void *, int, const char *, const char *), void *) =
        sym(lib, "fmi3InstantiateCoSimulation");
    int (*enter)(Component, bool, double, double, bool, double) = sym(lib, "fmi3EnterInitializationMode");
    int (*exit_init)(Component) = sym(lib, "fmi3ExitInitializationMode");
    int (*do_step)(Component, double, double, bool, bool *, bool *, bool *, double *) = sym(lib, "fmi3DoStep");
    void (*free_instance)(Component) = sym(lib, "fmi3FreeInstance");
    Component c = instantiate("bench", token, NULL, false, false, false, false, NULL, 0, NULL, log_message, NULL);
    if (!c || enter(c, false, 0.0, 0.0, false, 0.0) || exit_init(c)) {
        fprintf(stderr, "FMI 3.0 initialization failed\n");
        exit(1);
    }
    bool event, terminate, early;
    double last;
    double t0 = now();
    for (int i = 0; i < N; i++) {
        if (do_step(c, i * H, H, true, &event, &terminate, &early, &last) != 0) {
            fprintf(stderr, "fmi3DoStep %d failed\n", i);
            exit(1);
        }
    }
    double wall = now() - t0;
    free_instance(c);
    return wall;
}

int main(int argc, char **argv)
{
    if (argc < 3 || argc > 5) { fprintf(stderr, "usage: %s LIBRARY GUID [TOKEN [RUNS]]\n", argv[0]); return 2; }
    int runs = argc == 5 ? atoi(argv[4]) : 15;
    if (runs < 1) { fprintf(stderr, "RUNS must be at least 1\n"); return 2; }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    double best2 = 1e300, best3 = 1e300;
    for (int run = 0; run < runs; run++) {
        double w = run2(lib, argv[2]);
        if (w < best2) best2 = w;
        if (argc >= 4) {
            w = run3(lib, argv[3]);
            if (w < best3) best3 = w;
        }
    }
    printf("dostep_ns=%.1f", best2 / N * 1e9);
    if (argc >= 4) printf(" dostep3_ns=%.1f ratio=%.3f", best3 / N * 1e9, best3 / best2);
    printf("\n");
    return 0;
}
