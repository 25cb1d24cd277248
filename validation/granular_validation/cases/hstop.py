"""The nonlocalHstop tutorial: a layer below the nonlocal fluidity's h_stop stops, one above
it flows; and what a layer of the nonlocal fluidity on the rough incline needs to start
flowing and to be told stopped or flowing, which the h_stop study
(:mod:`granular_validation.studies.hstop_study`) shares.

``granular-validate check hstop CASE`` (the tutorial's ``runValidation hstop``) classifies
the two layers of the tutorial, each run in its sub-case ``below/`` and ``above/``
(``granular-validate prepare layer CASE below|above`` makes one), from the flowing start
that ``granular-validate prepare flowing-start CASE`` writes (:func:`write_flowing_start`):
the linear law's local steady state, the Bagnold profile u(z) with I = (tan(theta) -
mus)/b and g = gammaDot/tan(theta), written into 0/U and 0/fluidity after setFields. A
layer is (:func:`classify`)

* ``stopped`` when its surface velocity has fallen to the viscosity cap's creep,
  u <= 2 u_creep (physics.bagnold.cap_creep_surface_velocity with etaMax), or below 1e-4
  of its start and is still falling;
* ``flowing`` when, above 1e-4 of its start, it settles (changes by less than 1 % over the
  last chunk of the run) or grows;

and the check fails when a layer does not do what its depth predicts (below h_stop
stops, above it flows). h_stop is the marginal stability of the fluidity equation
linearised about g = 0 with mu = tan(theta) (Kamrin & Henann, Soft Matter 2015):
h_stop = (pi/2) A d / sqrt(tan(theta) - mus) (physics.ngf.ngf_h_stop).
"""

from __future__ import annotations

import math
import re
import shutil
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..core import foamio, report
from ..core.caseinfo import read_case_settings
from ..physics.bagnold import bagnold_shear_rate, bagnold_surface_velocity, bagnold_velocity
from ..physics.ngf import ngf_b, ngf_h_stop
from .base import CaseValidation
from .inclined_plane import cap_creep

#: Stopped: the surface velocity at most this many times the cap's creep
STOPPED_CREEP = 2.0
#: Stopped: decayed below this fraction of the initial surface velocity, still falling;
#: flowing: settled (or growing) above it
STOPPED_DECAY = 1e-4
#: Flowing: settled to this relative change over the last chunk
FLOWING_SETTLED = 1e-2


def formula(settings: dict[str, float | str], theta_deg: float | None = None) -> float:
    """ngf_h_stop (kappa = pi/2) for a case's settings [m]."""
    theta = float(settings["theta"]) if theta_deg is None else theta_deg
    return float(ngf_h_stop(math.radians(theta), A=float(settings["A"]),
                            d=float(settings["d"]), mus=float(settings["mus"])))


def creep(settings: dict[str, float | str]) -> float:
    """The cap's creep surface velocity of the layer [m/s] (inclined_plane.cap_creep)."""
    return cap_creep(settings)


def relaxation_time(settings: dict[str, float | str]) -> float:
    """t0/(tan(theta) - mus): the time scale of the fluidity's growth or decay [s];
    a layer at h = h_stop (1 + delta) grows or decays at about 2 delta over it."""
    return float(settings["t0"]) / (math.tan(math.radians(float(settings["theta"])))
                                    - float(settings["mus"]))


