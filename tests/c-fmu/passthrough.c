/*
 * Passthrough: a minimal, hand-written FMI 2.0 Co-Simulation FMU in C, used by the master's
 * import tests as an FMU that this project did not build with its Rust export layer.
 *
 *   y_i = gain * u_i   (i = 1..3, direct feedthrough), gain a tunable parameter (start 1).
 *
 * All 34 fmi2 Co-Simulation functions are exported; the unsupported ones (FMU state,
 * directional derivatives, input/output derivatives, asynchronous steps) log and return
 * fmi2Error. No globals: every instance carries its own data. The state machine follows the
 * standard's table (one bit mask of allowed states per function, as in the Reference FMUs); a
 * call in the wrong state logs "illegal call sequence" and returns fmi2Error.
 *
 * Compiled by tools/cosim/build.rs into binaries/linux64/Passthrough.so of Passthrough.fmu, and with
 * -DOMIT_DOSTEP into PassthroughBroken.fmu (fmi2DoStep missing, for the import error tests).
 *
 * With -DINTEGRATOR it is Integrator.fmu (integrator.xml): y_i = x_i with dx_i/dt = gain * u_i,
 * integrated exactly for the input held over the step (x_i += h gain u_i), no direct
 * feedthrough; for the tests that tell the master's schemes apart.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* ---- FMI 2.0 types (fmi2TypesPlatform.h, fmi2FunctionTypes.h) ---- */
typedef void *fmi2Component;
typedef void *fmi2ComponentEnvironment;
typedef void *fmi2FMUstate;
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char *fmi2String;
typedef char fmi2Byte;
#define fmi2True 1
#define fmi2False 0

typedef enum { fmi2OK, fmi2Warning, fmi2Discard, fmi2Error, fmi2Fatal, fmi2Pending } fmi2Status;
typedef enum { fmi2ModelExchange, fmi2CoSimulation } fmi2Type;
typedef enum { fmi2DoStepStatus, fmi2PendingStatus, fmi2LastSuccessfulTime, fmi2Terminated } fmi2StatusKind;

typedef void (*fmi2CallbackLogger)(fmi2ComponentEnvironment, fmi2String, fmi2Status, fmi2String, fmi2String, ...);
typedef void *(*fmi2CallbackAllocateMemory)(size_t, size_t);
typedef void (*fmi2CallbackFreeMemory)(void *);
typedef void (*fmi2StepFinished)(fmi2ComponentEnvironment, fmi2Status);

typedef struct {
    const fmi2CallbackLogger logger;
    const fmi2CallbackAllocateMemory allocateMemory;
    const fmi2CallbackFreeMemory freeMemory;
    const fmi2StepFinished stepFinished;
    const fmi2ComponentEnvironment componentEnvironment;
} fmi2CallbackFunctions;

#define EXPORT __attribute__((visibility("default")))

/* ---- the model ---- */
#ifdef INTEGRATOR
#define GUID "{5a0c2f7e-9d41-4c61-b3f2-1e7d0a9c4b58}"
#else
#define GUID "{8c4e810f-3df3-4a00-8276-176fa3c9f003}"
#endif
#define N 3
enum { VR_U1 = 0, VR_Y1 = 3, VR_GAIN = 6, N_VR = 7 };

/* States of the Co-Simulation state machine, as bits. */
enum {
    S_INSTANTIATED = 1 << 0,
    S_INIT_MODE = 1 << 1,
    S_STEP_COMPLETE = 1 << 2,
    S_STEP_FAILED = 1 << 3,
    S_TERMINATED = 1 << 4,
    S_ERROR = 1 << 5,
    S_FATAL = 1 << 6,
};
#define S_ANY_BUT_FATAL (S_INSTANTIATED | S_INIT_MODE | S_STEP_COMPLETE | S_STEP_FAILED | S_TERMINATED | S_ERROR)
#define S_CAN_GET (S_INIT_MODE | S_STEP_COMPLETE | S_STEP_FAILED | S_TERMINATED | S_ERROR)
#define S_CAN_SET (S_INSTANTIATED | S_INIT_MODE | S_STEP_COMPLETE)
#define S_STATUS (S_STEP_COMPLETE | S_STEP_FAILED | S_TERMINATED)

