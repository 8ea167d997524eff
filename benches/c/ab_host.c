/* Two or more builds of the FMU compared in one process, for before/after figures on a machine whose speed drifts.
 *
 *   ab_host MODEL_DESCRIPTION HOURS SO_A SO_B [SO_C …]      each SO as PATH[:ITS_DESCRIPTION][@NAME=VALUE…]
 *
 * dlopen()s each shared library, runs one instance of each over HOURS simulated hours with the model's defaults in
 * 10 ms communication steps, every Real output read after every step (as hour_host does), and steps them in turn,
 * 50 communication steps at a time, the order rotated every round: a drift of the machine's speed over seconds or
 * minutes falls on every build alike. Prints each build's time per internal step, its ratio to the first build's and
 * the fingerprint of everything it read (equal fingerprints: bit-identical runs). Asserts nothing about time.
 * The places are not quite equal (the same build in both has run 1-6 % faster in the second, from where each
 * instance's memory falls): compare in both orders.
 * `PATH:ITS_DESCRIPTION` gives a build whose GUID differs (another commit's) its own model description, for its GUID
 * and the settings' value references; the Real outputs read are MODEL_DESCRIPTION's. `PATH@NAME=VALUE` sets a
 * parameter of that build's instance in initialisation mode, found by name in its model description (an Integer or
 * Enumeration through fmi2SetInteger, a Real through fmi2SetReal): e.g. `libvehicle_ride.so@tire.enveloping=1`
 * runs it with the point-contact tyre.
 * Built and run by scripts/bench-ab and scripts/point-contact-fingerprint.
 */
#define main hour_host_main /* the description reader and the FMI types come from hour_host.c */
#include "hour_host.c"
#undef main

#define MAX_BUILDS 8
#define MAX_SETTINGS 8
#define CHUNK 50 /* communication steps a build runs before the next one's turn */

/* One parameter a build's instance is given before its run. */
typedef struct {
    const char *name;
    fmi2ValueReference vr;
    int is_real;
    double value;
} Setting;

typedef struct {
    const char *path, *label;
    char guid[128];
    Setting settings[MAX_SETTINGS];
    int n_settings;
    fmi2Status (*DoStep)(fmi2Component, fmi2Real, fmi2Real, fmi2Boolean);
    fmi2Status (*GetReal)(fmi2Component, const fmi2ValueReference *, size_t, fmi2Real *);
    fmi2Component c;
    double seconds, h;
    uint64_t fingerprint;
} Build;

static char *read_text(const char *path) {
    FILE *f = fopen(path, "rb");
    if (!f) {
        perror(path);
        exit(2);
    }
    fseek(f, 0, SEEK_END);
    long n = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = malloc(n + 1);
    if (fread(text, 1, n, f) != (size_t)n) exit(2);
    text[n] = 0;
    fclose(f);
    return text;
}

/* The Integer, Enumeration or Real variable `name` of the model description, as a setting to `value`. */
static Setting find_setting(const char *xml, const char *name, const char *value) {
    for (const char *v = strstr(xml, "<ScalarVariable"); v; v = strstr(v + 1, "<ScalarVariable")) {
        const char *end = strstr(v, "</ScalarVariable>");
        char found[256], vr[32];
        if (!end) break;
        if (!attr(v, end, "name", found, sizeof found) || strcmp(found, name) != 0 ||
            !attr(v, end, "valueReference", vr, sizeof vr))
            continue;
        const char *real = strstr(v, "<Real"), *integer = strstr(v, "<Integer"), *enumeration = strstr(v, "<Enum");
        Setting s = {name, (fmi2ValueReference)strtoul(vr, NULL, 10), real && real < end, atof(value)};
        if (!s.is_real && !(integer && integer < end) && !(enumeration && enumeration < end)) {
            fprintf(stderr, "ab_host: %s is neither a Real, an Integer nor an Enumeration\n", name);
            exit(2);
        }
        return s;
    }
    fprintf(stderr, "ab_host: the model description has no variable %s\n", name);
    exit(2);
}

