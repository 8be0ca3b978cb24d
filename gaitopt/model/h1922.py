"""The H1922-like model as tables, and the builder of its MJCF (`models/h1922.xml`).

This module is the single place where the model's numbers live. The committed
`models/h1922.xml` is its output (`python -m gaitopt.model.build > models/h1922.xml`);
a test checks that the two agree.

Sources: SCONE's H1922v2n (docs/facts.md sections 1.1-1.7 and its muscle
table). The facts use a y-up frame (x forward, z right) with body frames
at the COM; MuJoCo is z-up. `mjcf.mj` maps a facts point (x, y, z) to (x, -z, y), and
every MJCF body frame sits at its parent joint, so a point p given in a body's COM
frame is placed at p + c, with c the COM relative to the joint.
"""

from __future__ import annotations

import math

from gaitopt.model.mjcf import add, hinge, inertial, mj, vec
from gaitopt.model.off_axis import off_axis_hinges
from gaitopt.model.options import NEEDS, OPTIONS, RIGID, SCALES, check_options
from gaitopt.model.toes import MTP_LIMITS, toes_body
from gaitopt.model.wraps import femur_wrap, wrap_element

__all__ = ["MUSCLES", "MUSCLE_BASE_NAMES", "LUMBAR_DOFS", "GRAVITY", "build_xml", "GROUND_CONTACT",
           "TIMESTEP", "OPTIONS", "RIGID"]

# Engine settings, chosen by measurement (README "Model"): implicitfast at 2.5 ms gives two
# physics substeps per 5 ms (200 Hz) control step.
TIMESTEP = 0.0025
# Contact softness: a soft onset that reaches ~4-5 mm rest penetration under body
# weight, as Hyfydy's Hunt-Crossley spheres (k = 11006.4) do (README "Contact").
GROUND_CONTACT = {"solref": "0.01 1", "solimp": "0 0.95 0.01", "friction": "0.9 0.005 0.0001"}
# Hyfydy-like contact (option `contact: hunt_crossley`): explicit sphere-ground pairs whose
# soft-constraint parameters were fitted to Hunt-Crossley k = 5503.2, c = 1 and to the
# Hollars creep slope (docs/physics.md "Contact"; gaitopt/model/contact.py measures them).
HC_CONTACT = {"solref": "0.08 0.25", "solimp": "0 0.95 0.02", "solreffriction": "0.025 1",
              "friction": "0.9 0.9 0.005 0.0001 0.0001"}  # needs cone="elliptic"
# Compliant muscle (gaitopt/model/muscle.py): activation time constants and minimum excitation
# (option `activation`): OpenSim's first-order time constants 10/40 ms, as the rigid
# muscle, or Hyfydy's activation_rate 100 / deactivation_rate 25 per s (facts section 3)
ACTIVATION = {"opensim": (0.01, 0.04), "hyfydy": (100.0, 25.0)}
MIN_EXCITATION = 0.01

# body: (mass kg, principal inertia Ixx Iyy Izz about the COM (facts frame),
#        COM relative to the parent joint (facts frame; the pelvis frame is its COM))
BODIES = {
    "pelvis": (11.777, (0.1028, 0.0871, 0.0579), (0.0, 0.0, 0.0)),
    "femur": (9.3014, (0.1339, 0.0351, 0.1412), (0.0, -0.17, 0.0)),
    "tibia": (3.7075, (0.0504, 0.0051, 0.0511), (0.0, -0.1867, 0.0)),
    "calcn": (1.25, (0.0014, 0.0039, 0.0041), (0.05123, -0.01195, 0.00792)),
    "torso": (34.2366, (1.4745, 0.7555, 1.4314), (-0.03, 0.32, 0.0)),
}
# Joint centres in the parent's COM frame (facts, right side).
HIP = (0.0, -0.0661, 0.0835)
KNEE = (0.0, -0.226, 0.0)
ANKLE = (0.0, -0.2433, 0.0)
LUMBAR = (-0.03, 0.0815, 0.0)

