"""The scene of a gait, shared by the report's video, its filmstrip and `gaitopt view`.

`render_model` loads a result's model.xml through `mujoco.MjSpec` and adds what is
drawn only: a foot segment (a convex mesh over the heel and toe contact spheres, with
contype = conaffinity = 0 and no mass, so nothing about contact or dynamics changes) and a
ground grid texture; the qpos layout is the model's. `GaitPlayback` poses that model at any
time of a `Trajectory` (linear interpolation between samples), colours each muscle path
(the model's spatial tendon of the same name) by its activation through ``tendon_rgba``,
and draws ground reaction force vectors into a scene as user geoms: capsules from the
contact point, GRF_SCALE long per body weight (MuJoCo 4.0.1 draws an ``mjGEOM_ARROW``
connector at about half its length, measured against a box of known size, so the exact
capsule connector is used).

MuJoCo 4.0.1's own option (flags ``mjVIS_ACTUATOR`` and ``mjVIS_ACTIVATION``) leaves the
tendons grey and draws extra actuator geoms along them, blended from ``vis.rgba.actuator``
to ``actuatorpositive`` by ``data.act``. Setting ``tendon_rgba`` instead colours the paths
themselves straight from the trajectory's recorded activation, with nothing to keep in
sync in ``data.act`` or in each scene's option flags (video, filmstrip and viewer alike).
"""

from __future__ import annotations

from pathlib import Path

import mujoco
import numpy as np

from gaitopt.simulation.trajectory import Trajectory

__all__ = ["FRONT", "GRF_SCALE", "SIDE", "GaitPlayback", "muscle_rgba", "render_model"]

REST_RGBA = np.array([0.25, 0.35, 0.85, 1.0])
"""Muscle colour at activation 0 (blue); it blends linearly to ACTIVE_RGBA at 1."""
ACTIVE_RGBA = np.array([0.95, 0.10, 0.10, 1.0])
TENDON_WIDTH = 0.009  # [m], drawn muscle path radius (the model's 3 mm is hard to see)
BONE_RADIUS = 0.022  # [m], capsules of bodies that muscles cross are drawn this thin at most,
#                      so that the muscle paths around them are not hidden inside
GRF_SCALE = 0.6  # force vector length per body weight [m / BW]
GRF_RGBA = np.array([0.1, 0.85, 0.2, 1.0])
GRF_MIN_BW = 0.02  # forces below this fraction of body weight are not drawn
FOOT_RGBA = np.array([0.85, 0.8, 0.7, 1.0])
SIDE = {"azimuth": 90.0, "elevation": -6.0, "distance": 2.6}
"""Camera on the walker's right, looking left: forward (+x) is to the right of the image."""
FRONT = {"azimuth": 180.0, "elevation": -6.0, "distance": 2.8}
"""Camera ahead of the walker, looking back at it."""
LOOK_HEIGHT = 0.8  # [m], the cameras look at the pelvis x, y at this fixed height
LEGS = ("r", "l")  # the trajectory's GRF order: right (0), left (1)


def muscle_rgba(activation: np.ndarray) -> np.ndarray:
    """(N) activations -> (N x 4) colours, clipped to [0, 1] and blended blue -> red."""
    a = np.clip(np.asarray(activation, float), 0.0, 1.0)[:, None]
    return (1.0 - a) * REST_RGBA + a * ACTIVE_RGBA


def _foot_vertices(spheres: list[tuple[np.ndarray, float]]) -> np.ndarray:
    """Corners of a foot segment around the contact spheres (heel first), body frame."""
    heel, rh = spheres[0]
    toes = [p for p, _ in spheres[1:]]
    rt = min(r for _, r in spheres[1:])
    front = np.mean(toes, axis=0)
    fwd = front - heel
    fwd[2] = 0.0
    fwd /= np.linalg.norm(fwd)
    lat = np.array([-fwd[1], fwd[0], 0.0])
    sole = min(p[2] - r for p, r in spheres)
    half = max(abs(float(np.dot(p - front, lat))) for p in toes) + rt
    verts = []
    for s in (-1.0, 1.0):
        for p, up in ((heel - fwd * rh + s * lat * rh, 0.06), (heel + fwd * 0.06
                      + s * lat * 0.75 * half, 0.08)):
            verts += [[p[0], p[1], sole], [p[0], p[1], sole + up]]
        p = front + fwd * rt + s * lat * half
        verts += [[p[0], p[1], sole], [p[0], p[1], sole + 0.025]]
    return np.array(verts)


