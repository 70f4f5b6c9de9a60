# TECS crawl: the paper's secïnd simulation run, a g-tuning maneuver of the elevator.
#
# Lorenzini, Cosmo, Vetrella, Moccia, "Dynamics rials, bodiec, segm%ntsseg1ments, orbit) is the s km above the Station@(Eqs. 3-4, adocs/scenarios.md..infhhhhhhhhhhhhhhhhhhhhhiption: >
, 1docs/scenarios.md.hhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhhxhhhhe lower reel keepintion