/* FlatWagon status bridge: the FMU's binary, a thin C layer around pythonfmu's library.
 *
 * pythonfmu 0.7.0 can only report fmi2OK, fmi2Discard (do_step returned False) and
 * fmi2Fatal (an exception escaped Python), and it passes log messages to the host only
 * when the host instantiated with loggingOn. The FMU contract (docs/fmu.md) needs
 * fmi2Error for refused parameters and for a diverged run, and its messages must reach the
 * host. This layer forwards every FMI 2.0 call to pythonfmu's library (shipped as
 * resources/binaries/<platform>/pythonfmu-export.so) and
 *   - returns the worse of pythonfmu's status and the status word the Python slave keeps
 *     for the current call (shared memory; its address comes from get_string of
 *     STATUS_ADDRESS_VR once per instance), and
 *   - instantiates pythonfmu with logging on and filters itself: messages of status
 *     warning or worse always reach the host, the others only with loggingOn (and the
 *     categories of fmi2SetDebugLogging), and
 *   - shuts pythonfmu's interpreter state down before its static objects are destroyed, and
 *   - answers fmi2GetReal, and fmi2SetReal of inputs, from the slave's value buffer without
 *     calling Python (a call through pythonfmu costs microseconds, a copy nanoseconds): the
 *     slave shares its array of every Real variable (value reference = index), their kinds
 *     and two flags (address from get_string of VALUES_ADDRESS_VR); `ready` says the
 *     outputs in the buffer belong to the current state, `inputsSet` tells the next doStep
 *     to take the inputs from it. Any other call (parameters, unknown value references,
 *     outputs not ready) goes to Python as before, and
 *   - takes fmi2DoStep without Python while the slave says it may (flag `armed`): the
 *     slave shares the address of the model's compiled communication step, a C function
 *     int32_t step(double t, double h, void* table), and of the table of its arrays, so a
 *     step costs what the model's step costs. When that step is not taken (refused, an input
 *     refused, diverged) the call goes to Python with the flag `tried` up, and Python reports
 *     the outcome the compiled step left without stepping again. The bridge then answers
 *     fmi2GetRealStatus(fmi2LastSuccessfulTime) itself (pythonfmu saw no step). A step
 *     leaves the outputs `stale`; the first fmi2GetReal after it has them computed by the
 *     model's compiled publish function, int32_t publish(void* table), and
 *   - in a host that is not a Python process, makes the embedded Python ready before
 *     pythonfmu's library is loaded (pythonReady below): libpython loaded globally and the
 *     interpreter started with the home and module path the build recorded in
 *     resources/python_env.txt, one interpreter for every FMU of the process, never finalised
 *     (pythonfmu finalises the interpreter it started when its library is unloaded, which
 *     crashes every other pythonfmu FMU still loaded in the process).
 * Without the status word or the buffer (another slave), calls pass through unchanged.
 * Built by harness/build.py; no physics, no state of its own beyond the above.
 */
#define _GNU_SOURCE                 /* RTLD_DEFAULT, RTLD_NODELETE */
#include <dlfcn.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define STATUS_ADDRESS_VR 0x7FFFFFF0u
#define VALUES_ADDRESS_VR 0x7FFFFFF1u
#define KIND_INPUT 1                 /* kinds[vr], as the slave writes them */
#define FLAG_READY 0                 /* flags[], shared with the slave */
#define FLAG_INPUTS_SET 1
#define FLAG_ARMED 2
#define FLAG_TRIED 3
#define FLAG_STALE 4
#define INNER_LIBRARY "resources/binaries/linux64/pythonfmu-export.so"
#define PYTHON_ENV "resources/python_env.txt"

