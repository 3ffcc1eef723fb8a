"""Loading libchute.so and declaring its functions (ctypes, no compiled code of our own).

The library is found, in this order:
  1. the path in the environment variable CHUTE_LIBRARY;
  1b. the library shipped with this package: chute/_paths.py, written by cmake --install
     and by the wheel build, holds the directory of libchute relative to this package's own
     directory (prefix/lib/python3.X/dist-packages/chute -> prefix/lib; chute/_libs in a
     wheel), never an absolute path, so a moved prefix or virtual environment still works;
  2. ``ctypes.util.find_library("chute")`` (ldconfig cache, LD_LIBRARY_PATH via the loader);
  3. the dynamic loader's own search for the SONAME ``libchute.so.<major>``.
Its version (chute_version_number) must have the major version this package was written for
and at least the minor version whose functions it declares; otherwise ImportError says which
library was found and what is needed.
"""
from __future__ import annotations

import ctypes as C
import ctypes.util
import os
from typing import Optional

#: The library version this package was written against (CHUTE_VERSION_ENCODE).
MAJOR = 1
MIN_MINOR = 2  # the 1.2 functions (per-group seeds, sensitivity, proportion/polygon stats) are declared below

vp, dbl, i32, size_t, u64 = C.c_void_p, C.c_double, C.c_int, C.c_size_t, C.c_uint64
DP, IP, ZP, UP = C.POINTER(dbl), C.POINTER(i32), C.POINTER(size_t), C.POINTER(u64)
VPP = C.POINTER(vp)
CP = C.c_char_p
I32P = C.POINTER(C.c_int32)

# Callback types of the C API (sim_run.h, wind.h, mc.h).
RECORD_FN = C.CFUNCTYPE(C.c_int, vp, DP, size_t)
SIM_PROGRESS_FN = C.CFUNCTYPE(C.c_int, vp, dbl, dbl)
WIND_FIELD_FN = C.CFUNCTYPE(C.c_int, vp, dbl, dbl, dbl, dbl, DP)
MC_PROGRESS_FN = C.CFUNCTYPE(C.c_int, vp, size_t, size_t)


def shipped_library_dir() -> Optional[str]:
    """The directory of the libchute installed or bundled with this package (chute/_paths.py,
    relative to this package's directory), or None when there is none or it holds no
    libchute.so.<major> (then the loader's search is used)."""
    try:
        from ._paths import LIBDIR
    except ImportError:  # a source tree, or a package installed without one (Debian's)
        return None
    here = os.path.dirname(os.path.abspath(__file__))
    d = os.path.normpath(os.path.join(here, LIBDIR))
    return d if os.path.exists(os.path.join(d, f"libchute.so.{MAJOR}")) else None


def _load_errors(candidates):
    return "; ".join(f"{c}: {e}" for c, e in candidates)


def find_library():
    """Path or SONAME of the libchute to load (see the module docstring)."""
    env = os.environ.get("CHUTE_LIBRARY")
    if env:
        return env
    shipped = shipped_library_dir()
    if shipped is not None:
        return os.path.join(shipped, f"libchute.so.{MAJOR}")
    found = ctypes.util.find_library("chute")
    return found or f"libchute.so.{MAJOR}"


def load():
    name = find_library()
    try:
        lib = C.CDLL(name)
    except OSError as e:
        hint = ("set CHUTE_LIBRARY to the path of libchute.so.1, or install libchute "
                "(cmake --install) where the dynamic loader finds it")
        raise ImportError(f"chute: cannot load the libchute shared library ({name}): {e}; {hint}") from None
    try:
        vn = lib.chute_version_number
    except AttributeError:
        raise ImportError(f"chute: {name} is not libchute (no chute_version_number)") from None
    vn.restype, vn.argtypes = C.c_uint32, []
    return lib, name, check_version(vn(), name)


def check_version(number, name):
    """(major, minor, patch) of a chute_version_number(); ImportError unless this package fits it."""
    major, minor, patch = number // 1000000, number // 1000 % 1000, number % 1000
    if major != MAJOR or minor < MIN_MINOR:
        raise ImportError(f"chute: {name} is libchute {major}.{minor}.{patch}; this package needs "
                          f"{MAJOR}.x with x >= {MIN_MINOR} (set CHUTE_LIBRARY to a matching library)")
    return major, minor, patch


# Prototypes: name -> (restype, argtypes). Only what the package calls; a function a library
# lacks fails when first used (AttributeError naming it), not at import.
_P = {}


