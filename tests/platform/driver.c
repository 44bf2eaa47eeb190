/* A small FMI 2.0 co-simulation master in C (FMI 3.0 compiled with -DFMI3), compiled for each
 * platform the FMU ships for and run there (natively, under Wine, under qemu-aarch64), so that
 * the binary inside the FMU is exercised the way an importer on that platform calls it.
 *
 *   driver LIBRARY EXPERIMENT
 *
 * EXPERIMENT is a text file of lines (tests/python/test_platforms.py writes them):
 *   guid GUID                    the FMU's GUID
 *   tolerance T                  relative tolerance for fmi2SetupExperiment
 *   stop T                       stop time
 *   step H                       communication step
 *   set VR VALUE                 a value set in initialisation mode
 *   at T VR VALUE                an input switched at communication point T
 *   out VR                       a Real output recorded at every point
 *   count VR                     an Integer (a solver counter) printed at the end
 * Writes one line per communication point: the time and each output as the 16 hex digits of
 * its IEEE-754 bits (so that platforms can be compared bit for bit), and the counters at the
 * end. Exits non-zero on any status but OK. */

#include <inttypes.h>
#include <stdarg.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
typedef HMODULE Library;
static Library open_library(const char *path) { return LoadLibraryA(path); }
static void *symbol(Library lib, const char *name) { return (void *)GetProcAddress(lib, name); }
#else
#include <dlfcn.h>
typedef void *Library;
static Library open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *symbol(Library lib, const char *name) { return dlsym(lib, name); }
#endif

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef int fmi2Status;
typedef fmi2Status (*Plain)(fmi2Component);
typedef void (*FreeInstance)(fmi2Component);

#ifdef FMI3
/* FMI 3.0: the same calls under its names; the experiment comes with initialisation mode,
 * arrays carry their number of values, the step answers four flags. */
#define PREFIX "fmi3"
typedef void (*Logger)(void *, int, const char *, const char *);
typedef fmi2Component (*Instantiate)(const char *, const char *, const char *, bool, bool, bool,
                                     bool, const fmi2ValueReference *, size_t, void *, Logger,
                                     void *);
typedef fmi2Status (*Enter)(fmi2Component, bool, double, double, bool, double);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const double *,
                              size_t);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, double *, size_t);
typedef fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference *, size_t, int *, size_t);
typedef fmi2Status (*DoStep)(fmi2Component, double, double, bool, bool *, bool *, bool *, double *);

static void logger(void *env, int status, const char *category, const char *message) {
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", status, category, message);
}
#define N_VALUES(n) , (n)
#else
#define PREFIX "fmi2"
typedef void (*Logger)(void *, const char *, int, const char *, const char *, ...);
typedef struct {
    Logger logger;
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(void *, int);
    void *componentEnvironment;
} Callbacks;

typedef fmi2Component (*Instantiate)(const char *, int, const char *, const char *,
                                     const Callbacks *, int, int);
typedef fmi2Status (*Setup)(fmi2Component, int, double, double, int, double);
typedef fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const double *);
typedef fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, double *);
typedef fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference *, size_t, int *);
typedef fmi2Status (*DoStep)(fmi2Component, double, double, int);

static void logger(void *env, const char *name, int status, const char *category,
                   const char *message, ...) {
    va_list ap;
    (void)env;
    fprintf(stderr, "[%s %d %s] ", name, status, category);
    va_start(ap, message);
    vfprintf(stderr, message, ap);
    va_end(ap);
    fputc('\n', stderr);
}
#define N_VALUES(n)
#endif

#define MAX_ITEMS 4096

static void *need(Library lib, const char *name) {
    void *f = symbol(lib, name);
    if (!f) {
        fprintf(stderr, "driver: the library does not export %s\n", name);
        exit(2);
    }
    return f;
}

static void check(fmi2Status s, const char *what, double t) {
    if (s != 0) {
        fprintf(stderr, "driver: %s returned status %d at t = %.17g\n", what, s, t);
        exit(3);
    }
}

static void hex(double x) {
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    printf(" %016" PRIx64, bits);
}

