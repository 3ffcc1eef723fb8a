# lib/sim: one trajectory: the simulation handle and its state, right-hand side, events,
# stages and inflation schedules, the step (RK4, stable step), runs and modes, peak loads, the
# 3-DOF point-mass model, and the reference cases S and P built as simulations.
# Uses lib/solve, lib/model and lib/base.
chute_component(sim SOURCES sim.c sim_state.c sim_rhs.c sim_modes.c sim_step.c sim_events.c
  sim_run.c sim_dispatch.c pointmass.c pointmass_ode.c pointmass_peaks.c stages.c inflation.c stable_step.c
  peaks.c peaks_opening.c cases.c sim_rosenbrock.c sim_jacobian.c sim_geo.c
  USES solve model base)
