/* An FMI 3.0 Co-Simulation host that calls the FMU in the sequences of fmusim, the reference importer, in its four
 * ways of running a Co-Simulation FMU (written from the FMI 3.0 standard's call sequences, against its headers in
 * tests/c/fmi3/): every call must return fmi3OK, as fmusim aborts at the first status above it.
 *
 *   fmusim3_sequence SO TOKEN MODE STOP H FLOAT64 INT32 BOOLEAN
 *
 *   MODE          plain         fmi3DoStep at every communication point k*H up to STOP
 *                 early         earlyReturnAllowed: after an early return the next step starts at lastSuccessfulTime
 *                 event         eventModeUsed: the event iteration (fmi3UpdateDiscreteStates until nothing needs an
 *                               update, then fmi3EnterStepMode) after initialization and after every step that sets
 *                               eventHandlingNeeded (fmi3EnterEventMode first)
 *                 intermediate  requiredIntermediateVariables = the recorded variables and a callback that reads
 *                               them all whenever intermediateVariableGetAllowed (and asks for no early return)
 *   FLOAT64 ...   comma-separated value references of the recorded variables of each type ("-" for none)
 *
 * Prints one line per sample: "step" or "iu", the time and the recorded values (%.17g, Booleans as 0/1), then
 * "fmusim3_sequence: N failures". Loads the library with dlopen, so a leak checker sees only the FMU and this host.
 */
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi3/fmi3FunctionTypes.h"

static fmi3InstantiateCoSimulationTYPE *InstantiateCoSimulation;
static fmi3FreeInstanceTYPE *FreeInstance;
static fmi3EnterInitializationModeTYPE *EnterInitializationMode;
static fmi3ExitInitializationModeTYPE *ExitInitializationMode;
static fmi3EnterEventModeTYPE *EnterEventMode;
static fmi3UpdateDiscreteStatesTYPE *UpdateDiscreteStates;
static fmi3EnterStepModeTYPE *EnterStepMode;
static fmi3TerminateTYPE *Terminate;
static fmi3GetFloat64TYPE *GetFloat64;
static fmi3GetInt32TYPE *GetInt32;
static fmi3GetBooleanTYPE *GetBoolean;
static fmi3DoStepTYPE *DoStep;

static int failures = 0;

#define CHECK(call)                                                                                    \
    do {                                                                                               \
        fmi3Status s_ = (call);                                                                        \
        if (s_ != fmi3OK) {                                                                            \
            fprintf(stderr, "%s:%d: %s returned %d, not fmi3OK\n", __FILE__, __LINE__, #call, (int)s_); \
            failures++;                                                                                \
        }                                                                                              \
    } while (0)

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message) {
    (void)env;
    if (status != fmi3OK) fprintf(stderr, "[%d] %s: %s\n", (int)status, category, message);
}

typedef struct {
    size_t n;
    fmi3ValueReference *vr;
} List;

static List parse(const char *text) {
    List l = {0, NULL};
    if (strcmp(text, "-") == 0) return l;
    l.vr = malloc(sizeof *l.vr * (strlen(text) / 2 + 1));
    for (const char *p = text; *p;) {
        char *end;
        l.vr[l.n++] = (fmi3ValueReference)strtoul(p, &end, 10);
        p = *end == ',' ? end + 1 : end;
    }
    return l;
}

static List reals, ints, bools;
static fmi3Instance instance;

/* Reads every recorded variable and prints them as one sample. */
static void sample(const char *kind, double t) {
    double *x = malloc(sizeof *x * (reals.n + 1));
    fmi3Int32 *i = malloc(sizeof *i * (ints.n + 1));
    fmi3Boolean *b = malloc(sizeof *b * (bools.n + 1));
    if (reals.n) CHECK(GetFloat64(instance, reals.vr, reals.n, x, reals.n));
    if (ints.n) CHECK(GetInt32(instance, ints.vr, ints.n, i, ints.n));
    if (bools.n) CHECK(GetBoolean(instance, bools.vr, bools.n, b, bools.n));
    printf("%s %.17g", kind, t);
    for (size_t k = 0; k < reals.n; k++) printf(" %.17g", x[k]);
    for (size_t k = 0; k < ints.n; k++) printf(" %d", (int)i[k]);
    for (size_t k = 0; k < bools.n; k++) printf(" %d", b[k] ? 1 : 0);
    printf("\n");
    free(x);
    free(i);
    free(b);
}

