/* A minimal FMI 2.0 Co-Simulation host for memory checks (tests/python/test_memory.py, scripts/memcheck) and for
 * the cross-platform checks (scripts/test-platforms: the same source built natively, with mingw-w64 and with the
 * aarch64 cross compiler, run under Wine and qemu-user).
 *
 *   lifecycle SO GUID lifecycle   full lifecycle, run under valgrind: instantiate, set up, initialize, 1000 steps,
 *                                 get/set values, get/set/serialize/deserialize/free FMU states, a refused call,
 *                                 reset, a second run, terminate, free. Exit 0 when every status was as expected.
 *   lifecycle SO GUID rss N       RSS (from /proc/self/statm) around N instantiate/free cycles and N get/free
 *                                 FMU-state cycles, after a warm-up of N/10 cycles each; prints one JSON line.
 *                                 (Linux only.)
 *   lifecycle SO GUID reload N    N times: load the library, instantiate, initialize, 200 steps (every output read
 *                                 after every step), free, unload it and check that it is really gone (no pinning);
 *                                 every load's outputs must equal the first load's bit for bit. Run under valgrind,
 *                                 memory the library keeps in process-wide stores would show as lost (its statics
 *                                 unmapped with it). (Linux/POSIX only.)
 *   lifecycle SO GUID unload N URI
 *                                 the same for any FMU of the workspace (no value references): N times load,
 *                                 instantiate with resources at URI, initialize, 10 steps, free, unload.
 *   lifecycle SO GUID trace N K OUT STATE VR...
 *                                 N steps of 1 ms from t = 0 with an input change every second; after every step
 *                                 the Reals VR... are appended to OUT (native little-endian doubles, N rows); the
 *                                 FMU state after step K is serialized into STATE.
 *   lifecycle SO GUID resume N K OUT STATE VR...
 *                                 instantiates, deserializes STATE (from any platform), sets it and runs steps
 *                                 K+1..N as trace does, writing their N-K rows to OUT.
 *
 * Loads the FMU's shared library with dlopen (LoadLibrary on Windows), so a leak checker sees only the FMU, this
 * host and libc. The logger is a real variadic C function that formats the message with vsnprintf.
 */
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
#include <windows.h>
#else
#include <dlfcn.h>
#include <unistd.h>
#endif

typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Byte;
typedef const char *fmi2String;
#define fmi2True 1
#define fmi2False 0
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;

typedef struct {
    void (*logger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
    void *(*allocateMemory)(size_t, size_t);
    void (*freeMemory)(void *);
    void (*stepFinished)(fmi2ComponentEnvironment, fmi2Status);
    fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

static fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *,
                                    fmi2Boolean, fmi2Boolean);
static void (*FreeInstance)(fmi2Component);
static fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
static fmi2Status (*EnterInitializationMode)(fmi2Component);
static fmi2Status (*ExitInitializationMode)(fmi2Component);
static fmi2Status (*Terminate)(fmi2Component);
static fmi2Status (*Reset)(fmi2Component);
static fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
static fmi2Status (*SetReal)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *);
static fmi2Status (*GetInteger)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Integer *);
static fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *);
static fmi2Status (*GetBoolean)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Boolean *);
static fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
static fmi2Status (*GetFMUstate)(fmi2Component, fmi2FMUstate *);
static fmi2Status (*SetFMUstate)(fmi2Component, fmi2FMUstate);
static fmi2Status (*FreeFMUstate)(fmi2Component, fmi2FMUstate *);
static fmi2Status (*SerializedFMUstateSize)(fmi2Component, fmi2FMUstate, size_t *);
static fmi2Status (*SerializeFMUstate)(fmi2Component, fmi2FMUstate, fmi2Byte *, size_t);
static fmi2Status (*DeSerializeFMUstate)(fmi2Component, const fmi2Byte *, size_t, fmi2FMUstate *);
static fmi2Status (*SetDebugLogging)(fmi2Component, fmi2Boolean, size_t, const fmi2String *);

static int failures = 0;
static int messages = 0;
static int quiet = 0;

