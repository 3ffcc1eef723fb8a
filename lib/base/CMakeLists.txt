# lib/base: what every component uses: status codes and the per-handle message (internal.h,
# status.c), the numerical settings (params.c), random streams, interpolation tables, units,
# 3-vectors. Uses lib/shared and the public headers only.
chute_component(base SOURCES status.c params.c random.c table.c units.c)