def render_model(model_path: str | Path | None = None, *, xml: str | None = None,
                 width: int = 640, height: int = 480) -> mujoco.MjModel:
    """The model at ``model_path`` (or MJCF text ``xml``) plus visual-only feet and a grid."""
    spec = (mujoco.MjSpec.from_string(xml) if xml is not None
            else mujoco.MjSpec.from_file(str(model_path)))
    for leg in LEGS:
        body = spec.body(f"calcn_{leg}")
        if body is None:
            continue
        spheres = [(np.array(g.pos), float(g.size[0])) for g in body.geoms
                   if g.type == mujoco.mjtGeom.mjGEOM_SPHERE and g.contype != 0]
        if len(spheres) < 3:
            continue
        spheres.sort(key=lambda s: s[0][0])  # heel is the hindmost sphere
        spec.add_mesh(name=f"gaitopt_foot_{leg}", uservert=_foot_vertices(spheres).ravel())
        body.add_geom(name=f"gaitopt_foot_{leg}", type=mujoco.mjtGeom.mjGEOM_MESH,
                      meshname=f"gaitopt_foot_{leg}", contype=0, conaffinity=0, group=1,
                      mass=0.0, rgba=FOOT_RGBA)
    spec.add_texture(name="gaitopt_grid", type=mujoco.mjtTexture.mjTEXTURE_2D,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_CHECKER,
                     mark=mujoco.mjtMark.mjMARK_EDGE, rgb1=[0.32, 0.36, 0.42],
                     rgb2=[0.36, 0.40, 0.46], markrgb=[0.85, 0.85, 0.85], width=512,
                     height=512)
    mat = spec.add_material(name="gaitopt_grid", texrepeat=[2.0, 2.0], texuniform=True)
    mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = "gaitopt_grid"
    for g in spec.geoms:
        if g.type == mujoco.mjtGeom.mjGEOM_PLANE:
            g.material = "gaitopt_grid"  # 0.5 m checker squares with white edges
    spec.add_texture(name="gaitopt_sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX,
                     builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT, rgb1=[0.55, 0.65, 0.8],
                     rgb2=[0.1, 0.12, 0.18], width=256, height=256)
    model = spec.compile()
    model.tendon_width[:] = TENDON_WIDTH
    site_bodies = set(model.site_bodyid[model.wrap_objid[model.wrap_type ==
                                                         mujoco.mjtWrap.mjWRAP_SITE]])
    for g in range(model.ngeom):
        if (model.geom_type[g] == mujoco.mjtGeom.mjGEOM_CAPSULE and model.geom_group[g] == 1
                and model.geom_bodyid[g] in site_bodies):
            model.geom_size[g, 0] = min(model.geom_size[g, 0], BONE_RADIUS)
    model.vis.quality.shadowsize = 2048
    model.vis.global_.offwidth = max(model.vis.global_.offwidth, width)
    model.vis.global_.offheight = max(model.vis.global_.offheight, height)
    return model


class GaitPlayback:
    """Poses ``model`` at time t of world 0 of ``traj``: coordinates, muscle colours, GRF."""

    def __init__(self, model: mujoco.MjModel, traj: Trajectory) -> None:
        if traj.qpos.shape[-1] != model.nq:
            raise ValueError(f"model has nq = {model.nq}, the trajectory "
                             f"{traj.qpos.shape[-1]} coordinates")
        self.model, self.traj = model, traj
        self.data = mujoco.MjData(model)
        self.tendons = np.array([mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_TENDON, n)
                                 for n in traj.muscle_names])
        self.pelvis = max(mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "pelvis"),
                          min(1, model.nbody - 1))
        self.feet = []  # per leg: ids of the contact geoms of calcn_<leg>
        for leg in LEGS:
            b = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, f"calcn_{leg}")
            self.feet.append([g for g in range(model.ngeom) if b >= 0 and
                              model.geom_bodyid[g] == b and model.geom_contype[g] != 0])
        alive = np.asarray(traj.alive[0], bool)
        self.t_start = float(traj.time[0])
        self.t_end = float(traj.time[alive][-1]) if alive.any() else self.t_start
        self.grf = np.zeros((2, 3))

    def _sample(self, field: np.ndarray, t: float) -> np.ndarray:
        time = self.traj.time
        i = int(np.clip(np.searchsorted(time, t) - 1, 0, len(time) - 2))
        w = float(np.clip((t - time[i]) / (time[i + 1] - time[i]), 0.0, 1.0))
        return (1.0 - w) * field[0, i] + w * field[0, i + 1]

    def pose(self, t: float) -> None:
        """Set coordinates, tendon paths and muscle colours at time ``t`` [s]."""
        t = float(np.clip(t, self.t_start, self.t_end))
        self.data.qpos[:] = self._sample(self.traj.qpos, t)
        mujoco.mj_fwdPosition(self.model, self.data)
        known = self.tendons >= 0
        act = self._sample(self.traj.activation, t)
        self.model.tendon_rgba[self.tendons[known]] = muscle_rgba(act[known])
        self.grf = self._sample(self.traj.grf, t)

    def camera(self, view: dict[str, float], cam: mujoco.MjvCamera | None = None
               ) -> mujoco.MjvCamera:
        """A free camera ``view`` (SIDE or FRONT) looking at the pelvis."""
        cam = cam or mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        x, y = self.data.xpos[self.pelvis][:2]
        cam.lookat[:] = (x, y, view.get("height", LOOK_HEIGHT))
        cam.azimuth, cam.elevation, cam.distance = view["azimuth"], view["elevation"], \
            view["distance"]
        return cam

    def add_grf(self, scene: mujoco.MjvScene) -> int:
        """Append one force vector per loaded foot to ``scene``, from its contact point."""
        bw = self.traj.body_weight
        added = 0
        for leg, geoms in enumerate(self.feet):
            f = self.grf[leg]
            if not geoms or np.linalg.norm(f) < GRF_MIN_BW * bw or scene.ngeom >= scene.maxgeom:
                continue
            pos = self.data.geom_xpos[geoms]
            gap = pos[:, 2] - self.model.geom_size[geoms, 0]
            touch = gap < gap.min() + 0.005  # the spheres in contact (or the lowest one)
            start = np.array([*pos[touch, :2].mean(axis=0), 0.0])
            geom = scene.geoms[scene.ngeom]
            mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, np.zeros(3), np.zeros(3),
                                np.eye(3).ravel(), GRF_RGBA.astype(np.float32))
            mujoco.mjv_connector(geom, mujoco.mjtGeom.mjGEOM_CAPSULE, 0.012, start,
                                 start + f * (GRF_SCALE / bw))
            geom.category = mujoco.mjtCatBit.mjCAT_DECOR
            scene.ngeom += 1
            added += 1
        return added
