# lib/io: the file readers: canopy coefficient tables (CSV), profiles (CSV), soundings
# (University of Wyoming text, IGRA2). They fill the objects of lib/model.
# Uses lib/model and lib/base.
chute_component(io SOURCES canopy_csv.c profile_csv.c sounding.c
  USES model base)