enum { CAT_EVENTS, CAT_DISCARD, CAT_ERROR, N_CAT };
static const char *const CATEGORY_NAMES[N_CAT] = {"logEvents", "logStatusDiscard", "logStatusError"};

typedef struct {
    char *instanceName;
    fmi2CallbackLogger logger;
    fmi2ComponentEnvironment env;
    int category_on[N_CAT];
    int state;
    double time;
    double start_time;
    int stop_defined;
    double stop_time;
    double u[N];
    double x[N];
    double gain;
    double last_successful_time;
} Instance;

/* Format and send a message; the message reaches the master as the argument of "%s", so a '%'
 * in it is never read as a format. Errors and discards are always sent; events follow
 * loggingOn and fmi2SetDebugLogging. */
static void logf_(const Instance *inst, fmi2Status status, int category, const char *fmt, ...) {
    char buf[512];
    va_list ap;
    if (!inst || !inst->logger) return;
    if (category == CAT_EVENTS && !inst->category_on[CAT_EVENTS]) return;
    va_start(ap, fmt);
    vsnprintf(buf, sizeof buf, fmt, ap);
    va_end(ap);
    inst->logger(inst->env, inst->instanceName, status, CATEGORY_NAMES[category], "%s", buf);
}

#define LOG_ERROR(inst, ...) logf_((inst), fmi2Error, CAT_ERROR, __VA_ARGS__)
#define LOG_EVENT(inst, ...) logf_((inst), fmi2OK, CAT_EVENTS, __VA_ARGS__)

static const char *state_name(int state) {
    switch (state) {
    case S_INSTANTIATED: return "instantiated";
    case S_INIT_MODE: return "initializationMode";
    case S_STEP_COMPLETE: return "stepComplete";
    case S_STEP_FAILED: return "stepFailed";
    case S_TERMINATED: return "terminated";
    case S_ERROR: return "error";
    case S_FATAL: return "fatal";
    default: return "unknown";
    }
}

/* Check that `c` is an instance in one of the states of `mask`; log otherwise. */
static int allowed(Instance *inst, const char *func, int mask) {
    if (!inst) return 0;
    if (!(inst->state & mask)) {
        LOG_ERROR(inst, "%s: illegal call sequence: not allowed in state %s", func, state_name(inst->state));
        return 0;
    }
    return 1;
}

/* Return `status`; an error moves the instance into the error state. */
static fmi2Status ret(Instance *inst, fmi2Status status) {
    if (status == fmi2Error) inst->state = S_ERROR;
    if (status == fmi2Fatal) inst->state = S_FATAL;
    return status;
}

static fmi2Status unsupported(fmi2Component c, const char *func, const char *why) {
    Instance *inst = (Instance *)c;
    if (!inst) return fmi2Error;
    LOG_ERROR(inst, "%s: not supported by Passthrough (%s)", func, why);
    return fmi2Error; /* does not change the state: the instance stays usable */
}

static void set_defaults(Instance *inst) {
    int i;
    for (i = 0; i < N; i++) inst->u[i] = inst->x[i] = 0.0;
    inst->gain = 1.0;
    inst->time = 0.0;
    inst->start_time = 0.0;
    inst->stop_defined = 0;
    inst->stop_time = 0.0;
    inst->last_successful_time = 0.0;
}

/* ---- inquiry, logging, life cycle ---- */
EXPORT const char *fmi2GetTypesPlatform(void) { return "default"; }
EXPORT const char *fmi2GetVersion(void) { return "2.0"; }

