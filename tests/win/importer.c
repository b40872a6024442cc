/*
 * tests/win/importer.c — an FMI 2.0 co-simulation importer that replays a plan.
 *
 *   usage: importer LIBRARY GUID RESOURCE_URI PLAN
 *
 * Loads LIBRARY (dlopen on Linux, LoadLibrary on Windows), then makes the FMI
 * calls listed in the text file PLAN, one per line, and prints one line per
 * call: the command, the returned fmi2Status and any values read. RESOURCE_URI
 * is passed to fmi2Instantiate ("-" passes NULL).
 *
 * The same source is compiled with gcc against the linux64 .so and with MinGW
 * against the win64 .dll (run under wine), so the two outputs can be compared
 * line by line. Reals cross the boundary as the 16 hex digits of their IEEE 754
 * bits, in both directions: no decimal conversion by either C runtime, so the
 * inputs are the same bits on both platforms and the outputs compare exactly.
 * Value references come from the plan (tests/python/test_win64.py looks them
 * up by name in modelDescription.xml); nothing here knows the model.
 *
 * Plan commands (VR, BITS and N are decimal, hex and decimal; one instance at
 * a time):
 *   instantiate NAME                    fmi2Instantiate(NAME, fmi2CoSimulation, ...)
 *   setup_experiment START_BITS         fmi2SetupExperiment(no tolerance, no stop time)
 *   enter_init | exit_init | terminate | free
 *   set_real VR:BITS ...                fmi2SetReal of all pairs in one call
 *   set_integer VR:VALUE ...            fmi2SetInteger
 *   set_boolean VR:0|1 ...              fmi2SetBoolean
 *   get_real VR ...                     fmi2GetReal, prints the values' bits
 *   get_boolean VR ...                  fmi2GetBoolean, prints 0 or 1
 *   do_step T_BITS H_BITS               fmi2DoStep(T, H, noSetFMUStatePriorToCurrentPoint)
 *   last_successful_time                fmi2GetRealStatus(fmi2LastSuccessfulTime)
 * Lines that are empty or start with '#' are skipped.
 *
 * Exit status: 0 when the plan ran (whatever the FMU returned), 2 on a usage,
 * loading or plan error.
 *
 * Compiled with -DIMPORTER_FMI3 it is the same importer through the FMI 3.0
 * functions, for the FMI 3.0 FMU: GUID is the instantiationToken, RESOURCE_URI
 * the resource directory's path (FMI 3.0's resourcePath, with its trailing
 * separator); instantiate is fmi3InstantiateCoSimulation (no event mode, early
 * return allowed), setup_experiment keeps START for enter_init
 * (fmi3EnterInitializationMode), set_real / get_real are fmi3Set/GetFloat64,
 * set_integer is fmi3SetInt64 (the enumerations), set_boolean / get_boolean
 * fmi3Set/GetBoolean; do_step prints fmi3DoStep's status and its
 * eventHandlingNeeded, terminateSimulation and earlyReturn (0 or 1), and
 * last_successful_time the lastSuccessfulTime of the last fmi3DoStep.
 */
#ifndef _WIN32
#define _POSIX_C_SOURCE 200809L
#endif

#include <inttypes.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#ifdef _WIN32
#include <windows.h>
#else
#include <dlfcn.h>
#endif

#ifdef IMPORTER_FMI3
#include <stdbool.h>
#include "fmi3FunctionTypes.h"
/* the FMI 2.0 names of the types, for the code both share */
typedef fmi3ValueReference fmi2ValueReference;
typedef fmi3Float64 fmi2Real;
typedef fmi3Int64 fmi2Integer;
typedef fmi3Boolean fmi2Boolean;
typedef fmi3Status fmi2Status;
typedef fmi3Instance fmi2Component;
#define fmi2OK fmi3OK
#define fmi2True true
#define fmi2False false
#else
#include "fmi2FunctionTypes.h"
#endif

#define MAX_VALUES 256
#define MAX_LINE 16384

typedef void (*any_function)(void);

static const char *plan_path;
static long line_number;

static void die(const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    if (line_number > 0)
        fprintf(stderr, "importer: %s:%ld: ", plan_path, line_number);
    else
        fprintf(stderr, "importer: ");
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    exit(2);
}

/* ---- the library ---------------------------------------------------------- */

#ifdef _WIN32
static HMODULE library;