typedef struct {
    fmi2Component inner;
    fmi2CallbackFunctions host;     /* the host's callbacks */
    fmi2CallbackFunctions mine;     /* given to pythonfmu: logger filter, environment = this */
    fmi2Boolean loggingOn;
    char* name;                     /* the host's instance name, for the bridge's own messages */
    size_t nCategories;
    char** categories;
    volatile int32_t* status;       /* the slave's status word, or NULL */
    double* values;                 /* the slave's Real variables by value reference, or NULL */
    const int8_t* kinds;            /* their kinds (KIND_INPUT, ...) */
    volatile int32_t* flags;        /* FLAG_READY, FLAG_INPUTS_SET */
    size_t nValues;
    int32_t (*step)(double, double, void*);   /* the model's compiled communication step, or NULL */
    int32_t (*publish)(void*);      /* its compiled output computation */
    void* stepTable;                /* their table of arrays */
    int stepTaken;                  /* the last doStep was taken here: lastTime answers for pythonfmu */
    double lastTime;
} Bridge;

/* pythonfmu's entry points, loaded once per process */
static struct {
    void* handle;
    fmi2InstantiateTYPE* Instantiate;
    fmi2FreeInstanceTYPE* FreeInstance;
    fmi2SetupExperimentTYPE* SetupExperiment;
    fmi2EnterInitializationModeTYPE* EnterInitializationMode;
    fmi2ExitInitializationModeTYPE* ExitInitializationMode;
    fmi2TerminateTYPE* Terminate;
    fmi2ResetTYPE* Reset;
    fmi2GetRealTYPE* GetReal;
    fmi2GetIntegerTYPE* GetInteger;
    fmi2GetBooleanTYPE* GetBoolean;
    fmi2GetStringTYPE* GetString;
    fmi2SetRealTYPE* SetReal;
    fmi2SetIntegerTYPE* SetInteger;
    fmi2SetBooleanTYPE* SetBoolean;
    fmi2SetStringTYPE* SetString;
    fmi2GetFMUstateTYPE* GetFMUstate;
    fmi2SetFMUstateTYPE* SetFMUstate;
    fmi2FreeFMUstateTYPE* FreeFMUstate;
    fmi2SerializedFMUstateSizeTYPE* SerializedFMUstateSize;
    fmi2SerializeFMUstateTYPE* SerializeFMUstate;
    fmi2DeSerializeFMUstateTYPE* DeSerializeFMUstate;
    fmi2DoStepTYPE* DoStep;
    fmi2GetRealStatusTYPE* GetRealStatus;
    void (*finalize)(void);
} lib;

/* pythonfmu's library tears its interpreter state down in a destructor that runs after its
 * own static objects are destroyed (use after free at process exit: heap corruption, often
 * "corrupted double-linked list"). Run it first: handlers registered with atexit here run
 * before those static destructors (at exit, or when this library is unloaded). */
static void finalizeInner(void)
{
    if (lib.finalize) lib.finalize();
    lib.finalize = NULL;
}

/* The host gets text. FMI passes the logger a printf format and its arguments, but hosts
 * that cannot take C varargs (fmpy) show the format as it is ("%s is not supported"): so
 * every message is formatted here and handed on as a format without conversions, its '%'
 * doubled (a host that formats it shows the text; one that does not, the text with '%%'). */
static void vforward(const fmi2CallbackFunctions* f, fmi2String name, fmi2Status s, fmi2String category,
                     const char* format, va_list ap)
{
    if (!f || !f->logger || !format) return;
    va_list copy;
    va_copy(copy, ap);
    int n = vsnprintf(NULL, 0, format, copy);
    va_end(copy);
    char* text = n >= 0 ? malloc((size_t)n + 1) : NULL;
    char* escaped = n >= 0 ? malloc(2 * (size_t)n + 1) : NULL;
    if (text && escaped) {
        vsnprintf(text, (size_t)n + 1, format, ap);
        size_t k = 0;
        for (int i = 0; i < n; i++) {
            if (text[i] == '%') escaped[k++] = '%';
            escaped[k++] = text[i];
        }
        escaped[k] = '\0';
        f->logger(f->componentEnvironment, name, s, category, escaped);
    } else {
        f->logger(f->componentEnvironment, name, s, category, "(out of memory formatting a message)");
    }
    free(text);
    free(escaped);
}