def _decl(restype, names, *argtypes):
    for n in names.split():
        _P[n] = (restype, list(argtypes))


# common.h
_decl(i32, "chute_status_count chute_param_count")
_decl(CP, "chute_status_name chute_status_message chute_param_name", i32)
_decl(CP, "chute_version")
_decl(i32, "chute_param_find", CP, IP)
_decl(i32, "chute_param_get_info", i32, DP, DP, DP, IP)
# runtime enumerations
for _e in ("record_column", "counter", "stage_kind", "trigger_kind", "sample_status", "mc_input", "mc_column"):
    _decl(i32, f"chute_{_e}_count")
    _decl(CP, f"chute_{_e}_name", i32)
# constructors, destructors, last errors
for _k in ("canopy", "payload", "network", "atmosphere", "wind", "sim", "mc", "profile"):
    _decl(None, f"chute_{_k}_destroy", vp)
    _decl(CP, f"chute_{_k}_last_error", vp)
for _k in ("canopy", "payload", "network", "atmosphere", "wind", "profile"):
    _decl(i32, f"chute_{_k}_create", VPP, CP, size_t)
for _k in ("canopy", "payload", "network", "atmosphere", "wind", "sim", "profile"):
    _decl(i32, f"chute_{_k}_clone", vp, VPP, CP, size_t)

# canopy.h
_decl(i32, "chute_canopy_set_mass chute_canopy_set_diameter chute_canopy_set_cp_offset", vp, dbl)
_decl(i32, "chute_canopy_get_mass chute_canopy_get_diameter chute_canopy_get_cp_offset", vp, DP)
_decl(i32, "chute_canopy_set_inertia chute_canopy_get_inertia chute_canopy_set_riser_attach "
      "chute_canopy_get_riser_attach", vp, DP)
_decl(i32, "chute_canopy_set_added_mass_factors chute_canopy_set_coefficient_scales", vp, dbl, dbl)
_decl(i32, "chute_canopy_get_added_mass_factors chute_canopy_get_coefficient_scales", vp, DP, DP)
_decl(i32, "chute_canopy_set_coefficients", vp, size_t, DP, DP, DP)
_decl(i32, "chute_canopy_load_coefficients_csv", vp, CP)
_decl(i32, "chute_canopy_get_coefficients", vp, size_t, DP, DP, DP, ZP)
_decl(i32, "chute_canopy_coefficients_at", vp, dbl, DP, DP)
# payload.h
_decl(i32, "chute_payload_set_mass", vp, dbl)
_decl(i32, "chute_payload_get_mass", vp, DP)
_decl(i32, "chute_payload_set_inertia chute_payload_get_inertia", vp, DP)
_decl(i32, "chute_payload_set_drag", vp, dbl, dbl)
_decl(i32, "chute_payload_get_drag", vp, DP, DP)
_decl(i32, "chute_payload_set_coefficients", vp, dbl, size_t, DP, DP, DP)
_decl(i32, "chute_payload_get_coefficients", vp, size_t, DP, DP, DP, ZP, DP)
_decl(i32, "chute_payload_add_attach_point", vp, DP, ZP)
_decl(i32, "chute_payload_get_attach_count", vp, ZP)
_decl(i32, "chute_payload_get_attach_point", vp, size_t, DP)
_decl(i32, "chute_payload_clear_attach_points", vp)
# network.h
_decl(i32, "chute_network_add_bridle", vp, size_t, dbl, dbl, dbl, ZP)
_decl(i32, "chute_network_get_bridle_count", vp, ZP)
_decl(i32, "chute_network_get_bridle", vp, size_t, ZP, DP, DP, DP)
_decl(i32, "chute_network_set_riser", vp, dbl, dbl, dbl)
_decl(i32, "chute_network_get_riser", vp, DP, DP, DP)
_decl(i32, "chute_network_set_line_law", vp, size_t, size_t, DP, DP)
_decl(i32, "chute_network_get_line_law", vp, size_t, size_t, DP, DP, ZP)
_decl(i32, "chute_network_set_fixed_anchor chute_network_get_fixed_anchor", vp, DP)
_decl(i32, "chute_network_set_confluence_mass", vp, dbl)
_decl(i32, "chute_network_get_confluence_mass", vp, DP)
# atmosphere.h
_decl(i32, "chute_atmosphere_set_us1976", vp)
_decl(i32, "chute_atmosphere_set_constant", vp, dbl, dbl, dbl)
_decl(i32, "chute_atmosphere_set_table", vp, size_t, DP, DP, DP, DP)
_decl(i32, "chute_atmosphere_get_model", vp, IP)
_decl(i32, "chute_atmosphere_get_constant", vp, DP, DP, DP)
_decl(i32, "chute_atmosphere_get_table", vp, size_t, DP, DP, DP, DP, ZP)
_decl(i32, "chute_atmosphere_get_altitude_range", vp, DP, DP)
_decl(i32, "chute_atmosphere_at", vp, dbl, DP, DP, DP, DP)
_decl(i32, "chute_atmosphere_set_us1976_offset", vp, dbl)
_decl(i32, "chute_atmosphere_get_temperature_offset", vp, DP)
_decl(i32, "chute_atmosphere_set_profile", vp, vp)
# wind.h
_decl(i32, "chute_wind_set_mean_constant chute_wind_get_mean_constant", vp, DP)
_decl(i32, "chute_wind_set_mean_table", vp, size_t, DP, DP, DP, DP)
_decl(i32, "chute_wind_get_mean_table", vp, size_t, DP, DP, DP, DP, ZP)
_decl(i32, "chute_wind_set_mean_field", vp, WIND_FIELD_FN, vp)
_decl(i32, "chute_wind_get_mean_kind", vp, IP)
_decl(i32, "chute_wind_set_mean_scale chute_wind_set_gust_azimuth chute_wind_set_mean_direction_offset "
      "chute_wind_set_mean_speed_factor", vp, dbl)