EXPORT fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories, const fmi2String categories[]) {
    Instance *inst = (Instance *)c;
    size_t i;
    int k;
    if (!allowed(inst, "fmi2SetDebugLogging", S_ANY_BUT_FATAL)) return fmi2Error;
    if (nCategories == 0) {
        for (k = 0; k < N_CAT; k++) inst->category_on[k] = loggingOn != fmi2False;
        return fmi2OK;
    }
    if (!categories) {
        LOG_ERROR(inst, "fmi2SetDebugLogging: categories is NULL but nCategories = %zu", nCategories);
        return fmi2Error;
    }
    for (i = 0; i < nCategories; i++) {
        int found = 0;
        for (k = 0; k < N_CAT; k++) {
            if (categories[i] && strcmp(categories[i], CATEGORY_NAMES[k]) == 0) {
                inst->category_on[k] = loggingOn != fmi2False;
                found = 1;
            }
        }
        if (!found) {
            LOG_ERROR(inst, "fmi2SetDebugLogging: unknown log category '%s' (declared: logEvents, logStatusDiscard, logStatusError)",
                      categories[i] ? categories[i] : "(null)");
            return fmi2Error;
        }
    }
    return fmi2OK;
}

EXPORT fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID, fmi2String fmuResourceLocation,
                                     const fmi2CallbackFunctions *functions, fmi2Boolean visible, fmi2Boolean loggingOn) {
    Instance tmp, *inst;
    int k;
    (void)visible;
    if (!functions || !functions->logger) return NULL;
    /* A temporary instance only to log through the callback before allocation. */
    memset(&tmp, 0, sizeof tmp);
    tmp.logger = functions->logger;
    tmp.env = functions->componentEnvironment;
    tmp.instanceName = (char *)(instanceName ? instanceName : "Passthrough");
    if (!instanceName || !instanceName[0]) {
        LOG_ERROR(&tmp, "fmi2Instantiate: the instance name must be a non-empty string");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        LOG_ERROR(&tmp, "fmi2Instantiate: Passthrough is a Co-Simulation FMU only (fmuType = %d)", (int)fmuType);
        return NULL;
    }
    if (!fmuGUID || strcmp(fmuGUID, GUID) != 0) {
        LOG_ERROR(&tmp, "fmi2Instantiate: GUID '%s' does not match the binary's GUID '%s'", fmuGUID ? fmuGUID : "(null)", GUID);
        return NULL;
    }
    inst = (Instance *)calloc(1, sizeof *inst);
    if (!inst) {
        LOG_ERROR(&tmp, "fmi2Instantiate: out of memory");
        return NULL;
    }
    inst->instanceName = (char *)malloc(strlen(instanceName) + 1);
    if (!inst->instanceName) {
        free(inst);
        LOG_ERROR(&tmp, "fmi2Instantiate: out of memory");
        return NULL;
    }
    strcpy(inst->instanceName, instanceName);
    inst->logger = functions->logger;
    inst->env = functions->componentEnvironment;
    for (k = 0; k < N_CAT; k++) inst->category_on[k] = loggingOn != fmi2False;
    inst->state = S_INSTANTIATED;
    set_defaults(inst);
    LOG_EVENT(inst, "fmi2Instantiate: resources at %s", fmuResourceLocation ? fmuResourceLocation : "(none)");
    return inst;
}

EXPORT void fmi2FreeInstance(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (!inst) return;
    free(inst->instanceName);
    free(inst);
}

EXPORT fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance, fmi2Real startTime,
                                      fmi2Boolean stopTimeDefined, fmi2Real stopTime) {
    Instance *inst = (Instance *)c;
    (void)toleranceDefined;
    (void)tolerance;
    if (!allowed(inst, "fmi2SetupExperiment", S_INSTANTIATED)) return fmi2Error;
    if (stopTimeDefined && stopTime < startTime) {
        LOG_ERROR(inst, "fmi2SetupExperiment: stopTime %g is before startTime %g", stopTime, startTime);
        return ret(inst, fmi2Error);
    }
    inst->start_time = startTime;
    inst->time = startTime;
    inst->last_successful_time = startTime;
    inst->stop_defined = stopTimeDefined != fmi2False;
    inst->stop_time = stopTime;
    return fmi2OK;
}

EXPORT fmi2Status fmi2EnterInitializationMode(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (!allowed(inst, "fmi2EnterInitializationMode", S_INSTANTIATED)) return fmi2Error;
    inst->state = S_INIT_MODE;
    return fmi2OK;
}

