/*
 * GeoTIFF (any GDAL raster) DEMs through the optional chute_gdal component, or a clear
 * refusal (terrain_gdal.h). The component is loaded at run time (dlopen) by the first
 * GeoTIFF, from the directory of the libchute in use (it is built and installed beside it),
 * else by the loader's search: linking it would make every start of the tool load GDAL and
 * its hundred libraries (a quarter of a second each time on a busy machine), most runs for
 * nothing. (Not the caller's run path alone: under AddressSanitizer dlopen is called from
 * its runtime, which has none.)
 */
#ifdef CHUTE_CLI_HAVE_GDAL
#define _GNU_SOURCE /* dladdr */
#endif
#include "terrain_gdal.h"
#include <stdio.h>
#ifdef CHUTE_CLI_HAVE_GDAL
#include <dlfcn.h>
#include <pthread.h>
#include <string.h>
#endif

int cli_gdal_available(void)
{
#ifdef CHUTE_CLI_HAVE_GDAL
    return 1;
#else
    return 0;
#endif
}

const char *cli_gdal_missing(void)
{
    return "this chute was built without the GDAL component libchute_gdal, which reads GeoTIFF DEMs "
           "(Debian: apt-get install -y libgdal-dev, then configure with -DCHUTE_WITH_GDAL=ON and build again); "
           "SRTM/NASADEM tiles need no component (terrain.hgt)";
}

#ifdef CHUTE_CLI_HAVE_GDAL
typedef int (*add_fn)(chute_terrain *t, const char *path, char *errbuf, size_t errbuf_size);
static pthread_once_t loaded = PTHREAD_ONCE_INIT;
static add_fn gdal_add;
static char load_error[512];

static void load(void)
{
    void *h = NULL;
    Dl_info info;
    /* beside libchute: the directory of the object that holds chute_version */
    if (dladdr((void *)(size_t)&chute_version, &info) && info.dli_fname && strchr(info.dli_fname, '/')) {
        char path[4096];
        const char *slash = strrchr(info.dli_fname, '/');
        int n = snprintf(path, sizeof path, "%.*s/%s", (int)(slash - info.dli_fname), info.dli_fname,
                         CHUTE_CLI_GDAL_SONAME);
        if (n > 0 && (size_t)n < sizeof path) h = dlopen(path, RTLD_NOW | RTLD_LOCAL);
    }
    if (!h) h = dlopen(CHUTE_CLI_GDAL_SONAME, RTLD_NOW | RTLD_LOCAL);
    if (!h) {
        const char *e = dlerror();
        snprintf(load_error, sizeof load_error, "cannot load the GDAL component %s (%s): install it beside libchute",
                 CHUTE_CLI_GDAL_SONAME, e ? e : "no reason given");
        return;
    }
    /* POSIX: a function pointer through a void * (dlsym's documented idiom) */
    void *sym = dlsym(h, "chute_gdal_terrain_add");
    if (!sym) {
        snprintf(load_error, sizeof load_error, "%s has no chute_gdal_terrain_add", CHUTE_CLI_GDAL_SONAME);
        return;
    }
    *(void **)(&gdal_add) = sym; /* kept loaded for the process's life */
}
#endif

int cli_gdal_terrain_add(chute_terrain *t, const char *path, char *err, size_t size)
{
#ifdef CHUTE_CLI_HAVE_GDAL
    pthread_once(&loaded, load);
    if (!gdal_add) {
        snprintf(err, size, "%s: %s", path, load_error);
        return CHUTE_E_UNSUPPORTED;
    }
    return gdal_add(t, path, err, size);
#else
    (void)t;
    snprintf(err, size, "%s: %s", path, cli_gdal_missing());
    return CHUTE_E_UNSUPPORTED;
#endif
}