static void logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                   fmi2String message, ...) {
    char buf[4096];
    va_list ap;
    (void)env;
    va_start(ap, message);
    vsnprintf(buf, sizeof buf, message, ap);
    va_end(ap);
    messages++;
    if (!quiet) fprintf(stderr, "[%s] %d %s: %s\n", name, (int)status, category, buf);
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

#define EXPECT(call, want)                                                                      \
    do {                                                                                        \
        fmi2Status s_ = (call);                                                                 \
        if (s_ != (want)) {                                                                     \
            fprintf(stderr, "%s:%d: %s returned %d, expected %d\n", __FILE__, __LINE__, #call,  \
                    (int)s_, (int)(want));                                                      \
            failures++;                                                                         \
        }                                                                                       \
    } while (0)

#ifdef _WIN32
static void *open_library(const char *path) { return (void *)LoadLibraryA(path); }
static void *find_symbol(void *lib, const char *name) { return (void *)GetProcAddress((HMODULE)lib, name); }
static const char *load_error(void) {
    static char text[64];
    snprintf(text, sizeof text, "LoadLibrary error %lu", (unsigned long)GetLastError());
    return text;
}
#else
static void *open_library(const char *path) { return dlopen(path, RTLD_NOW | RTLD_LOCAL); }
static void *find_symbol(void *lib, const char *name) { return dlsym(lib, name); }
static const char *load_error(void) { return dlerror(); }
#endif

static void *sym(void *lib, const char *name) {
    void *p = find_symbol(lib, name);
    if (!p) {
        fprintf(stderr, "missing symbol %s\n", name);
        exit(2);
    }
    return p;
}

static void *load(const char *so) {
    void *lib = open_library(so);
    if (!lib) {
        fprintf(stderr, "loading %s: %s\n", so, load_error());
        exit(2);
    }
    *(void **)&Instantiate = sym(lib, "fmi2Instantiate");
    *(void **)&FreeInstance = sym(lib, "fmi2FreeInstance");
    *(void **)&SetupExperiment = sym(lib, "fmi2SetupExperiment");
    *(void **)&EnterInitializationMode = sym(lib, "fmi2EnterInitializationMode");
    *(void **)&ExitInitializationMode = sym(lib, "fmi2ExitInitializationMode");
    *(void **)&Terminate = sym(lib, "fmi2Terminate");
    *(void **)&Reset = sym(lib, "fmi2Reset");
    *(void **)&GetReal = sym(lib, "fmi2GetReal");
    *(void **)&SetReal = sym(lib, "fmi2SetReal");
    *(void **)&GetInteger = sym(lib, "fmi2GetInteger");
    *(void **)&SetInteger = sym(lib, "fmi2SetInteger");
    *(void **)&GetBoolean = sym(lib, "fmi2GetBoolean");
    *(void **)&DoStep = sym(lib, "fmi2DoStep");
    *(void **)&GetFMUstate = sym(lib, "fmi2GetFMUstate");
    *(void **)&SetFMUstate = sym(lib, "fmi2SetFMUstate");
    *(void **)&FreeFMUstate = sym(lib, "fmi2FreeFMUstate");
    *(void **)&SerializedFMUstateSize = sym(lib, "fmi2SerializedFMUstateSize");
    *(void **)&SerializeFMUstate = sym(lib, "fmi2SerializeFMUstate");
    *(void **)&DeSerializeFMUstate = sym(lib, "fmi2DeSerializeFMUstate");
    *(void **)&SetDebugLogging = sym(lib, "fmi2SetDebugLogging");
    /* the library stays loaded until exit (but in the reload mode), so that leak reports keep its symbols */
    return lib;
}

/* value references of the model description (checked by the Python tests against modelDescription.xml) */
enum { VR_SPEED = 60, VR_HEIGHT = 61, VR_DAMPING_FRONT = 12, VR_SEED = 4, VR_OUT_FIRST = 100, VR_OUT_LAST = 121 };

static void run(fmi2Component c, double *t, int steps) {
    const double h = 0.001;
    fmi2ValueReference out[VR_OUT_LAST - VR_OUT_FIRST + 1];
    double y[VR_OUT_LAST - VR_OUT_FIRST + 1];
    size_t n = sizeof out / sizeof out[0];
    for (size_t k = 0; k < n; k++) out[k] = VR_OUT_FIRST + (fmi2ValueReference)k;
    for (int k = 0; k < steps; k++) {
        if (k % 100 == 50) {
            fmi2ValueReference vr[2] = {VR_SPEED, VR_DAMPING_FRONT};
            double x[2] = {10.0 + k / 100, 3000.0 + k};
            EXPECT(SetReal(c, vr, 2, x), fmi2OK);
        }
        fmi2Status s = DoStep(c, *t, h, fmi2True);
        if (s != fmi2OK && s != fmi2Warning) {
            fprintf(stderr, "DoStep at %g: %d\n", *t, (int)s);
            failures++;
            return;
        }
        *t += h;
        EXPECT(GetReal(c, out, n, y), fmi2OK);
    }
}

static int lifecycle(const char *guid) {
    fmi2Component c = Instantiate("memcheck", fmi2CoSimulation, guid, "file:///nonexistent/resources",
                                  &callbacks, fmi2False, fmi2True);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate returned NULL\n");
        return 1;
    }
    const fmi2String cats[] = {"logEvents"};
    EXPECT(SetDebugLogging(c, fmi2True, 1, cats), fmi2OK);
    fmi2ValueReference seed = VR_SEED;
    fmi2Integer seed_value = 7;
    for (int run_no = 0; run_no < 2; run_no++) {
        double t = 0.0;
        EXPECT(SetInteger(c, &seed, 1, &seed_value), fmi2OK);
        EXPECT(SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, 10.0), fmi2OK);
        EXPECT(EnterInitializationMode(c), fmi2OK);
        EXPECT(ExitInitializationMode(c), fmi2OK);
        run(c, &t, run_no == 0 ? 1000 : 200);

        /* FMU states: get, overwrite, serialize, deserialize, set, free */
        fmi2FMUstate s = NULL, s2 = NULL;
        EXPECT(GetFMUstate(c, &s), fmi2OK);
        double t_s = t;
        run(c, &t, 50);
        EXPECT(GetFMUstate(c, &s), fmi2OK); /* reuse: overwrites the state behind s */
        t_s = t;
        size_t size = 0;
        EXPECT(SerializedFMUstateSize(c, s, &size), fmi2OK);
        fmi2Byte *buf = malloc(size);
        EXPECT(SerializeFMUstate(c, s, buf, size), fmi2OK);
        EXPECT(DeSerializeFMUstate(c, buf, size, &s2), fmi2OK);
        EXPECT(DeSerializeFMUstate(c, buf, size, &s2), fmi2OK); /* into the existing state */
        EXPECT(DeSerializeFMUstate(c, buf, size / 2, &s2), fmi2Error); /* truncated: refused, s2 kept */
        EXPECT(Reset(c), fmi2OK);
        EXPECT(SetFMUstate(c, s2), fmi2OK);
        t = t_s;
        run(c, &t, 50);
        EXPECT(SetFMUstate(c, s), fmi2OK);
        t = t_s;
        run(c, &t, 20);
        EXPECT(FreeFMUstate(c, &s), fmi2OK);
        EXPECT(FreeFMUstate(c, &s2), fmi2OK);
        free(buf);

        /* a refused call (error path with its message), then reset */
        fmi2ValueReference bad = 99999;
        double x = 1.0;
        EXPECT(SetReal(c, &bad, 1, &x), fmi2Error);
        EXPECT(DoStep(c, t, 0.001, fmi2True), fmi2Error);
        EXPECT(Reset(c), fmi2OK);
    }
    /* a state that outlives its instance */
    fmi2FMUstate orphan = NULL;
    EXPECT(SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    EXPECT(EnterInitializationMode(c), fmi2OK);
    EXPECT(ExitInitializationMode(c), fmi2OK);
    double t = 0.0;
    run(c, &t, 10);
    EXPECT(GetFMUstate(c, &orphan), fmi2OK);
    EXPECT(Terminate(c), fmi2OK);
    FreeInstance(c);
    EXPECT(FreeFMUstate(NULL, &orphan), fmi2OK);

    /* refused instantiation (wrong GUID): nothing to free */
    c = Instantiate("wrong", fmi2CoSimulation, "{not-the-guid}", NULL, &callbacks, fmi2False, fmi2False);
    if (c) {
        fprintf(stderr, "instantiated with a wrong GUID\n");
        failures++;
        FreeInstance(c);
    }
    printf("lifecycle: %d failures, %d messages logged\n", failures, messages);
    return failures ? 1 : 0;
}