EXPORT fmi2Status fmi2ExitInitializationMode(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (!allowed(inst, "fmi2ExitInitializationMode", S_INIT_MODE)) return fmi2Error;
    inst->state = S_STEP_COMPLETE;
    LOG_EVENT(inst, "initialized at t = %g with gain = %g", inst->time, inst->gain);
    return fmi2OK;
}

EXPORT fmi2Status fmi2Terminate(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (!allowed(inst, "fmi2Terminate", S_STEP_COMPLETE | S_STEP_FAILED)) return fmi2Error;
    inst->state = S_TERMINATED;
    return fmi2OK;
}

EXPORT fmi2Status fmi2Reset(fmi2Component c) {
    Instance *inst = (Instance *)c;
    if (!allowed(inst, "fmi2Reset", S_ANY_BUT_FATAL)) return fmi2Error;
    set_defaults(inst);
    inst->state = S_INSTANTIATED;
    return fmi2OK;
}

/* ---- variables ---- */
static int check_args(Instance *inst, const char *func, const fmi2ValueReference vr[], size_t nvr, const void *value) {
    if (nvr > 0 && (!vr || !value)) {
        LOG_ERROR(inst, "%s: vr or value is NULL with nvr = %zu", func, nvr);
        return 0;
    }
    return 1;
}

EXPORT fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    Instance *inst = (Instance *)c;
    size_t i;
    if (!allowed(inst, "fmi2GetReal", S_CAN_GET)) return fmi2Error;
    if (!check_args(inst, "fmi2GetReal", vr, nvr, value)) return ret(inst, fmi2Error);
    for (i = 0; i < nvr; i++) {
        fmi2ValueReference r = vr[i];
        if (r < VR_Y1) {
            value[i] = inst->u[r - VR_U1];
        } else if (r < VR_GAIN) {
#ifdef INTEGRATOR
            value[i] = inst->x[r - VR_Y1]; /* the state: no feedthrough */
#else
            value[i] = inst->gain * inst->u[r - VR_Y1]; /* direct feedthrough */
#endif
        } else if (r == VR_GAIN) {
            value[i] = inst->gain;
        } else {
            LOG_ERROR(inst, "fmi2GetReal: unknown value reference %u (Passthrough has 0..%d)", r, N_VR - 1);
            return ret(inst, fmi2Error);
        }
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    Instance *inst = (Instance *)c;
    size_t i;
    if (!allowed(inst, "fmi2SetReal", S_CAN_SET)) return fmi2Error;
    if (!check_args(inst, "fmi2SetReal", vr, nvr, value)) return ret(inst, fmi2Error);
    /* Check everything first so that a rejected call changes nothing. */
    for (i = 0; i < nvr; i++) {
        fmi2ValueReference r = vr[i];
        if (r >= N_VR) {
            LOG_ERROR(inst, "fmi2SetReal: unknown value reference %u (Passthrough has 0..%d)", r, N_VR - 1);
            return ret(inst, fmi2Error);
        }
        if (r >= VR_Y1 && r < VR_GAIN) {
            LOG_ERROR(inst, "fmi2SetReal: y_%u (value reference %u) is an output and cannot be set", r - VR_Y1 + 1, r);
            return ret(inst, fmi2Error);
        }
        if (!isfinite(value[i])) {
            LOG_ERROR(inst, "fmi2SetReal: value %g for value reference %u is not finite", value[i], r);
            return ret(inst, fmi2Error);
        }
    }
    for (i = 0; i < nvr; i++) {
        if (vr[i] == VR_GAIN)
            inst->gain = value[i];
        else
            inst->u[vr[i] - VR_U1] = value[i];
    }
    return fmi2OK;
}