_decl(i32, "chute_wind_get_mean_scale chute_wind_get_gust_azimuth chute_wind_get_mean_direction_offset "
      "chute_wind_get_mean_speed_factor", vp, DP)
_decl(i32, "chute_wind_set_gust", vp, i32, dbl, dbl, dbl, dbl)
_decl(i32, "chute_wind_get_gust", vp, IP, DP, DP, DP, DP)
_decl(i32, "chute_wind_get_zone_count", vp, ZP)
_decl(i32, "chute_wind_draw", vp, u64, u64)
_decl(i32, "chute_wind_set_zone", vp, size_t, dbl, dbl)
_decl(i32, "chute_wind_get_zone", vp, size_t, DP)
_decl(i32, "chute_wind_at", vp, DP, dbl, DP)
_decl(i32, "chute_wind_set_perturbation", vp, dbl, dbl, dbl, dbl, dbl)
_decl(i32, "chute_wind_get_perturbation", vp, DP, DP, DP, DP, DP)
_decl(i32, "chute_wind_set_mean_profile", vp, vp)
# wind.h, 1.3: continuous turbulence
_decl(i32, "chute_wind_set_turbulence", vp, i32, dbl, dbl, dbl)
_decl(i32, "chute_wind_get_turbulence", vp, IP, DP, DP, DP)
_decl(i32, "chute_wind_set_turbulence_standard", vp, dbl, dbl)
_decl(i32, "chute_wind_get_turbulence_standard", vp, DP, DP)
_decl(i32, "chute_wind_set_turbulence_scales", vp, dbl, dbl, dbl, dbl)
_decl(i32, "chute_wind_get_turbulence_scales", vp, IP, DP, DP, DP, DP)
_decl(i32, "chute_wind_set_turbulence_factor", vp, dbl)
_decl(i32, "chute_wind_get_turbulence_factor", vp, DP)
_decl(i32, "chute_wind_turbulence_intensity", vp, dbl, DP, DP)
_decl(dbl, "chute_random_uniform", u64, u64, u64)
# sim.h and the headers it includes: sim_state.h, sim_run.h, sim_stages.h, sim_peaks.h
_decl(i32, "chute_sim_create", vp, vp, vp, vp, vp, VPP, CP, size_t)
_decl(i32, "chute_sim_get_canopy chute_sim_get_payload chute_sim_get_network chute_sim_get_atmosphere "
      "chute_sim_get_wind", vp, VPP)
_decl(i32, "chute_sim_set_wind", vp, vp)
_decl(i32, "chute_sim_draw_wind", vp, u64, u64)
_decl(i32, "chute_sim_set_payload_mass chute_sim_set_gravity chute_sim_set_ground_altitude "
      "chute_sim_set_max_stretch chute_sim_set_time", vp, dbl)
_decl(i32, "chute_sim_get_gravity chute_sim_get_ground_altitude chute_sim_get_max_stretch chute_sim_get_time "
      "chute_sim_get_canopy_alpha chute_sim_get_max_alpha chute_sim_estimate_stable_step "
      "chute_sim_get_auto_step", vp, DP)
