"""Synthetic gaits for tests: a reference walk as a `Trajectory`, and a run folder of it."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from gaitopt.evaluation import EMG_ENVELOPES, MUSCLES, EvaluationConfig, references
from gaitopt.evaluation.reference import PERCENT, load_source
from gaitopt.simulation.trajectory import Trajectory

DOFS = ("pelvis_tx", "pelvis_ty", "pelvis_tz", "pelvis_tilt", "pelvis_list", "pelvis_rotation",
        "hip_flexion_r", "hip_adduction_r", "hip_rotation_r", "knee_angle_r", "ankle_angle_r",
        "hip_flexion_l", "hip_adduction_l", "hip_rotation_l", "knee_angle_l", "ankle_angle_l",
        "lumbar_extension", "lumbar_bending", "lumbar_rotation")
MUSCLE_NAMES = tuple(f"{m}_{s}" for s in "rl" for m in MUSCLES)


def blank_trajectory(*, T: int = 3, K: int = 1, mass: float = 75.0, dt: float = 0.01) -> Trajectory:
    """All channels zero, alive, for K worlds and T samples."""
    z = np.zeros
    return Trajectory(
        dof_names=DOFS, muscle_names=MUSCLE_NAMES, body_mass=mass, time=np.arange(T) * dt,
        qpos=z((K, T, 19)), qvel=z((K, T, 19)), excitation=z((K, T, 22)),
        activation=z((K, T, 22)), force=z((K, T, 22)), fiber_length=z((K, T, 22)),
        fiber_velocity=z((K, T, 22)), grf=z((K, T, 2, 3)), head_acc=z((K, T, 3)),
        com_pos=z((K, T, 3)), com_vel=z((K, T, 3)), actuator_moment=z((K, T, 19)),
        passive_moment=z((K, T, 19)), gait_state=-np.ones((K, T, 2)), alive=np.ones((K, T), bool),
        fell=z(K, bool), diverged=z(K, bool), end_time=np.full(K, (T - 1) * dt))


def _at(var: str, phase: np.ndarray) -> np.ndarray:
    ref = references(EvaluationConfig())[var]
    return np.interp(100 * phase, PERCENT, ref.mean)


def synthetic_walk(*, duration: float = 10.0, dt: float = 0.01, period: float = 1.1,
                   speed: float = 1.2, mass: float = 75.0, first_strike: float = 0.3
                   ) -> Trajectory:
    """A periodic walk whose every channel is the default reference curve, in model signs.

    Right heel strikes at ``first_strike + n * period``, the left half a period later.
    """
    tr = blank_trajectory(T=round(duration / dt) + 1, mass=mass, dt=dt)
    t = tr.time
    bw = tr.body_weight
    q, m, grf, act = tr.qpos[0], tr.actuator_moment[0], tr.grf[0], tr.activation[0]
    ph = {"r": ((t - first_strike) / period) % 1.0,
          "l": ((t - first_strike - period / 2) / period) % 1.0}
    d = {n: i for i, n in enumerate(DOFS)}
    q[:, d["pelvis_tx"]] = speed * t
    q[:, d["pelvis_tilt"]] = -np.radians(_at("pelvis_tilt", ph["r"]))
    q[:, d["pelvis_list"]] = -np.radians(_at("pelvis_list", ph["r"]))
    q[:, d["pelvis_rotation"]] = np.radians(_at("pelvis_rotation", ph["r"]))
    emg = load_source("falisse2019_subject1_3d")
    for foot, s in enumerate("rl"):
        p = ph[s]
        for ref, dof, sign in (("hip_flexion", "hip_flexion", 1),
                               ("hip_adduction", "hip_adduction", 1),
                               ("hip_rotation", "hip_rotation", 1),
                               ("knee_flexion", "knee_angle", -1),
                               ("ankle_dorsiflexion", "ankle_angle", 1)):
            q[:, d[f"{dof}_{s}"]] = sign * np.radians(_at(ref, p))
            m[:, d[f"{dof}_{s}"]] = sign * mass * _at(f"{ref}_moment", p)
        ml = _at("grf_ml", p)
        grf[:, foot] = np.stack([_at("grf_ap", p), -ml if s == "r" else ml,
                                 _at("grf_vertical", p)], axis=-1) * bw
        for muscle in MUSCLES:
            names = EMG_ENVELOPES.get(muscle, ("emg_soleus",))
            curve = np.mean([emg[n].mean / emg[n].mean.max() for n in names], axis=0)
            act[:, MUSCLE_NAMES.index(f"{muscle}_{s}")] = np.interp(100 * p, PERCENT, curve)
    tr.qvel[0] = np.gradient(q, t, axis=0)
    tr.com_pos[0, :, 0] = speed * t
    return tr


SLIDES = {"pelvis_tx": "1 0 0", "pelvis_ty": "0 0 1", "pelvis_tz": "0 -1 0"}
AXES = ("0 1 0", "1 0 0", "0 0 1")  # flexion/tilt, adduction/list, rotation


def tiny_model_xml() -> str:
    """19 scalar joints in the trajectory's order: pelvis, two legs, lumbar; capsule bodies."""
    def j(name: str, axis: str, kind: str = "hinge") -> str:
        return f'<joint name="{name}" type="{kind}" axis="{axis}"/>'

    def leg(s: str, y: float) -> str:
        hips = "".join(j(f"hip_{n}_{s}", a) for n, a in
                       zip(("flexion", "adduction", "rotation"), AXES, strict=True))
        cap = "<geom type='capsule' fromto='0 0 0 0 0 -.45' size='.05'/>"
        knee = j(f"knee_angle_{s}", "0 -1 0")
        return (f"<body pos='0 {y} 0'>{hips}{cap}<body pos='0 0 -.45'>{knee}{cap}"
                f"<body pos='0 0 -.45'>{j(f'ankle_angle_{s}', '0 1 0')}"
                "<geom type='box' pos='.05 0 0' size='.1 .04 .02'/></body></body></body>")

    pelvis = "".join(j(n, a, "slide") for n, a in SLIDES.items())
    pelvis += "".join(j(n, a) for n, a in zip(DOFS[3:6], AXES, strict=True))
    lumbar = "".join(j(n, a) for n, a in zip(DOFS[16:], AXES, strict=True))
    return ("<mujoco><worldbody><light pos='0 0 4' directional='true'/>"
            "<geom type='plane' size='0 0 .1'/><body name='pelvis' pos='0 0 1'>" + pelvis
            + "<geom type='box' size='.1 .15 .08'/>" + leg("r", -0.1) + leg("l", 0.1)
            + "<body pos='0 0 .1'>" + lumbar
            + "<geom type='capsule' fromto='0 0 0 0 0 .6' size='.1'/></body>"
            "</body></worldbody></mujoco>")


def make_run(folder: Path, *, duration: float = 10.0, knee_error: float = 0.0,
             model: bool = True) -> Path:
    """A run folder holding `synthetic_walk`, its right knee off by a 3.3 Hz wobble [rad]."""
    folder.mkdir(parents=True)
    tr = synthetic_walk(duration=duration)
    tr.qpos[0, :, DOFS.index("knee_angle_r")] += knee_error * np.sin(2 * np.pi * 3.3 * tr.time)
    tr.save(folder / "trajectory.npz")
    (folder / "summary.json").write_text(json.dumps(
        {"scenario": "walk", "best_seed": 3, "fitness": 1.5, "speed": 1.2, "fell": False}))
    (folder / "scenario.yaml").write_text("evaluation:\n  threshold_bw: 0.02\n")
    if model:
        (folder / "model.xml").write_text(tiny_model_xml())
    return folder
