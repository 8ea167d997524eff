/* An independent C host benchmark of the FMU through its exported FMI 2.0 API.
 *
 *   hour_host SO MODEL_DESCRIPTION [--hours H] [--comm STEP] [--crg FILE] [--linear]
 *
 * dlopen()s the FMU's shared library, reads the GUID and the Real outputs from modelDescription.xml (as an
 * importer does), runs H simulated hours (default 1) with the model's defaults (1 ms internal step, class C road,
 * 60 km/h) in communication steps of STEP s (default 0.01) at t = k·STEP, and after every step reads every Real
 * output with one fmi2GetReal (as libcosim does). Then, in the same process, it times the bare floor of a dense
 * exact step: x = Φ x + Γ [u; u̇] for the vehicle's 12 states (12×12 + 12×4) and for today's 26 states (26×26 +
 * 26×4), as column-axpy loops over the same number of steps. Prints figures; asserts nothing about time.
 * --crg FILE: then the same hours, in the same process, on the OpenCRG road (road.generator = OpenCRG, FILE an
 * absolute path, road.crg.borderMode = Repeat), and the ratio of its time per internal step to the spectral road's
 * (the target: within 10 %). --linear: tyre contact and stops off on every run (no events on either road).
 * Built and run by scripts/bench-c-host (`--hours 0.05` in ./scripts/test's short profile).
 */
#include <dlfcn.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <time.h>

typedef void *fmi2Component;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Boolean;
typedef const char *fmi2String;
typedef int fmi2Integer;
typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef struct {
    void *logger, *allocateMemory, *freeMemory, *stepFinished, *componentEnvironment;
} fmi2CallbackFunctions;

static fmi2Component (*Instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *,
                                    fmi2Boolean, fmi2Boolean);
static void (*FreeInstance)(fmi2Component);
static fmi2Status (*SetupExperiment)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real);
static fmi2Status (*EnterInitializationMode)(fmi2Component);
static fmi2Status (*ExitInitializationMode)(fmi2Component);
static fmi2Status (*Terminate)(fmi2Component);
static fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
static fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
static fmi2Status (*SetInteger)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *);
static fmi2Status (*SetBoolean)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Boolean *);
static fmi2Status (*SetString)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2String *);

#define MAX_VARS 1024

static void *sym(void *so, const char *name) {
    void *p = dlsym(so, name);
    if (!p) {
        fprintf(stderr, "hour_host: %s not exported: %s\n", name, dlerror());
        exit(2);
    }
    return p;
}