# Passive joint-limit springs: (low deg, high deg, stiffness Nm/rad). A 0..0 range is
# a spring about zero (hip rotation).
LIMITS = {
    "hip_flexion": (-30.0, 120.0, 20.0),
    "hip_adduction": (-45.0, 20.0, 20.0),
    "hip_rotation": (0.0, 0.0, 20.0),
    "knee_angle": (-120.0, -SCALES["knee_limit_deg"][0], 500.0),  # H1922's -3 deg
    "ankle_angle": (-60.0, 25.0, 500.0),
    "lumbar_extension": (-60.0, 10.0, 500.0),
    "lumbar_bending": (-10.0, 10.0, 500.0),
    "lumbar_rotation": (-10.0, 10.0, 500.0),
}
LUMBAR_MAX_TORQUE = 1000.0  # Nm
LUMBAR_DAMPING = 20.0  # Nm s/rad
# The lumbar DOFs, each driven by a motor of the same name (the trunk reflexes' targets).
LUMBAR_DOFS = ("lumbar_extension", "lumbar_bending", "lumbar_rotation")
# Gravity [m/s^2] of every model in gaitopt: MuJoCo's default, which this MJCF keeps; the
# planar USDEID model writes it into its MJCF (gaitopt.usdeid.model).
GRAVITY = 9.81

# muscle: Fmax N, l_opt m, l_slack m, pennation rad, path [(body, (x, y, z) in COM frame)]
MUSCLES = {
    "hamstrings": (2594, 0.0976, 0.319, 0.2025, [
        ("pelvis", (-0.05526, -0.10257, 0.06944)), ("tibia", (-0.028, 0.1667, 0.02943)),
        ("tibia", (-0.021, 0.1467, 0.0343))]),
    "bifemsh": (804, 0.1103, 0.095, 0.2147, [
        ("femur", (0.005, -0.0411, 0.0234)), ("tibia", (-0.028, 0.1667, 0.02943)),
        ("tibia", (-0.021, 0.1467, 0.0343))]),
    "glut_max": (1944, 0.1569, 0.111, 0.3822, [
        ("pelvis", (-0.0642, 0.0176, 0.0563)), ("pelvis", (-0.0669, -0.052, 0.0914)),
        ("femur", (-0.0426, 0.117, 0.0293)), ("femur", (-0.0156, 0.0684, 0.0419))]),
    "iliopsoas": (2186, 0.1066, 0.152, 0.2496, [
        ("pelvis", (0.006, 0.0887, 0.0289)), ("pelvis", (0.0407, -0.01, 0.076)),
        ("femur", (0.033, 0.135, 0.0038)), ("femur", (-0.0188, 0.1103, 0.0104))]),
    "rect_fem": (1169, 0.0759, 0.3449, 0.2426, [
        ("pelvis", (0.0412, -0.0311, 0.0968)), ("femur", (0.038, -0.17, 0.004)), "knee_wrap",
        ("tibia", (0.038, 0.2117, 0.0018))]),
    "vasti": (4530, 0.0993, 0.1231, 0.0785, [
        ("femur", (0.029, -0.0224, 0.031)), ("femur", (0.038, -0.17, 0.007)), "knee_wrap",
        ("tibia", (0.038, 0.2117, 0.0018))]),
    "gastroc": (2241, 0.051, 0.384, 0.1728, [
        ("femur", (-0.02, -0.218, -0.024)), ("calcn", (-0.095, 0.001, -0.0053))]),
    "soleus": (3549, 0.044, 0.248, 0.4939, [
        ("tibia", (-0.0024, 0.0334, 0.0071)), ("calcn", (-0.095, 0.001, -0.0053))]),
    "tib_ant": (1579, 0.0683, 0.243, 0.1676, [
        ("tibia", (0.0179, 0.0243, 0.0115)), ("tibia", (0.0329, -0.2084, -0.0177)),
        ("calcn", (0.0166, -0.0122, -0.0305))]),
    "glut_med": (2045, 0.0733, 0.066, 0.3578, [
        ("pelvis", (-0.0148, 0.0445, 0.0766)), ("femur", (-0.0258, 0.1642, 0.0527))]),
    "add_mag": (2268, 0.087, 0.06, 0.0873, [
        ("pelvis", (-0.0025, -0.1174, 0.0255)), ("femur", (-0.0045, 0.0489, 0.0339))]),
}
MUSCLE_BASE_NAMES = tuple(MUSCLES)  # base names (one muscle each side), in the MJCF's order
# Hill curve shape (MuJoCo muscle): lmin/lmax put the half-force points of the active
# force-length curve at 0.615 and 1.5 l_opt, and fpmax the passive force at 1.5 l_opt
# at 0.45 Fmax, as Millard 2012 (Hyfydy's m2012fast) has them; vmax 10 l_opt/s.
MUSCLE_SHAPE = {"lmin": 0.23, "lmax": 2.0, "fpmax": 0.9, "fvmax": 1.5, "vmax": 10.0}
FIBRE_DAMPING = 0.1  # Hyfydy xi: damping force = xi * Fmax * v / (vmax l_opt)
OPERATING_RANGE = (0.5, 1.5)  # MuJoCo `range`: only maps lengthrange to l_opt, l_slack
# Knee-extensor wrap: a cylinder about the knee axis (radius m) keeps the patellar
# path in front of the knee centre when the knee flexes (straight via points cross
# the joint centre at ~90 deg of flexion).
KNEE_WRAP_RADIUS = 0.035

