/* Deprecated spelling of <chute/config.h> (libchute_config), kept so that existing programs build. */
#include <chute/config.h>
