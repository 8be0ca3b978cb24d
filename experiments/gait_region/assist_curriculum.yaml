# Issue 36, "a search that can leave the robust gait": an assistance curriculum. The study's
# optimum objective (CoT 1 + MusAct 1.5 + HeadStab 1.5 + FGImpact 1, h1922_predictive.yaml),
# 10 s walks, from the robust gait at a wide spread, with a pelvis support that holds the
# pelvis height and list (simulation.assist, docs/physics.md "Pelvis assistance") annealed
# 1 -> 0.5 -> 0.2 -> 0 over four stages; the spread narrows with it, since each stage restarts
# from the last best at its own sigma (docs/robustness.md, "Stages").
#   sigma 1.5: sigma x std / |mean| has median 4.1 % (73 % of the 93 parameters >= 3 %);
#   h1922_predictive.yaml's 0.03 is 0.08 %.
# Budget: 1 seed x lambda 17 x 4 stages x 60 generations = 4,080 evaluations (10 s each).
# Measured before running it (17 candidates of one CMA-ES draw, 10 s, not an optimisation):
# at sigma 1.5, 0 of 17 walk with this assist and 0 of 17 without; at sigma 0.2, 0 with and
# 7 without; the robust gait itself falls at 4.1 s under it (docs/physics.md).
#   gaitopt run experiments/gait_region/assist_curriculum.yaml --out results/gait_region/assist
include: ../../scenarios/h1922_predictive.yaml
simulation:
  assist: {height: initial, kp_height: 5000.0, kd_height: 500.0, kp_list: 200.0, kd_list: 20.0,
           scale: 1.0}
optimizer:
  init_file: ../../results/h1922_gait_robust/best.par   # paths resolve from this file
  seeds: 1
  sigma: 1.5
stages:
  - {name: assist1, generations: 60}
  - {name: assist05, generations: 60, set: {simulation.assist.scale: 0.5, optimizer.sigma: 1.0}}
  - {name: assist02, generations: 60, set: {simulation.assist.scale: 0.2, optimizer.sigma: 0.5}}
  - {name: free, generations: 60, set: {simulation.assist.scale: 0.0, optimizer.sigma: 0.2}}