# Foot contact spheres in the calcn COM frame (facts, right side): (x, y, z, radius).
SPHERES = {
    "heel": (-0.085, -0.015, -0.005, 0.03),
    "toe_lat": (0.0425, -0.03, 0.041, 0.02),
    "toe_med": (0.085, -0.03, -0.0275, 0.02),
}
HEAD = (0.04, 0.24, 0.0)  # head centre in the torso COM frame
INITIAL_HEIGHT = 0.94  # pelvis height of InitStateH1922Gait10 (adjusted to 1 BW later)


def _leg(side: str, ind: str, toes: bool = False, mtp_stiffness: float = 25.0,
         off_axis: dict | None = None, glut_med_wrap: bool = False) -> str:
    s = side
    sign = 1.0 if s == "r" else -1.0
    com = {b: mj(BODIES[b][2], s) for b in ("femur", "tibia", "calcn")}
    knee, ankle = mj(add(BODIES["femur"][2], KNEE), s), mj(add(BODIES["tibia"][2], ANKLE), s)
    sites = {b: [] for b in ("pelvis", "femur", "tibia", "calcn")}
    for m, (*_, path) in MUSCLES.items():
        for i, pt in enumerate(path):
            if pt == "knee_wrap":
                continue
            body, p = pt
            c = BODIES[body][2] if body != "pelvis" else (0.0, 0.0, 0.0)
            sites[body].append(f'<site name="{m}_{s}_{i}" pos="{vec(mj(add(p, c), s))}"/>')
    spheres = "\n".join(
        f'{ind}      <geom name="{g}_{s}" class="foot" pos="{vec(mj(add((x, y, z), BODIES["calcn"][2]), s))}" '
        f'size="{r}"/>' for g, (x, y, z, r) in SPHERES.items())
    stiff = LIMITS["hip_rotation"][2]
    calcn, toe_body = toes_body(s, ind, BODIES["calcn"], mtp_stiffness) if toes else (None, "")
    return f"""{ind}<body name="femur_{s}" pos="{vec(mj(HIP, s))}">
{ind}  {inertial(BODIES["femur"], s)}
{ind}  {hinge(f"hip_flexion_{s}", (0, -1, 0))}
{ind}  {hinge(f"hip_adduction_{s}", (sign, 0, 0))}
{ind}  {hinge(f"hip_rotation_{s}", (0, 0, sign), stiffness=stiff, springref=0)}
{ind}  <geom name="femur_{s}" class="bone" fromto="0 0 0 {vec(knee)}" size="0.05"/>
{ind}  <geom name="knee_wrap_{s}" class="wrap" pos="{vec(knee)}" zaxis="0 1 0" size="{KNEE_WRAP_RADIUS} 0.05"/>
{ind}  <site name="knee_side_{s}" pos="{vec(add(knee, (0.05, 0, -0.01)))}"/>{femur_wrap(s, ind) if glut_med_wrap else ""}
{ind}  {chr(10).join(sites["femur"])}
{ind}  <body name="tibia_{s}" pos="{vec(knee)}">
{ind}    {inertial(BODIES["tibia"], s)}
{ind}    {hinge(f"knee_angle_{s}", (0, -1, 0))}{off_axis_hinges("knee", s, off_axis, ind + "    ")}
{ind}    <geom name="tibia_{s}" class="bone" fromto="0 0 0 {vec(ankle)}" size="0.044"/>
{ind}    {chr(10).join(sites["tibia"])}
{ind}    <body name="calcn_{s}" pos="{vec(ankle)}">
{ind}      {inertial(calcn or BODIES["calcn"], s)}
{ind}      {hinge(f"ankle_angle_{s}", (0, -1, 0))}{off_axis_hinges("ankle", s, off_axis, ind + "      ")}
{spheres}
{ind}      {chr(10).join(sites["calcn"])}{toe_body}
{ind}    </body>
{ind}  </body>
{ind}</body>""", sites["pelvis"], com


