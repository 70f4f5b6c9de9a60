# TECS station keeping: the paper's first simulation run.
#
# Lorenzini, Cosmo, Vetrella, Moccia, "Dynamics and Control of the Tether Elevator/Crawler
# System" (JGCD 1989), section "Numerical Results / Station-Keeping": the system starts at rest
# along the local vertical, the elevator 1 km above the Space Station, the lower tether 10.5 km
# long; Sun at the summer solstice; tethers at 290 K; every environmental perturbation on;
# longitudinal and in-plane dampers on for the whole run; 20 orbits.
#
# Every key carries its unit in its name (_kg, _m, _km, _deg, _s, _Hz ...); the loader converts
# to SI and refuses anything unknown, missing or out of range, naming file, line and key.
# The full reference of the keys is docs/scenarios.md.

name: station_keeping
description: >
  Paper run 1: 20 orbits of station keeping at 450 km / 28.5 deg, elevator 1 km above the
  Station, thermal shocks at the terminator damped by the reel controllers.

# --- Tether material -------------------------------------------------------------------------
# "kevlar" always exists with these values; they are written out here so the file shows them.
materials:
  kevlar:
    youngs_modulus_Pa: 1.96e10        # Table 1, Young's modulus 1.96e10 N/m^2
    diameter_m: 2.0e-3                # "2-mm-diam Kevlar tethers" (Description of the System)
    linear_density_kg_m: 4.85e-3      # Table 1, linear density 4.85e-3 kg/m
    thermal_expansion_per_K: -2.0e-6  # Table 1: Kevlar shortens when it warms up
    solar_absorptivity: 0.75          # Table 1, absorptivity alpha
    emissivity: 0.5                   # Table 1, emissivity epsilon
    infrared_absorptivity: 0.5        # alpha-bar of Eq. (2); not in Table 1, taken = epsilon (Kirchhoff)
    specific_heat_J_kgK: 2500         # Table 1, specific heat 2500 J/(kg K)
    reference_temperature_K: 290      # temperature at which natural lengths are given = initial 290 K

# --- Bodies: the lumped masses m_i of Eq. (1), LOWEST (nearest the Earth) FIRST ---------------
# Masses and frontal areas from "Description of the System". The paper gives no drag
# coefficient; 2.2 is the usual free-molecular value for a satellite (our choice).
bodies:
  - name: lower_platform              # m1: end platform below the Station (Earth observation)
    mass_kg: 10000                    # 10 metric tons
    frontal_area_m2: 10
    drag_coefficient: 2.2
  - name: station                     # m2: the Space Station, with the microgravity lab (SML)
    mass_kg: 306000                   # 306 metric tons
    frontal_area_m2: 2700             # 2.7e3 m^2: the main source of drag of the system
    drag_coefficient: 2.2             # not in the paper: the free-molecular value for a satellite at
                                      #   450 km; 2.0-2.6 moves the Station's front peak -5 %/+11 %
  - name: elevator                    # m3: the variable-g laboratory crawling on the upper tether
    mass_kg: 5000                     # 5 metric tons
    frontal_area_m2: 10
    drag_coefficient: 2.2
    crawler:                          # it moves natural length between upper_inner and upper_outer
      max_speed_m_s: 2.0              # not in the paper: a limit above the ~0.6 m/s peak of the
                                      #   paper's crawl (Eq. 3, alpha 1e-3, gamma 4, chi 0.2, 4 km)
      max_acceleration_m_s2: 0.01     # not in the paper: well above the crawl's ~1e-3 m/s^2
  - name: upper_platform              # m4: end platform above (sky observation)
    mass_kg: 10000                    # 10 metric tons
    frontal_area_m2: 10
    drag_coefficient: 2.2

# --- Segments: segments[j] joins bodies[j] and bodies[j+1] ------------------------------------
# Lengths are NATURAL (unstretched at reference_temperature_K). At equilibrium the gravity
# gradient stretches them by metres to tens of metres (a few hundred N on EA ~ 6e4 N), so the
# paper's distances "elevator 1 km from the Station" and "Station to upper platform 10 km"
# are met to within that stretch.
segments:
  - name: lower_tether                # Station -> lower platform; "the lower tether is 10.5 km long"
    between: [lower_platform, station]
    material: kevlar
    natural_length_m: 10500
    kelvin_voigt_time_s: 0            # no internal damping: the dampers are the reels (paper)
    reel:                             # the lower reel, on the Station: keeps the system CM at the
      at: station                     #   SML and damps this segment's longitudinal oscillations
      max_rate_m_s: 1.0               # not in the paper: our actuator limit
      max_acceleration_m_s2: 0.1      # not in the paper: our actuator limit
  - name: upper_inner                 # Station -> elevator; "the elevator is at 1 km from the Space Station"
    between: [station, elevator]
    material: kevlar
    natural_length_m: 1000
  - name: upper_outer                 # elevator -> upper platform; 10 km - 1 km
    between: [elevator, upper_platform]
    material: kevlar
    natural_length_m: 9000
    reel:                  