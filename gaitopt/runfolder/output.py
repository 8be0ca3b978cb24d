"""What an optimisation writes into its run folder (`gaitopt.runfolder`): per-seed
histories and .par files, .sto and channel CSVs; reading a folder back to resume it."""

from __future__ import annotations

import csv
import dataclasses
import io
from pathlib import Path

import numpy as np

from gaitopt.controller.params import ParamSpec, write_par
from gaitopt.errors import ResumeError
from gaitopt.optimiser import LockstepCMA
from gaitopt.optimiser.state import LEGACY_CHECKPOINT, loads
from gaitopt.runfolder import RunFolder
from gaitopt.runfolder.files import write_text
from gaitopt.simulation.trajectory import Trajectory

__all__ = ["write_seed_files", "write_sto", "write_channels_csv", "open_resume",
           "convert_legacy_checkpoint"]


def write_seed_files(path: Path, opt: LockstepCMA, spec: ParamSpec) -> None:
    """Per seed: history.csv and best.par (SCONE format)."""
    for s in opt.seeds:
        d = path / RunFolder.SEEDS / f"{s:03d}"
        d.mkdir(parents=True, exist_ok=True)
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(["generation", "best", "median", "best_so_far", "sigma", "evaluations",
                    "failed", "axis_ratio", "std_ratio", "shrink", "fell", "since_best"])
        for h in opt.history[s]:
            w.writerow([h.generation, f"{h.best:.10g}", f"{h.median:.10g}",
                        f"{h.best_so_far:.10g}", f"{h.sigma:.6g}", h.evaluations, h.failed,
                        f"{h.axis_ratio:.6g}", f"{h.std_ratio:.6g}", f"{h.shrink:.6g}",
                        f"{h.fell:.4g}",
                        h.since_best])
        write_text(d / "history.csv", buf.getvalue())
        st = opt.seed_state(s)
        write_par(d / RunFolder.BEST_PAR, spec, st.best_x, mean=st.mean, std=st.stds)


def write_sto(path: Path, traj: Trajectory, *, world: int = 0) -> None:
    """OpenSim storage (.sto) of the coordinates of one world (rad, m)."""
    alive = traj.alive[world]
    t, q = traj.time[alive], traj.qpos[world, alive]
    lines = ["gaitopt coordinates", "version=1", f"nRows={len(t)}",
             f"nColumns={1 + len(traj.dof_names)}", "inDegrees=no", "endheader",
             "\t".join(("time",) + traj.dof_names)]
    lines += ["\t".join([f"{ti:.5f}"] + [f"{v:.8g}" for v in row]) for ti, row in zip(t, q)]
    write_text(path, "\n".join(lines) + "\n")


def write_channels_csv(path: Path, traj: Trajectory, *, world: int = 0) -> None:
    """All recorded channels of one world as CSV (one column per scalar channel)."""
    alive = traj.alive[world]
    cols: dict[str, np.ndarray] = {"time": traj.time[alive]}
    for i, n in enumerate(traj.dof_names):
        cols[f"{n}"] = traj.qpos[world, alive, i]
        cols[f"{n}_u"] = traj.qvel[world, alive, i]
    for f in ("excitation", "activation", "force", "fiber_length", "fiber_velocity"):
        for i, m in enumerate(traj.muscle_names):
            cols[f"{m}.{f}"] = getattr(traj, f)[world, alive, i]
    for j, foot in enumerate(("r", "l")):
        for a, ax in enumerate("xyz"):
            cols[f"grf_{foot}_{ax}"] = traj.grf[world, alive, j, a]
    for f in ("head_acc", "com_pos", "com_vel"):
        for a, ax in enumerate("xyz"):
            cols[f"{f}_{ax}"] = getattr(traj, f)[world, alive, a]
    for f in ("actuator_moment", "passive_moment"):
        for i, n in enumerate(traj.dof_names):
            cols[f"{n}.{f}"] = getattr(traj, f)[world, alive, i]
    for j, leg in enumerate(("r", "l")):
        cols[f"gait_state_{leg}"] = traj.gait_state[world, alive, j]
    buf = io.StringIO()
    w = csv.writer(buf)
    w.writerow(cols)
    for row in zip(*cols.values()):
        w.writerow([f"{v:.7g}" for v in row])
    write_text(path, buf.getvalue())


def open_resume(path: Path) -> tuple[dict, Path, LockstepCMA]:
    """The resolved scenario, its source path and the checkpoint of a run folder.

    The source path only names the scenario: the saved scenario.yaml is used.
    """
    folder = RunFolder(path)
    if not folder.path.is_dir():
        raise ResumeError(f"{path}: no such results folder")
    if not folder.scenario_file.is_file():
        raise ResumeError(f"{path}: not a gaitopt run folder (no scenario.yaml)")
    mapping = folder.read_scenario()
    return mapping, folder.source(), folder.read_checkpoint()


def convert_legacy_checkpoint(folder: Path) -> Path:
    """Rewrite a trusted `checkpoint.pkl` of an earlier gaitopt as `checkpoint.json`; its path.

    Unpickling runs whatever code the file names: the caller vouches for the file
    (`gaitopt convert-checkpoint --trusted`). The new file is read back and must encode
    to the same bytes before the pickle is removed.
    """
    old, new = folder / LEGACY_CHECKPOINT, RunFolder(folder).checkpoint_file
    if not old.is_file():
        raise ResumeError(f"{old}: no pickle checkpoint to convert")
    import pickle
    try:
        with open(old, "rb") as f:
            opt = pickle.load(f)  # noqa: S301 (trusted by the caller, see above)
    except Exception as e:  # noqa: BLE001 (any failure of a foreign pickle is the file's)
        raise ResumeError(f"{old}: unreadable pickle ({type(e).__name__}: {e})") from None
    if not isinstance(opt, LockstepCMA):
        raise ResumeError(f"{old}: not a gaitopt checkpoint")
    # written before ask/tell (always between generations) and before run folders kept no
    # machine paths: as `gaitopt.optimiser.state.loads` reads a version-1 checkpoint
    if not hasattr(opt, "asked"):
        opt.asked = {}
    opt.config = dataclasses.replace(opt.config, init_file="")
    data = opt.dumps()
    if loads(data, where=new).dumps() != data:
        raise ResumeError(f"{old}: the converted checkpoint does not read back identically")
    write_text(new, data)
    old.unlink()
    return new