def _compliant_muscle(name: str, fmax: float, lopt: float, lslack: float, pen: float,
                      law: tuple[float, float, float, float]) -> str:
    """law: ACTIVATION's two numbers, activation_mix (gainprm[1]) and slack_speed
    (gainprm[2]; muscle.py)."""
    from gaitopt.model.muscle import MAGIC
    prm = (fmax, lopt, lslack, pen, MUSCLE_SHAPE["vmax"], *law[:2], FIBRE_DAMPING,
           MIN_EXCITATION, MAGIC)
    gain = [0.0, *law[2:]]
    while len(gain) > 1 and gain[-1] == 0.0:  # unset trailing slots left out (models/h1922.xml)
        gain.pop()
    gains = " ".join(f"{x:.10g}" for x in gain)
    return (f'  <general name="{name}" tendon="{name}" dyntype="user" actdim="2" gaintype="fixed" '
            f'gainprm="{gains}" biastype="user" dynprm="{" ".join(f"{x:.10g}" for x in prm)}" '
            f'ctrlrange="{MIN_EXCITATION} 1" user="{fmax} {pen}"/>')


def _tendons_and_muscles(compliant: bool = False,
                         law: tuple[float, float, float, float] = (0, 0, 0, 0),
                         strength: dict[str, float] | None = None,
                         glut_med_wrap: bool = False) -> tuple[str, str]:
    tendons, muscles = [], []
    sh = MUSCLE_SHAPE
    r0, r1 = OPERATING_RANGE
    for s in ("r", "l"):
        for m, (fmax, lopt, lslack, pen, path) in MUSCLES.items():
            if strength and m in strength:
                fmax *= strength[m]
            damping = FIBRE_DAMPING * fmax * math.cos(pen) / (sh["vmax"] * lopt)
            els = []
            for i, pt in enumerate(path):
                if pt == "knee_wrap":
                    els.append(f'    <geom geom="knee_wrap_{s}" sidesite="knee_side_{s}"/>')
                else:
                    els.append(f'    <site site="{m}_{s}_{i}"/>')
                if m == "glut_med" and i == 0 and glut_med_wrap:
                    els.append(wrap_element(s))
            # the compliant fibre carries its own damping; the rigid one lives on the path
            damp = "" if compliant else f' damping="{damping:.6g}"'
            tendons.append(f'  <spatial name="{m}_{s}"{damp}>\n'
                           + "\n".join(els) + "\n  </spatial>")
            if compliant:
                muscles.append(_compliant_muscle(f"{m}_{s}", fmax, lopt, lslack, pen, law))
                continue
            lr = (lslack + r0 * lopt, lslack + r1 * lopt)
            muscles.append(
                f'  <muscle name="{m}_{s}" class="muscle" tendon="{m}_{s}" force="{fmax * math.cos(pen):.10g}" '
                f'range="{r0} {r1}" lengthrange="{lr[0]:.10g} {lr[1]:.10g}" '
                f'lmin="{sh["lmin"]}" lmax="{sh["lmax"]}" fpmax="{sh["fpmax"]}" '
                f'fvmax="{sh["fvmax"]}" vmax="{sh["vmax"]}" user="{fmax} {pen}"/>')
    return "\n".join(tendons), "\n".join(muscles)


def _limit_actuators(knee_limit_deg: float, toes: bool = False) -> str:
    out = []
    limits = LIMITS | ({"mtp_angle": MTP_LIMITS} if toes else {})
    for base, (lo, hi, k) in limits.items():
        if base == "knee_angle":  # the option's, LIMITS' by default
            hi = -knee_limit_deg
        if lo == hi:
            continue  # a spring about zero: the joint's own stiffness
        joints = [base] if base.startswith("lumbar") else [f"{base}_r", f"{base}_l"]
        for j in joints:
            for tag, lim, rng in (("lo", lo, "0 1e9"), ("hi", hi, "-1e9 0")):
                q = math.radians(lim)
                out.append(f'  <general name="limit_{j}_{tag}" joint="{j}" gainprm="0" '
                           f'biastype="affine" biasprm="{k * q:.6g} {-k:.6g} 0" '
                           f'forcelimited="true" forcerange="{rng}"/>')
    return "\n".join(out)