static void on_intermediate_update(fmi3InstanceEnvironment env, fmi3Float64 time, fmi3Boolean set_requested,
                                   fmi3Boolean get_allowed, fmi3Boolean step_finished, fmi3Boolean can_return_early,
                                   fmi3Boolean *early_return_requested, fmi3Float64 *early_return_time) {
    (void)env, (void)set_requested, (void)step_finished, (void)can_return_early, (void)early_return_time;
    if (get_allowed) sample("iu", time);
    *early_return_requested = fmi3False;
}

static void event_iteration(void) {
    fmi3Boolean need = fmi3True, terminate, nominals, values, defined;
    fmi3Float64 next;
    while (need) {
        CHECK(UpdateDiscreteStates(instance, &need, &terminate, &nominals, &values, &defined, &next));
        if (terminate) {
            fprintf(stderr, "the FMU asked to terminate at an event\n");
            failures++;
            break;
        }
    }
    CHECK(EnterStepMode(instance));
}

#define LOAD(f) (*(void **)&f = dlsym(lib, "fmi3" #f), f ? (void)0 : (fprintf(stderr, "no fmi3" #f "\n"), exit(2)))

int main(int argc, char **argv) {
    if (argc != 9) {
        fprintf(stderr, "usage: %s SO TOKEN plain|early|event|intermediate STOP H FLOAT64 INT32 BOOLEAN\n", argv[0]);
        return 2;
    }
    void *lib = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!lib) {
        fprintf(stderr, "loading %s: %s\n", argv[1], dlerror());
        return 2;
    }
    LOAD(InstantiateCoSimulation);
    LOAD(FreeInstance);
    LOAD(EnterInitializationMode);
    LOAD(ExitInitializationMode);
    LOAD(EnterEventMode);
    LOAD(UpdateDiscreteStates);
    LOAD(EnterStepMode);
    LOAD(Terminate);
    LOAD(GetFloat64);
    LOAD(GetInt32);
    LOAD(GetBoolean);
    LOAD(DoStep);
    const char *mode = argv[3];
    double stop = atof(argv[4]), h = atof(argv[5]);
    reals = parse(argv[6]), ints = parse(argv[7]), bools = parse(argv[8]);
    int early = strcmp(mode, "early") == 0, event = strcmp(mode, "event") == 0;
    int intermediate = strcmp(mode, "intermediate") == 0;
    if (!early && !event && !intermediate && strcmp(mode, "plain") != 0) {
        fprintf(stderr, "unknown mode %s\n", mode);
        return 2;
    }
    /* fmusim names every recorded variable, of any type, as required. */
    size_t n_required = reals.n + ints.n + bools.n;
    fmi3ValueReference *required = malloc(sizeof *required * (n_required + 1));
    memcpy(required, reals.vr, sizeof *required * reals.n);
    memcpy(required + reals.n, ints.vr, sizeof *required * ints.n);
    memcpy(required + reals.n + ints.n, bools.vr, sizeof *required * bools.n);
    instance = InstantiateCoSimulation("fmusim3", argv[2], NULL, fmi3False, fmi3False, event, early,
                                       intermediate ? required : NULL, intermediate ? n_required : 0, NULL, logger,
                                       intermediate ? on_intermediate_update : NULL);
    if (!instance) {
        fprintf(stderr, "fmi3InstantiateCoSimulation returned NULL\n");
        return 1;
    }
    CHECK(EnterInitializationMode(instance, fmi3False, 0.0, 0.0, fmi3True, stop));
    CHECK(ExitInitializationMode(instance));
    if (event) event_iteration();
    sample("step", 0.0);
    double t = 0.0;
    for (unsigned long k = 1; t < stop - 1e-9 * stop && failures == 0;) {
        double target = (double)k * h;
        if (target > stop) target = stop;
        fmi3Boolean handle = fmi3False, terminate = fmi3False, returned = fmi3False;
        fmi3Float64 last = t;
        CHECK(DoStep(instance, t, target - t, fmi3True, &handle, &terminate, &returned, &last));
        if (terminate) break;
        if (handle) {
            CHECK(EnterEventMode(instance));
            event_iteration();
        }
        t = returned ? last : target;
        if (!returned) k++;
        sample("step", t);
    }
    CHECK(Terminate(instance));
    FreeInstance(instance);
    free(required);
    free(reals.vr);
    free(ints.vr);
    free(bools.vr);
    printf("fmusim3_sequence: %d failures\n", failures);
    return failures != 0;
}
