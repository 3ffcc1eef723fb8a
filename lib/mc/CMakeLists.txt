# lib/mc: Monte Carlo studies: the driver and its threads, sampling and perturbation of the
# uncertain inputs, seeds, weather ensembles, result files, statistics, sensitivity indices,
# and the plausibility checks of the inputs. Runs simulations of lib/sim.
# Uses lib/sim, lib/solve (the simulation header includes it), lib/model and lib/base.
chute_component(mc SOURCES mc.c mc_io.c mc_sample.c mc_step.c mc_seeds.c mc_ensemble.c perturb.c
  sensitivity.c stats.c plausible.c
  USES sim solve model base)