static void forward(const fmi2CallbackFunctions* f, fmi2String name, fmi2Status s, fmi2String category,
                    const char* format, ...)
{
    va_list ap;
    va_start(ap, format);
    vforward(f, name, s, category, format, ap);
    va_end(ap);
}

static void hostLog(const fmi2CallbackFunctions* f, fmi2String name, fmi2Status s, const char* msg)
{
    forward(f, name, s, "logStatusError", "%s", msg);
}

static int fromHex(int c)
{
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
}

/* file: URI of the resources folder -> path of the FMU's root folder (malloc'ed) */
static char* rootFromResources(const char* uri)
{
    const char* p = uri;
    if (strncmp(p, "file://", 7) == 0) {
        p += 7;
        if (strncmp(p, "localhost/", 10) == 0) p += 9;
    } else if (strncmp(p, "file:", 5) == 0) {
        p += 5;
    }
    size_t n = strlen(p);
    char* path = malloc(n + 1);
    if (!path) return NULL;
    size_t k = 0;
    for (size_t i = 0; i < n; i++) {
        if (p[i] == '%' && i + 2 < n && fromHex(p[i + 1]) >= 0 && fromHex(p[i + 2]) >= 0) {
            path[k++] = (char)(fromHex(p[i + 1]) * 16 + fromHex(p[i + 2]));
            i += 2;
        } else {
            path[k++] = p[i];
        }
    }
    path[k] = '\0';
    while (k > 0 && path[k - 1] == '/') path[--k] = '\0';          /* .../resources */
    char* slash = strrchr(path, '/');
    if (slash) *slash = '\0';                                       /* FMU root */
    return path;
}

/* value of `key=` in resources/python_env.txt (malloc'ed), or NULL */
static char* recorded(const char* root, const char* key)
{
    size_t n = strlen(root) + strlen(PYTHON_ENV) + 2, k = strlen(key);
    char* path = malloc(n);
    if (!path) return NULL;
    snprintf(path, n, "%s/%s", root, PYTHON_ENV);
    FILE* f = fopen(path, "r");
    free(path);
    if (!f) return NULL;
    char* line = NULL;
    size_t cap = 0;
    char* value = NULL;
    while (!value && getline(&line, &cap, f) > 0) {
        line[strcspn(line, "\r\n")] = '\0';
        if (strncmp(line, key, k) == 0 && line[k] == '=') value = strdup(line + k + 1);
    }
    free(line);
    fclose(f);
    return value;
}

/* setenv(name, value) unless the environment sets it; returns whether it did */
static int setDefault(const char* name, const char* value)
{
    if (!value || !*value || getenv(name)) return 0;
    return setenv(name, value, 1) == 0;
}

/* Python ready for pythonfmu's library: its symbols global, the interpreter running.
 * In a Python process (fmpy, ...) both are already true. Otherwise libpython is
 * FLATWAGON_LIBPYTHON, else the one the build recorded; PYTHONHOME and PYTHONPATH are the
 * environment's, else the recorded ones (set only while the interpreter starts). */