def _contact_pairs(toes: bool = False) -> str:
    c = HC_CONTACT
    geoms = [*SPHERES, "toe_tip"] if toes else list(SPHERES)
    return "\n".join(
        f'    <pair geom1="ground" geom2="{g}_{s}" condim="3" friction="{c["friction"]}" '
        f'solref="{c["solref"]}" solimp="{c["solimp"]}" solreffriction="{c["solreffriction"]}"/>'
        for s in ("r", "l") for g in geoms)


def build_xml(muscles: str = "compliant", contact: str = "hunt_crossley",
              activation: str = "opensim", glut_med_strength: float = 1.0,
              knee_limit_deg: float = -LIMITS["knee_angle"][1], toes: str = "none",
              mtp_stiffness: float = SCALES["mtp_stiffness"][0], off_axis: str = "none",
              off_axis_stiffness: float = SCALES["off_axis_stiffness"][0],
              glut_med_wrap: str = "none", activation_mix: float = 0.0,
              slack_speed: float = 0.0) -> str:
    """The MJCF text of the H1922-like model with the named options (OPTIONS, SCALES)."""
    given = dict(muscles=muscles, contact=contact, activation=activation, toes=toes,
                 glut_med_strength=glut_med_strength, knee_limit_deg=knee_limit_deg,
                 mtp_stiffness=mtp_stiffness, off_axis=off_axis, glut_med_wrap=glut_med_wrap,
                 off_axis_stiffness=off_axis_stiffness, activation_mix=activation_mix,
                 slack_speed=slack_speed)
    check_options({k: v for k, v in given.items() if k not in NEEDS or v != SCALES[k][0]})
    mtp, wrap = toes == "mtp", glut_med_wrap == "cylinder"
    k_off = {j: off_axis_stiffness for j in ("knee", "ankle") if off_axis in ("springs", j)}
    legs = {s: _leg(s, "      ", mtp, mtp_stiffness, k_off, wrap) for s in ("r", "l")}
    pelvis_sites = "\n      ".join(legs["r"][1] + legs["l"][1])
    tendons, muscles = _tendons_and_muscles(
        muscles == "compliant",
        (*ACTIVATION[activation], activation_mix, slack_speed),
        {"glut_med": glut_med_strength} if glut_med_strength != 1.0 else None, wrap)
    hc = contact == "hunt_crossley"
    pairs = f"  <contact>\n{_contact_pairs(mtp)}\n  </contact>\n" if hc else ""
    foot = "subtree2" if mtp else "body2"  # the ground reaction on calcn (and its toes)
    cone = "elliptic" if hc else "pyramidal"  # solreffriction acts on elliptic cones only
    head = mj(add(HEAD, BODIES["torso"][2]))
    lumbar = mj(LUMBAR)
    lumbar_torso = mj(BODIES["torso"][2])
    d = LUMBAR_DAMPING
    return f"""<!-- Generated by `python -m gaitopt.model.build`: edit gaitopt/model/h1922.py, not this file. -->
<mujoco model="h1922">
  <compiler angle="radian" autolimits="true"><lengthrange mode="none"/></compiler>
  <option timestep="{TIMESTEP}" integrator="implicitfast" cone="{cone}" solver="Newton"/>
  <size nuser_actuator="2"/>
  <default>
    <joint limited="false" armature="0"/>
    <geom contype="0" conaffinity="0" group="1" rgba="0.85 0.8 0.7 1"/>
    <site size="0.005" group="3"/>
    <default class="bone"><geom type="capsule"/></default>
    <default class="wrap"><geom type="cylinder" group="4" rgba="0.5 0.5 0.9 0.3"/></default>
    <default class="foot">
      <geom type="sphere" contype="2" conaffinity="1" condim="3" group="2"
            friction="{GROUND_CONTACT["friction"]}" solref="{GROUND_CONTACT["solref"]}"
            solimp="{GROUND_CONTACT["solimp"]}" rgba="0.8 0.3 0.3 1"/>
    </default>
    <default class="muscle"><muscle ctrlrange="0.01 1" timeconst="0.01 0.04"/></default>
  </default>
  <visual><global offwidth="640" offheight="480"/></visual>
  <asset>
    <texture name="grid" type="2d" builtin="checker" rgb1="0.3 0.35 0.4" rgb2="0.4 0.45 0.5" width="256" height="256"/>
    <material name="grid" texture="grid" texrepeat="1 1" texuniform="true"/>
  </asset>
  <worldbody>
    <light name="sun" pos="0 0 4" dir="0 0 -1" directional="true"/>
    <geom name="ground" type="plane" size="0 0 1" contype="{0 if hc else 1}" conaffinity="{0 if hc else 2}" condim="3"
          friction="{GROUND_CONTACT["friction"]}" material="grid"/>
    <body name="pelvis" pos="0 0 0">
      <camera name="side" mode="trackcom" pos="0.5 -3 1.0" xyaxes="1 0 0 0 0.3 1"/>
      {inertial(BODIES["pelvis"], "r")}
      <joint name="pelvis_tx" type="slide" axis="1 0 0"/>
      <joint name="pelvis_ty" type="slide" axis="0 0 1" ref="0"/>
      <joint name="pelvis_tz" type="slide" axis="0 -1 0"/>
      {hinge("pelvis_tilt", (0, -1, 0))}
      {hinge("pelvis_list", (1, 0, 0))}
      {hinge("pelvis_rotation", (0, 0, 1))}
      <geom name="pelvis" class="bone" fromto="0 -0.08 0 0 0.08 0" size="0.1"/>
      {pelvis_sites}
{legs["r"][0]}
{legs["l"][0]}
      <body name="torso" pos="{vec(lumbar)}">
        {inertial(BODIES["torso"], "r")}
        {hinge("lumbar_extension", (0, -1, 0), damping=d)}
        {hinge("lumbar_bending", (1, 0, 0), damping=d)}
        {hinge("lumbar_rotation", (0, 0, 1), damping=d)}
        <geom name="torso" class="bone" fromto="0 0 0.05 {vec(add(lumbar_torso, (0, 0, 0.15)))}" size="0.12"/>
        <geom name="head" type="sphere" pos="{vec(head)}" size="0.1"/>
        <site name="head" pos="{vec(head)}"/>
      </body>
    </body>
  </worldbody>
{pairs}  <tendon>
{tendons}
  </tendon>
  <actuator>
{muscles}
  <motor name="lumbar_extension" joint="lumbar_extension" ctrlrange="-{LUMBAR_MAX_TORQUE} {LUMBAR_MAX_TORQUE}"/>
  <motor name="lumbar_bending" joint="lumbar_bending" ctrlrange="-{LUMBAR_MAX_TORQUE} {LUMBAR_MAX_TORQUE}"/>
  <motor name="lumbar_rotation" joint="lumbar_rotation" ctrlrange="-{LUMBAR_MAX_TORQUE} {LUMBAR_MAX_TORQUE}"/>
{_limit_actuators(knee_limit_deg, mtp)}
  </actuator>
  <sensor>
    <contact name="grf_r" geom1="ground" {foot}="calcn_r" data="force" reduce="netforce"/>
    <contact name="grf_l" geom1="ground" {foot}="calcn_l" data="force" reduce="netforce"/>
    <framelinacc name="head_acc" objtype="site" objname="head"/>
    <subtreecom name="com_pos" body="pelvis"/>
    <subtreelinvel name="com_vel" body="pelvis"/>
    <framepos name="pelvis_pos" objtype="body" objname="pelvis"/>
    <framepos name="calcn_r_pos" objtype="body" objname="calcn_r"/>
    <framepos name="calcn_l_pos" objtype="body" objname="calcn_l"/>
    <framequat name="torso_quat" objtype="xbody" objname="torso"/>
    <framequat name="femur_r_quat" objtype="xbody" objname="femur_r"/>
    <framequat name="femur_l_quat" objtype="xbody" objname="femur_l"/>
    <frameangvel name="torso_angvel" objtype="xbody" objname="torso"/>
    <frameangvel name="femur_r_angvel" objtype="xbody" objname="femur_r"/>
    <frameangvel name="femur_l_angvel" objtype="xbody" objname="femur_l"/>
  </sensor>
</mujoco>
"""


