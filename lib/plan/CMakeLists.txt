# lib/plan: mission planning on Monte Carlo results: drop zones and P(in zone) with its Wilson
# interval, the CARP fixed point and the release window along a track, the stop on convergence
# (--until), and the statistics of a streamed run (include/chute/plan.h). Runs and reads
# chute_mc studies of lib/mc; prints nothing (the CLI writes the outputs).
# Uses lib/mc, lib/sim, lib/solve, lib/model and lib/base.
chute_component(plan SOURCES plan_zone.c plan_carp.c plan_until.c plan_stream.c
  USES mc sim solve model base)
