/* Two or more builds of the FMU compared in one process, for before/after figures on a machine whose speed drifts.
 *
 *   ab_host MODEL_DESCRIPTION HOURS SO_A SO_B [SO_C …]
 *
 * dlopen()s each shared library, runs one instance of each over HOURS simulated hours with the model's defaults in
 * 10 ms communication steps, every Real output read after every step (as hour_host does), and steps them in turn,
 * 50 communication steps at a time, the order rotated every round: a drift of the machine's speed over seconds or
 * minutes falls on every build alike. Prints each build's time per internal step, its ratio to the first build's and
 * the fingerprint of everything it read (equal fingerprints: bit-identical runs). Asserts nothing about time.
 * The places are not quite equal (the same build in both has run 1-6 % faster in the second, from where each
 * instance's memory falls): compare in both orders.
 * Built and run by scripts/bench-ab.
 */
#define main hour_host_main /* the description reader and the FMI types come from hour_host.c */
#include "hour_host.c"
#undef main

#define MAX_BUILDS 8
#define CHUNK 50 /* communication steps a build runs before the next one's turn */

typedef struct {
    const char *path;
    fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
    fmi2Component c;
    double seconds, h;
    uint64_t fingerprint;
} Build;

static void start(Build *b, const char *guid, double stop) {
    void *so = dlopen(b->path, RTLD_NOW | RTLD_LOCAL);
    if (!so) {
        fprintf(stderr, "ab_host: %s\n", dlerror());
        exit(2);
    }
    fmi2Component (*instantiate)(fmi2String, fmi2Type, fmi2String, fmi2String, const fmi2CallbackFunctions *,
                                 fmi2Boolean, fmi2Boolean) = sym(so, "fmi2Instantiate");
    fmi2Status (*setup)(fmi2Component, fmi2Boolean, fmi2Real, fmi2Real, fmi2Boolean, fmi2Real) =
        sym(so, "fmi2SetupExperiment");
    fmi2Status (*enter)(fmi2Component) = sym(so, "fmi2EnterInitializationMode");
    fmi2Status (*exit_init)(fmi2Component) = sym(so, "fmi2ExitInitializationMode");
    b->DoStep = sym(so, "fmi2DoStep");
    b->GetReal = sym(so, "fmi2GetReal");
    b->c = instantiate("ab_host", fmi2CoSimulation, guid, NULL, NULL, 0, 0);
    if (!b->c || setup(b->c, 0, 0.0, 0.0, 1, stop) != fmi2OK || enter(b->c) != fmi2OK || exit_init(b->c) != fmi2OK) {
        fprintf(stderr, "ab_host: initialisation of %s failed\n", b->path);
        exit(1);
    }
    fmi2ValueReference h_vr = need(INTERNAL_STEP);
    b->GetReal(b->c, &h_vr, 1, &b->h);
    b->fingerprint = 1469598103934665603ull; /* FNV-1a, as hour_host */
}

int main(int argc, char **argv) {
    if (argc < 5 || argc - 3 > MAX_BUILDS) {
        fprintf(stderr, "usage: ab_host MODEL_DESCRIPTION HOURS SO_A SO_B [… up to %d builds]\n", MAX_BUILDS);
        return 2;
    }
    char guid[128];
    static fmi2ValueReference outs[MAX_VARS];
    static double values[MAX_VARS];
    for (int i = 0; i < NAMED_COUNT; i++) named[i] = -1;
    size_t n_out = read_description(argv[1], guid, sizeof guid, outs, named);
    double hours = atof(argv[2]), comm = 0.01, stop = hours * 3600.0;
    long n_comm = lround(stop / comm);
    int n = argc - 3;
    Build builds[MAX_BUILDS] = {0};
    for (int i = 0; i < n; i++) {
        builds[i].path = argv[3 + i];
        start(&builds[i], guid, stop);
    }
    for (long k0 = 0, round = 0; k0 < n_comm; k0 += CHUNK, round++) {
        for (int j = 0; j < n; j++) {
            Build *b = &builds[(round + j) % n];
            double t0 = now();
            for (long k = k0; k < k0 + CHUNK && k < n_comm; k++) {
                if (b->DoStep(b->c, k * comm, comm, 1) != fmi2OK || b->GetReal(b->c, outs, n_out, values) != fmi2OK) {
                    fprintf(stderr, "ab_host: %s failed at t = %g\n", b->path, k * comm);
                    return 1;
                }
                for (size_t v = 0; v < n_out; v++) {
                    uint64_t bits;
                    memcpy(&bits, &values[v], sizeof bits);
                    b->fingerprint = (b->fingerprint ^ bits) * 1099511628211ull;
                }
            }
            b->seconds += now() - t0;
        }
    }
    printf("ab_host: %g h simulated by each build, %zu Real outputs read after each 10 ms step, in turns of %d steps\n",
           hours, n_out, CHUNK);
    for (int i = 0; i < n; i++) {
        Build *b = &builds[i];
        printf("  %-40s %7.1f ns per internal step  %.3f x the first  fingerprint %016llx%s\n", b->path,
               b->seconds / (stop / b->h) * 1e9, b->seconds / builds[0].seconds, (unsigned long long)b->fingerprint,
               b->fingerprint == builds[0].fingerprint ? "" : "  (other bits than the first)");
    }
    return 0;
}
