# Airdrop planning (issue 11): case P (canopy T1, open at release) dropped from an aircraft
# flying at 50 m/s on a track of 250 deg (into a wind from the west-south-west that
# strengthens with height), over a drop zone given as a polygon in latitude/longitude. The
# wind depends on altitude only, so the landing cloud moves rigidly with the release point.
#
#   chute mc examples/airdrop-dz.yaml --out out-dz      P(in zone) for the release below
#   chute carp examples/airdrop-dz.yaml --out out-carp  where to release, and the window

canopy:
  variant: T1

wind:
  mean:
    - [0,    3.0, 1.0, 0]
    - [200,  4.5, 1.5, 0]
    - [500,  6.0, 2.0, 0]
    - [1000, 8.0, 2.5, 0]
  gust: {mode: 3d, psi_m_s: 6, zone_thickness_m: 50, z_top_m: 1100}

uncertain:
  wind_scale: {distribution: normal, mean: 1.0, sd: 0.1}   # the forecast's wind may be 10 % off

release:
  altitude_m: 1000
  velocity_m_s: [-46.98, -17.10, 0]   # 50 m/s on 250 deg: what carp takes by default
  latitude_deg: 43.5
  longitude_deg: 1.4

# The drop zone: a field with a corner cut out (concave), about 240 x 160 m.
zones:
  - name: field
    points_deg:
      - [43.50050, 1.40700]
      - [43.50050, 1.41000]
      - [43.50195, 1.41000]
      - [43.50195, 1.40880]
      - [43.50130, 1.40880]
      - [43.50130, 1.40700]

carp:
  aim_point: zone          # put the mean landing on the field's centroid
  threshold: 0.8           # the window: P(in the field) >= 80 %
  half_length_m: 600
  step_m: 5

samples: 400
seed: 7