#ifndef _WIN32
static long rss_bytes(void) {
    long size = 0, resident = 0;
    FILE *f = fopen("/proc/self/statm", "r");
    if (!f || fscanf(f, "%ld %ld", &size, &resident) != 2) {
        fprintf(stderr, "cannot read /proc/self/statm\n");
        exit(2);
    }
    fclose(f);
    return resident * sysconf(_SC_PAGESIZE);
}

static void instantiate_free(const char *guid, int n) {
    for (int k = 0; k < n; k++) {
        fmi2Component c = Instantiate("cycle", fmi2CoSimulation, guid, NULL, &callbacks, fmi2False, fmi2False);
        if (!c) {
            failures++;
            return;
        }
        FreeInstance(c);
    }
}

static void state_cycles(fmi2Component c, int n) {
    for (int k = 0; k < n; k++) {
        fmi2FMUstate s = NULL;
        EXPECT(GetFMUstate(c, &s), fmi2OK);
        EXPECT(FreeFMUstate(c, &s), fmi2OK);
    }
}

static int rss(const char *guid, int n) {
    quiet = 1;
    int warm = n / 10;
    instantiate_free(guid, warm);
    long a0 = rss_bytes();
    instantiate_free(guid, n);
    long a1 = rss_bytes();

    fmi2Component c = Instantiate("states", fmi2CoSimulation, guid, NULL, &callbacks, fmi2False, fmi2False);
    EXPECT(SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
    EXPECT(EnterInitializationMode(c), fmi2OK);
    EXPECT(ExitInitializationMode(c), fmi2OK);
    double t = 0.0;
    run(c, &t, 100);
    size_t state_size = 0;
    fmi2FMUstate probe = NULL;
    EXPECT(GetFMUstate(c, &probe), fmi2OK);
    EXPECT(SerializedFMUstateSize(c, probe, &state_size), fmi2OK);
    EXPECT(FreeFMUstate(c, &probe), fmi2OK);
    state_cycles(c, warm);
    long b0 = rss_bytes();
    state_cycles(c, n);
    long b1 = rss_bytes();
    FreeInstance(c);
    printf("{\"cycles\": %d, \"warmup\": %d, \"instance_rss_before\": %ld, \"instance_rss_after\": %ld, "
           "\"state_rss_before\": %ld, \"state_rss_after\": %ld, \"serialized_state_bytes\": %zu, "
           "\"failures\": %d}\n",
           n, warm, a0, a1, b0, b1, state_size, failures);
    return failures ? 1 : 0;
}

/* Unloads the library and checks that it is gone (RTLD_NOLOAD finds it only if it is still mapped). */
static void unload(void *lib, const char *so) {
    if (dlclose(lib) != 0) {
        fprintf(stderr, "dlclose: %s\n", dlerror());
        failures++;
    }
    void *still = dlopen(so, RTLD_NOW | RTLD_NOLOAD);
    if (still) {
        fprintf(stderr, "the library stayed loaded after dlclose\n");
        failures++;
        dlclose(still);
    }
}

/* One drive on a fresh load of the library: every output after every step into rows (steps x outputs). */
static void reload_drive(const char *so, const char *guid, double *rows, int steps, size_t n) {
    void *lib = load(so);
    fmi2ValueReference out[VR_OUT_LAST - VR_OUT_FIRST + 1];
    for (size_t k = 0; k < n; k++) out[k] = VR_OUT_FIRST + (fmi2ValueReference)k;
    fmi2Component c = Instantiate("reload", fmi2CoSimulation, guid, NULL, &callbacks, fmi2False, fmi2False);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate returned NULL\n");
        failures++;
    } else {
        EXPECT(SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, steps * 0.001), fmi2OK);
        EXPECT(EnterInitializationMode(c), fmi2OK);
        EXPECT(ExitInitializationMode(c), fmi2OK);
        for (int k = 0; k < steps; k++) {
            EXPECT(DoStep(c, k * 0.001, 0.001, fmi2True), fmi2OK);
            EXPECT(GetReal(c, out, n, rows + (size_t)k * n), fmi2OK);
        }
        EXPECT(Terminate(c), fmi2OK);
        FreeInstance(c);
    }
    unload(lib, so); /* an unload that did not happen would prove nothing */
}