def write_flowing_start(case: Path) -> None:
    """Write the linear law's local steady state into ``case/0``: the Bagnold velocity
    with I = (tan(theta) - mus)/b in the layer (the surface velocity in the air above)
    and g = gammaDot/tan(theta) (0 in the air), on the tutorial's uniform 1D mesh."""
    s = settings_with_depth(case)
    theta, h, d = math.radians(float(s["theta"])), float(s["h"]), float(s["d"])
    nz, n_air, nx = int(s["nz"]), int(s["nzAir"]), int(s["nx"])
    mus, b = float(s["mus"]), ngf_b(float(s["mus"]), float(s["mu2"]), float(s["I0"]))
    I = (math.tan(theta) - mus) / b
    prm = dict(h=h, theta=theta, d=d, rho_s=float(s["rhoS"]), phi=float(s["phi"]),
               g=float(s["g0"]), I_theta=I, rho_ambient=float(s["rhoAir"]))
    dz = h / nz
    z = (np.arange(nz) + 0.5) * dz
    u_layer = np.asarray(bagnold_velocity(z, **prm), dtype=float)
    gamma = np.asarray(bagnold_shear_rate(z, **prm), dtype=float)
    u_top = float(bagnold_surface_velocity(h, **{k: v for k, v in prm.items()
                                                 if k != "h"}))
    u = np.concatenate([u_layer, np.full(n_air, u_top)])
    g = np.concatenate([gamma / math.tan(theta), np.zeros(n_air)])
    # blockMesh numbers the cells of each block with x fastest: nx per layer
    ux = np.repeat(u, nx)
    write_internal_field(case / "0" / "U", "List<vector> " + f"{ux.size}("
                         + " ".join(f"({float(x)!r} 0 0)" for x in ux) + ")")
    gg = np.repeat(g, nx)
    write_internal_field(case / "0" / "fluidity", "List<scalar> " + f"{gg.size}("
                         + " ".join(repr(float(x)) for x in gg) + ")")


def write_internal_field(path: Path, values: str) -> None:
    """Replace the ``internalField`` entry of a field file by ``nonuniform values``
    (written as text: foamlib takes a list of 3 or 6 scalars for one vector or tensor)."""
    text, n = re.subn(r"^internalField\s+[^;]*;", f"internalField   nonuniform {values};",
                      path.read_text(), count=1, flags=re.MULTILINE)
    if n != 1:
        raise foamio.FoamOutputError(f"{path}: no internalField entry to replace")
    path.write_text(text)


def settings_with_depth(case: Path) -> dict[str, float | str]:
    """A case's caseSettings with its depth h: a layer of the nonlocalHstop tutorial has
    none, its system/layer names the entry (hBelow or hAbove, in units of h_stop)."""
    s = read_case_settings(case)
    if "h" not in s:
        match = re.search(r"^hOverHstop\s+\$(\w+)\s*;", (case / "system" / "layer").read_text(),
                          re.MULTILINE)
        if match is None:
            raise foamio.FoamOutputError(f"{case / 'system' / 'layer'}: no 'hOverHstop $KEY;'")
        s["h"] = layer_depth(s, match.group(1))
    return s


def surface_history(case: Path) -> tuple[np.ndarray, np.ndarray]:
    """Time and along-slope velocity of the top granular cell (the surfaceVelocity probe),
    its restarts joined (:func:`granular_validation.core.foamio.read_probe`)."""
    return foamio.read_probe(case, "surfaceVelocity", "U")


def classify(t: np.ndarray, u: np.ndarray, u_creep: float, chunk: float,
             final: bool = False) -> tuple[str, str] | None:
    """("stopped"|"flowing", reason) from a surface-velocity history, or None when the
    run must go on; ``final``: decide by the last chunk's trend if nothing else holds."""
    u_end, u0 = float(u[-1]), float(u[0])
    earlier = float(np.interp(t[-1] - chunk, t, u))
    falling = u_end < earlier
    if u_end <= STOPPED_CREEP * u_creep:
        return "stopped", f"u = {u_end / u_creep:.3g} u_creep"
    if falling and u_end <= STOPPED_DECAY * u0:
        return "stopped", f"decayed to {u_end / u0:.2e} u(0), falling"
    if u_end > STOPPED_DECAY * u0:
        change = abs(u_end - earlier) / u_end
        if change < FLOWING_SETTLED:
            return "flowing", f"settled at {u_end:.4g} m/s ({u_end / u0:.2e} u(0))"
        if not falling:
            return "flowing", f"growing, {u_end:.4g} m/s ({u_end / u0:.2e} u(0))"
    if final:
        return (("stopped", f"still falling at the end, {u_end / u0:.2e} u(0)")
                if falling else
                ("flowing", f"not falling at the end, {u_end / u0:.2e} u(0)"))
    return None


