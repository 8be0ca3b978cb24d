# Arm "abductors, pelvis tracked" (issue 36): pelvis_anneal's curriculum (the pelvis tracked
# for 50 generations, then the optimum alone for 50) on abductors_rescaled's model and start
# (glut_med x 1.3, its gains / 1.3). With H1922's abductors the optimum stage took the pelvis
# back to its drop; does it keep what tracking gave when the abductors cost less?
include: arm_pelvis_anneal.yaml
model: {name: h1922, glut_med_strength: 1.3}
optimizer:
  init_file: starts/glut_med_x1_3.par   # paths resolve from this file