/* Passthrough has no Integer, Boolean or String variables: only empty calls succeed. */
static fmi2Status no_variables(fmi2Component c, const char *func, int mask, const fmi2ValueReference vr[], size_t nvr, const void *value) {
    Instance *inst = (Instance *)c;
    if (!allowed(inst, func, mask)) return fmi2Error;
    if (!check_args(inst, func, vr, nvr, value)) return ret(inst, fmi2Error);
    if (nvr > 0) {
        LOG_ERROR(inst, "%s: unknown value reference %u (Passthrough has no variables of this type)", func, vr[0]);
        return ret(inst, fmi2Error);
    }
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    return no_variables(c, "fmi2GetInteger", S_CAN_GET, vr, nvr, value);
}
EXPORT fmi2Status fmi2GetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Boolean value[]) {
    return no_variables(c, "fmi2GetBoolean", S_CAN_GET, vr, nvr, value);
}
EXPORT fmi2Status fmi2GetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2String value[]) {
    return no_variables(c, "fmi2GetString", S_CAN_GET, vr, nvr, value);
}
EXPORT fmi2Status fmi2SetInteger(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    return no_variables(c, "fmi2SetInteger", S_CAN_SET, vr, nvr, value);
}
EXPORT fmi2Status fmi2SetBoolean(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Boolean value[]) {
    return no_variables(c, "fmi2SetBoolean", S_CAN_SET, vr, nvr, value);
}
EXPORT fmi2Status fmi2SetString(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2String value[]) {
    return no_variables(c, "fmi2SetString", S_CAN_SET, vr, nvr, value);
}

/* ---- FMU state, derivatives: not supported (canGetAndSetFMUstate="false") ---- */
EXPORT fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    (void)FMUstate;
    return unsupported(c, "fmi2GetFMUstate", "canGetAndSetFMUstate=\"false\"");
}
EXPORT fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate FMUstate) {
    (void)FMUstate;
    return unsupported(c, "fmi2SetFMUstate", "canGetAndSetFMUstate=\"false\"");
}
EXPORT fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate *FMUstate) {
    (void)FMUstate;
    return unsupported(c, "fmi2FreeFMUstate", "canGetAndSetFMUstate=\"false\"");
}
EXPORT fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate FMUstate, size_t *size) {
    (void)FMUstate;
    (void)size;
    return unsupported(c, "fmi2SerializedFMUstateSize", "canSerializeFMUstate=\"false\"");
}
EXPORT fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate FMUstate, fmi2Byte serializedState[], size_t size) {
    (void)FMUstate;
    (void)serializedState;
    (void)size;
    return unsupported(c, "fmi2SerializeFMUstate", "canSerializeFMUstate=\"false\"");
}
EXPORT fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte serializedState[], size_t size, fmi2FMUstate *FMUstate) {
    (void)serializedState;
    (void)size;
    (void)FMUstate;
    return unsupported(c, "fmi2DeSerializeFMUstate", "canSerializeFMUstate=\"false\"");
}
EXPORT fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference vUnknown_ref[], size_t nUnknown,
                                               const fmi2ValueReference vKnown_ref[], size_t nKnown, const fmi2Real dvKnown[],
                                               fmi2Real dvUnknown[]) {
    (void)vUnknown_ref;
    (void)nUnknown;
    (void)vKnown_ref;
    (void)nKnown;
    (void)dvKnown;
    (void)dvUnknown;
    return unsupported(c, "fmi2GetDirectionalDerivative", "providesDirectionalDerivative=\"false\"");
}
EXPORT fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer order[],
                                              const fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2SetRealInputDerivatives", "canInterpolateInputs=\"false\"");
}
EXPORT fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer order[],
                                               fmi2Real value[]) {
    (void)vr;
    (void)nvr;
    (void)order;
    (void)value;
    return unsupported(c, "fmi2GetRealOutputDerivatives", "maxOutputDerivativeOrder=\"0\"");
}

