/* Deprecated spelling of <chute/grib.h> (libchute_grib), kept so that existing programs build. */
#include <chute/grib.h>
