# lib/shared: sources compiled into several binaries on purpose, one copy in each (curl's
# lib/curlx/ is the model). numlocale.c (numbers in the C locale whatever the process's locale)
# is compiled into libchute here, and again into chute_config_core (lib/config) and
# libchute_grib (lib/grib): libchute's chute_i_* symbols are hidden, so no other binary can
# link to them. now.h: the monotonic clock (static inline) of the Monte Carlo driver and of the
# tool. tablelimits.h: the row limit every table reader, library or config, shares. libc only.
chute_component(shared SOURCES numlocale.c)