/* ---- stepping ---- */
#ifndef OMIT_DOSTEP
EXPORT fmi2Status fmi2DoStep(fmi2Component c, fmi2Real currentCommunicationPoint, fmi2Real communicationStepSize,
                             fmi2Boolean noSetFMUStatePriorToCurrentPoint) {
    Instance *inst = (Instance *)c;
    double t = currentCommunicationPoint, h = communicationStepSize, end;
    int i;
    (void)noSetFMUStatePriorToCurrentPoint;
    if (!allowed(inst, "fmi2DoStep", S_STEP_COMPLETE)) return fmi2Error;
    if (!(h > 0.0)) {
        LOG_ERROR(inst, "fmi2DoStep: communicationStepSize %g must be > 0", h);
        return ret(inst, fmi2Error);
    }
    if (fabs(t - inst->time) > 1e-9 * fmax(1.0, fabs(inst->time))) {
        LOG_ERROR(inst, "fmi2DoStep: currentCommunicationPoint %.17g does not match the FMU's time %.17g", t, inst->time);
        return ret(inst, fmi2Error);
    }
    end = t + h;
    if (inst->stop_defined && end > inst->stop_time + 1e-9 * fmax(1.0, fabs(inst->stop_time))) {
        LOG_ERROR(inst, "fmi2DoStep: step to t = %g goes past stopTime %g", end, inst->stop_time);
        return ret(inst, fmi2Error);
    }
    /* Test triggers for the master's failure paths: gain = -99 fails the step with fmi2Error,
     * gain = -999 with fmi2Fatal. */
    if (inst->gain == -99.0 || inst->gain == -999.0) {
        fmi2Status st = inst->gain == -99.0 ? fmi2Error : fmi2Fatal;
        logf_(inst, st, CAT_ERROR, "fmi2DoStep: gain = %g is the test trigger for %s; step from t = %g failed", inst->gain,
              st == fmi2Error ? "fmi2Error" : "fmi2Fatal", t);
        return ret(inst, st);
    }
    for (i = 0; i < N; i++) {
        if (!isfinite(inst->gain * inst->u[i])) {
            logf_(inst, fmi2Discard, CAT_DISCARD, "fmi2DoStep: y_%d = gain * u_%d = %g * %g is not finite; step from t = %g discarded", i + 1,
                  i + 1, inst->gain, inst->u[i], t);
            inst->state = S_STEP_FAILED;
            return fmi2Discard;
        }
    }
#ifdef INTEGRATOR
    for (i = 0; i < N; i++) inst->x[i] += h * inst->gain * inst->u[i];
#endif
    inst->time = end;
    inst->last_successful_time = end;
    return fmi2OK;
}
#endif

EXPORT fmi2Status fmi2CancelStep(fmi2Component c) {
    return unsupported(c, "fmi2CancelStep", "fmi2DoStep never returns fmi2Pending");
}

EXPORT fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind s, fmi2Status *value) {
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetStatus", "only meaningful after fmi2Pending, which Passthrough never returns");
}

EXPORT fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind s, fmi2Real *value) {
    Instance *inst = (Instance *)c;
    if (!allowed(inst, "fmi2GetRealStatus", S_STATUS)) return fmi2Error;
    if (s != fmi2LastSuccessfulTime || !value) {
        LOG_ERROR(inst, "fmi2GetRealStatus: only fmi2LastSuccessfulTime is available (kind %d)", (int)s);
        return fmi2Error;
    }
    *value = inst->last_successful_time;
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind s, fmi2Integer *value) {
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetIntegerStatus", "FMI 2.0 defines no integer status");
}

EXPORT fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind s, fmi2Boolean *value) {
    Instance *inst = (Instance *)c;
    if (!allowed(inst, "fmi2GetBooleanStatus", S_STATUS)) return fmi2Error;
    if (s != fmi2Terminated || !value) {
        LOG_ERROR(inst, "fmi2GetBooleanStatus: only fmi2Terminated is available (kind %d)", (int)s);
        return fmi2Error;
    }
    /* A discarded step can be retried after fmi2Reset; the simulation is not over by itself. */
    *value = fmi2False;
    return fmi2OK;
}

EXPORT fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind s, fmi2String *value) {
    (void)s;
    (void)value;
    return unsupported(c, "fmi2GetStringStatus", "only meaningful after fmi2Pending, which Passthrough never returns");
}
