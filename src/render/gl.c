/*
 * render/gl.c - loads libOSMesa at the first canvas (render/gl.h says why).
 */
#include <dlfcn.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "imoabc/render.h"
#include "render/gl.h"

/* Debian 12's libosmesa6 ships libOSMesa.so.8; .so.6 is the older soname
 * some systems keep, and the bare name is what a -dev package provides.
 * IMOABC_OSMESA_LIBRARY, when set, names the one library to load instead
 * (a Mesa built elsewhere). */
static const char *const g_sonames[] = {"libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"};

typedef struct {
    const char *symbol;
    size_t offset; /* of its pointer in imoabc_rnd_gl_t */
} entry_t;

#define IMOABC_RND_GL_ENTRY(ret, name, params) {#name, offsetof(imoabc_rnd_gl_t, name)},
static const entry_t g_entries[] = {IMOABC_RND_GL_ENTRIES(IMOABC_RND_GL_ENTRY)};
#undef IMOABC_RND_GL_ENTRY

/* dlsym hands back an object pointer; POSIX guarantees it converts to the
 * function pointer it names. ISO C has no such conversion, so the bytes are
 * copied, which needs both to be the same size. */
typedef char fn_pointer_size_check[sizeof(void *) == sizeof(void (*)(void)) ? 1 : -1];

static imoabc_rnd_gl_t g_table;
static int g_state;            /* 0 not tried, 1 loaded, -1 failed */
static imoabc_error_t g_fault; /* why it failed, repeated to every caller */

static void load(void)
{
    const char *chosen = getenv("IMOABC_OSMESA_LIBRARY");
    int user = chosen != NULL && chosen[0] != '\0'; /* the user's, and only it */
    size_t tries = user ? 1 : sizeof g_sonames / sizeof g_sonames[0];
    void *lib = NULL;
    const char *why = NULL, *name = "";
    size_t i;

    for (i = 0; i < tries && lib == NULL; i++) {
        name = user ? chosen : g_sonames[i];
        lib = dlopen(name, RTLD_NOW | RTLD_LOCAL);
        if (lib == NULL && i == 0) {
            why = dlerror(); /* the first name's reason is the telling one */
        }
    }
    why = why != NULL ? why : "not found";
    if (lib == NULL) {
        (void)imoabc_error_fail(&g_fault, IMOABC_ERR_STATE, NULL, 0,
                                "PNG images need OSMesa, which could not be loaded (%s); "
                                "on Debian: apt-get install libosmesa6",
                                why);
        g_state = -1;
        return;
    }
    for (i = 0; i < sizeof g_entries / sizeof g_entries[0]; i++) {
        void *sym = dlsym(lib, g_entries[i].symbol);
        if (sym == NULL) {
            (void)imoabc_error_fail(&g_fault, IMOABC_ERR_STATE, NULL, 0,
                                    "%s has no %s; PNG images need OSMesa with OpenGL 3.0 "
                                    "framebuffer objects",
                                    name, g_entries[i].symbol);
            g_state = -1;
            return; /* lib stays loaded: unloading Mesa is not supported */
        }
        memcpy((char *)&g_table + g_entries[i].offset, &sym, sizeof sym);
    }
    g_state = 1;
}

const imoabc_rnd_gl_t *imoabc_rnd_gl(imoabc_error_t *err)
{
    if (g_state == 0) {
        load();
    }
    if (g_state < 0) {
        (void)imoabc_error_fail(err, IMOABC_ERR_STATE, NULL, 0, "%s", g_fault.reason);
        return NULL;
    }
    return &g_table;
}

imoabc_status_t imoabc_render_available(imoabc_error_t *err)
{
    return imoabc_rnd_gl(err) != NULL ? IMOABC_OK : IMOABC_ERR_STATE;
}