static void open_library(const char *path)
{
    library = LoadLibraryA(path);
    if (!library)
        die("LoadLibrary(%s) failed, error %lu", path, (unsigned long)GetLastError());
}

static any_function symbol(const char *name)
{
    FARPROC p = GetProcAddress(library, name);
    if (!p)
        die("GetProcAddress(%s) failed", name);
    return (any_function)(void (*)(void))p;
}

static void close_library(void)
{
    FreeLibrary(library);
}
#else
static void *library;

static void open_library(const char *path)
{
    library = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    if (!library)
        die("dlopen(%s): %s", path, dlerror());
}

static any_function symbol(const char *name)
{
    void *p = dlsym(library, name);
    any_function f;
    if (!p)
        die("dlsym(%s): %s", name, dlerror());
    memcpy(&f, &p, sizeof f); /* POSIX: a data pointer that holds a function's address */
    return f;
}

static void close_library(void)
{
    dlclose(library);
}
#endif

#ifdef IMPORTER_FMI3
static struct {
    fmi3InstantiateCoSimulationTYPE *instantiate;
    fmi3FreeInstanceTYPE *free_instance;
    fmi3EnterInitializationModeTYPE *enter_init;
    fmi3ExitInitializationModeTYPE *exit_init;
    fmi3TerminateTYPE *terminate;
    fmi3SetFloat64TYPE *set_real;
    fmi3SetInt64TYPE *set_integer;
    fmi3SetBooleanTYPE *set_boolean;
    fmi3GetFloat64TYPE *get_real;
    fmi3GetBooleanTYPE *get_boolean;
    fmi3DoStepTYPE *do_step;
} fmi;

#define LOAD(field, name) fmi.field = (name##TYPE *)symbol(#name)

static void load_functions(void)
{
    LOAD(instantiate, fmi3InstantiateCoSimulation);
    LOAD(free_instance, fmi3FreeInstance);
    LOAD(enter_init, fmi3EnterInitializationMode);
    LOAD(exit_init, fmi3ExitInitializationMode);
    LOAD(terminate, fmi3Terminate);
    LOAD(set_real, fmi3SetFloat64);
    LOAD(set_integer, fmi3SetInt64);
    LOAD(set_boolean, fmi3SetBoolean);
    LOAD(get_real, fmi3GetFloat64);
    LOAD(get_boolean, fmi3GetBoolean);
    LOAD(do_step, fmi3DoStep);
}

/* ---- the importer's callbacks ------------------------------------------------ */

static void logger(fmi3InstanceEnvironment env, fmi3Status status, fmi3String category, fmi3String message)
{
    (void)env;
    fprintf(stderr, "[%d %s] %s\n", (int)status, category ? category : "?", message ? message : "");
}
#else
static struct {
    fmi2InstantiateTYPE *instantiate;
    fmi2FreeInstanceTYPE *free_instance;
    fmi2SetupExperimentTYPE *setup_experiment;
    fmi2EnterInitializationModeTYPE *enter_init;
    fmi2ExitInitializationModeTYPE *exit_init;
    fmi2TerminateTYPE *terminate;
    fmi2SetRealTYPE *set_real;
    fmi2SetIntegerTYPE *set_integer;
    fmi2SetBooleanTYPE *set_boolean;
    fmi2GetRealTYPE *get_real;
    fmi2GetBooleanTYPE *get_boolean;
    fmi2DoStepTYPE *do_step;
    fmi2GetRealStatusTYPE *get_real_status;
} fmi;

#define LOAD(field, name) fmi.field = (name##TYPE *)symbol(#name)

static void load_functions(void)
{
    LOAD(instantiate, fmi2Instantiate);
    LOAD(free_instance, fmi2FreeInstance);
    LOAD(setup_experiment, fmi2SetupExperiment);
    LOAD(enter_init, fmi2EnterInitializationMode);
    LOAD(exit_init, fmi2ExitInitializationMode);
    LOAD(terminate, fmi2Terminate);
    LOAD(set_real, fmi2SetReal);
    LOAD(set_integer, fmi2SetInteger);
    LOAD(set_boolean, fmi2SetBoolean);
    LOAD(get_real, fmi2GetReal);
    LOAD(get_boolean, fmi2GetBoolean);
    LOAD(do_step, fmi2DoStep);
    LOAD(get_real_status, fmi2GetRealStatus);
}

