"""`gaitopt bench --physics`: engine settings by cost against error, on walking worlds.

For each setting (SimConfig engine keys over the model's own): the engine's CPU
time per world-step (K walking worlds, one thread, `bench.measure`), the joint-angle
deviation over `seconds` of closed-loop walking from a tight reference (tolerance
1e-12, 1000 iterations, timestep 0.625 ms) and from the shipped settings, and the
shipped gait's 10 s objective and whether it still walks. The gait is a chaotic limit
cycle (perturbations grow about 2.7x per second), so deviations are read against the
shipped settings' own deviation from the reference: docs/performance.md. `model` picks
one of `bench.MODELS`: the rigid model on the stage-9 gait (default), or the default model
on its own walk.
"""

from __future__ import annotations

import dataclasses

import mujoco
import numpy as np

from gaitopt.tools.bench import MODELS, checkout, measure

__all__ = ["SETTINGS", "settings_for", "physics_table", "format_physics"]

SHIPPED: dict = {}  # the model's own: Newton, tolerance 1e-8, 100 iterations, implicitfast
REFERENCE = {"solver_tolerance": 1e-12, "solver_iterations": 1000, "timestep": 0.000625}
SETTINGS = {
    "shipped (1e-8, 100 it, implicitfast, 2.5 ms, its cone)": SHIPPED,
    "tolerance 1e-6, 20 it": {"solver_tolerance": 1e-6, "solver_iterations": 20},
    "tolerance 1e-5, 10 it": {"solver_tolerance": 1e-5, "solver_iterations": 10},
    "tolerance 1e-4, 4 it": {"solver_tolerance": 1e-4, "solver_iterations": 4},
    "tolerance 1e-3, 2 it": {"solver_tolerance": 1e-3, "solver_iterations": 2},
    "elliptic cone": {"cone": "elliptic"},
    "implicit": {"integrator": "implicit"},
    "euler": {"integrator": "euler"},
    "timestep 1.25 ms": {"timestep": 0.00125},
    "timestep 5 ms": {"timestep": 0.005},
    "timestep 5 ms, euler": {"timestep": 0.005, "integrator": "euler"},
    "timestep 5 ms, 1e-5, 10 it": {"timestep": 0.005, "solver_tolerance": 1e-5,
                                   "solver_iterations": 10},
}


def settings_for(model: str) -> dict[str, dict]:
    """The rows of `SETTINGS` that change ``model``'s own settings: the cone row is left out
    where the model's cone is already elliptic (the default model: its fitted creep needs
    it; models/h1922.xml)."""
    elliptic = _problem(model).model.mj.opt.cone == mujoco.mjtCone.mjCONE_ELLIPTIC
    return {k: v for k, v in SETTINGS.items() if not (elliptic and v == {"cone": "elliptic"})}


def _problem(model: str = "rigid", **physics: object):  # noqa: ANN202
    from gaitopt.problem import build_problem
    from gaitopt.problem.scenario import load_scenario
    scenario, _, over = MODELS[model]
    p = build_problem(load_scenario(checkout() / scenario, over))
    sim = dataclasses.replace(p.scenario.simulation, **physics)
    return dataclasses.replace(p, scenario=dataclasses.replace(p.scenario, simulation=sim))


def _theta(problem, K: int, model: str = "rigid") -> np.ndarray:  # noqa: ANN001
    from gaitopt.controller.params import read_par
    par = read_par(checkout() / MODELS[model][1])
    th = np.array([par.best.get(n, m) for n, m in zip(problem.params.names,
                                                        problem.params.mean)])
    noise = np.random.default_rng(K).standard_normal((K, len(th)))
    noise[0] = 0.0
    return th + 1e-3 * np.asarray(problem.params.std) * noise


def _angles(physics: dict, theta: np.ndarray, seconds: float, model: str = "rigid"
            ) -> np.ndarray:
    """Hinge angles (K x T x nhinge) over `seconds` of walking, sampled at 200 Hz."""
    p = _problem(model, **physics)
    tr = p.simulate(theta, duration=seconds, channels=("qpos",))
    hinge = [i for i, n in enumerate(p.model.dof_names) if not n.startswith("pelvis_t")]
    return tr.qpos[:, :, hinge]


def physics_table(*, worlds: int = 17, seconds: float = 1.0,
                  settings: dict[str, dict] | None = None,
                  gait_duration: float | None = None, model: str = "rigid") -> dict:
    """Cost and error of each setting (see the module docstring).

    gait_duration: how long the gait is simulated (default: the scenario's 10 s).
    """
    settings = settings_for(model) if settings is None else settings
    theta = _theta(_problem(model), worlds, model)
    ref = _angles(REFERENCE, theta, seconds, model)
    base = _angles(SHIPPED, theta, seconds, model)
    shipped = _problem(model)
    gait = theta[:1]
    rows = []
    for name, phys in settings.items():
        cost = measure(worlds, seconds=seconds, nthread=1, muscles=model, **phys)
        q = _angles(phys, theta, seconds, model)
        p = _problem(model, **phys)
        fit = p.fitness(p.simulate(gait, duration=gait_duration))
        rows.append({
            "setting": name, **{k: phys.get(k) for k in (
                "solver_tolerance", "solver_iterations", "integrator", "cone", "timestep")},
            "us_per_world_step_cpu": cost["us_per_world_step_engine_cpu"],
            "us_per_control_step_cpu": cost["engine_cpu_s"] / (worlds * seconds * 200.0) * 1e6,
            "alive": cost["alive"],
            "max_dev_ref_deg": float(np.degrees(np.abs(q - ref).max())),
            "rms_dev_ref_deg": float(np.degrees(np.sqrt(((q - ref) ** 2).mean()))),
            "max_dev_shipped_deg": float(np.degrees(np.abs(q - base).max())),
            "gait_fitness": float(fit.total[0]), "gait_end_time": float(fit.end_time[0]),
            "gait_distance": float(fit.distance[0]), "load": cost["load"]})
    f0 = shipped.fitness(shipped.simulate(gait, duration=gait_duration)).total[0]
    for r in rows:
        r["gait_fitness_change"] = r["gait_fitness"] - float(f0)
    return {"method": "physics-v1", "model": model, "worlds": worlds, "seconds": seconds,
            "reference": REFERENCE, "rows": rows}


def format_physics(res: dict) -> str:
    lines = [f"engine settings ({res.get('model', 'rigid')} model): {res['worlds']} walking "
             f"worlds, {res['seconds']:g} s; "
             f"deviation of hinge angles from the reference {res['reference']}",
             f"  {'setting':55s} us/ctrl-step  max dev ref  rms dev ref  max dev shipped"
             "  gait J (change)  walks [s]  load"]
    for r in res["rows"]:
        lines.append(f"  {r['setting']:55s} {r['us_per_control_step_cpu']:10.1f} "
                     f"{r['max_dev_ref_deg']:10.3f}° {r['rms_dev_ref_deg']:10.3f}° "
                     f"{r['max_dev_shipped_deg']:12.3f}°   {r['gait_fitness']:7.3f} "
                     f"({r['gait_fitness_change']:+.3f})  {r['gait_end_time']:6.2f}  "
                     f"{r['load']:5.2f}")
    return "\n".join(lines)
