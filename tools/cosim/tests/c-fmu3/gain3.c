/*
 * The master's FMI 3.0 Co-Simulation test double: structural parameter n (1..8), array input
 * u[n], array output y[n] = k u[n] (direct feedthrough), x += h sum(u) per step, a step count.
 * stop_at: from that time on fmi3DoStep answers terminateSimulation = true; early = true:
 * fmi3DoStep returns earlyReturn = true half way (although the master did not allow it);
 * fail_at: from that time on fmi3DoStep fails, fmi3Discard with terminateSimulation = false.
 * No global state: everything lives in the instance.
 */
#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define EXPORT __attribute__((visibility("default")))
#define N_MAX 8

typedef enum { OK = 0, Warning = 1, Discard = 2, Error = 3, Fatal = 4 } Status;
typedef void (*LogFn)(void *env, int status, const char *category, const char *message);
typedef enum { Instantiated, Configuration, Initialization, Step, Terminated } Mode;

typedef struct {
    void *env;
    LogFn log;
    Mode mode;
    uint64_t n;
    double k, u[N_MAX], x, stop_at, fail_at, time;
    bool early;
    int32_t steps;
} Gain;

static void reset(Gain *g) {
    g->mode = Instantiated;
    g->n = 2;
    g->k = 2;
    for (int i = 0; i < N_MAX; i++) g->u[i] = i + 1;
    g->x = 0;
    g->stop_at = 1e300;
    g->fail_at = 1e300;
    g->early = false;
    g->steps = 0;
    g->time = 0;
}

static Status error(Gain *g, const char *msg) {
    if (g->log) g->log(g->env, Error, "logStatusError", msg);
    return Error;
}

EXPORT const char *fmi3GetVersion(void) { return "3.0"; }
EXPORT Status fmi3SetDebugLogging(void *i, bool on, size_t n, const char *const c[]) {
    (void)i; (void)on; (void)n; (void)c;
    return OK;
}

EXPORT void *fmi3InstantiateCoSimulation(const char *name, const char *token, const char *res, bool visible,
                                         bool logging, bool eventMode, bool early, const uint32_t *req, size_t nreq,
                                         void *env, LogFn log, void *update) {
    (void)name; (void)res; (void)visible; (void)logging; (void)eventMode; (void)early; (void)req; (void)nreq;
    (void)update;
    if (!token || strcmp(token, "{6c1c7e0e-3f0b-4d39-9a57-0f3b1d3c0003}") != 0) {
        if (log) log(env, Error, "logStatusError", "wrong instantiationToken");
        return NULL;
    }
    Gain *g = calloc(1, sizeof(Gain));
    if (!g) return NULL;
    g->env = env;
    g->log = log;
    reset(g);
    return g;
}

EXPORT void fmi3FreeInstance(void *i) { free(i); }

EXPORT Status fmi3EnterConfigurationMode(void *i) {
    Gain *g = i;
    if (g->mode != Instantiated) return error(g, "fmi3EnterConfigurationMode is only allowed after instantiation");
    g->mode = Configuration;
    return OK;
}
EXPORT Status fmi3ExitConfigurationMode(void *i) {
    Gain *g = i;
    if (g->mode != Configuration) return error(g, "not in configuration mode");
    g->mode = Instantiated;
    return OK;
}
EXPORT Status fmi3EnterInitializationMode(void *i, bool tolDef, double tol, double start, bool stopDef, double stop) {
    Gain *g = i;
    (void)tolDef; (void)tol; (void)stopDef; (void)stop;
    if (g->mode != Instantiated) return error(g, "fmi3EnterInitializationMode is only allowed after instantiation");
    g->mode = Initialization;
    g->time = start;
    return OK;
}
EXPORT Status fmi3ExitInitializationMode(void *i) {
    Gain *g = i;
    if (g->mode != Initialization) return error(g, "not in initialization mode");
    g->mode = Step;
    return OK;
}
EXPORT Status fmi3Terminate(void *i) {
    ((Gain *)i)->mode = Terminated;
    return OK;
}
EXPORT Status fmi3Reset(void *i) {
    reset(i);
    return OK;
}

EXPORT Status fmi3DoStep(void *i, double t, double h, bool noSet, bool *event, bool *terminate, bool *early,
                         double *last) {
    Gain *g = i;
    (void)noSet;
    *event = false;
    *terminate = false;
    *early = false;
    if (g->mode != Step) return error(g, "fmi3DoStep outside step mode");
    if (g->early) {
        *early = true;
        *last = t + h / 2;
        g->time = *last;
        return OK;
    }
    if (t + h > g->fail_at) {
        *last = t;
        if (g->log) g->log(g->env, Discard, "logStatusDiscard", "fmi3DoStep: the step passes fail_at; discarded");
        return Discard;
    }
    double s = 0;
    for (uint64_t j = 0; j < g->n; j++) s += g->u[j];
    g->x += h * s;
    g->steps++;
    g->time = t + h;
    *last = g->time;
    *terminate = g->time >= g->stop_at;
    return OK;
}