/* ---- the importer's callbacks ------------------------------------------------ */

static void logger(fmi2ComponentEnvironment env, fmi2String instance, fmi2Status status, fmi2String category,
                   fmi2String message, ...)
{
    va_list ap;
    (void)env;
    va_start(ap, message);
    fprintf(stderr, "[%s %d %s] ", instance ? instance : "?", (int)status, category ? category : "?");
    vfprintf(stderr, message, ap);
    fputc('\n', stderr);
    va_end(ap);
}

static void *allocate(size_t n, size_t size)
{
    return calloc(n, size);
}
#endif

/* ---- parsing ------------------------------------------------------------------ */

static double real_from_bits(const char *s)
{
    char *end;
    uint64_t bits = strtoull(s, &end, 16);
    double x;
    if (end == s || *end != '\0' || strlen(s) != 16)
        die("'%s' is not 16 hex digits", s);
    memcpy(&x, &bits, sizeof x);
    return x;
}

static void print_real(double x)
{
    uint64_t bits;
    memcpy(&bits, &x, sizeof bits);
    printf(" %016" PRIx64, bits);
}

static long parse_long(const char *s)
{
    char *end;
    long v = strtol(s, &end, 10);
    if (end == s || *end != '\0')
        die("'%s' is not a decimal integer", s);
    return v;
}

static fmi2ValueReference parse_vr(const char *s)
{
    long v = parse_long(s);
    if (v < 0)
        die("negative value reference %ld", v);
    return (fmi2ValueReference)v;
}

static char *next_token(void)
{
    return strtok(NULL, " \t\r\n");
}

/* "VR:VALUE" → vr and the text of VALUE. */
static const char *split_pair(char *token, fmi2ValueReference *vr)
{
    char *colon = strchr(token, ':');
    if (!colon)
        die("'%s' is not VR:VALUE", token);
    *colon = '\0';
    *vr = parse_vr(token);
    return colon + 1;
}

/* ---- the plan ------------------------------------------------------------------ */

static fmi2Component component;
static const char *guid, *resource_uri;
#ifdef IMPORTER_FMI3
static double start_time, last_successful_time;
#else
static fmi2CallbackFunctions callbacks = {logger, allocate, free, NULL, NULL};
#endif

static void need_instance(const char *command)
{
    if (!component)
        die("%s without an instance", command);
}

