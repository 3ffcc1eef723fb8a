# lib/solve: numerical building blocks of the 6-DOF model: the Newton solve of the confluence
# point of the riser network (confluence.c) and its root finding.
# Uses lib/model and lib/base.
chute_component(solve SOURCES confluence.c
  USES model base)