/* PATH[:ITS_DESCRIPTION][@NAME=VALUE…] into the build's library path, GUID and settings (`arg` is split in place;
 * without a description of its own, `guid` and `xml` are the first argument's). */
static void parse_build(Build *b, char *arg, const char *guid, const char *xml) {
    b->label = strdup(arg);
    char *at = strchr(arg, '@'), *colon = strchr(arg, ':'), *own = NULL;
    if (at) *at = 0;
    b->path = arg;
    snprintf(b->guid, sizeof b->guid, "%s", guid);
    if (colon) {
        *colon = 0;
        static fmi2ValueReference unused[MAX_VARS];
        long unused_named[NAMED_COUNT];
        read_description(colon + 1, b->guid, sizeof b->guid, unused, unused_named);
        xml = own = read_text(colon + 1);
    }
    while (at) {
        *at = 0;
        char *setting = at + 1, *eq = strchr(setting, '=');
        at = strchr(setting, '@');
        if (!eq || (at && eq > at) || b->n_settings == MAX_SETTINGS) {
            fprintf(stderr, "ab_host: a setting is NAME=VALUE, at most %d a build: %s\n", MAX_SETTINGS, b->label);
            exit(2);
        }
        *eq = 0;
        b->settings[b->n_settings++] = find_setting(xml, setting, eq + 1);
    }
    free(own);
}

static void start(Build *b, double stop) {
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
    fmi2Status (*set_integer)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Integer *) =
        sym(so, "fmi2SetInteger");
    fmi2Status (*set_real)(fmi2Component, const fmi2ValueReference *, size_t, const fmi2Real *) =
        sym(so, "fmi2SetReal");
    b->DoStep = sym(so, "fmi2DoStep");
    b->GetReal = sym(so, "fmi2GetReal");
    b->c = instantiate("ab_host", fmi2CoSimulation, b->guid, NULL, NULL, 0, 0);
    int ok = b->c && setup(b->c, 0, 0.0, 0.0, 1, stop) == fmi2OK && enter(b->c) == fmi2OK;
    for (int i = 0; ok && i < b->n_settings; i++) {
        const Setting *s = &b->settings[i];
        fmi2Integer code = (fmi2Integer)lround(s->value);
        ok = (s->is_real ? set_real(b->c, &s->vr, 1, &s->value) : set_integer(b->c, &s->vr, 1, &code)) == fmi2OK;
    }
    if (!ok || exit_init(b->c) != fmi2OK) {
        fprintf(stderr, "ab_host: initialisation of %s failed\n", b->label);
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
    char *xml = read_text(argv[1]);
    double hours = atof(argv[2]), comm = 0.01, stop = hours * 3600.0;
    long n_comm = lround(stop / comm);
    int n = argc - 3;
    Build builds[MAX_BUILDS] = {0};
    for (int i = 0; i < n; i++) {
        parse_build(&builds[i], argv[3 + i], guid, xml);
        start(&builds[i], stop);
    }
    for (long k0 = 0, round = 0; k0 < n_comm; k0 += CHUNK, round++) {
        for (int j = 0; j < n; j++) {
            Build *b = &builds[(round + j) % n];
            double t0 = now();
            for (long k = k0; k < k0 + CHUNK && k < n_comm; k++) {
                if (b->DoStep(b->c, k * comm, comm, 1) != fmi2OK || b->GetReal(b->c, outs, n_out, values) != fmi2OK) {
                    fprintf(stderr, "ab_host: %s failed at t = %g\n", b->label, k * comm);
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
    free(xml);
    for (int i = 0; i < n; i++) {
        Build *b = &builds[i];
        printf("  %-40s %7.1f ns per internal step  %.3f x the first  fingerprint %016llx%s\n", b->label,
               b->seconds / (stop / b->h) * 1e9, b->seconds / builds[0].seconds, (unsigned long long)b->fingerprint,
               b->fingerprint == builds[0].fingerprint ? "" : "  (other bits than the first)");
    }
    return 0;
}
