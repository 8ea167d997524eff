/* A minimal FMI 3.0 Co-Simulation host, the twin of lifecycle.c (FMI 2.0) for the FMI 3.0 face of the same library:
 * built natively, with mingw-w64 and with the aarch64 cross compiler by scripts/test-platforms.py, run natively,
 * under Wine and under qemu-user; under valgrind natively. Written against the standard's headers (tests/c/fmi3/).
 *
 *   lifecycle3 SO TOKEN lifecycle   instantiate, initialize, 1000 steps, get/set values (Float64, Int32, Boolean),
 *                                   get/set/serialize/deserialize/free FMU states, reset, a second run, terminate,
 *                                   free; every function called in a state where it is not allowed, with an unknown
 *                                   value reference or with a wrong value count returns fmi3Error, and the instance
 *                                   comes back through fmi3Reset or fmi3SetFMUState; a wrong instantiation token
 *                                   gives NULL. Exit 0 when every status was as expected.
 *
 * Loads the library with dlopen (LoadLibrary on Windows), so a leak checker sees only the FMU, this host and libc.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#ifdef _WIN32
#include <windows.h>
#else
#include <dlfcn.h>
#endif

#include "fmi3/fmi3FunctionTypes.h"

/* windows.h declares GetVersion: the pointer takes another name (LOAD still looks up "fmi3" "GetVersion"). */
#define GetVersion fmi3_get_version

static fmi3GetVersionTYPE *GetVersion;
static fmi3InstantiateCoSimulationTYPE *InstantiateCoSimulation;
static fmi3FreeInstanceTYPE *FreeInstance;
static fmi3SetDebugLoggingTYPE *SetDebugLogging;
static fmi3EnterInitializationModeTYPE *EnterInitializationMode;
static fmi3ExitInitializationModeTYPE *ExitInitializationMode;
static fmi3EnterConfigurationModeTYPE *EnterConfigurationMode;
static fmi3EnterEventModeTYPE *EnterEventMode;
static fmi3TerminateTYPE *Terminate;
static fmi3ResetTYPE *Reset;
static fmi3GetFloat64TYPE *GetFloat64;
static fmi3SetFloat64TYPE *SetFloat64;
static fmi3GetInt32TYPE *GetInt32;
static fmi3SetInt32TYPE *SetInt32;
static fmi3GetBooleanTYPE *GetBoolean;
static fmi3DoStepTYPE *DoStep;
static fmi3GetFMUStateTYPE *GetFMUState;
static fmi3SetFMUStateTYPE *SetFMUState;
static fmi3FreeFMUStateTYPE *FreeFMUState;
static fmi3SerializedFMUStateSizeTYPE *SerializedFMUStateSize;
static fmi3SerializeFMUStateTYPE *SerializeFMUState;
static fmi3DeserializeFMUStateTYPE *DeserializeFMUState;
static fmi3GetContinuousStatesTYPE *GetContinuousStates;

static int failures = 0;
static int messages = 0;
static int named_bad_reference = 0;

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    (void)env;
    messages++;
    if (strstr(message, "99999")) named_bad_reference++;
    fprintf(stderr, "[%d] %s: %s\n", (int)status, category ? category : "(null)", message ? message : "(null)");
}

