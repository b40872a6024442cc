/*
 * tests/c/test_me_importer.c — the FMU in Model Exchange driven as the FMU
 * Compliance Checker (FMI Library's fmuCheck) drives it: explicit Euler with a
 * fixed step h, and every input set at every step in continuous-time mode:
 *
 *   set the inputs (instantiated), setup, initialization, event iteration,
 *   continuous-time mode, then per step: get the derivatives, set the time to
 *   t + h, set every input at t + h (fmi2SetReal of all Real inputs, then
 *   fmi2SetBoolean), x += h dx, set the states, get the event indicators,
 *   fmi2CompletedIntegratorStep, and an event iteration where an indicator
 *   changed sign.
 *
 * The time is k·h (the checker adds h to a running sum; a product puts the
 * work/rest switches exactly on the grid, so that the comparison below sees
 * Euler's error only). Against the FMU's own co-simulation (which integrates
 * Eq. 1-3 exactly over each step, the inputs held over it, as here):
 *
 *  1. the 30 s work / 30 s rest cycle of the paper's case (3.5 kg, mean
 *     worker), 120 s: every call returns fmi2OK, the logger receives nothing
 *     of status Warning or worse, and the states at 30, 60, 90, 120 s agree
 *     with co-simulation to first order in h: explicit Euler's global error is
 *     C·h + O(h²), so halving h halves it (the ratio of the errors at h and
 *     h/2 is within 2 ± 0.2, h = 0.2, 0.1, 0.05 s), and Richardson's
 *     2·x(h/2) − x(h) is ten times closer to co-simulation than x(h/2);
 *  2. the posture moving (q1 and q4 new at every step, set in continuous-time
 *     mode) in fixed strength mode, where a posture change moves no state:
 *     accepted with fmi2OK, first order against co-simulation stepping with
 *     the same posture samples;
 *  3. the same in posture strength mode, where a posture change rescales the
 *     strength with Γmax (an event): the first changed q1 is refused with
 *     fmi2Error and a message that says to set it in event mode, and the
 *     instance's states are as they were.
 *
 * Built by tests/c/run.sh against libarmfatigue.so and the FMI 2.0 headers
 * fmpy ships (fmpy/c-code); md_variables.h is generated from
 * modelDescription.xml by tests/c/md_header.py. Prints "N passed, M failed".
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "md_variables.h"

static int passed, failed;

#define CHECK(cond, ...)                                      \
    do {                                                      \
        if (cond) {                                           \
            passed++;                                         \
        } else {                                              \
            failed++;                                         \
            printf("FAIL %s:%d: ", __FILE__, __LINE__);       \
            printf(__VA_ARGS__);                              \
            printf("\n");                                     \
        }                                                     \
    } while (0)

/* --- the logger: the worst status received, the last message ------------- */
static fmi2Status worst_logged;
static char last_message[1024];

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String format, ...) {
    va_list args;
    (void)env;
    (void)instance;
    (void)category;
    va_start(args, format);
    vsnprintf(last_message, sizeof last_message, format, args);
    va_end(args);
    if (status > worst_logged) {
        worst_logged = status;
    }
    if (status >= fmi2Warning) {
        printf("     logged (status %d): %s\n", (int)status, last_message);
    }
}

static const fmi2CallbackFunctions callbacks = {logger, calloc, free, NULL, NULL};

/* --- the inputs ------------------------------------------------------------ */
#define WORK 30.0
#define N_MARKS 4 /* the states at 30, 60, 90 and 120 s */
#define T_END (N_MARKS * WORK)
#define LOAD_MASS 3.5 /* kg: the paper's heavier tool (Table 5) */
#define DEG (3.14159265358979323846 / 180.0)

static size_t input_index(const char *name) {
    size_t i;
    for (i = 0; i < MD_N_INPUTS; i++) {
        if (strcmp(MD_INPUTS[i].name, name) == 0) {
            return i;
        }
    }
    printf("FAIL: no input '%s' in modelDescription.xml\n", name);
    exit(1);
}

