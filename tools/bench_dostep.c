/* Cost of fmi2DoStep called from C in a loop: the 500 s default circle at
 * h = 0.01 s (50 000 calls, no outputs read), best of 15 runs, printed as
 * `dostep_ns=<ns per call>`. tools/bench_fmu.py builds and runs it beside
 * the core's own step rate.
 *
 *   cc -O2 -o bench_dostep tools/bench_dostep.c -ldl
 *   ./bench_dostep dist/fmu/binaries/linux64/AuvTracking.so '{guid}'
 */
#include <dlfcn.h>
#include <stdarg.h>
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

int main(int argc, char **argv)
{
    if (argc != 3) { fprintf(stderr, "usage: %s LIBRARY GUID\n", argv[0]); return 2; }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) { fprintf(stderr, "%s\n", dlerror()); return 2; }
    Component (*instantiate)(const char *, int, const char *, const char *, const Callbacks *, int, int) =
        sym(lib, "fmi2Instantiate");
    int (*setup)(Component, int, double, double, int, double) = sym(lib, "fmi2SetupExperiment");
    int (*enter)(Component) = sym(lib, "fmi2EnterInitializationMode");
    int (*exit_init)(Component) = sym(lib, "fmi2ExitInitializationMode");
    int (*do_step)(Component, double, double, int) = sym(lib, "fmi2DoStep");
    void (*free_instance)(Component) = sym(lib, "fmi2FreeInstance");
    Callbacks cb = {logger, 0, 0, 0, 0};
    const int n = 50000;
    const double h = 0.01;
    double best = 1e300;
    for (int run = 0; run < 15; run++) {
        Component c = instantiate("bench", 1, argv[2], "", &cb, 0, 0);
        if (!c || setup(c, 0, 0.0, 0.0, 0, 0.0) || enter(c) || exit_init(c)) {
            fprintf(stderr, "initialization failed\n");
            return 1;
        }
        double t0 = now();
        for (int i = 0; i < n; i++) {
            if (do_step(c, i * h, h, 1) != 0) { fprintf(stderr, "step %d failed\n", i); return 1; }
        }
        double wall = now() - t0;
        if (wall < best) best = wall;
        free_instance(c);
    }
    printf("dostep_ns=%.1f\n", best / n * 1e9);
    return 0;
}