int main(int argc, char **argv) {
    char guid[128] = "", line[512];
    double tolerance = 1e-6, stop = 1.0, step = 1e-3;
    fmi2ValueReference set_vr[MAX_ITEMS], at_vr[MAX_ITEMS], out_vr[64], cnt_vr[64];
    double set_val[MAX_ITEMS], at_t[MAX_ITEMS], at_val[MAX_ITEMS], out_val[64];
    int cnt_val[64];
    size_t n_set = 0, n_at = 0, n_out = 0, n_cnt = 0, next_at = 0;
    FILE *f;
    Library lib;
#ifndef FMI3
    Callbacks cb = {logger, calloc, free, NULL, NULL};
#endif
    fmi2Component c;
    double t = 0.0;
    long k, n;

    if (argc != 3) {
        fprintf(stderr, "usage: driver LIBRARY EXPERIMENT\n");
        return 2;
    }
    f = fopen(argv[2], "r");
    if (!f) {
        fprintf(stderr, "driver: cannot read %s\n", argv[2]);
        return 2;
    }
    while (fgets(line, sizeof line, f)) {
        unsigned vr;
        double a, b;
        if (sscanf(line, "guid %127s", guid) == 1) continue;
        if (sscanf(line, "tolerance %lf", &tolerance) == 1) continue;
        if (sscanf(line, "stop %lf", &stop) == 1) continue;
        if (sscanf(line, "step %lf", &step) == 1) continue;
        if (sscanf(line, "set %u %lf", &vr, &a) == 2 && n_set < MAX_ITEMS) {
            set_vr[n_set] = vr;
            set_val[n_set++] = a;
        } else if (sscanf(line, "at %lf %u %lf", &a, &vr, &b) == 3 && n_at < MAX_ITEMS) {
            at_t[n_at] = a;
            at_vr[n_at] = vr;
            at_val[n_at++] = b;
        } else if (sscanf(line, "out %u", &vr) == 1 && n_out < 64) {
            out_vr[n_out++] = vr;
        } else if (sscanf(line, "count %u", &vr) == 1 && n_cnt < 64) {
            cnt_vr[n_cnt++] = vr;
        }
    }
    fclose(f);

    lib = open_library(argv[1]);
    if (!lib) {
        fprintf(stderr, "driver: cannot load %s\n", argv[1]);
        return 2;
    }
    {
#ifdef FMI3
        Instantiate instantiate = (Instantiate)need(lib, "fmi3InstantiateCoSimulation");
        Enter enter = (Enter)need(lib, "fmi3EnterInitializationMode");
        SetReal set_real = (SetReal)need(lib, "fmi3SetFloat64");
        GetReal get_real = (GetReal)need(lib, "fmi3GetFloat64");
        GetInteger get_integer = (GetInteger)need(lib, "fmi3GetInt32");
        bool event, stop_now, early;
        double last;
#else
        Instantiate instantiate = (Instantiate)need(lib, "fmi2Instantiate");
        Setup setup = (Setup)need(lib, "fmi2SetupExperiment");
        Plain enter = (Plain)need(lib, "fmi2EnterInitializationMode");
        SetReal set_real = (SetReal)need(lib, "fmi2SetReal");
        GetReal get_real = (GetReal)need(lib, "fmi2GetReal");
        GetInteger get_integer = (GetInteger)need(lib, "fmi2GetInteger");
#endif
        Plain exit_init = (Plain)need(lib, PREFIX "ExitInitializationMode");
        Plain terminate = (Plain)need(lib, PREFIX "Terminate");
        DoStep do_step = (DoStep)need(lib, PREFIX "DoStep");
        FreeInstance free_instance = (FreeInstance)need(lib, PREFIX "FreeInstance");

#ifdef FMI3
        c = instantiate("driver", guid, "", false, false, false, false, NULL, 0, NULL, logger, NULL);
#else
        c = instantiate("driver", 1, guid, "", &cb, 0, 0);
#endif
        if (!c) {
            fprintf(stderr, "driver: the instantiation failed\n");
            return 3;
        }
#ifdef FMI3
        check(enter(c, true, tolerance, 0.0, true, stop), "fmi3EnterInitializationMode", t);
#else
        check(setup(c, 1, tolerance, 0.0, 1, stop), "fmi2SetupExperiment", t);
        check(enter(c), "fmi2EnterInitializationMode", t);
#endif
        check(set_real(c, set_vr, n_set, set_val N_VALUES(n_set)), "SetReal", t);
        check(exit_init(c), "ExitInitializationMode", t);
        n = (long)(stop / step + 0.5);
        for (k = 0; k <= n; k++) {
            t = k * step;
            check(get_real(c, out_vr, n_out, out_val N_VALUES(n_out)), "GetReal", t);
            hex(t);
            for (size_t i = 0; i < n_out; i++) hex(out_val[i]);
            putchar('\n');
            if (k == n) break;
            while (next_at < n_at && at_t[next_at] <= t + 0.5 * step) {
                check(set_real(c, &at_vr[next_at], 1, &at_val[next_at] N_VALUES(1)), "SetReal", t);
                next_at++;
            }
#ifdef FMI3
            check(do_step(c, t, step, true, &event, &stop_now, &early, &last), "fmi3DoStep", t);
            if (event || stop_now || early || last < t + 0.5 * step || last > t + 1.5 * step) {
                fprintf(stderr, "driver: fmi3DoStep flags %d %d %d, last %.17g at t = %.17g\n",
                        event, stop_now, early, last, t);
                return 3;
            }
#else
            check(do_step(c, t, step, 1), "fmi2DoStep", t);
#endif
        }
        check(get_integer(c, cnt_vr, n_cnt, cnt_val N_VALUES(n_cnt)), "GetInteger", t);
        printf("counters");
        for (size_t i = 0; i < n_cnt; i++) printf(" %d", cnt_val[i]);
        putchar('\n');
        check(terminate(c), "Terminate", t);
        free_instance(c);
    }
    return 0;
}