static int unload_cycles(const char *so, const char *guid, int loads, const char *resources) {
    quiet = 1;
    for (int k = 0; k < loads; k++) {
        void *lib = load(so);
        fmi2Component c = Instantiate("unload", fmi2CoSimulation, guid, resources, &callbacks, fmi2False, fmi2False);
        if (!c) {
            fprintf(stderr, "fmi2Instantiate returned NULL\n");
            failures++;
        } else {
            EXPECT(SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0), fmi2OK);
            EXPECT(EnterInitializationMode(c), fmi2OK);
            EXPECT(ExitInitializationMode(c), fmi2OK);
            for (int j = 0; j < 10; j++) EXPECT(DoStep(c, j * 0.001, 0.001, fmi2True), fmi2OK);
            EXPECT(Terminate(c), fmi2OK);
            FreeInstance(c);
        }
        unload(lib, so);
    }
    printf("unload: %d loads, %d failures\n", loads, failures);
    return failures ? 1 : 0;
}

static int reload(const char *so, const char *guid, int loads) {
    enum { STEPS = 200 };
    size_t n = VR_OUT_LAST - VR_OUT_FIRST + 1;
    double *first = malloc(STEPS * n * sizeof *first), *again = malloc(STEPS * n * sizeof *again);
    int differing = 0;
    quiet = 1;
    for (int k = 0; k < loads; k++) {
        reload_drive(so, guid, k == 0 ? first : again, STEPS, n);
        if (k > 0 && memcmp(first, again, STEPS * n * sizeof *first) != 0) {
            fprintf(stderr, "load %d: the outputs differ from the first load's\n", k + 1);
            differing++;
        }
    }
    free(first);
    free(again);
    printf("reload: %d loads, %d failures, %d loads with outputs other than the first's\n", loads, failures,
           differing);
    return failures || differing ? 1 : 0;
}