_decl(i32, "chute_sim_set_canopy_coefficient_scales", vp, dbl, dbl)
_decl(i32, "chute_sim_set_solver", vp, dbl, i32)
_decl(i32, "chute_sim_set_integrator", vp, i32)
_decl(i32, "chute_sim_get_integrator", vp, IP)
_decl(i32, "chute_sim_set_rosenbrock_tolerance", vp, dbl, DP)
_decl(i32, "chute_sim_get_rosenbrock_tolerance", vp, DP, DP)
_decl(i32, "chute_sim_set_rosenbrock_step_limits", vp, dbl, dbl)
_decl(i32, "chute_sim_get_rosenbrock_step_limits", vp, DP, DP)
_decl(i32, "chute_sim_get_rosenbrock_stats", vp, UP, UP)
_decl(i32, "chute_sim_get_solver", vp, DP, IP)
_decl(i32, "chute_sim_set_max_steps", vp, u64)
_decl(i32, "chute_sim_get_max_steps", vp, UP)
_decl(i32, "chute_sim_set_zone_splitting", vp, i32)
_decl(i32, "chute_sim_get_zone_splitting", vp, IP)
_decl(i32, "chute_sim_set_level_release", vp, DP, DP)
_decl(i32, "chute_sim_set_canopy_state chute_sim_set_payload_state chute_sim_get_canopy_state "
      "chute_sim_get_payload_state", vp, DP, DP, DP, DP)
_decl(i32, "chute_sim_set_confluence_state chute_sim_get_confluence_state", vp, DP, DP)
_decl(i32, "chute_sim_tilt_canopy", vp, DP, dbl)
_decl(i32, "chute_sim_update chute_sim_reset_counters chute_sim_clear_stages", vp)
_decl(i32, "chute_sim_get_line_count", vp, ZP)
_decl(i32, "chute_sim_get_line_tensions", vp, size_t, DP, IP)
_decl(i32, "chute_sim_get_energy", vp, DP, DP, DP)
_decl(i32, "chute_sim_get_state_vector", vp, DP, size_t, ZP)
_decl(i32, "chute_sim_set_state_vector", vp, DP, size_t)
_decl(i32, "chute_sim_step", vp, dbl)
_decl(i32, "chute_sim_run_to_landing", vp, dbl, dbl)
_decl(i32, "chute_sim_run_to_landing_retry", vp, dbl, dbl, i32, DP)
_decl(i32, "chute_sim_get_landing", vp, DP, DP, DP)
_decl(None, "chute_sim_interrupt chute_mc_cancel", vp)
_decl(i32, "chute_sim_set_progress", vp, SIM_PROGRESS_FN, vp, dbl)
_decl(i32, "chute_sim_set_recorder", vp, dbl, RECORD_FN, vp)
_decl(i32, "chute_sim_get_recorded_rows", vp, ZP)
_decl(i32, "chute_sim_get_counter", vp, i32, UP)
_decl(i32, "chute_sim_add_stage", vp, i32, i32, dbl)
_decl(i32, "chute_sim_get_stage_count", vp, ZP)
_decl(i32, "chute_sim_get_stage", vp, size_t, IP, IP, DP)
_decl(i32, "chute_sim_set_inflation", vp, i32, dbl, dbl)
_decl(i32, "chute_sim_get_inflation", vp, IP, DP, DP)
_decl(i32, "chute_sim_set_reefing", vp, size_t, DP, DP)
_decl(i32, "chute_sim_get_reefing", vp, size_t, DP, DP, ZP)
_decl(i32, "chute_sim_set_drogue", vp, dbl, dbl, DP)
_decl(i32, "chute_sim_get_drogue", vp, DP, DP, DP)
_decl(i32, "chute_sim_get_stage_time", vp, size_t, DP, DP)
_decl(i32, "chute_sim_get_full_inflation_time chute_sim_get_max_riser_tension", vp, DP, DP)
_decl(i32, "chute_sim_get_stage_state", vp, ZP, DP)
# terrain.h (1.3)
_decl(i32, "chute_terrain_create", VPP, CP, size_t)
_decl(None, "chute_terrain_destroy", vp)
_decl(CP, "chute_terrain_last_error", vp)
_decl(i32, "chute_terrain_set_origin", vp, dbl, dbl, dbl, dbl, dbl)
_decl(i32, "chute_terrain_set_void_rule", vp, i32)
_decl(i32, "chute_terrain_add_hgt", vp, CP)
_decl(i32, "chute_terrain_add_raster", vp, CP, size_t, size_t, dbl, dbl, dbl, dbl, DP)
_decl(i32, "chute_terrain_tile_count", vp, ZP)
_decl(i32, "chute_terrain_set_grid", vp, size_t, size_t, dbl, dbl, dbl, dbl, DP)
_decl(i32, "chute_terrain_set_function", vp, vp, vp)
_decl(i32, "chute_terrain_height", vp, dbl, dbl, DP, DP)
_decl(i32, "chute_terrain_get_max_height", vp, DP)
_decl(i32, "chute_sim_set_terrain", vp, vp)
_decl(i32, "chute_sim_get_landing_ground", vp, DP, DP, DP)
# geodesy.h (1.3)
_decl(i32, "chute_wgs84_radii", dbl, DP, DP)
_decl(i32, "chute_geo_move", dbl, dbl, dbl, dbl, dbl, DP, DP)
_decl(i32, "chute_sim_set_geo_origin", vp, dbl, dbl, dbl, dbl, dbl)
_decl(i32, "chute_sim_clear_geo_origin", vp)
_decl(i32, "chute_sim_get_geo_origin", vp, DP, DP, DP, DP, DP)
_decl(i32, "chute_sim_get_geo_position", vp, DP, DP)
_decl(i32, "chute_sim_get_landing_geo", vp, DP, DP)
# mc.h
_decl(i32, "chute_mc_create", vp, vp, VPP, CP, size_t)
_decl(i32, "chute_mc_set_samples", vp, size_t)
_decl(i32, "chute_mc_get_samples", vp, ZP)
_decl(i32, "chute_mc_set_seed", vp, u64)
_decl(i32, "chute_mc_get_seed", vp, UP)
_decl(i32, "chute_mc_set_threads chute_mc_set_auto_step chute_mc_set_retries", vp, i32)
_decl(i32, "chute_mc_get_threads chute_mc_get_effective_threads chute_mc_get_auto_step chute_mc_get_retries",
      vp, IP)
