# lib/model: the physical objects and their laws: canopy, payload, riser network, atmosphere
# (day profiles, density), wind, turbulence, profiles and their levels, terrain (model.h).
# Uses lib/base.
chute_component(model SOURCES canopy.c payload.c network.c atmosphere.c atmosphere_day.c wind.c
  turbulence.c profile.c levels.c terrain.c terrain_raster.c geodesy.c
  USES base)
