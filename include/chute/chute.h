/*
 * libchute - umbrella header. Include this one: <chute/chute.h>.
 * The experimental interfaces (experimental.h) come only with CHUTE_EXPERIMENTAL defined.
 */
#ifndef CHUTE_CHUTE_H
#define CHUTE_CHUTE_H
#include "chute/version.h"
#include "common.h"
#include "atmosphere.h"
#include "canopy.h"
#include "payload.h"
#include "network.h"
#include "wind.h"
#include "sim.h"
#include "mc.h"
#include "stats.h"
#include "plan.h"
#include "sensitivity.h"
#include "weather.h"
#include "terrain.h"
#include "geodesy.h"
#ifdef CHUTE_EXPERIMENTAL
#include "experimental.h"
#endif
#endif