#endif

/* Steps first..last-1 of the trace experiment: t = k h exactly as every platform computes it, an input change at
 * every k = 500 (mod 1000) that depends on k only, all VRs read after every step and appended to out. */
static int trace_steps(fmi2Component c, int first, int last, const fmi2ValueReference *vr, size_t n, FILE *out,
                       int save_after, const char *state_path) {
    const double h = 0.001;
    double *y = malloc(n * sizeof *y);
    for (int k = first; k < last; k++) {
        if (k % 1000 == 500) {
            fmi2ValueReference in[2] = {VR_SPEED, VR_DAMPING_FRONT};
            double x[2] = {12.0 + 2.0 * (k / 1000), 2500.0 + 100.0 * (k / 1000)};
            EXPECT(SetReal(c, in, 2, x), fmi2OK);
        }
        fmi2Status s = DoStep(c, k * h, h, fmi2True);
        if (s != fmi2OK && s != fmi2Warning) {
            fprintf(stderr, "DoStep at step %d: %d\n", k, (int)s);
            failures++;
            break;
        }
        EXPECT(GetReal(c, vr, n, y), fmi2OK);
        if (fwrite(y, sizeof *y, n, out) != n) {
            fprintf(stderr, "cannot write the trace\n");
            failures++;
            break;
        }
        if (k + 1 == save_after) {
            fmi2FMUstate st = NULL;
            size_t size = 0;
            EXPECT(GetFMUstate(c, &st), fmi2OK);
            EXPECT(SerializedFMUstateSize(c, st, &size), fmi2OK);
            fmi2Byte *buf = malloc(size);
            EXPECT(SerializeFMUstate(c, st, buf, size), fmi2OK);
            FILE *f = fopen(state_path, "wb");
            if (!f || fwrite(buf, 1, size, f) != size) {
                fprintf(stderr, "cannot write %s\n", state_path);
                failures++;
            }
            if (f) fclose(f);
            free(buf);
            EXPECT(FreeFMUstate(c, &st), fmi2OK);
        }
    }
    free(y);
    return failures;
}