static int pythonReady(const char* root, char* err, size_t errlen)
{
    int (*isInitialized)(void) = (int (*)(void))dlsym(RTLD_DEFAULT, "Py_IsInitialized");
    if (!isInitialized) {
        char* lib = getenv("FLATWAGON_LIBPYTHON") ? strdup(getenv("FLATWAGON_LIBPYTHON"))
                                                  : recorded(root, "libpython");
        if (!lib) {
            snprintf(err, errlen, "no libpython: %s/%s does not name one and FLATWAGON_LIBPYTHON "
                     "is not set (docs/fmu.md, \"Non-Python hosts\")", root, PYTHON_ENV);
            return 0;
        }
        void* h = dlopen(lib, RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE);
        if (!h) {
            snprintf(err, errlen, "cannot load libpython %s: %s (set FLATWAGON_LIBPYTHON to the "
                     "libpython of a Python with the FMU's dependencies, docs/fmu.md)", lib, dlerror());
            free(lib);
            return 0;
        }
        free(lib);
        isInitialized = (int (*)(void))dlsym(h, "Py_IsInitialized");
        if (!isInitialized) {
            snprintf(err, errlen, "the loaded libpython lacks Py_IsInitialized");
            return 0;
        }
    }
    if (isInitialized()) return 1;
    void (*initializeEx)(int) = (void (*)(int))dlsym(RTLD_DEFAULT, "Py_InitializeEx");
    void* (*saveThread)(void) = (void* (*)(void))dlsym(RTLD_DEFAULT, "PyEval_SaveThread");
    if (!initializeEx || !saveThread) {
        snprintf(err, errlen, "libpython lacks Py_InitializeEx/PyEval_SaveThread");
        return 0;
    }
    char* home = recorded(root, "home");
    char* path = recorded(root, "path");
    int setHome = setDefault("PYTHONHOME", home), setPath = setDefault("PYTHONPATH", path);
    initializeEx(0);                /* 0: the host keeps its signal handlers */
    if (setHome) unsetenv("PYTHONHOME");
    if (setPath) unsetenv("PYTHONPATH");
    free(home);
    free(path);
    saveThread();                   /* release the GIL; pythonfmu takes it per call */
    return 1;
}

