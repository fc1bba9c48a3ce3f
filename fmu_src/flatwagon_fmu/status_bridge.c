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
 *     to take the inputs from it; an input of the kind `feedthrough` (one the outputs depend
 *     on directly: TrackLayout's position.s) lowers `ready` when its value changes, so the
 *     next get has Python compute the outputs. Any other call (parameters, outputs not
 *     ready) goes to Python as before, and
 *   - takes fmi2DoStep without Python while the slave says it may (flag `armed`): the
 *     slave shares the address of the model's compiled communication step, a C function
 *     int32_t step(double t, double h, void* table), and of the table of its arrays, so a
 *     step costs what the model's step costs. When that step is not taken (refused, an input
 *     refused, diverged) the call goes to Python with the flag `tried` up, and Python reports
 *     the outcome the compiled step left without stepping again. A step leaves the outputs
 *     `stale`; the first fmi2GetReal after it has them computed by the model's compiled
 *     publish function, int32_t publish(void* table); a slave armed without a step
 *     function has nothing to step (TrackLayout: no state), and its doStep is the time's
 *     bookkeeping alone, and
 *   - in a host that is not a Python process, makes the embedded Python ready before
 *     pythonfmu's library is loaded (pythonReady below): libpython loaded globally and the
 *     interpreter started (isolated PyConfig, its status checked: a failure is a message,
 *     never an exit of the host) with the home and module path the build recorded in
 *     resources/python_env.txt, one interpreter for every FMU of the process, never finalised
 *     (pythonfmu finalises the interpreter it started when its library is unloaded, which
 *     crashes every other pythonfmu FMU still loaded in the process); in any host the
 *     modules the FMU's Python code needs are imported once first, so that a missing one is
 *     fmi2Instantiate = NULL with a message saying what to install, and
 *   - enforces the Co-Simulation life cycle (FMI 2.0.4, section 4.2.4) and refuses the host's
 *     errors before pythonfmu sees them (which crashes or answers nonsense on many of them):
 *     a call in a state where the standard does not allow it, NULL pointers, value
 *     references that are not variables of the called type (the table of variables and the
 *     GUID come from the FMU's modelDescription.xml), a wrong GUID or fmuType, a resource
 *     folder without the slave. Each is fmi2Error with a message saying what and why; the
 *     instance stays in its state (docs/fmu.md, "Calling sequence"), and
 *   - hands out FMU states of its own (SavedState: pythonfmu's state inside), so that
 *     fmi2GetFMUstate into a held state updates it in place, fmi2FreeFMUstate sets the
 *     handle to NULL, a handle this instance did not hand out is refused, and the life-cycle
 *     state and time travel with the FMU state (the slave keeps them as an opaque note,
 *     LIFECYCLE_VR), and
 *   - answers the status queries (fmi2GetRealStatus(fmi2LastSuccessfulTime) from the time
 *     it tracks), and
 *   - makes the first instantiation of the process one at a time (startLock: starting the
 *     interpreter and pythonfmu's first instance are not thread-safe).
 * Without the status word or the buffer (another slave), calls pass through unchanged.
 * Built by harness/fmu/build.py (Python.h of the building Python: PyConfig's layout); no physics,
 * no state of its own beyond the above.
 */
#define PY_SSIZE_T_CLEAN
#include <Python.h>                  /* types only (PyConfig); defines _GNU_SOURCE: RTLD_DEFAULT, RTLD_NODELETE */
#include <ctype.h>
#include <dlfcn.h>
#include <link.h>                    /* dl_iterate_phdr: the FMU carrying the shared runtime */
#include <pthread.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"

#define PY_MAJOR_MINOR Py_STRINGIFY(PY_MAJOR_VERSION) "." Py_STRINGIFY(PY_MINOR_VERSION)

#define STATUS_ADDRESS_VR 0x7FFFFFF0u
#define VALUES_ADDRESS_VR 0x7FFFFFF1u
#define LIFECYCLE_VR 0x7FFFFFF2u       /* get/set_string: the bridge's note kept in the slave's FMU state */
#define KIND_INPUT 1                 /* kinds[vr], as the slave writes them */
#define KIND_FEEDTHROUGH 4           /* an input the outputs depend on directly: a new value lowers `ready` */
#define FLAG_READY 0                 /* flags[], shared with the slave */
#define FLAG_INPUTS_SET 1
#define FLAG_ARMED 2
#define FLAG_TRIED 3
#define FLAG_STALE 4
#define INNER_LIBRARY "resources/binaries/linux64/pythonfmu-export.so"
#define PYTHON_ENV "resources/python_env.txt"
#define BLAS_CORE "OPENBLAS_CORETYPE"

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
    int phase;                      /* the life-cycle state, one of PHASE_* */
    double time;                    /* the host's time the FMU is at (fmi2LastSuccessfulTime) */
    struct SavedState* states;      /* the FMU states handed out and not yet freed */
} Bridge;

/* life-cycle states of FMI 2.0.4 section 4.2.4 that this FMU can be in (it never returns
 * fmi2Pending, so stepInProgress and stepCanceled do not occur), as bits of a call's mask */
enum { PHASE_INSTANTIATED = 1, PHASE_INITIALISING = 2, PHASE_STEPPING = 4, PHASE_TERMINATED = 8,
       PHASE_FATAL = 16 };
#define PHASE_ALIVE (PHASE_INSTANTIATED | PHASE_INITIALISING | PHASE_STEPPING | PHASE_TERMINATED)

/* an FMU state handed to the host: pythonfmu's state (a Python object) inside */
typedef struct SavedState {
    struct SavedState* next;
    fmi2FMUstate inner;
} SavedState;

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

/* file: URI of the resources folder -> its path, without a trailing '/' (malloc'ed) */
static char* resourcesFromUri(const char* uri)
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
    while (k > 1 && path[k - 1] == '/') path[--k] = '\0';          /* .../resources */
    return path;
}

/* path of the resources folder -> the FMU's root folder (malloc'ed) */
static char* rootOf(const char* resources)
{
    char* root = strdup(resources);
    char* slash = root ? strrchr(root, '/') : NULL;
    if (slash) *slash = '\0';
    return root;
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

/* The embedded Python's C API, called through dlsym: the bridge is not linked with libpython
 * (a host without one loads it all the same and gets a message). Python.h gives the types
 * (PyConfig's layout is that of the building Python's minor version: checked before use). */
#define PYSYM(f) __typeof__(&f) f##_ = (__typeof__(&f))dlsym(py, #f)

static void* py = RTLD_DEFAULT;     /* where the C API is: the host's, or the libpython loaded here */
static char startError[1536];       /* why Python could not be made ready (kept: no second attempt) */

/* the value of the environment's `name`, else the record's `key` (malloc'ed), or NULL */
static char* setting(const char* root, const char* name, const char* key)
{
    const char* env = getenv(name);
    return env && *env ? strdup(env) : recorded(root, key);
}

/* the entries of `path` (':'-separated) in front of sys.path, as PYTHONPATH's would be (an
 * isolated configuration ignores pythonpath_env), or at its end (`append`: after the host's
 * own, each only once); called holding the GIL */
static void insertPath(const char* path, int append)
{
    PYSYM(PySys_GetObject); PYSYM(PyUnicode_DecodeFSDefault); PYSYM(PyList_Insert); PYSYM(PyList_Append);
    PYSYM(PySequence_Contains); PYSYM(Py_DecRef);
    PyObject* list = PySys_GetObject_ ? PySys_GetObject_("path") : NULL;
    if (!list || !PyUnicode_DecodeFSDefault_ || !PyList_Insert_ || !PyList_Append_ || !PySequence_Contains_ || !Py_DecRef_)
        return;
    char* copy = strdup(path);
    Py_ssize_t at = 0;
    for (char *save = NULL, *p = copy ? strtok_r(copy, ":", &save) : NULL; p; p = strtok_r(NULL, ":", &save)) {
        PyObject* entry = PyUnicode_DecodeFSDefault_(p);
        if (entry && append && PySequence_Contains_(list, entry) == 0) PyList_Append_(list, entry);
        else if (entry && !append && PyList_Insert_(list, at, entry) == 0) at++;
        Py_DecRef_(entry);
    }
    free(copy);
}

/* the FMU's own Python (resources/python_env.txt `bundle`: its folder below resources/, made
 * by harness/fmu/bundle.py), as root/resources/<bundle> (malloc'ed), or NULL: the lean FMU */
static char* bundleHome(const char* root)
{
    char* bundle = recorded(root, "bundle");
    if (!bundle) return NULL;
    size_t n = strlen(root) + strlen(bundle) + 16;
    char* home = malloc(n);
    if (home) snprintf(home, n, "%s/resources/%s", root, bundle);
    free(bundle);
    return home;
}

/* dl_iterate_phdr callback: the root folder of the loaded object whose path ends in
 * /binaries/linux64/<identifier>.so (the FMU's binary a host loaded) */
struct Carrier { const char* suffix; char* root; };
static int findCarrier(struct dl_phdr_info* info, size_t size, void* data)
{
    (void)size;
    struct Carrier* c = data;
    size_t n = info->dlpi_name ? strlen(info->dlpi_name) : 0, k = strlen(c->suffix);
    if (n <= k || strcmp(info->dlpi_name + n - k, c->suffix) != 0) return 0;
    c->root = strndup(info->dlpi_name, n - k);
    return 1;
}

/* the root folder of the FMU whose Python this one runs on (malloc'ed): its own, or, when
 * python_env.txt says `runtime=<identifier>` (an SSP's FMUs share the runtime one of them
 * carries, harness/fmu/bundle.py share_runtime), that FMU's as the host loaded it; NULL with
 * a message when that one is not loaded in this process */
static char* runtimeRoot(const char* root, char* err, size_t errlen)
{
    char* carrier = recorded(root, "runtime");
    if (!carrier) return strdup(root);
    char suffix[300];
    snprintf(suffix, sizeof suffix, "/binaries/linux64/%s.so", carrier);
    struct Carrier c = {suffix, NULL};
    dl_iterate_phdr(findCarrier, &c);
    if (!c.root)
        snprintf(err, errlen, "this FMU runs on the Python inside %s.fmu, which comes with it in the same SSP, and "
                 "%s.fmu is not loaded in this process: load (instantiate) %s first, as the SSP lists it, or use "
                 "the stand-alone FMUs of `flatwagon build`, which carry a Python each (docs/fmu.md, "
                 "\"Portability\")", carrier, carrier, carrier);
    free(carrier);
    return c.root;
}

/* the bundle's libraries (`preload`, in its lib/) loaded with global symbols: the Python
 * modules that need them find them loaded whatever the host's library path; then its
 * libpython (malloc'ed path), or NULL with a message */
static char* loadBundle(const char* root, const char* home, char* err, size_t errlen)
{
    char* preload = recorded(root, "preload");
    char* name = recorded(root, "libpython");
    size_t n = strlen(home) + 300;
    char* path = malloc(n);
    int ok = path && name;
    if (!ok) snprintf(err, errlen, "%s/%s names no libpython of the FMU's Python", root, PYTHON_ENV);
    for (char *save = NULL, *lib = ok && preload ? strtok_r(preload, " ", &save) : NULL; ok && lib;
         lib = strtok_r(NULL, " ", &save)) {
        snprintf(path, n, "%s/lib/%s", home, lib);
        if (!dlopen(path, RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE)) {
            snprintf(err, errlen, "the FMU's Python is incomplete: %s (extract the whole FMU again)", dlerror());
            ok = 0;
        }
    }
    if (ok) snprintf(path, n, "%s/lib/%s", home, name);
    free(preload);
    free(name);
    if (!ok) {
        free(path);
        return NULL;
    }
    return path;
}

/* the bundle's module path: the standard library, its extension modules, site-packages */
static int bundlePaths(PyConfig* config, const char* home)
{
    PYSYM(Py_DecodeLocale); PYSYM(PyWideStringList_Append); PYSYM(PyStatus_Exception); PYSYM(PyMem_RawFree);
    if (!Py_DecodeLocale_ || !PyWideStringList_Append_ || !PyStatus_Exception_ || !PyMem_RawFree_) return 0;
    static const char* parts[] = {"", "/lib-dynload", "/site-packages"};
    size_t n = strlen(home) + 64;
    char* dir = malloc(n);
    int ok = dir != NULL;
    for (int i = 0; ok && i < 3; i++) {
        snprintf(dir, n, "%s/lib/python" PY_MAJOR_MINOR "%s", home, parts[i]);
        wchar_t* w = Py_DecodeLocale_(dir, NULL);
        ok = w && !PyStatus_Exception_(PyWideStringList_Append_(&config->module_search_paths, w));
        PyMem_RawFree_(w);
    }
    free(dir);
    config->module_search_paths_set = 1;
    config->site_import = 0;            /* site-packages is on the path; no .pth files, no user site */
    return ok;
}

/* the interpreter started in this (non-Python) host: isolated (the caller's PYTHON* variables
 * are not read by Python; PYTHONHOME and PYTHONPATH are honoured here, as overrides of the
 * record), without signal handlers; a failure is a message, never an exit of the host */
static int startPython(const char* root, const char* lib, const char* bundle, char* err, size_t errlen)
{
    PYSYM(PyConfig_InitIsolatedConfig); PYSYM(PyConfig_SetBytesString); PYSYM(PyConfig_Clear);
    PYSYM(Py_InitializeFromConfig); PYSYM(PyStatus_Exception); PYSYM(PyEval_SaveThread);
    if (!PyConfig_InitIsolatedConfig_ || !PyConfig_SetBytesString_ || !PyConfig_Clear_ || !Py_InitializeFromConfig_
        || !PyStatus_Exception_ || !PyEval_SaveThread_) {
        snprintf(err, errlen, "libpython %s lacks the PyConfig API of Python " PY_VERSION, lib);
        return 0;
    }
    char* home = bundle ? strdup(bundle) : setting(root, "PYTHONHOME", "home");
    char* path = bundle ? NULL : setting(root, "PYTHONPATH", "path");
    PyConfig config;
    PyConfig_InitIsolatedConfig_(&config);
    config.install_signal_handlers = 0;     /* the host keeps its own */
    PyStatus s = {0};
    if (home) s = PyConfig_SetBytesString_(&config, &config.home, home);
    if (bundle && !PyStatus_Exception_(s) && !bundlePaths(&config, bundle)) {
        snprintf(err, errlen, "cannot set the module path of the FMU's Python (%s)", bundle);
        PyConfig_Clear_(&config);
        free(home);
        return 0;
    }
    if (!PyStatus_Exception_(s)) s = Py_InitializeFromConfig_(&config);
    PyConfig_Clear_(&config);
    int ok = !PyStatus_Exception_(s);
    if (!ok) {
        char stdlib[1024] = "";             /* the usual cause, named */
        if (home) snprintf(stdlib, sizeof stdlib, "%s/lib/python" PY_MAJOR_MINOR "/encodings/__init__.py", home);
        FILE* f = home ? fopen(stdlib, "r") : NULL;
        if (f) fclose(f);
        snprintf(err, errlen, "the embedded Python did not start: %s%s%s (libpython %s, PYTHONHOME %s, PYTHONPATH "
                 "%s)%s%s. PYTHONHOME must be the prefix of the Python that libpython belongs to (its standard library "
                 "in <prefix>/lib/python" PY_MAJOR_MINOR "): set PYTHONHOME, or FLATWAGON_LIBPYTHON and PYTHONHOME "
                 "together (flatwagon fmu-env prints them; docs/fmu.md, \"Non-Python hosts\")",
                 s.func ? s.func : "", s.func ? ": " : "", s.err_msg ? s.err_msg : "unknown error", lib,
                 home ? home : "(none)", path ? path : "(none)", home && !f ? "; there is no standard library: no " : "",
                 home && !f ? stdlib : "");
    } else {
        if (path) insertPath(path, 0);
        PYSYM(PyRun_SimpleString);
        if (bundle && PyRun_SimpleString_)    /* the host's numba settings are not the FMU's */
            PyRun_SimpleString_("import os\nfor k in [k for k in os.environ if k.startswith('NUMBA_')]:\n"
                                "    del os.environ[k]\n");
        PyEval_SaveThread_();               /* release the GIL; pythonfmu takes it per call */
    }
    free(home);
    free(path);
    return ok;
}

/* the modules the FMU's Python code needs (resources/python_env.txt `needs`: "numpy==2.4.6 ...")
 * import in the running interpreter; else a message naming the first missing one and the fix */
static int modulesPresent(const char* root, int embedded, char* err, size_t errlen)
{
    PYSYM(PyGILState_Ensure); PYSYM(PyGILState_Release); PYSYM(PyImport_ImportModule); PYSYM(PyErr_Fetch);
    PYSYM(PyObject_Str); PYSYM(PyUnicode_AsUTF8); PYSYM(Py_DecRef); PYSYM(Py_GetVersion);
    if (!PyGILState_Ensure_ || !PyGILState_Release_ || !PyImport_ImportModule_ || !PyErr_Fetch_ || !PyObject_Str_
        || !PyUnicode_AsUTF8_ || !Py_DecRef_ || !Py_GetVersion_) {
        snprintf(err, errlen, "the Python in this process lacks the C API this FMU calls");
        return 0;
    }
    char* needs = recorded(root, "needs");
    if (!needs) return 1;
    int ok = 1;
    PyGILState_STATE g = PyGILState_Ensure_();
    for (char *save = NULL, *req = strtok_r(needs, " ", &save); ok && req; req = strtok_r(NULL, " ", &save)) {
        char module[128];
        snprintf(module, sizeof module, "%.*s", (int)strcspn(req, "=<>!~ "), req);
        PyObject* m = PyImport_ImportModule_(module);
        if (m) {
            Py_DecRef_(m);
            continue;
        }
        ok = 0;
        PyObject *type = NULL, *value = NULL, *tb = NULL;
        PyErr_Fetch_(&type, &value, &tb);
        PyObject* text = value ? PyObject_Str_(value) : NULL;
        const char* why = text ? PyUnicode_AsUTF8_(text) : NULL;
        char* all = recorded(root, "needs");
        snprintf(err, errlen, "the FMU's Python code needs %s, which the %s Python %.*s cannot import (%s). Install "
                 "what it needs into that Python (pip install %s)%s (docs/fmu.md, \"Non-Python hosts\")", module,
                 embedded ? "embedded" : "host's", (int)strcspn(Py_GetVersion_(), " "), Py_GetVersion_(), why ? why : "import failed", all ? all : req,
                 embedded ? ", or set PYTHONPATH to the site-packages folder of a Python that has it" : "");
        free(all);
        Py_DecRef_(text);
        Py_DecRef_(type);
        Py_DecRef_(value);
        Py_DecRef_(tb);
    }
    PyGILState_Release_(g);
    free(needs);
    return ok;
}

/* Python ready for pythonfmu's library: its symbols global, the interpreter running, the FMU's
 * modules importable. In a Python process (fmpy, ...) the first two are already true.
 * Otherwise libpython is FLATWAGON_LIBPYTHON, else the one the build recorded, and it must be
 * the building Python's minor version. Decided once per process: the message is kept. */
static int pythonReady(const char* root, char* err, size_t errlen)
{
    static int ready;
    if (ready) return 1;
    if (startError[0]) {
        snprintf(err, errlen, "%s", startError);
        return 0;
    }
    int (*isInitialized)(void) = (int (*)(void))dlsym(RTLD_DEFAULT, "Py_IsInitialized");
    char* lib = NULL;
    char* home = runtimeRoot(root, startError, sizeof startError);
    if (!home && isInitialized) startError[0] = '\0';    /* a Python host: its own packages may do */
    char* bundle = home ? bundleHome(home) : NULL;    /* a Python host runs it on its own interpreter */
    int ok = home || isInitialized, embedded = 0;
    if (ok && !isInitialized) {
        lib = bundle ? loadBundle(home, bundle, startError, sizeof startError)
                     : setting(root, "FLATWAGON_LIBPYTHON", "libpython");
        void* h = lib ? dlopen(lib, RTLD_NOW | RTLD_GLOBAL | RTLD_NODELETE) : NULL;
        if (!lib && bundle)
            ;                                   /* loadBundle said why */
        else if (!lib)
            snprintf(startError, sizeof startError, "no libpython: %s/%s does not name one and FLATWAGON_LIBPYTHON "
                     "is not set (docs/fmu.md, \"Non-Python hosts\")", root, PYTHON_ENV);
        else if (!h)
            snprintf(startError, sizeof startError, "cannot load libpython %s: %s (set FLATWAGON_LIBPYTHON to the "
                     "libpython of a Python " PY_MAJOR_MINOR " with the FMU's dependencies, docs/fmu.md)", lib, dlerror());
        ok = h != NULL;
        if (h) py = h;
        isInitialized = ok ? (int (*)(void))dlsym(py, "Py_IsInitialized") : NULL;
    }
    const char* (*version)(void) = ok ? (const char* (*)(void))dlsym(py, "Py_GetVersion") : NULL;
    if (ok && (!isInitialized || !version)) {
        snprintf(startError, sizeof startError, "%s is no libpython (no Py_IsInitialized, Py_GetVersion)",
                 lib ? lib : "the Python in this process");
        ok = 0;
    } else if (ok && bundle && strncmp(version(), PY_MAJOR_MINOR ".", sizeof PY_MAJOR_MINOR) != 0) {
        snprintf(startError, sizeof startError, "this FMU carries its own Python " PY_MAJOR_MINOR ", and a Python host "
                 "runs it on the host's interpreter, which must then be Python " PY_MAJOR_MINOR ": this host's is Python "
                 "%.*s. Run it from a Python " PY_MAJOR_MINOR " (e.g. fmpy in a Python " PY_MAJOR_MINOR " environment; "
                 "it needs nothing else installed) or from a host that is not a Python process (fmusim, fmuCheck, "
                 "OMSimulator; docs/fmu.md, \"Portability\")", (int)strcspn(version(), " "), version());
        ok = 0;
    } else if (ok && (strncmp(version(), PY_MAJOR_MINOR ".", sizeof PY_MAJOR_MINOR) != 0)) {
        snprintf(startError, sizeof startError, "this FMU was built for Python " PY_MAJOR_MINOR " and cannot run in "
                 "Python %.*s (%s): use a Python " PY_MAJOR_MINOR " host, or in a C host set FLATWAGON_LIBPYTHON to "
                 "the libpython of a Python " PY_MAJOR_MINOR " (docs/fmu.md, \"Non-Python hosts\")",
                 (int)strcspn(version(), " "), version(),
                 lib ? lib : "the host's interpreter");
        ok = 0;
    }
    if (ok && !isInitialized()) {
        embedded = 1;
        ok = startPython(root, lib, bundle, startError, sizeof startError);
    } else if (ok && bundle) {      /* a Python host of this minor version: the packages it lacks from the bundle */
        PYSYM(PyGILState_Ensure); PYSYM(PyGILState_Release);
        char site[4096];
        snprintf(site, sizeof site, "%s/lib/python" PY_MAJOR_MINOR "/site-packages", bundle);
        if (PyGILState_Ensure_ && PyGILState_Release_) {
            PyGILState_STATE g = PyGILState_Ensure_();
            insertPath(site, 1);
            PyGILState_Release_(g);
        }
    }
    free(lib);
    free(bundle);
    free(home);
    /* numpy's OpenBLAS picks its kernels by CPU when it is loaded, and the model's set-up
     * (matrix products, solves) then differs between CPUs in the last bits (1.7e-13 of a
     * peak): in the interpreter started here it gets those of the x86-64-v2 baseline,
     * whatever the host's environment says (which is restored after numpy is loaded) */
    char* blas = embedded && getenv(BLAS_CORE) ? strdup(getenv(BLAS_CORE)) : NULL;
    if (embedded) setenv(BLAS_CORE, "NEHALEM", 1);
    if (ok) ok = modulesPresent(root, embedded, startError, sizeof startError);
    if (embedded && blas) setenv(BLAS_CORE, blas, 1);
    else if (embedded) unsetenv(BLAS_CORE);
    free(blas);
    if (!ok) {
        snprintf(err, errlen, "%s", startError);
        return 0;
    }
    ready = 1;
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
    LOAD(SerializeFMUstate) LOAD(DeSerializeFMUstate) LOAD(DoStep)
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

/* -- the FMU's variables, from its modelDescription.xml (once per process) ------------------ */
#define MAX_VR 1000000u                 /* larger value references are not this FMU's layout */

static struct {
    char* guid;
    fmi2ValueReference maxVr;           /* typeOf, nameOf have maxVr + 1 entries */
    char* typeOf;                       /* 'R', 'I' (also Enumeration), 'B', 'S', or 0: none */
    char** nameOf;
} model;

/* attribute `key` (with its '=' and '"') of the element from `tag` to `end`, or NULL (malloc'ed) */
static char* attribute(const char* tag, const char* end, const char* key)
{
    size_t k = strlen(key);
    for (const char* p = tag; (p = strstr(p, key)) && p < end; p++) {
        if (!isspace((unsigned char)p[-1])) continue;
        const char* q = strchr(p + k, '"');
        if (!q || q > end) return NULL;
        return strndup(p + k, (size_t)(q - p - k));
    }
    return NULL;
}

/* at exit, or when the host unloads this library (fmpy does at every fmi2FreeInstance) */
static void freeModel(void)
{
    for (fmi2ValueReference r = 0; model.nameOf && r <= model.maxVr; r++) free(model.nameOf[r]);
    free(model.nameOf);
    free(model.typeOf);
    free(model.guid);
    memset(&model, 0, sizeof model);
}

/* the build ships a copy in resources/ (hosts such as fmpy's simulate_fmu extract only
 * resources/ and binaries/); else the FMU's own */
static int readModel(const char* root, char* err, size_t errlen)
{
    size_t n = strlen(root) + 48;
    char* path = malloc(n);
    if (!path) return 0;
    snprintf(path, n, "%s/resources/modelDescription.xml", root);
    FILE* f = fopen(path, "rb");
    if (!f) {
        snprintf(path, n, "%s/modelDescription.xml", root);
        f = fopen(path, "rb");
    }
    char* text = NULL;
    long size = -1;
    if (f && fseek(f, 0, SEEK_END) == 0 && (size = ftell(f)) >= 0 && fseek(f, 0, SEEK_SET) == 0
        && (text = malloc((size_t)size + 1)) && fread(text, 1, (size_t)size, f) == (size_t)size) {
        text[size] = '\0';
    } else {
        free(text);
        text = NULL;
    }
    if (f) fclose(f);
    if (!text) {
        snprintf(err, errlen, "cannot read %s (fmuResourceLocation must be the resources folder of the "
                 "extracted FMU)", path);
        free(path);
        return 0;
    }
    const char* top = strstr(text, "<fmiModelDescription");
    model.guid = top ? attribute(top, strchr(top, '>'), "guid=\"") : NULL;
    /* first pass: the largest value reference; second: types and names */
    for (int pass = 0; pass < 2 && model.guid; pass++) {
        for (const char* p = text; (p = strstr(p, "<ScalarVariable")); p++) {
            const char* end = strchr(p, '>');
            char* vr = end ? attribute(p, end, "valueReference=\"") : NULL;
            unsigned long r = vr ? strtoul(vr, NULL, 10) : MAX_VR + 1ul;
            free(vr);
            if (r > MAX_VR) continue;
            if (pass == 0) {
                if (r > model.maxVr) model.maxVr = (fmi2ValueReference)r;
                continue;
            }
            const char* child = end[-1] == '/' ? NULL : strchr(end, '<');
            char type = 0;
            if (child && strncmp(child, "<Real", 5) == 0) type = 'R';
            else if (child && (strncmp(child, "<Integer", 8) == 0 || strncmp(child, "<Enumeration", 12) == 0)) type = 'I';
            else if (child && strncmp(child, "<Boolean", 8) == 0) type = 'B';
            else if (child && strncmp(child, "<String", 7) == 0) type = 'S';
            model.typeOf[r] = type;
            free(model.nameOf[r]);
            model.nameOf[r] = attribute(p, end, "name=\"");
        }
        if (pass == 0) {
            model.typeOf = calloc((size_t)model.maxVr + 1, 1);
            model.nameOf = calloc((size_t)model.maxVr + 1, sizeof(char*));
            if (!model.typeOf || !model.nameOf) break;
        }
    }
    free(text);
    if (!model.guid || !model.typeOf || !model.nameOf) {
        snprintf(err, errlen, "%s has no fmiModelDescription guid (or out of memory reading it)", path);
        freeModel();
        free(path);
        return 0;
    }
    free(path);
    atexit(freeModel);
    return 1;
}

static const char* typeName(char type)
{
    return type == 'R' ? "Real" : type == 'I' ? "Integer" : type == 'B' ? "Boolean" : type == 'S' ? "String" : "?";
}

/* "0-27, 29": the value references of the variables of `type` (into buf) */
static const char* referencesOf(char type, char* buf, size_t n)
{
    size_t k = 0;
    buf[0] = '\0';
    for (fmi2ValueReference r = 0; r <= model.maxVr && k + 32 < n; r++) {
        if (model.typeOf[r] != type || (r > 0 && model.typeOf[r - 1] == type)) continue;
        fmi2ValueReference last = r;
        while (last < model.maxVr && model.typeOf[last + 1] == type) last++;
        k += (size_t)snprintf(buf + k, n - k, k ? ", %u" : "%u", r);
        if (last > r) k += (size_t)snprintf(buf + k, n - k, "-%u", last);
    }
    return k ? buf : "none";
}

/* -- checks that refuse a call before it reaches Python ---------------------------------- */
static fmi2Status refuse(Bridge* b, const char* format, ...)
{
    va_list ap;
    va_start(ap, format);
    vforward(&b->host, b->name, fmi2Error, "logStatusError", format, ap);
    va_end(ap);
    return fmi2Error;
}

static const char* phaseNames(int mask, char* buf, size_t n)
{
    static const char* names[] = {"instantiated", "initialization mode", "step complete", "terminated",
                                  "fatal (a call returned fmi2Fatal)"};
    size_t k = 0;
    buf[0] = '\0';
    for (int i = 0; i < 5; i++)
        if (mask & (1 << i)) k += (size_t)snprintf(buf + k, k < n ? n - k : 0, k ? ", %s" : "%s", names[i]);
    return buf;
}

/* the call is allowed in the instance's life-cycle state (FMI 2.0.4, section 4.2.4) */
static int allowed(Bridge* b, int mask, const char* call)
{
    if (b->phase & mask) return 1;
    char now[64], where[160];
    refuse(b, "%s refused: not allowed in state %s (FMI 2.0.4 section 4.2.4: allowed in %s)", call,
           phaseNames(b->phase, now, sizeof now), phaseNames(mask, where, sizeof where));
    return 0;
}

/* every value reference names a variable of `type`; vr and value not NULL when nvr > 0 */
static int variablesOf(Bridge* b, char type, const fmi2ValueReference vr[], size_t nvr, const void* value,
                       const char* call)
{
    if (nvr && (!vr || !value)) {
        refuse(b, "%s refused: %s is NULL with nvr = %zu", call, vr ? "value" : "vr", nvr);
        return 0;
    }
    for (size_t i = 0; i < nvr; i++) {
        fmi2ValueReference r = vr[i];
        if (r <= model.maxVr && model.typeOf[r] == type) continue;
        char refs[256];
        if (r <= model.maxVr && model.typeOf[r])
            refuse(b, "%s refused: value reference %u (vr[%zu]) is %s (%s), not a variable of type %s", call, r, i,
                   model.nameOf[r] ? model.nameOf[r] : "?", typeName(model.typeOf[r]), typeName(type));
        else
            refuse(b, "%s refused: value reference %u (vr[%zu]) is no variable of this FMU (its %s variables "
                   "have the value references %s)", call, r, i, typeName(type), referencesOf(type, refs, sizeof refs));
        return 0;
    }
    return 1;
}

/* pythonfmu's status merged with the slave's; fmi2Fatal leaves the instance good for
 * fmi2FreeInstance only */
static fmi2Status done(Bridge* b, fmi2Status s)
{
    s = merge(b, s);
    if (s == fmi2Fatal) b->phase = PHASE_FATAL;
    return s;
}

/* the start of every call on an instance: NULL refused, the life cycle checked, the
 * slave's status word cleared */
#define ENTER(mask, call)                                                  \
    if (!c) return fmi2Error;                                              \
    Bridge* b = (Bridge*)c;                                                \
    if (!allowed(b, mask, call)) return fmi2Error;                         \
    if (b->status) *b->status = 0

/* masks of the calls (FMI 2.0.4, table of section 4.2.4, states this FMU can be in) */
#define M_GET (PHASE_INITIALISING | PHASE_STEPPING | PHASE_TERMINATED)
#define M_SET (PHASE_INSTANTIATED | PHASE_INITIALISING | PHASE_STEPPING)
#define M_STATUS (PHASE_STEPPING | PHASE_TERMINATED)

const char* fmi2GetTypesPlatform(void) { return fmi2TypesPlatform; }
const char* fmi2GetVersion(void) { return fmi2Version; }

/* the resources folder holds what pythonfmu's instantiation reads (slavemodule.txt and the
 * slave it names): pythonfmu crashes the host on a folder without them once its library is
 * loaded */
static int slavePresent(const char* resources, char* err, size_t errlen)
{
    size_t n = strlen(resources) + 300;
    char* path = malloc(n);
    if (!path) return 0;
    snprintf(path, n, "%s/slavemodule.txt", resources);
    FILE* f = fopen(path, "r");
    char module[256] = "";
    int ok = f && fgets(module, sizeof module, f);
    if (f) fclose(f);
    module[strcspn(module, "\r\n")] = '\0';
    if (ok && *module && !strchr(module, '/')) {
        snprintf(path, n, "%s/%s.py", resources, module);
        f = fopen(path, "r");
        ok = f != NULL;
        if (f) fclose(f);
    } else {
        ok = 0;
    }
    if (!ok) snprintf(err, errlen, "fmi2Instantiate refused: the resource folder %s lacks the slave (%s cannot be read): "
                      "fmuResourceLocation must be the resources folder of the extracted FMU", resources, path);
    free(path);
    return ok;
}

static pthread_mutex_t startLock = PTHREAD_MUTEX_INITIALIZER;
static int started;                 /* an instance was made: Python and pythonfmu are up */

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type fmuType, fmi2String fmuGUID,
                              fmi2String fmuResourceLocation, const fmi2CallbackFunctions* functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn)
{
    if (!functions || !functions->logger) return NULL;     /* nobody to tell why */
    fmi2String name = instanceName ? instanceName : "";
    if (!*name) {
        hostLog(functions, name, fmi2Error, "fmi2Instantiate refused: no instance name (NULL or empty)");
        return NULL;
    }
    if (fmuType != fmi2CoSimulation) {
        forward(functions, name, fmi2Error, "logStatusError", "fmi2Instantiate refused: fmuType %d is not "
                "fmi2CoSimulation (%d), the only interface this FMU has", (int)fmuType, (int)fmi2CoSimulation);
        return NULL;
    }
    if (!fmuResourceLocation) {
        hostLog(functions, name, fmi2Error, "fmi2Instantiate refused: no resource location (NULL)");
        return NULL;
    }
    char err[1024] = "";
    char* resources = resourcesFromUri(fmuResourceLocation);
    char* root = resources ? rootOf(resources) : NULL;
    int ok = root && slavePresent(resources, err, sizeof err);
    free(resources);
    /* the first instance of the process alone: starting Python and pythonfmu's first
     * instantiation are not thread-safe */
    int first = ok && !__atomic_load_n(&started, __ATOMIC_ACQUIRE);
    if (first) pthread_mutex_lock(&startLock);
    ok = ok && (model.guid || readModel(root, err, sizeof err)) && loadLibrary(root, err, sizeof err);
    free(root);
    Bridge* b = NULL;
    if (!ok) {
        hostLog(functions, name, fmi2Error, err[0] ? err : "fmi2Instantiate: out of memory");
    } else if (!fmuGUID || strcmp(fmuGUID, model.guid) != 0) {
        forward(functions, name, fmi2Error, "logStatusError", "fmi2Instantiate refused: GUID %s%s%s is not this "
                "FMU's (%s in its modelDescription.xml)", fmuGUID ? "\"" : "", fmuGUID ? fmuGUID : "NULL",
                fmuGUID ? "\"" : "", model.guid);
    } else if ((b = calloc(1, sizeof(Bridge)))) {
        b->host = *functions;
        b->mine = b->host;
        b->mine.logger = bridgeLogger;
        b->mine.componentEnvironment = b;
        b->loggingOn = loggingOn;
        b->phase = PHASE_INSTANTIATED;
        b->name = strdup(name);
        b->inner = b->name ? lib.Instantiate(name, fmuType, fmuGUID, fmuResourceLocation, &b->mine, visible,
                                             fmi2True) : NULL;
        if (b->inner) {
            findStatusWord(b);
            findValues(b);
        } else {
            free(b->name);
            free(b);
            b = NULL;
        }
    }
    if (first) {
        if (b) __atomic_store_n(&started, 1, __ATOMIC_RELEASE);
        pthread_mutex_unlock(&startLock);
    }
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
    Bridge* b = (Bridge*)c;
    while (b->states) {                     /* the states the host did not free */
        SavedState* st = b->states;
        b->states = st->next;
        lib.FreeFMUstate(b->inner, &st->inner);
        free(st);
    }
    lib.FreeInstance(b->inner);
    freeCategories(b);
    free(b->name);
    free(b);
}

fmi2Status fmi2SetDebugLogging(fmi2Component c, fmi2Boolean loggingOn, size_t nCategories,
                               const fmi2String categories[])
{
    ENTER(PHASE_ALIVE, "fmi2SetDebugLogging");
    if (nCategories && !categories) return refuse(b, "fmi2SetDebugLogging refused: categories is NULL with "
                                                  "nCategories = %zu", nCategories);
    freeCategories(b);
    b->loggingOn = loggingOn;
    if (nCategories) {
        b->categories = calloc(nCategories, sizeof(char*));
        if (!b->categories) return fmi2Error;
        for (size_t i = 0; i < nCategories; i++) b->categories[i] = strdup(categories[i] ? categories[i] : "");
        b->nCategories = nCategories;
    }
    return fmi2OK;
}

fmi2Status fmi2SetupExperiment(fmi2Component c, fmi2Boolean toleranceDefined, fmi2Real tolerance,
                               fmi2Real startTime, fmi2Boolean stopTimeDefined, fmi2Real stopTime)
{
    ENTER(PHASE_INSTANTIATED, "fmi2SetupExperiment");
    fmi2Status s = done(b, lib.SetupExperiment(b->inner, toleranceDefined, tolerance, startTime, stopTimeDefined,
                                               stopTime));
    if (s <= fmi2Warning) b->time = startTime;
    return s;
}

fmi2Status fmi2EnterInitializationMode(fmi2Component c)
{
    ENTER(PHASE_INSTANTIATED, "fmi2EnterInitializationMode");
    fmi2Status s = done(b, lib.EnterInitializationMode(b->inner));
    if (s <= fmi2Warning) b->phase = PHASE_INITIALISING;
    return s;
}

/* a failed initialisation (fmi2Error) steps on too: the slave refuses every step saying why */
fmi2Status fmi2ExitInitializationMode(fmi2Component c)
{
    ENTER(PHASE_INITIALISING, "fmi2ExitInitializationMode");
    fmi2Status s = done(b, lib.ExitInitializationMode(b->inner));
    if (s < fmi2Fatal) b->phase = PHASE_STEPPING;
    return s;
}

fmi2Status fmi2Terminate(fmi2Component c)
{
    ENTER(PHASE_STEPPING, "fmi2Terminate");
    fmi2Status s = done(b, lib.Terminate(b->inner));
    if (s < fmi2Fatal) b->phase = PHASE_TERMINATED;
    return s;
}

fmi2Status fmi2Reset(fmi2Component c)
{
    ENTER(PHASE_ALIVE, "fmi2Reset");
    b->values = NULL;                       /* pythonfmu makes a new Python instance ... */
    fmi2Status s = lib.Reset(b->inner);
    if (s < fmi2Error) {                    /* ... with new shared memory */
        findStatusWord(b);
        findValues(b);
        b->phase = PHASE_INSTANTIATED;
        b->time = 0.0;
    }
    return done(b, s);
}

/* an empty call (hosts such as libcosim's observers ask for every type each step) needs no Python */
#define GETSET(F, T, TYPE, MASK)                                                             \
    fmi2Status fmi2##F(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, T value)   \
    {                                                                                         \
        ENTER(MASK, "fmi2" #F);                                                               \
        if (!variablesOf(b, TYPE, vr, nvr, value, "fmi2" #F)) return fmi2Error;               \
        return nvr == 0 ? fmi2OK : done(b, lib.F(b->inner, vr, nvr, value));                  \
    }

GETSET(GetInteger, fmi2Integer*, 'I', M_GET)
GETSET(GetBoolean, fmi2Boolean*, 'B', M_GET)
GETSET(GetString, fmi2String*, 'S', M_GET)
GETSET(SetInteger, const fmi2Integer*, 'I', M_SET)
GETSET(SetBoolean, const fmi2Boolean*, 'B', M_SET)
GETSET(SetString, const fmi2String*, 'S', M_SET)

fmi2Status fmi2GetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[])
{
    ENTER(M_GET, "fmi2GetReal");
    if (!variablesOf(b, 'R', vr, nvr, value, "fmi2GetReal")) return fmi2Error;
    if (b->values && b->step && b->flags[FLAG_STALE] && b->flags[FLAG_ARMED]) b->publish(b->stepTable);
    if (b->values && b->flags[FLAG_READY]) {
        size_t i = 0;
        for (; i < nvr && vr[i] < b->nValues; i++) value[i] = b->values[vr[i]];
        if (i == nvr) return fmi2OK;
    }
    return done(b, lib.GetReal(b->inner, vr, nvr, value));
}

fmi2Status fmi2SetReal(fmi2Component c, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[])
{
    ENTER(M_SET, "fmi2SetReal");
    if (!variablesOf(b, 'R', vr, nvr, value, "fmi2SetReal")) return fmi2Error;
    if (b->values) {
        size_t i = 0;
        for (; i < nvr && vr[i] < b->nValues
               && (b->kinds[vr[i]] == KIND_INPUT || b->kinds[vr[i]] == KIND_FEEDTHROUGH); i++) {}
        if (i == nvr) {                     /* inputs only: held until the next doStep, or ... */
            for (i = 0; i < nvr; i++) {
                if (b->kinds[vr[i]] == KIND_FEEDTHROUGH) {
                    /* ... the next get: a new value (NaN included) has it computed in Python */
                    if (!(b->values[vr[i]] == value[i])) b->flags[FLAG_READY] = 0;
                } else {
                    b->flags[FLAG_INPUTS_SET] = 1;
                }
                b->values[vr[i]] = value[i];
            }
            return fmi2OK;
        }
    }
    return done(b, lib.SetReal(b->inner, vr, nvr, value));
}

/* -- FMU states ------------------------------------------------------------------------- */
static SavedState* ownState(Bridge* b, fmi2FMUstate s)
{
    for (SavedState* st = b->states; st; st = st->next)
        if ((fmi2FMUstate)st == s) return st;
    return NULL;
}

/* *s: NULL (a new state is made) or a state of this instance (updated in place) */
static fmi2Status stateSlot(Bridge* b, fmi2FMUstate* s, const char* call, SavedState** into)
{
    *into = NULL;
    if (!s) return refuse(b, "%s refused: FMUstate is NULL", call);
    if (*s && !(*into = ownState(b, *s)))
        return refuse(b, "%s refused: *FMUstate is neither NULL nor a state this instance handed out and "
                      "has not freed", call);
    return fmi2OK;
}

/* pythonfmu's new state `inner` into the host's handle *s (in place when it holds one) */
static fmi2Status handOut(Bridge* b, SavedState* st, fmi2FMUstate inner, fmi2FMUstate* s)
{
    if (st) {
        lib.FreeFMUstate(b->inner, &st->inner);
    } else if ((st = calloc(1, sizeof *st))) {
        st->next = b->states;
        b->states = st;
    } else {
        lib.FreeFMUstate(b->inner, &inner);
        return refuse(b, "out of memory for an FMU state");
    }
    st->inner = inner;
    *s = (fmi2FMUstate)st;
    return fmi2OK;
}

static fmi2Status checkedState(Bridge* b, fmi2FMUstate s, const char* call, SavedState** st)
{
    *st = s ? ownState(b, s) : NULL;
    if (!*st) return refuse(b, "%s refused: FMUstate is %s", call,
                            s ? "not a state this instance handed out and has not freed" : "NULL");
    return fmi2OK;
}

fmi2Status fmi2GetFMUstate(fmi2Component c, fmi2FMUstate* s)
{
    ENTER(PHASE_ALIVE, "fmi2GetFMUstate");
    SavedState* st;
    if (stateSlot(b, s, "fmi2GetFMUstate", &st) != fmi2OK) return fmi2Error;
    /* the life-cycle state and time go into the slave's state as its note */
    char note[64];
    fmi2String text = note;
    const fmi2ValueReference vr = LIFECYCLE_VR;
    snprintf(note, sizeof note, "%d %.17g", b->phase, b->time);
    lib.SetString(b->inner, &vr, 1, &text);
    if (b->status) *b->status = 0;
    fmi2FMUstate inner = NULL;
    fmi2Status r = done(b, lib.GetFMUstate(b->inner, &inner));
    if (r > fmi2Warning || !inner) return r > fmi2Warning ? r : refuse(b, "fmi2GetFMUstate: no state made");
    fmi2Status h = handOut(b, st, inner, s);
    return h > r ? h : r;
}

fmi2Status fmi2SetFMUstate(fmi2Component c, fmi2FMUstate s)
{
    ENTER(PHASE_ALIVE, "fmi2SetFMUstate");
    SavedState* st;
    if (checkedState(b, s, "fmi2SetFMUstate", &st) != fmi2OK) return fmi2Error;
    fmi2Status r = done(b, lib.SetFMUstate(b->inner, st->inner));
    if (r <= fmi2Warning) {                  /* the state's life-cycle state and time */
        const fmi2ValueReference vr = LIFECYCLE_VR;
        fmi2String text = NULL;
        int phase = 0;
        double t = 0.0;
        if (lib.GetString(b->inner, &vr, 1, &text) == fmi2OK && text && sscanf(text, "%d %lf", &phase, &t) == 2
            && (phase & PHASE_ALIVE) && !(phase & (phase - 1))) {
            b->phase = phase;
            b->time = t;
        }
    }
    return r;
}

fmi2Status fmi2FreeFMUstate(fmi2Component c, fmi2FMUstate* s)
{
    ENTER(PHASE_ALIVE, "fmi2FreeFMUstate");
    SavedState* st;
    if (stateSlot(b, s, "fmi2FreeFMUstate", &st) != fmi2OK) return fmi2Error;
    if (!st) return fmi2OK;                 /* *s NULL: nothing to free */
    for (SavedState** p = &b->states; *p; p = &(*p)->next)
        if (*p == st) {
            *p = st->next;
            break;
        }
    fmi2Status r = lib.FreeFMUstate(b->inner, &st->inner);
    free(st);
    *s = NULL;
    return done(b, r);
}

fmi2Status fmi2SerializedFMUstateSize(fmi2Component c, fmi2FMUstate s, size_t* size)
{
    ENTER(PHASE_ALIVE, "fmi2SerializedFMUstateSize");
    SavedState* st;
    if (checkedState(b, s, "fmi2SerializedFMUstateSize", &st) != fmi2OK) return fmi2Error;
    if (!size) return refuse(b, "fmi2SerializedFMUstateSize refused: size is NULL");
    return done(b, lib.SerializedFMUstateSize(b->inner, st->inner, size));
}

/* pythonfmu copies `size` bytes whatever the state's length: it is given exactly that */
fmi2Status fmi2SerializeFMUstate(fmi2Component c, fmi2FMUstate s, fmi2Byte bytes[], size_t size)
{
    ENTER(PHASE_ALIVE, "fmi2SerializeFMUstate");
    SavedState* st;
    if (checkedState(b, s, "fmi2SerializeFMUstate", &st) != fmi2OK) return fmi2Error;
    if (!bytes) return refuse(b, "fmi2SerializeFMUstate refused: serializedState is NULL");
    size_t need = 0;
    fmi2Status r = done(b, lib.SerializedFMUstateSize(b->inner, st->inner, &need));
    if (r > fmi2Warning) return r;
    if (size < need)
        return refuse(b, "fmi2SerializeFMUstate refused: the buffer has %zu bytes, the state needs %zu "
                      "(fmi2SerializedFMUstateSize)", size, need);
    return done(b, lib.SerializeFMUstate(b->inner, st->inner, bytes, need));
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
    if (!bytes) return "serializedState is NULL";
    if (size < m + 11 || memcmp(bytes, STATE_MAGIC, m) != 0)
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
    ENTER(PHASE_ALIVE, "fmi2DeSerializeFMUstate");
    SavedState* st;
    if (stateSlot(b, s, "fmi2DeSerializeFMUstate", &st) != fmi2OK) return fmi2Error;
    const char* why = stateBytesProblem(bytes, size);
    if (why) return refuse(b, "fmi2DeSerializeFMUstate refused: %s", why);
    fmi2FMUstate inner = NULL;
    fmi2Status r = done(b, lib.DeSerializeFMUstate(b->inner, bytes, size, &inner));
    if (r > fmi2Warning || !inner) return r > fmi2Warning ? r : refuse(b, "fmi2DeSerializeFMUstate: no state made");
    fmi2Status h = handOut(b, st, inner, s);
    return h > r ? h : r;
}

/* -- stepping --------------------------------------------------------------------------- */
fmi2Status fmi2DoStep(fmi2Component c, fmi2Real t, fmi2Real h, fmi2Boolean noSetFMUStatePriorToCurrentPoint)
{
    ENTER(PHASE_STEPPING, "fmi2DoStep");
    if (b->values && !b->step && b->flags[FLAG_ARMED]) {   /* a slave with nothing to step (TrackLayout) */
        b->time = t + h;
        return fmi2OK;
    }
    if (b->values && b->step && b->flags[FLAG_ARMED]) {
        if (b->step(t, h, b->stepTable)) {
            b->time = t + h;
            return fmi2OK;
        }
        b->flags[FLAG_TRIED] = 1;
    }
    fmi2Status s = done(b, lib.DoStep(b->inner, t, h, noSetFMUStatePriorToCurrentPoint));
    if (s <= fmi2Warning) b->time = t + h;
    return s;
}

static fmi2Status unsupported(fmi2Component c, const char* what)
{
    if (c) refuse((Bridge*)c, "%s is not supported by this FMU", what);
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

fmi2Status fmi2CancelStep(fmi2Component c)
{
    return unsupported(c, "fmi2CancelStep (no step is ever in progress: fmi2DoStep never returns fmi2Pending)");
}

/* -- status queries: the FMU never steps asynchronously (fmi2Pending) ------------------- */
static fmi2Status noStatus(Bridge* b, const char* call, fmi2StatusKind k)
{
    static const char* kinds[] = {"fmi2DoStepStatus", "fmi2PendingStatus", "fmi2LastSuccessfulTime",
                                  "fmi2Terminated"};
    if (k == fmi2DoStepStatus || k == fmi2PendingStatus)
        return refuse(b, "%s(%s) refused: the FMU never returns fmi2Pending (no asynchronous steps)", call,
                      kinds[k]);
    if ((unsigned)k < 4) return refuse(b, "%s(%s) refused: %s is no status of this type", call, kinds[k], kinds[k]);
    return refuse(b, "%s refused: %d is no fmi2StatusKind", call, (int)k);
}

#define STATUS_CALL(F)                                                            \
    ENTER(M_STATUS, "fmi2" #F);                                                   \
    if (!v) return refuse(b, "fmi2" #F " refused: value is NULL")

fmi2Status fmi2GetStatus(fmi2Component c, const fmi2StatusKind k, fmi2Status* v)
{
    STATUS_CALL(GetStatus);
    return noStatus(b, "fmi2GetStatus", k);
}

fmi2Status fmi2GetRealStatus(fmi2Component c, const fmi2StatusKind k, fmi2Real* v)
{
    STATUS_CALL(GetRealStatus);
    if (k != fmi2LastSuccessfulTime) return noStatus(b, "fmi2GetRealStatus", k);
    *v = b->time;
    return fmi2OK;
}

fmi2Status fmi2GetIntegerStatus(fmi2Component c, const fmi2StatusKind k, fmi2Integer* v)
{
    STATUS_CALL(GetIntegerStatus);
    return noStatus(b, "fmi2GetIntegerStatus", k);
}

/* fmi2Terminated: the slave never asks to end the run (a discarded step can be repeated) */
fmi2Status fmi2GetBooleanStatus(fmi2Component c, const fmi2StatusKind k, fmi2Boolean* v)
{
    STATUS_CALL(GetBooleanStatus);
    if (k != fmi2Terminated) return noStatus(b, "fmi2GetBooleanStatus", k);
    *v = fmi2False;
    return fmi2OK;
}

fmi2Status fmi2GetStringStatus(fmi2Component c, const fmi2StatusKind k, fmi2String* v)
{
    STATUS_CALL(GetStringStatus);
    return noStatus(b, "fmi2GetStringStatus", k);
}