/* trace / resume: argv = SO GUID MODE N K OUT STATE VR... */
static int trace(int argc, char **argv, int resume) {
    if (argc < 9) {
        fprintf(stderr, "usage: %s SO GUID %s N K OUT STATE VR...\n", argv[0], argv[3]);
        return 2;
    }
    int steps = atoi(argv[4]), k = atoi(argv[5]);
    size_t n = (size_t)(argc - 8);
    fmi2ValueReference *vr = malloc(n * sizeof *vr);
    for (size_t i = 0; i < n; i++) vr[i] = (fmi2ValueReference)strtoul(argv[8 + i], NULL, 10);
    quiet = 1;
    fmi2Component c = Instantiate("trace", fmi2CoSimulation, argv[2], NULL, &callbacks, fmi2False, fmi2False);
    if (!c) {
        fprintf(stderr, "fmi2Instantiate returned NULL\n");
        return 1;
    }
    EXPECT(SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2True, steps * 0.001), fmi2OK);
    EXPECT(EnterInitializationMode(c), fmi2OK);
    EXPECT(ExitInitializationMode(c), fmi2OK);
    int first = 0;
    if (resume) {
        FILE *f = fopen(argv[7], "rb");
        static fmi2Byte buf[1 << 20];
        size_t size = f ? fread(buf, 1, sizeof buf, f) : 0;
        if (f) fclose(f);
        if (size == 0 || size == sizeof buf) {
            fprintf(stderr, "cannot read the state %s\n", argv[7]);
            return 1;
        }
        fmi2FMUstate st = NULL;
        EXPECT(DeSerializeFMUstate(c, buf, size, &st), fmi2OK);
        EXPECT(SetFMUstate(c, st), fmi2OK);
        EXPECT(FreeFMUstate(c, &st), fmi2OK);
        first = k;
    }
    FILE *out = fopen(argv[6], "wb");
    if (!out) {
        fprintf(stderr, "cannot open %s\n", argv[6]);
        return 1;
    }
    if (failures == 0) trace_steps(c, first, steps, vr, n, out, resume ? -1 : k, argv[7]);
    fclose(out);
    EXPECT(Terminate(c), fmi2OK);
    FreeInstance(c);
    free(vr);
    printf("%s: %d failures\n", argv[3], failures);
    return failures ? 1 : 0;
}

int main(int argc, char **argv) {
    if (argc < 4) {
        fprintf(stderr, "usage: %s SO GUID lifecycle | reload N | unload N URI | rss N | trace N K OUT STATE VR... | resume N K OUT STATE VR...\n",
                argv[0]);
        return 2;
    }
#ifndef _WIN32
    if (strcmp(argv[3], "reload") == 0) return reload(argv[1], argv[2], argc > 4 ? atoi(argv[4]) : 3);
    if (strcmp(argv[3], "unload") == 0 && argc > 5) return unload_cycles(argv[1], argv[2], atoi(argv[4]), argv[5]);
#endif
    load(argv[1]);
    if (strcmp(argv[3], "lifecycle") == 0) return lifecycle(argv[2]);
    if (strcmp(argv[3], "trace") == 0) return trace(argc, argv, 0);
    if (strcmp(argv[3], "resume") == 0) return trace(argc, argv, 1);
#ifndef _WIN32
    if (strcmp(argv[3], "rss") == 0) return rss(argv[2], argc > 4 ? atoi(argv[4]) : 10000);
#endif
    fprintf(stderr, "unknown mode %s\n", argv[3]);
    return 2;
}