/* Every input at time t: the declared starts, the load, work/rest, and with
 * `moving` the posture q1 = -30° + 10° sin(2πt/20 s), q4 = -90° + 20° sin(2πt/15 s). */
struct inputs {
    fmi2ValueReference real_vr[MD_N_INPUTS], bool_vr[MD_N_INPUTS];
    fmi2Real real[MD_N_INPUTS];
    fmi2Boolean boolean[MD_N_INPUTS];
    size_t n_real, n_bool;
};

static void inputs_at(double t, int moving, struct inputs *in) {
    size_t i, q1 = input_index("q1"), q4 = input_index("q4"), load = input_index("load_mass");
    size_t resting = input_index("resting");
    in->n_real = in->n_bool = 0;
    for (i = 0; i < MD_N_INPUTS; i++) {
        double v = MD_INPUTS[i].start;
        if (i == load) {
            v = LOAD_MASS;
        } else if (i == resting) {
            v = fmod(t, 2 * WORK) >= WORK;
        } else if (moving && i == q1) {
            v = (-30.0 + 10.0 * sin(2 * 3.14159265358979323846 * t / 20.0)) * DEG;
        } else if (moving && i == q4) {
            v = (-90.0 + 20.0 * sin(2 * 3.14159265358979323846 * t / 15.0)) * DEG;
        }
        if (MD_INPUTS[i].type == 'B') {
            in->bool_vr[in->n_bool] = MD_INPUTS[i].vr;
            in->boolean[in->n_bool++] = v != 0.0 ? fmi2True : fmi2False;
        } else if (MD_INPUTS[i].type == 'R') {
            in->real_vr[in->n_real] = MD_INPUTS[i].vr;
            in->real[in->n_real++] = v;
        } else {
            printf("FAIL: input '%s' of a type this test does not set\n", MD_INPUTS[i].name);
            exit(1);
        }
    }
}

static fmi2Status set_inputs(fmi2Component c, double t, int moving) {
    struct inputs in;
    fmi2Status s;
    inputs_at(t, moving, &in);
    s = fmi2SetReal(c, in.real_vr, in.n_real, in.real);
    if (s != fmi2OK) {
        return s;
    }
    return fmi2SetBoolean(c, in.bool_vr, in.n_bool, in.boolean);
}

static fmi2Component instantiate(fmi2Type type, int strength_mode) {
    fmi2Component c = fmi2Instantiate("me-importer", type, MD_GUID, "", &callbacks, fmi2False, fmi2False);
    fmi2ValueReference vr = MD_VR_STRENGTH_MODE;
    fmi2Integer mode = strength_mode;
    if (c == NULL || fmi2SetInteger(c, &vr, 1, &mode) != fmi2OK) {
        printf("FAIL: instantiation (strength_mode %d): %s\n", strength_mode, last_message);
        exit(1);
    }
    return c;
}

static fmi2Status initialize(fmi2Component c, int moving) {
    fmi2Status s = set_inputs(c, 0.0, moving);
    if (s == fmi2OK) s = fmi2SetupExperiment(c, fmi2False, 0.0, 0.0, fmi2False, 0.0);
    if (s == fmi2OK) s = fmi2EnterInitializationMode(c);
    if (s == fmi2OK) s = fmi2ExitInitializationMode(c);
    return s;
}

/* The states at the end of each 30 s. */
typedef double marks_t[N_MARKS][MD_NX];

/* Co-simulation with steps of h, the inputs set at each communication point. */
static void cosimulate(double h, int moving, marks_t out) {
    fmi2Component c = instantiate(fmi2CoSimulation, MD_STRENGTH_FIXED);
    long k, n = lround(T_END / h), per_mark = lround(WORK / h);
    fmi2ValueReference vr[MD_NX];
    fmi2Status s;
    int j;
    for (j = 0; j < MD_NX; j++) vr[j] = MD_STATES[j].vr;
    worst_logged = fmi2OK;
    s = initialize(c, moving);
    for (k = 0; k < n && s == fmi2OK; k++) {
        s = set_inputs(c, k * h, moving);
        if (s == fmi2OK) s = fmi2DoStep(c, k * h, (k + 1) * h - k * h, fmi2True);
        if (s == fmi2OK && (k + 1) % per_mark == 0) s = fmi2GetReal(c, vr, MD_NX, out[(k + 1) / per_mark - 1]);
    }
    CHECK(s == fmi2OK && worst_logged == fmi2OK, "co-simulation (h %g, moving %d): status %d, logged %d: %s", h,
          moving, (int)s, (int)worst_logged, last_message);
    fmi2FreeInstance(c);
}