#define EXPECT(call, want)                                                                      \
    do {                                                                                        \
        fmi3Status s_ = (call);                                                                 \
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

#define LOAD(lib, f) (*(void **)&f = sym(lib, "fmi3" #f))

static void load(const char *so) {
    void *lib = open_library(so);
    if (!lib) {
        fprintf(stderr, "loading %s: %s\n", so, load_error());
        exit(2);
    }
    LOAD(lib, GetVersion);
    LOAD(lib, InstantiateCoSimulation);
    LOAD(lib, FreeInstance);
    LOAD(lib, SetDebugLogging);
    LOAD(lib, EnterInitializationMode);
    LOAD(lib, ExitInitializationMode);
    LOAD(lib, EnterConfigurationMode);
    LOAD(lib, EnterEventMode);
    LOAD(lib, Terminate);
    LOAD(lib, Reset);
    LOAD(lib, GetFloat64);
    LOAD(lib, SetFloat64);
    LOAD(lib, GetInt32);
    LOAD(lib, SetInt32);
    LOAD(lib, GetBoolean);
    LOAD(lib, DoStep);
    LOAD(lib, GetFMUState);
    LOAD(lib, SetFMUState);
    LOAD(lib, FreeFMUState);
    LOAD(lib, SerializedFMUStateSize);
    LOAD(lib, SerializeFMUState);
    LOAD(lib, DeserializeFMUState);
    LOAD(lib, GetContinuousStates);
    /* the library stays loaded until exit, so that leak reports keep its symbols */
}

/* FMI 3.0 value references of VehicleRide (modelDescription/fmi3/modelDescription.xml, checked by
 * scripts/test-platforms.py): Float64 keep their FMI 2.0 numbers, Int32 are 10000 + theirs, Boolean 20000 + theirs;
 * time is 50000. */
enum {
    VR_TIME = 50000,
    VR_SPEED = 60,
    VR_DAMPING_FRONT = 12,
    VR_SEED = 10004,
    VR_OUT_FIRST = 100,
    VR_OUT_LAST = 121,
    VR_MASS = 1
};
#define N_OUT (VR_OUT_LAST - VR_OUT_FIRST + 1)

static int step(fmi3Instance c, double t, double h) {
    fmi3Boolean event = fmi3False, terminate = fmi3False, early = fmi3False;
    fmi3Float64 last = -1.0;
    fmi3Status s = DoStep(c, t, h, fmi3True, &event, &terminate, &early, &last);
    if (s != fmi3OK && s != fmi3Warning) {
        fprintf(stderr, "DoStep at %g: %d\n", t, (int)s);
        failures++;
        return 0;
    }
    if (early || terminate) {
        fprintf(stderr, "DoStep at %g returned early or asked to terminate without being allowed to\n", t);
        failures++;
        return 0;
    }
    return 1;
}

static void run(fmi3Instance c, double *t, int steps) {
    const double h = 0.001;
    fmi3ValueReference out[N_OUT];
    double y[N_OUT];
    for (size_t k = 0; k < N_OUT; k++) out[k] = VR_OUT_FIRST + (fmi3ValueReference)k;
    for (int k = 0; k < steps; k++) {
        if (k % 100 == 50) {
            fmi3ValueReference vr[2] = {VR_SPEED, VR_DAMPING_FRONT};
            double x[2] = {10.0 + k / 100, 3000.0 + k};
            EXPECT(SetFloat64(c, vr, 2, x, 2), fmi3OK);
        }
        if (!step(c, *t, h)) return;
        *t += h;
        EXPECT(GetFloat64(c, out, N_OUT, y, N_OUT), fmi3OK);
    }
    /* the independent variable reads as the time reached */
    fmi3ValueReference time_vr = VR_TIME;
    double now = -1.0;
    EXPECT(GetFloat64(c, &time_vr, 1, &now, 1), fmi3OK);
    if (steps > 0 && (now < *t - 1e-9 || now > *t + 1e-9)) {
        fprintf(stderr, "time reads %.17g, expected %.17g\n", now, *t);
        failures++;
    }
}

static void initialize(fmi3Instance c) {
    EXPECT(EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3True, 10.0), fmi3OK);
    EXPECT(ExitInitializationMode(c), fmi3OK);
}

/* Calls that the state machine refuses in the state the instance is in: each must be fmi3Error, which puts the
 * instance in the Error state (FMI 3.0: only reset, FMU states and freeing are left); `back` restores the state it
 * was in (fmi3Reset, or fmi3SetFMUState of a state got there), and the lifecycle goes on from it. */
#define REFUSED(call, back)          \
    do {                             \
        EXPECT(call, fmi3Error);     \
        EXPECT(back, fmi3OK);        \
    } while (0)

static void refused_when_instantiated(fmi3Instance c) {
    fmi3Boolean b = fmi3False;
    fmi3Float64 last = 0.0;
    REFUSED(DoStep(c, 0.0, 0.001, fmi3True, &b, &b, &b, &last), Reset(c));
    REFUSED(ExitInitializationMode(c), Reset(c));
    REFUSED(EnterEventMode(c), Reset(c));
    double x[N_OUT];
    REFUSED(GetContinuousStates(c, x, 1), Reset(c)); /* Model Exchange only */
}

static void refused_when_stepping(fmi3Instance c, double t) {
    fmi3ValueReference mass = VR_MASS, bad = 99999, seed = VR_SEED, out = VR_OUT_FIRST;
    double x = 1.0, y[2] = {0.0, 0.0};
    fmi3Int32 i = 7;
    fmi3Boolean b = fmi3False;
    fmi3Float64 last = 0.0;
    fmi3FMUState here = NULL;
    EXPECT(GetFMUState(c, &here), fmi3OK);
    REFUSED(EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0), SetFMUState(c, here));
    REFUSED(SetFloat64(c, &mass, 1, &x, 1), SetFMUState(c, here)); /* a fixed parameter after initialization */
    REFUSED(SetInt32(c, &seed, 1, &i, 1), SetFMUState(c, here));   /* likewise */
    REFUSED(SetFloat64(c, &bad, 1, &x, 1), SetFMUState(c, here));  /* unknown reference, named in the message */
    REFUSED(GetFloat64(c, &out, 1, y, 2), SetFMUState(c, here));   /* nValues is not the scalar's one value */
    REFUSED(EnterEventMode(c), SetFMUState(c, here));              /* eventModeUsed was false */
    REFUSED(DoStep(c, t + 1.0, 0.001, fmi3True, &b, &b, &b, &last), SetFMUState(c, here)); /* not the time */
    REFUSED(DoStep(c, t, -0.001, fmi3True, &b, &b, &b, &last), SetFMUState(c, here));     /* negative step */
    EXPECT(FreeFMUState(c, &here), fmi3OK);
}