#define LOAD(name)                                                         \
    lib.name = (fmi2##name##TYPE*)dlsym(lib.handle, "fmi2" #name);         \
    if (!lib.name) { snprintf(err, errlen, "pythonfmu library lacks fmi2" #name); return 0; }

static int loadLibrary(const char* root, char* err, size_t errlen)
{
    if (lib.handle) return 1;
    size_t n = strlen(root) + strlen(INNER_LIBRARY) + 2;
    char* path = malloc(n);
    if (!path) return 0;
    snprintf(path, n, "%s/%s", root, INNER_LIBRARY);
    if (!pythonReady(root, err, errlen)) {
        free(path);
        return 0;
    }
    /* never unloaded: the interpreter outlives this FMU and may still refer to its code */
    void* h = dlopen(path, RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (!h) {
        snprintf(err, errlen, "cannot load %s: %s", path, dlerror());
        free(path);
        return 0;
    }
    free(path);
    lib.handle = h;
    LOAD(Instantiate) LOAD(FreeInstance) LOAD(SetupExperiment) LOAD(EnterInitializationMode)
    LOAD(ExitInitializationMode) LOAD(Terminate) LOAD(Reset) LOAD(GetReal) LOAD(GetInteger)
    LOAD(GetBoolean) LOAD(GetString) LOAD(SetReal) LOAD(SetInteger) LOAD(SetBoolean) LOAD(SetString)
    LOAD(GetFMUstate) LOAD(SetFMUstate) LOAD(FreeFMUstate) LOAD(SerializedFMUstateSize)
    LOAD(SerializeFMUstate) LOAD(DeSerializeFMUstate) LOAD(DoStep) LOAD(GetRealStatus)
    lib.finalize = (void (*)(void))dlsym(h, "finalizePythonInterpreter");
    if (lib.finalize) atexit(finalizeInner);
    return 1;
}

static void bridgeLogger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status s,
                         fmi2String category, fmi2String message, ...)
{
    Bridge* b = (Bridge*)env;
    if (!b || !b->host.logger) return;
    int pass = s >= fmi2Warning;
    if (!pass && b->loggingOn) {
        pass = b->nCategories == 0;
        for (size_t i = 0; !pass && i < b->nCategories; i++)
            pass = category && strcmp(category, b->categories[i]) == 0;
    }
    if (pass) {
        va_list ap;
        va_start(ap, message);     /* pythonfmu hands over its text as a printf format */
        vforward(&b->host, name, s, category, message, ap);
        va_end(ap);
    }
}

static void findStatusWord(Bridge* b)
{
    const fmi2ValueReference vr = STATUS_ADDRESS_VR;
    fmi2String text = NULL;
    b->status = NULL;
    if (lib.GetString(b->inner, &vr, 1, &text) != fmi2OK || !text || !*text) return;
    char* end = NULL;
    unsigned long long address = strtoull(text, &end, 10);
    if (end && *end == '\0' && address) b->status = (volatile int32_t*)(uintptr_t)address;
}

/* the value buffer from get_string of VALUES_ADDRESS_VR: "values kinds flags count step publish
 * table" (the last three 0 when the model is not loaded) */
static void findValues(Bridge* b)
{
    const fmi2ValueReference vr = VALUES_ADDRESS_VR;
    fmi2String text = NULL;
    b->values = NULL;
    b->step = NULL;
    b->stepTaken = 0;
    if (lib.GetString(b->inner, &vr, 1, &text) != fmi2OK || !text || !*text) return;
    unsigned long long a[7];
    char* p = (char*)text;
    for (int i = 0; i < 7; i++) {
        char* end = NULL;
        a[i] = strtoull(p, &end, 10);
        if (end == p || (i < 4 && !a[i])) return;
        p = end;
    }
    if (*p != '\0') return;
    b->kinds = (const int8_t*)(uintptr_t)a[1];
    b->flags = (volatile int32_t*)(uintptr_t)a[2];
    b->nValues = (size_t)a[3];
    b->values = (double*)(uintptr_t)a[0];
    if (a[4] && a[5] && a[6]) {
        b->step = (int32_t (*)(double, double, void*))(uintptr_t)a[4];
        b->publish = (int32_t (*)(void*))(uintptr_t)a[5];
        b->stepTable = (void*)(uintptr_t)a[6];
    }
}

static fmi2Status merge(Bridge* b, fmi2Status s)
{
    if (b->status && s < fmi2Fatal) {
        int32_t own = *b->status;
        if (own > (int32_t)s && own <= fmi2Fatal) s = (fmi2Status)own;
    }
    return s;
}

#define B ((Bridge*)c)
#define BEGIN if (B->status) *B->status = 0

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    char err[1024] = "";
    if (!fmuResourceLocation) {
        hostLog(functions, instanceName, fmi2Error, "fmi2Instantiate: no resource location");
        return NULL;
    }
    char* root = rootFromResources(fmuResourceLocation);
    if (!root || !loadLibrary(root, err, sizeof err)) {
        hostLog(functions, instanceName, fmi2Error, err[0] ? err : "fmi2Instantiate: out of memory");
        free(root);
        return NULL;
    }
    free(root);
    Bridge* b = calloc(1, sizeof(Bridge));
    if (!b) return NULL;
    if (functions) b->host = *functions;
    b->mine = b->host;
    b->mine.logger = bridgeLogger;
    b->mine.componentEnvironment = b;
    b->loggingOn = loggingOn;
    b->name = strdup(instanceName ? instanceName : "");
    if (!b->name) {
        free(b);
        return NULL;
    }
    b->inner = lib.Instantiate(instanceName, fmuType, fmuGUID, fmuResourceLocation, &b->mine, visible, fmi2True);
    if (!b->inner) {
        free(b->name);
        free(b);
        return NULL;
    }
    findStatusWord(b);
    findValues(b);
    return b;
}

static void freeCategories(Bridge* b)
{
    for (size_t i = 0; i < b->nCategories; i++) free(b->categories[i]);
    free(b->categories);
    b->categories = NULL;
    b->nCategories = 0;
}

void fmi2FreeInstance(fmi2Component c)
{
    if (!c) return;
    lib.FreeInstance(B->inner);
    freeCategories(B);
    free(B->name);
    free(B);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    freeCategories(B);
    B->loggingOn = loggingOn;
    if (nCategories && categories) {
        B->categories = calloc(nCategories, sizeof(char*));
        if (!B->categories) return fmi2Error;
        for (size_t i = 0; i < nCategories; i++) B->categories[i] = strdup(categories[i] ? categories[i] : "");
        B->nCategories = nCategories;
    }
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    BEGIN;
    return merge(B, lib.SetupExperiment(B->inner, toleranceDefined, tolerance, startTime, stopTimeDefined, stopTime));
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c) { BEGIN; return merge(B, lib.EnterInitializationMode(B->inner)); }
fmi2Status fmi2ExitInitializationMode(fmi2Component c) { BEGIN; return merge(B, lib.ExitInitializationMode(B->inner)); }
fmi2Status fmi2Terminate(fmi2Component c) { BEGIN; return merge(B, lib.Terminate(B->inner)); }

fmi2Status fmi2Reset(fmi2Component c)
{
    BEGIN;
    B->values = NULL;                       /* pythonfmu makes a new Python instance ... */
    fmi2Status s = lib.Reset(B->inner);
    if (s < fmi2Error) {                    /* ... with new shared memory */
        findStatusWord(B);
        findValues(B);
    }
    return merge(B, s);
}

/* an empty call (hosts such as libcosim's observers ask for every type each step) needs no Python */
#define GETSET(F, T)                                                                       \
    fmi2Status fmi2##F(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, T value) \
    { BEGIN; return nvr == 0 && B->values ? fmi2OK : merge(B, lib.F(B->inner, vr, nvr, value)); }

GETSET(GetInteger, fmi2Integer*)
GETSET(GetBoolean, fmi2Boolean*)
GETSET(GetString, fmi2String*)
GETSET(SetInteger, const fmi2Integer*)
GETSET(SetBoolean, const fmi2Boolean*)
GETSET(SetString, const fmi2String*)

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    BEGIN;
    const Bridge* b = B;
    if (b->values && b->step && b->flags[FLAG_STALE] && b->flags[FLAG_ARMED]) b->publish(b->stepTable);
    if (b->values && b->flags[FLAG_READY]) {
        size_t i = 0;
        for (; i < nvr && vr[i] < b->nValues; i++) value[i] = b->values[vr[i]];
        if (i == nvr) return fmi2OK;
    }
    return merge(B, lib.GetReal(B->inner, vr, nvr, value));
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    BEGIN;
    Bridge* b = B;
    if (b->values) {
        size_t i = 0;
        for (; i < nvr && vr[i] < b->nValues && b->kinds[vr[i]] == KIND_INPUT; i++) {}
        if (i == nvr) {                     /* inputs only: held until the next doStep */
            for (i = 0; i < nvr; i++) b->values[vr[i]] = value[i];
            if (nvr) b->flags[FLAG_INPUTS_SET] = 1;
            return fmi2OK;
        }
    }
    return merge(B, lib.SetReal(B->inner, vr, nvr, value));
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* s) { BEGIN; return merge(B, lib.GetFMUstate(B->inner, s)); }
fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s) { BEGIN; return merge(B, lib.SetFMUstate(B->inner, s)); }
fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* s) { return lib.FreeFMUstate(B->inner, s); }

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t* size)
{
    return lib.SerializedFMUstateSize(B->inner, s, size);
}

fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte bytes[], size_t size)
{
    return lib.SerializeFMUstate(B->inner, s, bytes, size);
}

/* CRC-32 (IEEE 802.3, as zlib.crc32) */
static uint32_t stateCrc32(const unsigned char* p, size_t n)
{
    uint32_t crc = 0xFFFFFFFFu;
    for (size_t i = 0; i < n; i++) {
        crc ^= p[i];
        for (int k = 0; k < 8; k++) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
    }
    return ~crc;
}

/* A serialised state of either slave starts with the line "FLATWAGON-STATE <crc32 of the rest,
 * 8 hex> <length of the rest>\n" (slave_support.py, state_to_bytes). Anything else is refused
 * here with fmi2Error before Python sees it (pythonfmu would make a failure there fmi2Fatal);
 * the slave checks the contents (whose state, which format) when the state is set. */
#define STATE_MAGIC "FLATWAGON-STATE "

static const char* stateBytesProblem(const fmi2Byte bytes[], size_t size)
{
    const size_t m = sizeof STATE_MAGIC - 1;
    if (!bytes || size < m + 11 || memcmp(bytes, STATE_MAGIC, m) != 0)
        return "not a serialised FlatWagon/TrackLayout FMU state (no header)";
    char head[40];
    size_t n = 0;
    while (m + n < size && n < sizeof head - 1 && bytes[m + n] != '\n') { head[n] = bytes[m + n]; n++; }
    head[n] = '\0';
    if (m + n >= size || bytes[m + n] != '\n') return "not a serialised FlatWagon/TrackLayout FMU state (no header)";
    unsigned long crc = 0;
    unsigned long long length = 0;
    char tail = 0;
    if (n < 10 || sscanf(head, "%8lx %llu%c", &crc, &length, &tail) != 2)
        return "not a serialised FlatWagon/TrackLayout FMU state (bad header)";
    size_t start = m + n + 1;
    if (length != size - start || stateCrc32((const unsigned char*)bytes + start, size - start) != (uint32_t)crc)
        return "the serialised FMU state is damaged (its length or CRC-32 does not match)";
    return NULL;
}

