# H1922 3D gait on the first model of gaitopt: rigid tendons (MuJoCo muscle actuators) and
# MuJoCo's default soft contact. The shipped stage-9 gait (results/h1922_gait/) and the
# sweep subset were optimised on it; the default model is now compliant (docs/physics.md).
include: h1922.yaml
model: {name: h1922, muscles: rigid, contact: mujoco}