static void run_command(const char *command)
{
    fmi2ValueReference vr[MAX_VALUES];
    fmi2Real reals[MAX_VALUES];
    fmi2Integer integers[MAX_VALUES];
    fmi2Boolean booleans[MAX_VALUES];
    size_t n = 0, i;
    char *token;
    fmi2Status status;

    if (strcmp(command, "instantiate") == 0) {
        const char *name = next_token();
        if (!name || component)
            die("instantiate needs a name and no live instance");
#ifdef IMPORTER_FMI3
        component = fmi.instantiate(name, guid, resource_uri, false, false, false, true, NULL, 0, NULL, logger, NULL);
#else
        component = fmi.instantiate(name, fmi2CoSimulation, guid, resource_uri, &callbacks, fmi2False, fmi2False);
#endif
        printf("instantiate %s\n", component ? "ok" : "null");
        return;
    }
    need_instance(command);
    if (strcmp(command, "free") == 0) {
        fmi.free_instance(component);
        component = NULL;
        printf("free\n");
        return;
    }
    if (strcmp(command, "last_successful_time") == 0) {
        fmi2Real t = 0.0;
#ifdef IMPORTER_FMI3
        status = fmi3OK;
        t = last_successful_time;
#else
        status = fmi.get_real_status(component, fmi2LastSuccessfulTime, &t);
#endif
        printf("%s %d", command, (int)status);
        print_real(t);
        printf("\n");
        return;
    }
    if (strcmp(command, "setup_experiment") == 0) {
        token = next_token();
        if (!token)
            die("setup_experiment needs START_BITS");
#ifdef IMPORTER_FMI3
        start_time = real_from_bits(token);
        status = fmi3OK;
#else
        status = fmi.setup_experiment(component, fmi2False, 0.0, real_from_bits(token), fmi2False, 0.0);
#endif
    } else if (strcmp(command, "enter_init") == 0) {
#ifdef IMPORTER_FMI3
        status = fmi.enter_init(component, false, 0.0, start_time, false, 0.0);
#else
        status = fmi.enter_init(component);
#endif
    } else if (strcmp(command, "exit_init") == 0) {
        status = fmi.exit_init(component);
    } else if (strcmp(command, "terminate") == 0) {
        status = fmi.terminate(component);
    } else if (strcmp(command, "do_step") == 0) {
        char *t = next_token(), *h = next_token();
        if (!t || !h)
            die("do_step needs T_BITS H_BITS");
#ifdef IMPORTER_FMI3
        {
            bool event = false, terminate = false, early = false;
            status = fmi.do_step(component, real_from_bits(t), real_from_bits(h), true, &event, &terminate, &early,
                                 &last_successful_time);
            if (next_token())
                die("%s: too many arguments", command);
            printf("%s %d %d %d %d\n", command, (int)status, event ? 1 : 0, terminate ? 1 : 0, early ? 1 : 0);
            return;
        }
#else
        status = fmi.do_step(component, real_from_bits(t), real_from_bits(h), fmi2True);
#endif
    } else if (strncmp(command, "set_", 4) == 0 || strncmp(command, "get_", 4) == 0) {
        const int set = command[0] == 's';
        const char *type = command + 4;
        while ((token = next_token()) != NULL) {
            const char *value = NULL;
            if (n == MAX_VALUES)
                die("more than %d values", MAX_VALUES);
            if (set)
                value = split_pair(token, &vr[n]);
            else
                vr[n] = parse_vr(token);
            if (set && strcmp(type, "real") == 0)
                reals[n] = real_from_bits(value);
            else if (set && strcmp(type, "integer") == 0)
                integers[n] = (fmi2Integer)parse_long(value);
            else if (set && strcmp(type, "boolean") == 0)
                booleans[n] = parse_long(value) ? fmi2True : fmi2False;
            n++;
        }
#ifdef IMPORTER_FMI3
#define N_VALUES , n /* FMI 3.0's nValues: one value per value reference */
#else
#define N_VALUES
#endif
        if (strcmp(command, "set_real") == 0)
            status = fmi.set_real(component, vr, n, reals N_VALUES);
        else if (strcmp(command, "set_integer") == 0)
            status = fmi.set_integer(component, vr, n, integers N_VALUES);
        else if (strcmp(command, "set_boolean") == 0)
            status = fmi.set_boolean(component, vr, n, booleans N_VALUES);
        else if (strcmp(command, "get_real") == 0)
            status = fmi.get_real(component, vr, n, reals N_VALUES);
        else if (strcmp(command, "get_boolean") == 0)
            status = fmi.get_boolean(component, vr, n, booleans N_VALUES);
        else
            die("unknown command '%s'", command);
        printf("%s %d", command, (int)status);
        if (strcmp(command, "get_real") == 0)
            for (i = 0; i < n; i++)
                print_real(status == fmi2OK ? reals[i] : 0.0);
        if (strcmp(command, "get_boolean") == 0)
            for (i = 0; i < n; i++)
                printf(" %d", status == fmi2OK && booleans[i] ? 1 : 0);
        printf("\n");
        return;
    } else {
        die("unknown command '%s'", command);
    }
    if (next_token())
        die("%s: too many arguments", command);
    printf("%s %d\n", command, (int)status);
}

int main(int argc, char **argv)
{
    static char line[MAX_LINE];
    FILE *plan;

    if (argc != 5) {
        fprintf(stderr, "usage: %s LIBRARY GUID RESOURCE_URI PLAN\n", argv[0]);
        return 2;
    }
    guid = argv[2];
    resource_uri = strcmp(argv[3], "-") == 0 ? NULL : argv[3];
    plan_path = argv[4];
    plan = fopen(plan_path, "r");
    if (!plan)
        die("cannot open the plan");
    open_library(argv[1]);
    load_functions();

    while (fgets(line, sizeof line, plan)) {
        char *command;
        line_number++;
        if (!strchr(line, '\n') && !feof(plan))
            die("line longer than %d characters", MAX_LINE - 1);
        command = strtok(line, " \t\r\n");
        if (!command || command[0] == '#')
            continue;
        run_command(command);
    }
    fclose(plan);
    if (component)
        fmi.free_instance(component);
    close_library();
    return fflush(stdout) == 0 ? 0 : 2;
}
