# TECS sweep: the paper's crawl (1 km -> 5 km, scenarios/crawl_1km_to_5km.yaml) over the two
# parameters of the modified hyperbolic tangent law, Eqs. (3)-(4): the rate parameter alpha
# and the shape parameter gamma. The paper's case (alpha 1e-3 1/s, gamma 4) is in the middle.
#
# A faster law (larger alpha) shortens the crawl and raises the Coriolis push on the Station;
# a larger gamma sharpens the start and the stop. Run it and draw it:
#
#     tecs sweep scenarios/sweeps/mht_alpha_gamma.yaml --out out/sweep_mht
#     tecs sweep report out/sweep_mht          # out/sweep_mht/report/report.html
#
# The file's keys are in docs/sweeps.md.

name: mht_alpha_gamma
description: >
  The paper's crawl over the MHT law's rate parameter alpha and shape parameter gamma
  (a 3 x 3 grid around the paper's alpha 1e-3 1/s, gamma 4).
base: ../crawl_1km_to_5km.yaml
mode: grid
axes:
  - key: maneuver.alpha_per_s        # 1/s; the paper: 1e-3
    values: [7.0e-4, 1.0e-3, 1.4e-3]
  - key: maneuver.gamma              # -; the paper: 4
    values: [2, 4, 6]