fmi2Status fmi2DeSerializeFMUstate(fmi2Component c, const fmi2Byte bytes[], size_t size, fmi2FMUstate* s)
{
    const char* why = stateBytesProblem(bytes, size);
    if (why) {
        forward(&B->host, B->name, fmi2Error, "logStatusError", "fmi2DeSerializeFMUstate refused: %s", why);
        return fmi2Error;
    }
    return lib.DeSerializeFMUstate(B->inner, bytes, size, s);
}

fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    BEGIN;
    Bridge* b = B;
    b->stepTaken = 0;
    if (b->values && b->step && b->flags[FLAG_ARMED]) {
        if (b->step(t, h, b->stepTable)) {
            b->stepTaken = 1;
            b->lastTime = t + h;
            return fmi2OK;
        }
        b->flags[FLAG_TRIED] = 1;
    }
    return merge(b, lib.DoStep(b->inner, t, h, noSetFMUStatePriorToCurrentPoint));
}

static fmi2Status unsupported(fmi2Component c, const char* what)
{
    if (c) forward(&B->host, B->name, fmi2Error, "logStatusError", "%s is not supported by this FMU", what);
    return fmi2Error;
}

fmi2Status fmi2GetDirectionalDerivative(fmi2Component c, const fmi2ValueReference u[], size_t nu,
                                        const fmi2ValueReference z[], size_t nz, const fmi2Real dv[], fmi2Real dz[])
{
    return unsupported(c, "fmi2GetDirectionalDerivative");
}

fmi2Status fmi2SetRealInputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                       const fmi2Integer order[], const fmi2Real value[])
{
    return unsupported(c, "fmi2SetRealInputDerivatives");
}

fmi2Status fmi2GetRealOutputDerivatives(fmi2Component c, const fmi2ValueReference vr[], size_t nvr,
                                        const fmi2Integer order[], fmi2Real value[])
{
    return unsupported(c, "fmi2GetRealOutputDerivatives");
}

fmi2Status fmi2CancelStep(fmi2Component c) { return unsupported(c, "fmi2CancelStep"); }
fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status* v) { return unsupported(c, "fmi2GetStatus"); }
fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real* v)
{
    if (k == fmi2LastSuccessfulTime && B->stepTaken && v) {
        *v = B->lastTime;
        return fmi2OK;
    }
    return lib.GetRealStatus(B->inner, k, v);
}
fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer* v) { return unsupported(c, "fmi2GetIntegerStatus"); }
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean* v) { return unsupported(c, "fmi2GetBooleanStatus"); }
fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String* v) { return unsupported(c, "fmi2GetStringStatus"); }