/* fmi2NewDiscreteStates until no new discrete states are needed. */
static fmi2Status event_iteration(fmi2Component c, fmi2EventInfo *info) {
    fmi2Status s = fmi2OK;
    info->newDiscreteStatesNeeded = fmi2True;
    info->terminateSimulation = fmi2False;
    while (s == fmi2OK && info->newDiscreteStatesNeeded && !info->terminateSimulation) {
        s = fmi2NewDiscreteStates(c, info);
    }
    return s;
}

/* Model Exchange with explicit Euler, step h, the checker's order of calls.
 * Returns the first status other than fmi2OK (fmi2OK if none); `at` is the
 * time of that call. */
static fmi2Status euler(fmi2Component c, double h, int moving, marks_t out, double *at) {
    double x[MD_NX], dx[MD_NX], z[MD_NI], z_prev[MD_NI];
    long k, n = lround(T_END / h), per_mark = lround(WORK / h);
    fmi2EventInfo info;
    fmi2Boolean enter_event_mode = fmi2False, terminate = fmi2False;
    fmi2Status s;
    int j;
    *at = 0.0;
    s = initialize(c, moving);
    if (s == fmi2OK) s = event_iteration(c, &info);
    if (s == fmi2OK) s = fmi2EnterContinuousTimeMode(c);
    if (s == fmi2OK) s = fmi2GetContinuousStates(c, x, MD_NX);
    if (s == fmi2OK) s = fmi2GetEventIndicators(c, z_prev, MD_NI);
    for (k = 0; k < n && s == fmi2OK; k++) {
        double t = (k + 1) * h;
        int crossed = 0;
        *at = t;
        s = fmi2GetDerivatives(c, dx, MD_NX);
        if (s == fmi2OK) s = fmi2SetTime(c, t);
        if (s == fmi2OK) s = set_inputs(c, t, moving);
        if (s != fmi2OK) break;
        for (j = 0; j < MD_NX; j++) x[j] += h * dx[j];
        s = fmi2SetContinuousStates(c, x, MD_NX);
        if (s == fmi2OK) s = fmi2GetEventIndicators(c, z, MD_NI);
        if (s == fmi2OK) s = fmi2CompletedIntegratorStep(c, fmi2True, &enter_event_mode, &terminate);
        if (s != fmi2OK) break;
        for (j = 0; j < MD_NI; j++) crossed |= z[j] * z_prev[j] < 0.0;
        if (enter_event_mode || crossed) {
            s = fmi2EnterEventMode(c);
            if (s == fmi2OK) s = event_iteration(c, &info);
            if (s == fmi2OK && info.valuesOfContinuousStatesChanged) s = fmi2GetContinuousStates(c, x, MD_NX);
            if (s == fmi2OK) s = fmi2GetEventIndicators(c, z_prev, MD_NI);
            if (s == fmi2OK) s = fmi2EnterContinuousTimeMode(c);
        }
        if ((k + 1) % per_mark == 0) memcpy(out[(k + 1) / per_mark - 1], x, sizeof x);
    }
    return s;
}

/* The largest relative difference of the states over the marks. */
static double max_relative(marks_t a, marks_t b) {
    double worst = 0.0;
    int m, j;
    for (m = 0; m < N_MARKS; m++) {
        for (j = 0; j < MD_NX; j++) {
            double r = fabs(a[m][j] / b[m][j] - 1.0);
            worst = r > worst ? r : worst;
        }
    }
    return worst;
}

