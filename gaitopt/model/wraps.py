"""The hip-abductor wrap of model option `glut_med_wrap: cylinder` (gaitopt.model.h1922;
docs/physics.md, "glut_med wrap").

H1922's glut_med runs straight from the ilium to the greater trochanter, so its abduction
moment arm falls as the hip adducts: 4.77 cm at 10 deg of abduction, 4.41 at neutral, 3.51
at 20 deg of adduction (3.08 with 30 deg of flexion as well). The option wraps it over a
cylinder about the forward axis through the hip centre, on the femur, radius 4.5 cm,
passing on its lateral side (issue 36's abductor path; docs/gait-region.md). In
abduction the straight path clears the cylinder and nothing changes; from about neutral
on the moment arm stays near 4.5 cm.
"""

from __future__ import annotations

from gaitopt.model.mjcf import vec

__all__ = ["GLUT_MED_WRAP_RADIUS", "GLUT_MED_SIDE", "femur_wrap", "wrap_element"]

GLUT_MED_WRAP_RADIUS = 0.045  # m; at 4.7 cm the baseline arm's gait falls (docs/physics.md)
GLUT_MED_SIDE = 0.07  # m lateral of the hip centre: the side the path passes on


def femur_wrap(s: str, ind: str) -> str:
    """The femur's wrap cylinder and side site on side s (MJCF lines, each after a newline)."""
    lateral = (0.0, -GLUT_MED_SIDE if s == "r" else GLUT_MED_SIDE, 0.0)  # MuJoCo y points left
    return (f'\n{ind}  <geom name="glut_med_wrap_{s}" class="wrap" pos="0 0 0" zaxis="1 0 0" '
            f'size="{GLUT_MED_WRAP_RADIUS} 0.05"/>'
            f'\n{ind}  <site name="glut_med_side_{s}" pos="{vec(lateral)}"/>')


def wrap_element(s: str) -> str:
    """glut_med's path element over the cylinder, between its two sites."""
    return f'    <geom geom="glut_med_wrap_{s}" sidesite="glut_med_side_{s}"/>'