#: The tutorial's layers: sub-case folder and the caseSettings entry of its depth
LAYERS = {"below": "hBelow", "above": "hAbove"}


def layer_depth(settings: dict[str, float | str], key: str) -> float:
    """Depth [m] of a layer given in units of the formula's h_stop."""
    return float(settings[key]) * formula(settings)


def make_layer(case: Path, layer: str) -> Path:
    """The sub-case ``case/layer``: a copy of 0.orig, constant and system whose
    system/layer names the layer's depth (hBelow or hAbove of caseSettings), and whose
    system/caseSettings is a link to the case's (one set of settings for both layers)."""
    sub = case / layer
    sub.mkdir()
    for folder in ("0.orig", "constant", "system"):
        shutil.copytree(case / folder, sub / folder)
    settings = sub / "system" / "caseSettings"
    settings.unlink()
    settings.symlink_to(Path("..") / ".." / "system" / "caseSettings")
    path = sub / "system" / "layer"
    text, n = re.subn(r"^hOverHstop\s+\$\w+\s*;", f"hOverHstop      ${LAYERS[layer]};",
                      path.read_text(), flags=re.MULTILINE)
    if n != 1:
        raise foamio.FoamOutputError(f"{case / 'system' / 'layer'}: no 'hOverHstop $KEY;' line")
    path.write_text(text)
    return sub


@dataclass(frozen=True)
class Layers:
    """The two layers of a nonlocalHstop case: the case's settings and each layer's depth
    and surface-velocity history."""

    settings: dict[str, float | str]
    depths: dict[str, float]
    histories: dict[str, tuple[np.ndarray, np.ndarray]]


@dataclass(frozen=True)
class LayerState:
    """What a layer did, against what its depth predicts."""

    state: str
    reason: str
    expected: str
    u_creep: float


class HstopLayers(CaseValidation[Layers, dict[str, LayerState]]):
    """Each layer of the nonlocalHstop tutorial stopped or flowing, against its depth:
    below h_stop it stops, above it flows."""

    title = "Nonlocal fluidity: a layer below h_stop stops, one above flows"

    def read(self, case: Path) -> Layers:
        s = read_case_settings(case)
        return Layers(s, {layer: layer_depth(s, key) for layer, key in LAYERS.items()},
                      {layer: surface_history(case / layer) for layer in LAYERS})

    def evaluate(self, run: Layers) -> dict[str, LayerState]:
        s = run.settings
        chunk = max(0.5, 30.0 * relaxation_time(s))
        states = {}
        for layer, key in LAYERS.items():
            t, u = run.histories[layer]
            u_creep = creep({**s, "h": run.depths[layer]})
            decision = classify(t, u, u_creep, min(chunk, 0.5 * t[-1]), final=True)
            assert decision is not None
            expected = "stopped" if float(s[key]) < 1 else "flowing"
            states[layer] = LayerState(decision[0], decision[1], expected, u_creep)
        return states

    def checks(self, run: Layers, result: dict[str, LayerState]) -> list[report.Check]:
        return [report.Check(f"the layer {layer} h_stop {state.expected}",
                             state.state == state.expected)
                for layer, state in result.items()]

    def summary(self, run: Layers, result: dict[str, LayerState]) -> str:
        s = run.settings
        hs = formula(s)
        lines = [f"h_stop = (pi/2) A d/sqrt(tan(theta) - mus) = {hs * 1e3:.4g} mm = "
                 f"{hs / float(s['d']):.3g} d at theta = {float(s['theta']):g} deg"]
        for layer, key in LAYERS.items():
            t, u = run.histories[layer]
            r = result[layer]
            ok = r.state == r.expected
            lines.append(f"{layer}: h = {float(s[key]):g} h_stop = {run.depths[layer] * 1e3:.4g} "
                         f"mm: {r.state} ({r.reason}; u(surface) {u[0]:.3g} -> {u[-1]:.3g} m/s "
                         f"in {t[-1]:g} s, creep {r.u_creep:.2g} m/s)"
                         f"{'' if ok else f': expected {r.expected}'}")
        return "\n".join(lines)