/* Cases 1 and 2: Euler at h = 0.2, 0.1, 0.05 s against co-simulation at the same h. */
static void first_order(int moving) {
    static const double steps[3] = {0.2, 0.1, 0.05};
    marks_t me[3], cs[3], extrapolated;
    double err[3];
    int i, m, j;
    for (i = 0; i < 3; i++) {
        fmi2Component c = instantiate(fmi2ModelExchange, MD_STRENGTH_FIXED);
        double at;
        fmi2Status s;
        cosimulate(steps[i], moving, cs[i]);
        worst_logged = fmi2OK;
        s = euler(c, steps[i], moving, me[i], &at);
        CHECK(s == fmi2OK, "Euler h %g (moving %d): status %d at t = %g: %s", steps[i], moving, (int)s, at,
              last_message);
        CHECK(worst_logged == fmi2OK, "Euler h %g (moving %d): a message of status %d: %s", steps[i], moving,
              (int)worst_logged, last_message);
        fmi2FreeInstance(c);
        err[i] = max_relative(me[i], cs[i]);
        printf("     moving %d  h = %-5g  largest relative difference from co-simulation %.3e\n", moving,
               steps[i], err[i]);
    }
    for (i = 0; i + 1 < 3; i++) {
        double ratio = err[i] / err[i + 1];
        CHECK(fabs(ratio - 2.0) < 0.2, "moving %d: error ratio h = %g / %g is %.3f, first order gives 2", moving,
              steps[i], steps[i + 1], ratio);
    }
    /* with the posture moving co-simulation's samples depend on h too: extrapolate both */
    for (m = 0; m < N_MARKS; m++) {
        for (j = 0; j < MD_NX; j++) {
            extrapolated[m][j] = 2.0 * me[2][m][j] - me[1][m][j] - (2.0 * cs[2][m][j] - cs[1][m][j]) + cs[2][m][j];
        }
    }
    CHECK(max_relative(extrapolated, cs[2]) < err[2] / 10.0,
          "moving %d: Richardson extrapolation %.3e is not ten times closer than %.3e", moving,
          max_relative(extrapolated, cs[2]), err[2]);
}

/* Case 3: posture mode, the posture moving: the first changed q1 is refused. */
static void posture_mode_refuses(void) {
    fmi2Component c = instantiate(fmi2ModelExchange, MD_STRENGTH_POSTURE_REGRESSION);
    marks_t me;
    double at, x[MD_NX], x_after[MD_NX];
    fmi2Status s;
    int j, same = 1;
    worst_logged = fmi2OK;
    s = euler(c, 0.1, 1, me, &at);
    CHECK(s == fmi2Error, "posture mode, q1 moving: status %d (expected fmi2Error)", (int)s);
    CHECK(fabs(at - 0.1) < 1e-12, "posture mode: refused at t = %g (expected the first step, 0.1 s)", at);
    CHECK(strstr(last_message, "'q1'") && strstr(last_message, "set it in eventMode"),
          "posture mode: the message names q1 and says what to do: %s", last_message);
    /* the refused call left the states as they were: the ones of t = 0 */
    CHECK(fmi2GetContinuousStates(c, x, MD_NX) == fmi2OK, "states after the refusal");
    fmi2FreeInstance(c);
    c = instantiate(fmi2ModelExchange, MD_STRENGTH_POSTURE_REGRESSION);
    if (initialize(c, 1) == fmi2OK && fmi2GetContinuousStates(c, x_after, MD_NX) == fmi2OK) {
        for (j = 0; j < MD_NX; j++) same &= x[j] == x_after[j];
    }
    CHECK(same, "posture mode: the states changed although the call was refused");
    fmi2FreeInstance(c);
}

int main(void) {
    printf("     the 30 s / 30 s cycle, constant posture\n");
    first_order(0);
    printf("     the posture moving, fixed strength mode (q1, q4 set in continuousTimeMode)\n");
    first_order(1);
    printf("     posture strength mode, the posture moving: refused (the message below is expected)\n");
    posture_mode_refuses();
    printf("%d passed, %d failed\n", passed, failed);
    return failed == 0 ? 0 : 1;
}