_decl(i32, "chute_mc_set_step chute_mc_set_time_limit", vp, dbl)
_decl(i32, "chute_mc_get_step chute_mc_get_time_limit", vp, DP)
_decl(i32, "chute_mc_set_progress", vp, MC_PROGRESS_FN, vp, dbl)
_decl(i32, "chute_mc_set_input", vp, i32, i32, dbl, dbl)
_decl(i32, "chute_mc_get_input", vp, i32, IP, DP, DP)
_decl(i32, "chute_mc_sample_inputs", vp, size_t, DP, size_t, ZP)
_decl(i32, "chute_mc_bind_column", vp, i32, vp, size_t, size_t)
_decl(i32, "chute_mc_bind_status", vp, vp, size_t, size_t)
_decl(i32, "chute_mc_run", vp)
_decl(i32, "chute_mc_run_range", vp, size_t, size_t)
_decl(i32, "chute_mc_get_counts", vp, ZP, ZP, ZP)
_decl(i32, "chute_mc_get_status_count", vp, i32, ZP)
_decl(i32, "chute_mc_sample_sim", vp, size_t, VPP, CP, size_t)
_decl(i32, "chute_mc_run_sample", vp, size_t, DP, size_t, I32P, CP, size_t)
_decl(i32, "chute_mc_set_wind_ensemble", vp, size_t, VPP, DP)
_decl(i32, "chute_mc_get_ensemble_size", vp, ZP)
_decl(i32, "chute_mc_sample_member", vp, size_t, ZP)
# stats.h (chute_stats_summarize is declared in stats.py with its structure)
_decl(i32, "chute_stats_mean_cov", size_t, DP, DP, DP, DP)
_decl(i32, "chute_stats_cep", size_t, DP, DP, dbl, dbl, DP, DP)
_decl(i32, "chute_stats_ellipse", DP, dbl, DP, DP, DP)
_decl(i32, "chute_stats_convergence", size_t, DP, DP, size_t, ZP, DP, DP, DP, DP)
_decl(i32, "chute_stats_fraction_in_circle", size_t, DP, DP, dbl, dbl, dbl, DP, DP, DP)
_decl(i32, "chute_stats_fraction_in_polygon", size_t, DP, DP, size_t, DP, DP, DP, DP, DP)
# 1.2: per-group seeds (mc.h), sensitivity.h, stats.h additions
_decl(i32, "chute_mc_set_input_seed", vp, i32, u64)
_decl(i32, "chute_mc_clear_input_seed", vp, i32)
_decl(i32, "chute_mc_get_input_seed", vp, i32, IP, UP)
_decl(i32, "chute_mc_set_wind_seed", vp, u64)
_decl(i32, "chute_mc_clear_wind_seed", vp)
_decl(i32, "chute_mc_get_wind_seed", vp, IP, UP)
_decl(i32, "chute_sensitivity_sobol", size_t, DP, DP, DP, DP, DP, DP, DP)
_decl(i32, "chute_sensitivity_src", size_t, size_t, DP, size_t, DP, DP, DP)
_decl(i32, "chute_stats_proportion_interval", size_t, size_t, dbl, DP, DP)
_decl(i32, "chute_stats_count_in_polygon", size_t, DP, DP, size_t, DP, DP, dbl, dbl, ZP)
_decl(i32, "chute_stats_polygon_area", size_t, DP, DP, DP, DP)
# 1.3: the opening shock (sim_peaks.h: chute_peak); a 1.2 library fails at the first use
_decl(i32, "chute_peak_count")
_decl(CP, "chute_peak_name", i32)
_decl(i32, "chute_sim_get_peak", vp, i32, DP, DP, DP)
# weather.h
_decl(i32, "chute_profile_set_unit", vp, CP, CP)
_decl(i32, "chute_profile_get_unit", vp, CP, CP, size_t)
_decl(i32, "chute_profile_set_ground_altitude", vp, dbl)
_decl(i32, "chute_profile_get_ground_altitude", vp, DP, IP)
_decl(i32, "chute_profile_set_wind_polar chute_profile_set_wind_components", vp, size_t, DP, DP, DP)
_decl(i32, "chute_profile_set_thermo", vp, size_t, DP, DP, DP, DP, DP)
_decl(i32, "chute_profile_get_wind", vp, size_t, DP, DP, DP, ZP)
_decl(i32, "chute_profile_get_thermo", vp, size_t, DP, DP, DP, DP, DP, ZP)
_decl(i32, "chute_profile_read_csv chute_profile_read_wyoming", vp, CP)
_decl(i32, "chute_profile_read_igra2", vp, CP, i32, i32, i32, i32)