EXPORT Status fmi3GetFloat64(void *i, const uint32_t vr[], size_t nvr, double v[], size_t nv) {
    Gain *g = i;
    size_t k = 0;
    for (size_t j = 0; j < nvr; j++) {
        size_t len = (vr[j] == 3 || vr[j] == 4) ? g->n : 1;
        if (k + len > nv) return error(g, "fmi3GetFloat64: nValues too small");
        switch (vr[j]) {
        case 0: v[k] = g->time; break;
        case 2: v[k] = g->k; break;
        case 3: memcpy(v + k, g->u, len * sizeof(double)); break;
        case 4: for (size_t e = 0; e < len; e++) v[k + e] = g->k * g->u[e]; break;
        case 5: v[k] = g->x; break;
        case 6: v[k] = g->stop_at; break;
        case 9: v[k] = g->fail_at; break;
        default: return error(g, "fmi3GetFloat64: no such Float64 variable");
        }
        k += len;
    }
    return k == nv ? OK : error(g, "fmi3GetFloat64: nValues does not match");
}

EXPORT Status fmi3SetFloat64(void *i, const uint32_t vr[], size_t nvr, const double v[], size_t nv) {
    Gain *g = i;
    size_t k = 0;
    if (g->mode == Configuration) return error(g, "only structural parameters can be set in configuration mode");
    for (size_t j = 0; j < nvr; j++) {
        size_t len = vr[j] == 3 ? g->n : 1;
        if (k + len > nv) return error(g, "fmi3SetFloat64: nValues too small");
        switch (vr[j]) {
        case 2: g->k = v[k]; break;
        case 3: memcpy(g->u, v + k, len * sizeof(double)); break;
        case 6: g->stop_at = v[k]; break;
        case 9: g->fail_at = v[k]; break;
        default: return error(g, "fmi3SetFloat64: variable cannot be set");
        }
        k += len;
    }
    return k == nv ? OK : error(g, "fmi3SetFloat64: nValues does not match");
}

EXPORT Status fmi3GetUInt64(void *i, const uint32_t vr[], size_t nvr, uint64_t v[], size_t nv) {
    Gain *g = i;
    if (nvr != nv) return error(g, "fmi3GetUInt64: nValues does not match");
    for (size_t j = 0; j < nvr; j++) {
        if (vr[j] != 1) return error(g, "fmi3GetUInt64: no such UInt64 variable");
        v[j] = g->n;
    }
    return OK;
}

EXPORT Status fmi3SetUInt64(void *i, const uint32_t vr[], size_t nvr, const uint64_t v[], size_t nv) {
    Gain *g = i;
    if (nvr != nv) return error(g, "fmi3SetUInt64: nValues does not match");
    if (g->mode != Configuration) return error(g, "n can only be set in configuration mode");
    for (size_t j = 0; j < nvr; j++) {
        if (vr[j] != 1) return error(g, "fmi3SetUInt64: no such UInt64 variable");
        if (v[j] < 1 || v[j] > N_MAX) {
            char msg[96];
            snprintf(msg, sizeof msg, "n = %llu is not supported: this FMU handles 1 <= n <= %d",
                     (unsigned long long)v[j], N_MAX);
            return error(g, msg);
        }
        g->n = v[j];
    }
    return OK;
}

EXPORT Status fmi3GetInt32(void *i, const uint32_t vr[], size_t nvr, int32_t v[], size_t nv) {
    Gain *g = i;
    if (nvr != nv) return error(g, "fmi3GetInt32: nValues does not match");
    for (size_t j = 0; j < nvr; j++) {
        if (vr[j] != 8) return error(g, "fmi3GetInt32: no such Int32 variable");
        v[j] = g->steps;
    }
    return OK;
}

EXPORT Status fmi3GetBoolean(void *i, const uint32_t vr[], size_t nvr, bool v[], size_t nv) {
    Gain *g = i;
    if (nvr != nv) return error(g, "fmi3GetBoolean: nValues does not match");
    for (size_t j = 0; j < nvr; j++) {
        if (vr[j] != 7) return error(g, "fmi3GetBoolean: no such Boolean variable");
        v[j] = g->early;
    }
    return OK;
}

EXPORT Status fmi3SetBoolean(void *i, const uint32_t vr[], size_t nvr, const bool v[], size_t nv) {
    Gain *g = i;
    if (nvr != nv) return error(g, "fmi3SetBoolean: nValues does not match");
    for (size_t j = 0; j < nvr; j++) {
        if (vr[j] != 7) return error(g, "fmi3SetBoolean: no such Boolean variable");
        g->early = v[j];
    }
    return OK;
}

/* The types this model has no variables of. */
#define NONE(T, name)                                                                          \
    EXPORT Status fmi3Get##name(void *i, const uint32_t vr[], size_t nvr, T v[], size_t nv) { \
        (void)vr; (void)v; (void)nv;                                                          \
        return nvr ? error(i, "fmi3Get" #name ": no such variable") : OK;                     \
    }                                                                                          \
    EXPORT Status fmi3Set##name(void *i, const uint32_t vr[], size_t nvr, const T v[], size_t nv) { \
        (void)vr; (void)v; (void)nv;                                                          \
        return nvr ? error(i, "fmi3Set" #name ": no such variable") : OK;                     \
    }
NONE(float, Float32)
NONE(int8_t, Int8)
NONE(uint8_t, UInt8)
NONE(int16_t, Int16)
NONE(uint16_t, UInt16)
NONE(uint32_t, UInt32)
NONE(int64_t, Int64)

EXPORT Status fmi3SetInt32(void *i, const uint32_t vr[], size_t nvr, const int32_t v[], size_t nv) {
    (void)vr; (void)v; (void)nv;
    return nvr ? error(i, "fmi3SetInt32: steps is an output") : OK;
}