static double now(void) {
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* The value of attribute `name="…"` inside [from, to), copied to out; 0 if absent. */
static int attr(const char *from, const char *to, const char *name, char *out, size_t cap) {
    char key[64];
    snprintf(key, sizeof key, " %s=\"", name);
    const char *a = strstr(from, key);
    if (!a || a >= to) return 0;
    a += strlen(key);
    const char *e = strchr(a, '"');
    if (!e || e >= to || (size_t)(e - a) >= cap) return 0;
    memcpy(out, a, e - a);
    out[e - a] = 0;
    return 1;
}

/* The value references of the variables this host reads or sets by name (NAMED_COUNT of them). */
static const char *const NAMED[] = {"comfort.seat.aw",     "solver.internalStep",    "road.generatorCode",
                                    "road.crg.file",       "road.crg.borderModeCode", "tire.unilateralContact",
                                    "suspension.stops"};
enum { AW, INTERNAL_STEP, GENERATOR_CODE, CRG_FILE, CRG_BORDER_CODE, UNILATERAL_CONTACT, STOPS, NAMED_COUNT };

/* GUID, the value references of every Real output, and those of the NAMED variables (named[i] = -1: absent). */
static size_t read_description(const char *path, char *guid, size_t guid_cap, fmi2ValueReference *outs,
                               long *named) {
    FILE *f = fopen(path, "rb");
    if (!f) {
        perror(path);
        exit(2);
    }
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *xml = malloc(n + 1);
    if (fread(xml, 1, n, f) != (size_t)n) exit(2);
    xml[n] = 0;
    fclose(f);
    const char *root = strstr(xml, "<fmiModelDescription");
    if (!root || !attr(root, strchr(root, '>'), "guid", guid, guid_cap)) {
        fprintf(stderr, "hour_host: no guid in %s\n", path);
        exit(2);
    }
    size_t count = 0;
    for (const char *v = strstr(xml, "<ScalarVariable"); v; v = strstr(v + 1, "<ScalarVariable")) {
        const char *end = strstr(v, "</ScalarVariable>");
        if (!end) break;
        char name[256], vr[32], causality[32];
        if (!attr(v, end, "name", name, sizeof name) || !attr(v, end, "valueReference", vr, sizeof vr)) continue;
        unsigned ref = (unsigned)strtoul(vr, NULL, 10);
        for (int i = 0; i < NAMED_COUNT; i++)
            if (strcmp(name, NAMED[i]) == 0) named[i] = ref;
        int is_real = strstr(v, "<Real") && strstr(v, "<Real") < end;
        if (is_real && attr(v, end, "causality", causality, sizeof causality) && strcmp(causality, "output") == 0 &&
            count < MAX_VARS)
            outs[count++] = ref;
    }
    free(xml);
    return count;
}

/* x = M [x; v] for an n-state system with 4 inputs, M stored as n+4 columns of n: the dense exact step. */
static double floor_ns(int n, long steps) {
    int nc = n + 4;
    double *m = malloc(sizeof(double) * n * nc), *x = calloc(n, sizeof(double)), *y = malloc(sizeof(double) * n);
    /* A contraction (every row's absolute sum ≤ 0.9) driven by a varying input: no blow-up, no subnormals. */
    for (int j = 0; j < nc; j++)
        for (int i = 0; i < n; i++) m[j * n + i] = 0.9 / nc * sin(1.0 + 7.0 * i + 3.0 * j);
    double v[4];
    double t0 = now();
    for (long k = 0; k < steps; k++) {
        v[0] = 1e-3 * (double)(k & 1023);
        v[1] = -v[0];
        v[2] = 0.5 * v[0];
        v[3] = 1e-3;
        for (int i = 0; i < n; i++) y[i] = 0.0;
        for (int j = 0; j < nc; j++) {
            double s = j < n ? x[j] : v[j - n];
            const double *col = m + j * n;
            for (int i = 0; i < n; i++) y[i] += col[i] * s;
        }
        double *t = x;
        x = y;
        y = t;
    }
    double ns = (now() - t0) / steps * 1e9;
    double sum = 0;
    for (int i = 0; i < n; i++) sum += x[i];
    if (!isfinite(sum)) printf("floor %d: non-finite state\n", n);
    free(m);
    free(x);
    free(y);
    return ns;
}

/* What one run measured. */
typedef struct {
    double init_ms, run_s, per_step_ns, h, aw, checksum;
    long steps;
    uint64_t fingerprint;
} Run;

static long named[NAMED_COUNT];

static fmi2ValueReference need(int which) {
    if (named[which] < 0) {
        fprintf(stderr, "hour_host: the model description has no variable %s\n", NAMED[which]);
        exit(2);
    }
    return (fmi2ValueReference)named[which];
}

/* One run of `hours` from instantiation to free; crg_file != NULL: on that OpenCRG file, repeated end to end. */
static Run run(const char *guid, const fmi2ValueReference *outs, size_t n_out, double hours, double comm,
               const char *crg_file, int linear) {
    Run r = {0};
    double stop = hours * 3600.0;
    long n_comm = lround(stop / comm);
    double t_init = now();
    fmi2Component c = Instantiate("hour_host", fmi2CoSimulation, guid, NULL, NULL, 0, 0);
    int ok = c && SetupExperiment(c, 0, 0.0, 0.0, 1, stop) == fmi2OK && EnterInitializationMode(c) == fmi2OK;
    if (ok && crg_file) {
        fmi2ValueReference vr[2] = {need(GENERATOR_CODE), need(CRG_BORDER_CODE)}, file_vr = need(CRG_FILE);
        const fmi2Integer codes[2] = {5, 2}; /* OpenCRG, Repeat */
        ok = SetInteger(c, vr, 2, codes) == fmi2OK && SetString(c, &file_vr, 1, &crg_file) == fmi2OK;
    }
    if (ok && linear) {
        fmi2ValueReference vr[2] = {need(UNILATERAL_CONTACT), need(STOPS)};
        const fmi2Boolean off[2] = {0, 0};
        ok = SetBoolean(c, vr, 2, off) == fmi2OK;
    }
    if (!ok || ExitInitializationMode(c) != fmi2OK) {
        fprintf(stderr, "hour_host: initialisation failed%s%s\n", crg_file ? " on the OpenCRG road " : "",
                crg_file ? crg_file : "");
        exit(1);
    }
    r.init_ms = (now() - t_init) * 1e3;
    fmi2ValueReference h_vr = need(INTERNAL_STEP), aw_vr = need(AW);
    GetReal(c, &h_vr, 1, &r.h);
    double *values = malloc(sizeof(double) * (n_out ? n_out : 1));
    // FNV-1a over the bits of every output read: equal fingerprints mean bit-identical runs.
    r.fingerprint = 1469598103934665603ull;
    double t0 = now();
    for (long k = 0; k < n_comm; k++) {
        fmi2Status s = DoStep(c, k * comm, comm, 1);
        if (s != fmi2OK && s != fmi2Warning) {
            fprintf(stderr, "hour_host: fmi2DoStep(%g) returned %d\n", k * comm, s);
            exit(1);
        }
        if (GetReal(c, outs, n_out, values) != fmi2OK) {
            fprintf(stderr, "hour_host: fmi2GetReal failed\n");
            exit(1);
        }
        r.checksum += values[0];
        for (size_t i = 0; i < n_out; i++) {
            uint64_t bits;
            memcpy(&bits, &values[i], sizeof bits);
            r.fingerprint = (r.fingerprint ^ bits) * 1099511628211ull;
        }
    }
    r.run_s = now() - t0;
    r.aw = NAN;
    GetReal(c, &aw_vr, 1, &r.aw);
    Terminate(c);
    FreeInstance(c);
    free(values);
    r.steps = lround(stop / r.h);
    r.per_step_ns = r.run_s / r.steps * 1e9;
    return r;
}

int main(int argc, char **argv) {
    if (argc < 3) {
        fprintf(stderr, "usage: hour_host SO MODEL_DESCRIPTION [--hours H] [--comm STEP] [--crg FILE] [--linear]\n");
        return 2;
    }
    double hours = 1.0, comm = 0.01;
    const char *crg_file = NULL;
    int linear = 0;
    for (int i = 3; i < argc; i++) {
        if (strcmp(argv[i], "--linear") == 0) {
            linear = 1;
            continue;
        }
        if (i + 1 >= argc) {
            fprintf(stderr, "hour_host: %s needs a value\n", argv[i]);
            return 2;
        }
        if (strcmp(argv[i], "--hours") == 0) hours = atof(argv[++i]);
        else if (strcmp(argv[i], "--comm") == 0) comm = atof(argv[++i]);
        else if (strcmp(argv[i], "--crg") == 0) crg_file = argv[++i];
        else {
            fprintf(stderr, "hour_host: unknown option %s\n", argv[i]);
            return 2;
        }
    }
    char guid[128];
    static fmi2ValueReference outs[MAX_VARS];
    for (int i = 0; i < NAMED_COUNT; i++) named[i] = -1;
    size_t n_out = read_description(argv[2], guid, sizeof guid, outs, named);

    void *so = dlopen(argv[1], RTLD_NOW | RTLD_LOCAL);
    if (!so) {
        fprintf(stderr, "hour_host: %s\n", dlerror());
        return 2;
    }
    Instantiate = sym(so, "fmi2Instantiate");
    FreeInstance = sym(so, "fmi2FreeInstance");
    SetupExperiment = sym(so, "fmi2SetupExperiment");
    EnterInitializationMode = sym(so, "fmi2EnterInitializationMode");
    ExitInitializationMode = sym(so, "fmi2ExitInitializationMode");
    Terminate = sym(so, "fmi2Terminate");
    GetReal = sym(so, "fmi2GetReal");
    DoStep = sym(so, "fmi2DoStep");
    SetInteger = sym(so, "fmi2SetInteger");
    SetBoolean = sym(so, "fmi2SetBoolean");
    SetString = sym(so, "fmi2SetString");

    Run r = run(guid, outs, n_out, hours, comm, NULL, linear);
    Run crg = {0};
    if (crg_file) crg = run(guid, outs, n_out, hours, comm, crg_file, linear);
    double f12 = floor_ns(12, r.steps), f26 = floor_ns(26, r.steps);
    struct rusage ru;
    getrusage(RUSAGE_SELF, &ru);
    printf("hour_host (C, dlopen, %zu Real outputs read after each fmi2DoStep): %g h simulated, internal step %g s, "
           "%ld fmi2DoStep of %g s%s\n",
           n_out, hours, r.h, lround(hours * 3600.0 / comm), comm, linear ? ", contact and stops off" : "");
    printf("  initialisation            %.2f ms\n", r.init_ms);
    printf("  stepping wall time        %.3f s   (%.3f s per simulated hour; target < 0.36 s: %s)\n", r.run_s,
           r.run_s / hours, r.run_s / hours < 0.36 ? "met" : "MISSED");
    printf("  per internal step         %.1f ns  (real-time factor %.0fx)\n", r.per_step_ns, hours * 3600.0 / r.run_s);
    printf("  floor 12x12+12x4 mat-vec  %.1f ns   ratio per step / floor = %.2f (target <= 3: %s)\n", f12,
           r.per_step_ns / f12, r.per_step_ns / f12 <= 3.0 ? "met" : "MISSED");
    printf("  floor 26x26+26x4 mat-vec  %.1f ns   ratio per step / floor = %.2f\n", f26, r.per_step_ns / f26);
    printf("  peak RSS                  %.1f MB\n", ru.ru_maxrss / 1024.0);
    printf("  comfort.seat.aw           %.4f m/s2  (checksum %.3e)\n", r.aw, r.checksum);
    printf("  fingerprint of all reads  %016llx  (aw %a)\n", (unsigned long long)r.fingerprint, r.aw);
    if (crg_file) {
        double ratio = crg.per_step_ns / r.per_step_ns;
        printf("OpenCRG road (%s, Repeat), the same run after it in this process:\n", crg_file);
        printf("  initialisation            %.2f ms\n", crg.init_ms);
        printf("  stepping wall time        %.3f s\n", crg.run_s);
        printf("  per internal step         %.1f ns  ratio to the spectral road %.3f (target within 10 %%: %s)\n",
               crg.per_step_ns, ratio, ratio <= 1.1 ? "met" : "MISSED");
        printf("  comfort.seat.aw           %.4f m/s2  (checksum %.3e)\n", crg.aw, crg.checksum);
        printf("  fingerprint of all reads  %016llx  (aw %a)\n", (unsigned long long)crg.fingerprint, crg.aw);
    }
    return 0;
}