# plan.h (1.3): the stop-on-convergence criterion (the handle-free planning functions are
# declared in plan.py, which owns their structs)
_decl(i32, "chute_until_create", VPP, CP, size_t)
_decl(None, "chute_until_destroy", vp)
_decl(CP, "chute_until_last_error", vp)
_decl(i32, "chute_until_parse", vp, CP)
_decl(i32, "chute_until_describe", vp, CP, size_t)
_decl(i32, "chute_until_set_target_point", vp, dbl, dbl)
_decl(i32, "chute_until_set_zones", vp, vp, size_t, size_t)
_decl(i32, "chute_until_get_outcome", vp, IP, ZP, DP, DP)
_decl(i32, "chute_until_get_previous", vp, ZP, DP, ZP)
_decl(i32, "chute_mc_run_until", vp, vp)

# experimental.h (CHUTE_EXPERIMENTAL_1.0; used only by chute.experimental)
_decl(i32, "chute_case_s_create", dbl, VPP, CP, size_t)
_decl(i32, "chute_case_p_canopy_create", i32, VPP, CP, size_t)
_decl(i32, "chute_case_p_payload_create chute_case_p_network_create", VPP, CP, size_t)
_decl(i32, "chute_case_p_wind_create", i32, dbl, VPP, CP, size_t)
_decl(i32, "chute_case_p_create", i32, vp, VPP, CP, size_t)
_decl(i32, "chute_case_p_set_initial_state", vp)
_decl(i32, "chute_case_p_coefficients", i32, size_t, DP, DP, DP, ZP)


class Functions:
    """The library's functions, declared on first use from the prototypes above."""

    def __init__(self, cdll, prototypes):
        self._cdll = cdll
        self._prototypes = prototypes

    def __getattr__(self, name):
        f = getattr(self._cdll, name)  # AttributeError names the missing symbol
        restype, argtypes = self._prototypes[name]
        f.restype, f.argtypes = restype, argtypes
        setattr(self, name, f)
        return f


cdll, path, version_tuple = load()
lib = Functions(cdll, _P)


def decode(b):
    return b.decode("utf-8", "replace") if b is not None else ""


def errbuf():
    return C.create_string_buffer(512)


def dptr(a):
    """A C double* to the data of a C-contiguous float64 numpy array (None for None)."""
    if a is None:
        return None
    return a.ctypes.data_as(DP)