static void refused_when_terminated(fmi3Instance c, double t) {
    fmi3Boolean b = fmi3False;
    fmi3Float64 last = 0.0;
    fmi3FMUState here = NULL;
    EXPECT(GetFMUState(c, &here), fmi3OK);
    REFUSED(DoStep(c, t, 0.001, fmi3True, &b, &b, &b, &last), SetFMUState(c, here));
    REFUSED(EnterInitializationMode(c, fmi3False, 0.0, 0.0, fmi3False, 0.0), SetFMUState(c, here));
    REFUSED(EnterConfigurationMode(c), SetFMUState(c, here));
    EXPECT(FreeFMUState(c, &here), fmi3OK);
}

static int lifecycle(const char *token) {
    if (strcmp(GetVersion(), "3.0") != 0) {
        fprintf(stderr, "fmi3GetVersion returned \"%s\"\n", GetVersion());
        failures++;
    }
    fmi3Instance c = InstantiateCoSimulation("lifecycle3", token, "/nonexistent/resources/", fmi3False, fmi3True,
                                             fmi3False, fmi3False, NULL, 0, NULL, logger, NULL);
    if (!c) {
        fprintf(stderr, "fmi3InstantiateCoSimulation returned NULL\n");
        return 1;
    }
    const fmi3String cats[] = {"logEvents"};
    EXPECT(SetDebugLogging(c, fmi3True, 1, cats), fmi3OK);
    fmi3ValueReference seed = VR_SEED;
    fmi3Int32 seed_value = 7;
    for (int run_no = 0; run_no < 2; run_no++) {
        double t = 0.0;
        refused_when_instantiated(c);
        EXPECT(SetInt32(c, &seed, 1, &seed_value, 1), fmi3OK);
        initialize(c);
        run(c, &t, run_no == 0 ? 1000 : 200);
        refused_when_stepping(c, t);

        /* FMU states: get, overwrite, serialize, deserialize, set, free; the run continues bit for bit */
        fmi3FMUState s = NULL, s2 = NULL;
        EXPECT(GetFMUState(c, &s), fmi3OK);
        run(c, &t, 50);
        EXPECT(GetFMUState(c, &s), fmi3OK); /* reuse: overwrites the state behind s */
        double t_s = t;
        fmi3ValueReference out[N_OUT];
        double a[N_OUT], b[N_OUT];
        for (size_t k = 0; k < N_OUT; k++) out[k] = VR_OUT_FIRST + (fmi3ValueReference)k;
        run(c, &t, 50);
        EXPECT(GetFloat64(c, out, N_OUT, a, N_OUT), fmi3OK);
        size_t size = 0;
        EXPECT(SerializedFMUStateSize(c, s, &size), fmi3OK);
        fmi3Byte *buf = malloc(size);
        EXPECT(SerializeFMUState(c, s, buf, size), fmi3OK);
        EXPECT(DeserializeFMUState(c, buf, size, &s2), fmi3OK);
        EXPECT(DeserializeFMUState(c, buf, size / 2, &s2), fmi3Error); /* truncated: refused, s2 kept */
        EXPECT(SetFMUState(c, s2), fmi3OK);
        t = t_s;
        run(c, &t, 50);
        EXPECT(GetFloat64(c, out, N_OUT, b, N_OUT), fmi3OK);
        if (memcmp(a, b, sizeof a) != 0) {
            fprintf(stderr, "the run from the deserialized state differs from the original\n");
            failures++;
        }
        EXPECT(SetFMUState(c, s), fmi3OK);
        t = t_s;
        run(c, &t, 20);
        EXPECT(FreeFMUState(c, &s), fmi3OK);
        EXPECT(FreeFMUState(c, &s2), fmi3OK);
        if (s || s2) {
            fprintf(stderr, "fmi3FreeFMUState left the pointer set\n");
            failures++;
        }
        free(buf);

        EXPECT(Terminate(c), fmi3OK);
        refused_when_terminated(c, t);
        EXPECT(Reset(c), fmi3OK);
    }
    FreeInstance(c);

    /* a wrong instantiation token: NULL, nothing to free */
    c = InstantiateCoSimulation("wrong", "{not-the-token}", NULL, fmi3False, fmi3False, fmi3False, fmi3False, NULL, 0,
                                NULL, logger, NULL);
    if (c) {
        fprintf(stderr, "instantiated with a wrong instantiation token\n");
        failures++;
        FreeInstance(c);
    }
    if (!named_bad_reference) {
        fprintf(stderr, "no message named value reference 99999\n");
        failures++;
    }
    printf("lifecycle3: %d failures, %d messages logged\n", failures, messages);
    return failures ? 1 : 0;
}

int main(int argc, char **argv) {
    if (argc < 4 || strcmp(argv[3], "lifecycle") != 0) {
        fprintf(stderr, "usage: lifecycle3 SO TOKEN lifecycle\n");
        return 2;
    }
    load(argv[1]);
    return lifecycle(argv[2]);
}
