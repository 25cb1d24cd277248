"""Running the LIGGGHTS cases of ``tutorials/dem`` and reducing them to continuum numbers.

Three cases, each an input deck pair (``in.prepare``, then ``in.shear`` or ``in.flow``
chunk after chunk) with its parameters in ``settings.lmp`` and the grains' in
``tutorials/dem/grains.lmp``:

* ``planeShear``: grains between two rough walls of glued grains, no gravity, the top
  wall moving at an imposed speed under an imposed normal stress P;
* ``inclinedPlane``: a periodic layer on a rough base of glued grains, gravity tilted by
  the angle theta;
* ``channel``: the same layer between two flat frictional side walls, periodic along the
  flow only, reduced to its cross-section (:func:`channel_section`,
  :mod:`granular_validation.dem.cross_section`).

A run is a sequence of chunks, each a LIGGGHTS process started from the latest restart
(``restart/<stage>.<step>.restart``; a killed run resumes from there).  After each chunk
the wall-force (plane shear) or flow-rate (inclined plane) series is tested for the
steady state: the means of the two halves of a trailing window agree within twice their
combined block-averaged standard error plus a small tolerance (:func:`steady_window`).
The run stops once the steady window is long enough to average; the coarse-grained
profiles (:mod:`granular_validation.dem.coarse_graining`) are then taken over that window.

Definitions used throughout (``z`` the normal, ``x`` the flow direction):

* stresses are the kernel-coarse-grained kinetic plus contact stress (tension positive),
  ``P = -sigma_zz`` the normal stress and ``tau = sigma_xz`` the shear stress, so
  ``mu = tau / P`` (da Cruz et al., Phys. Rev. E 72, 021309, 2005);
* ``I = gammaDot d / sqrt(P / rho_s)``, ``d`` the mean (number) diameter, ``rho_s`` the
  grain density, ``gammaDot = du_x/dz``;
* ``phi`` the coarse-grained solid fraction.
"""

from __future__ import annotations

import json
import math
import os
import re
import shutil
import subprocess
import time
import warnings
from concurrent.futures import ProcessPoolExecutor, as_completed
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Callable, Iterable, Mapping, Sequence

import numpy as np
import numpy.typing as npt
import pandas as pd

from ..core import paths
from . import calibration, coarse_graining as cg, cross_section

FloatArray = npt.NDArray[np.float64]
PathLike = str | os.PathLike[str]

#: The tutorials folder of the DEM cases
DEM_TUTORIALS = paths.DEM_TUTORIALS_DIR

#: Columns of ``compute pair/gran/local pos id force`` (LIGGGHTS 3.8: both centres,
#: remapped into the box, the two ids, a periodic flag, the force on the first particle)
CONTACT_COLUMNS = {
    "x1": "c_contacts[1]", "y1": "c_contacts[2]", "z1": "c_contacts[3]",
    "x2": "c_contacts[4]", "y2": "c_contacts[5]", "z2": "c_contacts[6]",
    "id1": "c_contacts[7]", "id2": "c_contacts[8]",
    "fx": "c_contacts[10]", "fy": "c_contacts[11]", "fz": "c_contacts[12]",
}

#: Atom type of the glued wall and base grains
WALL_TYPE = 2


class DemError(RuntimeError):
    """A DEM run that failed; the message names the case, the deck and the log."""


# ---------------------------------------------------------------------------------------
# Settings
# ---------------------------------------------------------------------------------------

_VARIABLE = re.compile(r"^\s*variable\s+(\w+)\s+index\s+(\S+)")


def read_settings(path: PathLike) -> dict[str, str]:
    """The ``variable NAME index VALUE`` lines of a LIGGGHTS settings file."""
    p = Path(path)
    out: dict[str, str] = {}
    for line in p.read_text().splitlines():
        m = _VARIABLE.match(line)
        if m:
            out[m.group(1)] = m.group(2)
    if not out:
        raise DemError(f"{p}: no 'variable NAME index VALUE' line")
    return out


@dataclass
class DemCase:
    """A DEM case folder with its settings and the overrides passed with ``-var``."""

    path: Path
    overrides: dict[str, str] = field(default_factory=dict)

    def __post_init__(self) -> None:
        self.path = Path(self.path).resolve()
        if not (self.path / "settings.lmp").is_file():
            raise DemError(f"{self.path}: no settings.lmp (not a DEM case)")
        grains = self.path.parent / "grains.lmp"
        if not grains.is_file():
            raise DemError(f"{self.path}: no ../grains.lmp beside the case")
        known = {**read_settings(grains), **read_settings(self.path / "settings.lmp")}
        unknown = sorted(set(self.overrides) - set(known))
        if unknown:
            raise DemError(f"{self.path}: unknown setting(s) {unknown}; the settings are "
                           f"{sorted(known)} (grains.lmp and settings.lmp)")
        self.overrides = {k: str(v) for k, v in self.overrides.items()}

    @property
    def settings(self) -> dict[str, float]:
        """Every numeric setting, overrides applied."""
        raw = {**read_settings(self.path.parent / "grains.lmp"),
               **read_settings(self.path / "settings.lmp"), **self.overrides}
        out = {}
        for k, v in raw.items():
            try:
                out[k] = float(v)
            except ValueError as exc:
                raise DemError(f"{self.path}: setting {k} = {v!r} is not a number") from exc
        return out


def copy_case(template: PathLike, target: PathLike) -> Path:
    """A copy of a DEM tutorial (decks and settings, not its results), with the shared
    ``grains.lmp`` and ``contactModel.lmp`` beside it, as the decks include them from
    ``..``."""
    src, dst = Path(template).resolve(), Path(target).resolve()
    dst.mkdir(parents=True, exist_ok=True)
    for name in ("grains.lmp", "contactModel.lmp"):
        if not (dst.parent / name).exists():
            # copied under a temporary name and renamed: two study workers may copy
            # at once, and neither may read a half-written file
            tmp = dst.parent / f".{name}.{os.getpid()}"
            shutil.copy2(src.parent / name, tmp)
            os.replace(tmp, dst.parent / name)
    for f in src.iterdir():
        if f.is_file() and (f.name.startswith("in.") or f.name == "settings.lmp"):
            shutil.copy2(f, dst / f.name)
    return dst


# ---------------------------------------------------------------------------------------
# Contact stiffness in the rigid limit
# ---------------------------------------------------------------------------------------

def hertz_stiffness_number(E: float, nu: float, P: float, d: float) -> float:
    """``kn / (P d)`` for two grains of diameter ``d`` pressed together by ``F = P d^2``.

    Hertz: ``F = 4/3 E* sqrt(R*) delta^(3/2)`` with ``E* = E / (2 (1 - nu^2))`` and
    ``R* = d/4``; the tangent stiffness ``kn = dF/d(delta) = 2 E* sqrt(R* delta)``, so
    ``kn / (P d) = (3/2)^(1/3) (E*/P)^(2/3)``.  The rigid limit asks ``>= 1e4``
    (da Cruz et al. 2005 use ``kappa = kn/(P d)`` for linear springs).
    """
    if min(E, P, d) <= 0 or not 0 <= nu < 0.5:
        raise ValueError("E, P, d must be positive and 0 <= nu < 0.5")
    e_star = E / (2.0 * (1.0 - nu * nu))
    return (1.5 ** (1.0 / 3.0)) * (e_star / P) ** (2.0 / 3.0)


def hertz_contact_time(E: float, nu: float, rho: float, d: float, P: float) -> float:
    """Duration ``pi sqrt(m*/kn)`` of a contact of two grains of diameter ``d`` at the
    stiffness :func:`hertz_stiffness_number` gives at the pressure ``P``."""
    m_star = rho * math.pi * d ** 3 / 12.0
    kn = hertz_stiffness_number(E, nu, P, d) * P * d
    return math.pi * math.sqrt(m_star / kn)


# ---------------------------------------------------------------------------------------
# Running LIGGGHTS
# ---------------------------------------------------------------------------------------

def liggghts_command(nprocs: int = 1) -> list[str]:
    """``liggghts`` (serial) or ``mpirun -np N liggghts`` (OpenFOAM's MPI, as root too)."""
    exe = shutil.which("liggghts")
    if exe is None:
        raise DemError("liggghts is not installed: run scripts/install-dependencies")
    if nprocs <= 1:
        return [exe]
    return ["mpirun", "-np", str(nprocs), "--oversubscribe", exe]


def run_deck(case: DemCase, deck: str, log: str, variables: Mapping[str, str] | None = None,
             nprocs: int = 1) -> Path:
    """Run one deck of the case; raise :class:`DemError` with the log's error line."""
    # The screen output is captured, not switched off: LIGGGHTS 3.8 writes to it
    # unconditionally in places (fix insert/pack) and crashes with -screen none
    args = liggghts_command(nprocs) + ["-in", deck, "-log", log, "-echo", "none", "-nocite"]
    for k, v in {**case.overrides, **(variables or {})}.items():
        args += ["-var", k, str(v)]
    env = dict(os.environ, OMPI_ALLOW_RUN_AS_ROOT="1", OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1",
               OMPI_MCA_rmaps_base_oversubscribe="1")
    proc = subprocess.run(args, cwd=case.path, env=env, capture_output=True, text=True)
    log_path = case.path / log
    text = log_path.read_text(errors="replace") if log_path.exists() else ""
    errors = [ln for ln in (text + proc.stdout + proc.stderr).splitlines()
              if ln.startswith("ERROR")]
    if proc.returncode != 0 or errors:
        msg = errors[0] if errors else (proc.stderr.strip().splitlines() or ["no output"])[-1]
        raise DemError(f"{case.path}: {deck} failed (exit {proc.returncode}): {msg}; "
                       f"see {log_path}")
    return log_path


def restarts(case: DemCase, stage: str) -> list[tuple[int, Path]]:
    """The ``restart/<stage>.<step>.restart`` files, oldest first."""
    out = []
    for p in (case.path / "restart").glob(f"{stage}.*.restart"):
        m = re.fullmatch(rf"{re.escape(stage)}\.(\d+)\.restart", p.name)
        if m:
            out.append((int(m.group(1)), p))
    return sorted(out)


def prepare(case: DemCase, nprocs: int = 1) -> Path:
    """Run ``in.prepare`` unless ``restart/prepared.restart`` exists."""
    done = case.path / "restart" / "prepared.restart"
    if not done.exists():
        run_deck(case, "in.prepare", "log.prepare", nprocs=nprocs)
        if not done.exists():
            raise DemError(f"{case.path}: in.prepare wrote no {done}")
    return done


def run_chunk(case: DemCase, deck: str, stage: str, nprocs: int = 1) -> int:
    """One chunk of ``deck`` from the latest ``stage`` restart (or the prepared state);
    returns the number of chunks run so far."""
    done = restarts(case, stage)
    start = done[-1][1] if done else case.path / "restart" / "prepared.restart"
    n = len(done)
    run_deck(case, deck, f"log.{stage}.{n:03d}",
             {"restartFile": str(start.relative_to(case.path)),
              "firstChunk": "1" if n == 0 else "0"}, nprocs=nprocs)
    if len(restarts(case, stage)) != n + 1:
        raise DemError(f"{case.path}: chunk {n} of {deck} wrote no restart")
    return n + 1


def loop_time(case: DemCase) -> float:
    """Seconds LIGGGHTS spent in its run loops over every log of the case (times the
    ranks of each run: the CPU time the case cost)."""
    total = 0.0
    for log in case.path.glob("log.*"):
        for m in re.finditer(r"Loop time of ([0-9.eE+-]+) on (\d+) procs",
                             log.read_text(errors="replace")):
            total += float(m.group(1)) * int(m.group(2))
    return total


def clean(case: DemCase) -> None:
    """Remove every result of the case (restarts, series, dumps, logs)."""
    for name in ("restart", "series", "dump", "post"):
        shutil.rmtree(case.path / name, ignore_errors=True)
    for p in case.path.glob("log.*"):
        p.unlink()


# ---------------------------------------------------------------------------------------
# Time series and the steady state
# ---------------------------------------------------------------------------------------

def read_series(case: DemCase) -> pd.DataFrame:
    """Every ``series/series.<step>.dat`` (``fix ave/time`` files, one a chunk) joined in
    step order, a restarted chunk's repeated steps dropped."""
    frames = []
    for p in sorted((case.path / "series").glob("series.*.dat"),
                    key=lambda q: int(q.name.split(".")[1])):
        header: list[str] | None = None
        rows = []
        for line in p.read_text().splitlines():
            if line.startswith("#"):
                words = line[1:].split()
                if words and words[0] == "TimeStep":
                    header = ["step"] + [w.split("_", 1)[-1] for w in words[1:]]
                continue
            if line.strip():
                rows.append([float(w) for w in line.split()])
        if header is None:
            raise DemError(f"{p}: no '# TimeStep ...' header")
        if rows:
            frames.append(pd.DataFrame(rows, columns=header))
    if not frames:
        return pd.DataFrame()
    s = pd.concat(frames, ignore_index=True)
    return s.drop_duplicates("step", keep="last").sort_values("step").reset_index(drop=True)


@dataclass
class SteadyTest:
    """The trailing-window test of one series."""

    name: str
    first_half: float
    second_half: float
    allowed: float
    resolution: float = math.inf    # largest allowed difference the test may have

    @property
    def passed(self) -> bool:
        resolved = self.allowed <= self.resolution * abs(0.5 * (self.first_half
                                                                + self.second_half))
        return resolved and abs(self.second_half - self.first_half) <= self.allowed


def halves_test(name: str, values: npt.ArrayLike, abs_tol: float,
                resolution: float = math.inf) -> SteadyTest:
    """Means of the two halves of ``values`` and the allowed difference: twice their
    combined standard error (5 blocks each) plus ``abs_tol``. With ``resolution``, the
    test fails when that allowance exceeds ``resolution`` times the mean: a noisy,
    slowly decaying series (a layer coming to rest) is not called steady."""
    v = np.asarray(values, dtype=float)
    if v.size < 20:
        raise ValueError(f"{name}: {v.size} samples are too few for the steady test (20)")
    half = v.size // 2
    m1, s1 = calibration.block_average(v[:half], 5)
    m2, s2 = calibration.block_average(v[half:], 5)
    return SteadyTest(name, m1, m2, 2.0 * math.hypot(s1, s2) + abs_tol, resolution)


def steady_window(x: npt.ArrayLike,
                  series: Mapping[str, tuple[npt.ArrayLike, float] | tuple[npt.ArrayLike, float, float]],
                  window: float, minimum: float) -> tuple[bool, list[SteadyTest]]:
    """Whether every series is steady over the trailing ``window`` of ``x``.

    ``series`` maps a name to ``(values, abs_tol)`` or ``(values, abs_tol, resolution)``
    (:func:`halves_test`); nothing is steady before ``x >= minimum``.
    """
    xs = np.asarray(x, dtype=float)
    if xs.size == 0 or xs[-1] < max(minimum, window):
        return False, []
    sel = xs >= xs[-1] - window
    tests = [halves_test(n, np.asarray(spec[0], dtype=float)[sel], *spec[1:])
             for n, spec in series.items()]
    return all(t.passed for t in tests), tests


# ---------------------------------------------------------------------------------------
# Dumps
# ---------------------------------------------------------------------------------------

def dump_steps(case: DemCase) -> list[int]:
    """Steps with both an atom and a contact dump, in order."""
    def steps(kind: str) -> set[int]:
        return {int(p.name.split(".")[1]) for p in (case.path / "dump").glob(f"{kind}.*.txt")}
    return sorted(steps("atoms") & steps("contacts"))


def frame(case: DemCase, step: int) -> tuple[cg.DumpFrame, cg.DumpFrame]:
    """The atom and contact frames of one dumped step."""
    atoms = cg.read_atom_dump(case.path / "dump" / f"atoms.{step}.txt")
    contacts = cg.read_local_dump(case.path / "dump" / f"contacts.{step}.txt",
                                  CONTACT_COLUMNS)
    if len(atoms) != 1 or len(contacts) != 1:
        raise DemError(f"{case.path}: step {step}: expected one frame per dump file")
    return atoms[0], contacts[0]


def contacts_with_glued_as_walls(atoms: cg.DumpFrame, contacts: cg.DumpFrame
                                 ) -> tuple[FloatArray, FloatArray, FloatArray]:
    """``(x_i, x_j, f)`` of the contacts that involve a moving grain, where a glued grain
    counts as a wall: ``x_i`` is the moving grain, ``x_j`` the contact point (on the line
    of centres, ``r_j - delta/2`` from the glued grain's centre), ``f`` the force on the
    moving grain.  Integrated over z, the contact stress of these branches is then
    ``-sum_i sum_c f_c (x) (x_i - x_c) / A`` over the moving grains, whose antisymmetric
    part is their total torque: zero in equilibrium (the symmetry test)."""
    x_i, x_j, f = cg.contact_arrays(contacts, atoms)
    table = atoms.data.set_index("id")
    id1 = contacts.data["id1"].to_numpy(np.int64)
    id2 = contacts.data["id2"].to_numpy(np.int64)
    t1 = table.loc[id1, "type"].to_numpy()
    t2 = table.loc[id2, "type"].to_numpy()
    r1 = table.loc[id1, "radius"].to_numpy(float)
    r2 = table.loc[id2, "radius"].to_numpy(float)
    keep = ~((t1 == WALL_TYPE) & (t2 == WALL_TYPE))
    swap = (t1 == WALL_TYPE) & keep
    xi, xj, ff = x_i.copy(), x_j.copy(), f.copy()
    xi[swap], xj[swap], ff[swap] = x_j[swap], x_i[swap], -f[swap]
    r_glued = np.where(swap, r1, r2)
    r_moving = np.where(swap, r2, r1)
    glued = keep & ((t1 == WALL_TYPE) | (t2 == WALL_TYPE))
    branch = cg.branch_vectors(xi, xj, atoms.box_lengths)
    dist = np.linalg.norm(branch, axis=1)
    unit = branch / dist[:, None]
    delta = r_glued + r_moving - dist
    point = xi - branch + unit * (r_glued - 0.5 * delta)[:, None]
    xj[glued] = point[glued]
    return xi[keep], xj[keep], ff[keep]


def coulomb_capped(x_i: FloatArray, x_j: FloatArray, f: FloatArray, mu_p: float,
                   box_lengths: Sequence[float | None]) -> FloatArray:
    """The contact forces with their tangential part capped at ``mu_p |f_n|``.

    LIGGGHTS 3.8's ``compute pair/gran/local`` reports tangential forces above the cap for
    a quarter of the contacts of a flowing layer, some by tens of times the grain's weight,
    and the grains' force balance fails with them. Its tangential model caps the elastic
    part of a sliding contact at mu_p |F_n| and adds the damping -gamma_t v_t only to
    sticking ones; the output's second evaluation of the contacts appears to add that
    damping to contacts that slid. The cap restores the sliding contacts; it also cuts the
    damping of a sticking contact whose elastic plus damping force exceeds the cap, which
    LIGGGHTS allows (doc/validation.md: the high-I plane shear). The normal is the line
    of centres (spheres)."""
    branch = cg.branch_vectors(x_i, x_j, box_lengths)
    unit = branch / np.linalg.norm(branch, axis=1)[:, None]
    fn = np.einsum("ij,ij->i", f, unit)
    ft = f - fn[:, None] * unit
    ftm = np.linalg.norm(ft, axis=1)
    cap = mu_p * np.abs(fn)
    scale = np.where(ftm > cap, cap / np.where(ftm > 0, ftm, 1.0), 1.0)
    return fn[:, None] * unit + ft * scale[:, None]


def frame_profiles(case: DemCase, atoms: cg.DumpFrame, contacts: cg.DumpFrame,
                   z: npt.ArrayLike, kernel: cg.Kernel) -> cg.Profiles:
    """The coarse-grained profiles of one frame: the glued grains carry no mass but their
    contacts count (along the whole branch), tangential forces Coulomb-capped
    (:func:`coulomb_capped`)."""
    x_i, x_j, f = cg.contact_arrays(contacts, atoms)
    f = coulomb_capped(x_i, x_j, f, case.settings["mup"], atoms.box_lengths)
    moving = atoms.data[atoms.data["type"] != WALL_TYPE]
    return cg.coarse_grain(z, moving[["x", "y", "z"]].to_numpy(float),
                           moving[["vx", "vy", "vz"]].to_numpy(float),
                           moving["mass"].to_numpy(float), moving["radius"].to_numpy(float),
                           atoms.area, kernel, contact_x_i=x_i, contact_x_j=x_j,
                           contact_forces=f, box_lengths=atoms.box_lengths)


def profiles_of_steps(case: DemCase, steps: Iterable[int], z: npt.ArrayLike,
                      width: float) -> list[cg.Profiles]:
    """The coarse-grained profiles (Gaussian kernel of width ``width``) of each step
    (:func:`frame_profiles`)."""
    kernel = cg.make_kernel("gaussian", width)
    return [frame_profiles(case, *frame(case, s), z, kernel) for s in steps]


def wall_planes(atoms: cg.DumpFrame) -> tuple[float, float]:
    """Mean heights of the bottom and the top wall's glued grains (plane shear): the two
    groups either side of the widest gap between glued grains' heights."""
    z = np.sort(atoms.data.loc[atoms.data["type"] == WALL_TYPE, "z"].to_numpy(float))
    if z.size < 2:
        raise DemError(f"{atoms.path}: fewer than two glued grains")
    split = z[int(np.argmax(np.diff(z)))]
    return float(z[z <= split].mean()), float(z[z > split].mean())


def base_level(atoms: cg.DumpFrame) -> float:
    """Level of the rough base: the mean height of the glued grains' tops (the highest
    top lies about half a diameter above it)."""
    w = atoms.data[atoms.data["type"] == WALL_TYPE]
    if w.empty:
        raise DemError(f"{atoms.path}: no glued base grains (type {WALL_TYPE})")
    return float((w["z"] + w["radius"]).mean())


# ---------------------------------------------------------------------------------------
# Plane shear
# ---------------------------------------------------------------------------------------

@dataclass
class ShearPoint:
    """One plane-shear run reduced to bulk numbers (mean and standard error)."""

    I_nominal: float
    I: float
    I_err: float
    mu: float
    mu_err: float
    phi: float
    phi_err: float
    P: float
    mu_wall: float
    mu_wall_err: float
    strain_total: float
    strain_averaged: float
    steady: bool
    n_frames: int
    normal_stress_difference: float = math.nan   # (sigma_xx - sigma_zz) / P

    def row(self) -> dict[str, float | bool | int]:
        return dict(self.__dict__)


def shear_rate(case: DemCase) -> float:
    """The wall-speed shear rate ``I sqrt(P/rho)/d`` the deck imposes (over ``H``)."""
    s = case.settings
    return s["I"] * math.sqrt(s["P"] / s["rho"]) / s["d"]


def shear_series(case: DemCase) -> pd.DataFrame:
    """The wall series with its strain ``gammaDot t`` and ``mu_wall = tau / P``, ``P`` the
    imposed normal stress (the grains' mean normal force on the top wall equals it in
    the steady state; a sample's is too noisy to divide by)."""
    s = read_series(case)
    if s.empty:
        return s
    s["strain"] = s["time"] * shear_rate(case)
    s["mu_wall"] = s["tau"] / case.settings["P"]
    return s


def _shear_steady(case: DemCase, s: pd.DataFrame, window: float, minimum: float
                  ) -> tuple[bool, list[SteadyTest]]:
    """The steady test of the wall series ``s`` (:func:`shear_series`)."""
    if s.empty:
        return False, []
    H = case.settings["H"] * case.settings["d"]
    return steady_window(s["strain"], {"mu_wall": (s["mu_wall"], 0.005),
                                       "gap": (s["gap"], 1e-3 * H)}, window, minimum)


def run_plane_shear(case: DemCase, window: float = 1.0, minimum: float = 1.0,
                    max_strain: float = 8.0, nprocs: int = 1,
                    progress: Callable[[str], object] = print) -> tuple[bool, float]:
    """Prepare and shear until the wall series are steady over ``window`` of strain
    (after at least ``minimum``), or ``max_strain``; returns (steady, strain)."""
    prepare(case, nprocs)
    while True:
        s = shear_series(case)
        steady, tests = _shear_steady(case, s, window, minimum)
        strain = float(s["strain"].iloc[-1]) if not s.empty else 0.0
        if steady or strain >= max_strain:
            progress(f"{case.path.name}: strain {strain:.2f}, "
                     f"{'steady' if steady else 'NOT steady'} "
                     + ", ".join(f"{t.name} {t.first_half:.4g}->{t.second_half:.4g}"
                                 for t in tests))
            return steady, strain
        run_chunk(case, "in.shear", "shear", nprocs)


def plane_shear_point(case: DemCase, window: float = 1.0, bulk_margin: float = 5.0,
                      width: float = 0.5, n_blocks: int = 5) -> ShearPoint:
    """Bulk mu, I, phi of a run: profiles of the frames in the last ``window`` of strain,
    bulk = at least ``bulk_margin`` d from both walls' mean planes."""
    s = case.settings
    d, rho = s["d"], s["rho"]
    series = shear_series(case)
    if series.empty:
        raise DemError(f"{case.path}: no series: run the case first")
    rate = shear_rate(case)
    end = float(series["strain"].iloc[-1])
    t0 = (end - window) / rate
    dt = s["dt"]
    steps = [st for st in dump_steps(case) if st * dt >= t0 - 1e-12]
    if len(steps) < n_blocks:
        raise DemError(f"{case.path}: {len(steps)} dumped frames in the averaging window, "
                       f"need {n_blocks}")
    first, _ = frame(case, steps[0])
    lo, hi = wall_planes(first)
    z = np.linspace(lo, hi, int(round((hi - lo) / (0.25 * d))) + 1)
    bulk = (z >= lo + bulk_margin * d) & (z <= hi - bulk_margin * d)
    if bulk.sum() < 4:
        raise DemError(f"{case.path}: the gap {(hi - lo) / d:.1f} d leaves no bulk "
                       f"{bulk_margin} d from the walls")
    values: dict[str, list[float]] = {k: [] for k in ("I", "mu", "phi", "P", "N1")}
    for p in profiles_of_steps(case, steps, z, width * d):
        zb = p.z[bulk]
        slope = np.polyfit(zb, p.velocity[bulk, 0], 1)[0]
        sig = p.stress
        P = -float(np.mean(sig[bulk, 2, 2]))
        tau = float(np.mean(sig[bulk, 0, 2]))
        values["P"].append(P)
        values["mu"].append(tau / P)
        values["I"].append(slope * d / math.sqrt(P / rho))
        values["phi"].append(float(np.mean(p.solid_fraction[bulk])))
        values["N1"].append(float(np.mean(sig[bulk, 0, 0] - sig[bulk, 2, 2])) / P)
    stats = {k: calibration.block_average(v, n_blocks) for k, v in values.items()}
    win = series[series["strain"] >= end - window]
    mw = calibration.block_average(win["mu_wall"], n_blocks)
    steady, _ = _shear_steady(case, series, window, 0.0)
    return ShearPoint(I_nominal=s["I"], I=stats["I"][0], I_err=stats["I"][1],
                      mu=stats["mu"][0], mu_err=stats["mu"][1],
                      phi=stats["phi"][0], phi_err=stats["phi"][1], P=stats["P"][0],
                      mu_wall=mw[0], mu_wall_err=mw[1], strain_total=end,
                      strain_averaged=window, steady=steady, n_frames=len(steps),
                      normal_stress_difference=stats["N1"][0])


# ---------------------------------------------------------------------------------------
# Inclined plane
# ---------------------------------------------------------------------------------------

def time_scale(case: DemCase) -> float:
    """``sqrt(d/g)``."""
    s = case.settings
    return math.sqrt(s["d"] / s["g"])


def incline_series(case: DemCase) -> pd.DataFrame:
    """The layer series with the time in units of ``sqrt(d/g)``."""
    s = read_series(case)
    if s.empty:
        return s
    s["t_star"] = s["time"] / time_scale(case)
    return s


def _at_final_angle(case: DemCase, s: pd.DataFrame) -> pd.DataFrame:
    """The samples of the layer series ``s`` taken at the final angle ``theta`` (after
    ``thetaStart``)."""
    if s.empty or "angleNow" not in s:
        return s
    return s[np.isclose(s["angleNow"], case.settings["theta"])].reset_index(drop=True)


def _incline_steady(case: DemCase, s: pd.DataFrame, window: float, minimum: float,
                    resolution: float = 0.05) -> tuple[bool, list[SteadyTest]]:
    """The steady test of the samples ``s`` at the final angle (:func:`_at_final_angle`)."""
    if s.empty:
        return False, []
    scale = math.sqrt(case.settings["g"] * case.settings["d"])
    tol = max(0.005 * float(s["ux"].abs().iloc[-1]), 1e-6 * scale)
    return steady_window(s["t_star"], {"ux": (s["ux"], tol, resolution)}, window, minimum)


def is_stopped(case: DemCase, threshold: float = 1e-3,
               series: pd.DataFrame | None = None) -> bool:
    """The layer's mean speed at the final angle has fallen below ``threshold sqrt(g d)``
    (``series``: the case's :func:`incline_series`, read if not given)."""
    s = _at_final_angle(case, incline_series(case) if series is None else series)
    if s.empty:
        return False
    return float(s["ux"].abs().iloc[-1]) < threshold * math.sqrt(case.settings["g"]
                                                                 * case.settings["d"])


def run_inclined_plane(case: DemCase, window: float = 40.0, minimum: float = 60.0,
                       max_time: float = 400.0, nprocs: int = 1,
                       progress: Callable[[str], object] = print,
                       resolution: float = 0.05) -> str:
    """Prepare and flow until steady over ``window`` (in ``sqrt(d/g)``; the mean velocity
    resolved to ``resolution`` of itself, :func:`halves_test`), stopped, or
    ``max_time``; returns ``"steady"``, ``"stopped"`` or ``"unsteady"``."""
    prepare(case, nprocs)
    while True:
        s = incline_series(case)
        t = float(s["t_star"].iloc[-1]) if not s.empty else 0.0
        final = _at_final_angle(case, s)
        t_final = t - float(final["t_star"].iloc[0]) if not final.empty else 0.0
        if is_stopped(case, series=s) and t_final >= window:
            state = "stopped"
        else:
            steady, _ = _incline_steady(case, final, window, minimum, resolution)
            state = "steady" if steady else ("unsteady" if t >= max_time else "")
        if state:
            progress(f"{case.path.name}: t = {t:.0f} sqrt(d/g), {state}")
            return state
        run_chunk(case, "in.flow", "flow", nprocs)


@dataclass
class InclineProfiles:
    """Time-averaged profiles of an inclined-plane run over its steady window; ``*_err``
    are standard errors from block averages of the frames."""

    theta: float
    z: FloatArray              # height above the base level (base_level) [m]
    u: FloatArray              # mean downslope velocity [m/s]
    u_err: FloatArray
    phi: FloatArray
    P: FloatArray              # -sigma_zz [Pa]
    tau: FloatArray            # sigma_xz [Pa]
    gamma_dot: FloatArray      # du/dz [1/s]
    I: FloatArray
    I_err: FloatArray
    mu: FloatArray
    mu_err: FloatArray
    h: float                   # layer depth (layer_depth) [m]
    n_frames: int

    def frame(self) -> pd.DataFrame:
        return pd.DataFrame({"z": self.z, "u": self.u, "u_err": self.u_err, "phi": self.phi,
                             "P": self.P, "tau": self.tau, "gamma_dot": self.gamma_dot,
                             "I": self.I, "I_err": self.I_err, "mu": self.mu,
                             "mu_err": self.mu_err})


def _mu_and_I(u: FloatArray, P: FloatArray, tau: FloatArray, z: FloatArray, d: float,
              rho: float) -> tuple[FloatArray, FloatArray, FloatArray]:
    gd = np.gradient(u, z)
    with np.errstate(invalid="ignore", divide="ignore"):
        Ppos = np.where(P > 0, P, np.nan)
        return gd, gd * d / np.sqrt(Ppos / rho), tau / Ppos


def layer_depth(atoms: cg.DumpFrame, z: FloatArray, phi: FloatArray, d: float) -> float:
    """Depth of the moving grains' layer above the base level: their volume over the plan
    area and the mean solid fraction of its interior (from 1 d above the base to 1 d
    below twice the centre of mass), so thin layers have one too."""
    moving = atoms.data[atoms.data["type"] != WALL_TYPE]
    if moving.empty:
        raise DemError(f"{atoms.path}: no moving grains")
    zb = base_level(atoms)
    volume = float((4.0 / 3.0 * math.pi * moving["radius"] ** 3).sum())
    m = moving["mass"].to_numpy(float)
    z_cm = float(np.sum(m * (moving["z"].to_numpy(float) - zb)) / m.sum())
    inner = (z >= d) & (z <= 2 * z_cm - d) & np.isfinite(phi)
    if inner.sum() < 2:
        inner = (z >= 0) & (z <= 2 * z_cm) & np.isfinite(phi)
    phi_inner = float(np.mean(phi[inner]))
    if not math.isfinite(phi_inner) or phi_inner <= 0:
        raise DemError(f"{atoms.path}: no solid fraction inside the layer")
    return volume / atoms.area / phi_inner


def incline_profiles(case: DemCase, window: float = 40.0, width: float = 0.5,
                     n_blocks: int = 5) -> InclineProfiles:
    """Profiles averaged over the frames of the last ``window`` (``sqrt(d/g)``)."""
    s = case.settings
    d, rho = s["d"], s["rho"]
    series = incline_series(case)
    if series.empty:
        raise DemError(f"{case.path}: no series: run the case first")
    t_end = float(series["time"].iloc[-1])
    t0 = t_end - window * time_scale(case)
    steps = [st for st in dump_steps(case) if st * s["dt"] >= t0 - 1e-12]
    if len(steps) < n_blocks:
        raise DemError(f"{case.path}: {len(steps)} dumped frames in the averaging window, "
                       f"need {n_blocks}")
    first, _ = frame(case, steps[0])
    zb = base_level(first)
    ztop = float(first.data["z"].max()) + 2 * d
    z = np.arange(zb, ztop, 0.25 * d)
    profs = profiles_of_steps(case, steps, z, width * d)
    u = np.array([p.velocity[:, 0] for p in profs])
    phi = np.array([p.solid_fraction for p in profs])
    P = -np.array([p.stress[:, 2, 2] for p in profs])
    tau = np.array([p.stress[:, 0, 2] for p in profs])
    # heights above the layer hold no grain: their means are NaN, without a warning
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RuntimeWarning)
        um, phim, Pm, taum = (np.nanmean(a, axis=0) for a in (u, phi, P, tau))
        blocks = np.array_split(np.arange(len(profs)), n_blocks)
        ub, Pb, tb = (np.array([np.nanmean(a[b], axis=0) for b in blocks])
                      for a in (u, P, tau))
        per_block = [_mu_and_I(ub[k], Pb[k], tb[k], z, d, rho) for k in range(n_blocks)]
        Ib = np.array([x[1] for x in per_block])
        mub = np.array([x[2] for x in per_block])
        root = math.sqrt(n_blocks)
        u_err = np.nanstd(ub, axis=0, ddof=1) / root
        I_err = np.nanstd(Ib, axis=0, ddof=1) / root
        mu_err = np.nanstd(mub, axis=0, ddof=1) / root
    gd, I, mu = _mu_and_I(um, Pm, taum, z, d, rho)
    h = layer_depth(first, z - zb, phim, d)
    return InclineProfiles(theta=s["theta"], z=z - zb, u=um, u_err=u_err, phi=phim, P=Pm,
                           tau=taum, gamma_dot=gd, I=I, I_err=I_err, mu=mu, mu_err=mu_err,
                           h=h, n_frames=len(steps))


# ---------------------------------------------------------------------------------------
# Channel between flat side walls
# ---------------------------------------------------------------------------------------

#: The wall fixes of the channel deck, at y = 0 and y = W
CHANNEL_WALLS = ("wallLo", "wallHi")


def wall_friction(case: DemCase, window: float) -> tuple[float, float]:
    """The side walls' friction over the last ``window`` (``sqrt(d/g)``): their total force
    along the flow over their total normal force (``wallFx``, ``wallFy`` of the series),
    the ratio of the sums in each of five blocks of samples: mean and standard error."""
    s = incline_series(case)
    if s.empty or "wallFx" not in s:
        raise DemError(f"{case.path}: no wall forces in the series (not a channel run)")
    win = s[s["t_star"] >= float(s["t_star"].iloc[-1]) - window]
    ratios = []
    for idx in np.array_split(np.arange(len(win)), 5):
        fy = float(win["wallFy"].iloc[idx].sum())
        if idx.size == 0 or fy <= 0:
            raise DemError(f"{case.path}: the walls carry no normal force over a block of "
                           f"the last {window:g} sqrt(d/g)")
        ratios.append(-float(win["wallFx"].iloc[idx].sum()) / fy)
    r = np.array(ratios)
    return float(r.mean()), float(r.std(ddof=1) / math.sqrt(r.size))


def channel_frame_fields(case: DemCase, step: int, y: FloatArray, z: FloatArray,
                         width: float, kernel: float = 0.5,
                         walls: bool = True) -> "cross_section.FrameFields":
    """One frame of a channel on the cross-section grid: the contacts' tangential forces
    Coulomb-capped (:func:`coulomb_capped`, at ``mup`` between grains and ``muWall`` on
    the walls), the walls' contacts as branches from the wall (:func:`cross_section.wall_contacts`;
    left out with ``walls=False``, to show what they carry); the kernel's standard
    deviation ``kernel`` d."""
    s = case.settings
    atoms, contacts = frame(case, step)
    x_i, x_j, f = cg.contact_arrays(contacts, atoms)
    f = coulomb_capped(x_i, x_j, f, s["mup"], atoms.box_lengths)
    wx, wc, wf = cross_section.wall_contacts(atoms, width, CHANNEL_WALLS)
    wf = coulomb_capped(wx, wc, wf, s["muWall"], atoms.box_lengths)
    if not walls:
        wx, wc, wf = (np.zeros((0, 3)),) * 3
    moving = atoms.data[atoms.data["type"] != WALL_TYPE]
    Lx = atoms.box_lengths[0]
    if Lx is None:
        raise DemError(f"{atoms.path}: the box is not periodic along x")
    return cross_section.frame_fields(
        y, z, moving[["x", "y", "z"]].to_numpy(float), moving[["vx", "vy", "vz"]].to_numpy(float),
        moving["mass"].to_numpy(float), moving["radius"].to_numpy(float), Lx,
        kernel * s["d"],
        np.vstack([x_i, wx]), np.vstack([x_j, wc]), np.vstack([f, wf]))


def channel_section(case: DemCase, window: float = 40.0, spacing: float = 0.5
                    ) -> "cross_section.Section":
    """The cross-section averaged over the frames of the last ``window`` (``sqrt(d/g)``),
    on a grid of ``spacing`` d from wall to wall and from the base level to 1 d above the
    highest grain; heights above the base level."""
    s = case.settings
    d = s["d"]
    series = incline_series(case)
    if series.empty:
        raise DemError(f"{case.path}: no series: run the case first")
    t0 = float(series["time"].iloc[-1]) - window * time_scale(case)
    steps = [st for st in dump_steps(case) if st * s["dt"] >= t0 - 1e-12]
    if len(steps) < cross_section.N_BLOCKS:
        raise DemError(f"{case.path}: {len(steps)} dumped frames in the averaging window, "
                       f"need {cross_section.N_BLOCKS}")
    first, _ = frame(case, steps[0])
    zb = base_level(first)
    width = s["W"] * d
    ny = max(2, int(round(s["W"] / spacing)))
    y = (np.arange(ny) + 0.5) * width / ny
    z = zb + np.arange(0.0, float(first.data["z"].max()) - zb + d, spacing * d)
    frames = [channel_frame_fields(case, st, y, z, width) for st in steps]
    return cross_section.average(frames, y, z - zb, width, d, s["rho"])


def channel_solid_height(case: DemCase) -> float:
    """The moving grains' volume over the channel's plan area ``Lx W`` (the last frame)."""
    atoms, _ = frame(case, dump_steps(case)[-1])
    moving = atoms.data[atoms.data["type"] != WALL_TYPE]
    Lx = atoms.box_lengths[0]
    if Lx is None or moving.empty:
        raise DemError(f"{atoms.path}: no moving grains, or the box is not periodic along x")
    volume = float((4.0 / 3.0 * math.pi * moving["radius"] ** 3).sum())
    return volume / (Lx * case.settings["W"] * case.settings["d"])


def interior_solid_fraction(section: "cross_section.Section") -> float:
    """The mean solid fraction of a section's interior: at least 2 d from the walls, the
    base and the height where the mean phi across the width falls to half its largest
    value."""
    d = section.d
    inner_y = (section.y >= 2 * d) & (section.y <= section.width - 2 * d)
    if not inner_y.any():
        inner_y = np.ones(section.y.size, dtype=bool)
    phi_col = np.nanmean(section.phi[:, inner_y], axis=1)
    above = section.z >= 2 * d
    low = np.where(above & (phi_col < 0.5 * np.nanmax(phi_col)))[0]
    if low.size == 0:
        raise DemError("the section has no free surface: phi never falls to half its "
                       "largest value")
    top = section.z[low[0]]
    sel = above & (section.z <= top - 2 * d)
    if not sel.any():
        raise DemError(f"the layer is thinner than 4 d (surface at {top / d:.2f} d)")
    return float(np.nanmean(phi_col[sel]))


def layer_depth_channel(case: DemCase, section: "cross_section.Section") -> float:
    """The channel layer's depth: its grains' volume over ``Lx W``
    (:func:`channel_solid_height`) at the section's interior solid fraction
    (:func:`interior_solid_fraction`)."""
    return channel_solid_height(case) / interior_solid_fraction(section)


# ---------------------------------------------------------------------------------------
# A study's runs on both cores
# ---------------------------------------------------------------------------------------

def run_tasks(worker: Callable[..., dict[str, object]], tasks: Sequence[object], out: Path,
              plan: object, jobs: int = 2,
              progress: Callable[[str], object] = print) -> pd.DataFrame:
    """A study's runs: the ``plan`` (a dataclass) written to ``out/plan.json``, then
    ``worker(task, str(out), plan)`` for every task, ``jobs`` processes at a time (each a
    serial LIGGGHTS run); the rows it returns (each with ``name``, ``state`` and
    ``wall_time``), sorted by name, written to ``out/runs.csv``, and the study's wall time
    to ``out/wall_time.txt``."""
    out.mkdir(parents=True, exist_ok=True)
    (out / "plan.json").write_text(json.dumps(asdict(plan), indent=1))  # type: ignore[call-overload]
    start = time.monotonic()
    rows = []
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(worker, t, str(out), plan) for t in tasks]
        for f in as_completed(futures):
            row = f.result()
            rows.append(row)
            progress(f"{row['name']}: {row['state']} after {float(row.get('wall_time', 0.0)):.0f} s")
    table = pd.DataFrame(rows).sort_values("name")
    table.to_csv(out / "runs.csv", index=False)
    total = time.monotonic() - start
    (out / "wall_time.txt").write_text(f"{total:.1f}\n")
    progress(f"{len(rows)} DEM runs in {total:.0f} s wall time on {jobs} processes")
    return table


def study_main(prog: str, full: object, reduced: object, run: Callable[..., object],
               analyse: Callable[[Path, object], int], argv: Sequence[str] | None = None) -> int:
    """The command line of a DEM study, ``run|analyse|all OUT [--jobs N] [--reduced]``:
    ``run(OUT, plan, jobs)``, then ``analyse(OUT, plan)``, with the ``full`` plan or the
    test suite's ``reduced`` one."""
    import argparse
    ap = argparse.ArgumentParser(prog=prog)
    ap.add_argument("stage", choices=["run", "analyse", "all"])
    ap.add_argument("out", type=Path)
    ap.add_argument("--jobs", type=int, default=2)
    ap.add_argument("--reduced", action="store_true", help="the test suite's small version")
    args = ap.parse_args(argv)
    plan = reduced if args.reduced else full
    if args.stage in ("run", "all"):
        run(args.out, plan, args.jobs)
    if args.stage in ("analyse", "all"):
        return analyse(args.out, plan)
    return 0


# ---------------------------------------------------------------------------------------
# Command line (the tutorials' Allrun)
# ---------------------------------------------------------------------------------------

def _overrides(pairs: Sequence[str]) -> dict[str, str]:
    out = {}
    for item in pairs:
        if "=" not in item:
            raise SystemExit(f"--var takes NAME=VALUE, not {item!r}")
        k, v = item.split("=", 1)
        out[k] = v
    return out


def main(argv: Sequence[str] | None = None) -> int:
    import argparse
    ap = argparse.ArgumentParser(prog="granular-validate dem",
                                 description="Run a DEM case of tutorials/dem to its steady "
                                             "state and reduce it (restarts from the latest "
                                             "chunk).")
    ap.add_argument("kind", choices=["plane-shear", "inclined-plane", "channel", "clean"])
    ap.add_argument("case", type=Path)
    ap.add_argument("--var", action="append", default=[], metavar="NAME=VALUE",
                    help="override a setting of settings.lmp or grains.lmp")
    ap.add_argument("--np", type=int, default=1, help="MPI ranks of each LIGGGHTS run")
    args = ap.parse_args(argv)
    try:
        case = DemCase(args.case, _overrides(args.var))
        if args.kind == "clean":
            clean(case)
            return 0
        post = case.path / "post"
        post.mkdir(exist_ok=True)
        if args.kind == "plane-shear":
            s = case.settings
            print(f"kn/(P d) = {hertz_stiffness_number(s['E'], s['nu'], s['P'], s['d']):.3g}, "
                  f"dt = contact time / "
                  f"{hertz_contact_time(s['E'], s['nu'], s['rho'], s['d'], s['P']) / s['dt']:.1f}")
            steady, _ = run_plane_shear(case, nprocs=args.np)
            point = plane_shear_point(case)
            pd.DataFrame([point.row()]).to_csv(post / "point.csv", index=False)
            print(f"bulk: I = {point.I:.4g} +- {point.I_err:.2g}, mu = {point.mu:.4f} +- "
                  f"{point.mu_err:.4f} (walls {point.mu_wall:.4f}), phi = {point.phi:.4f} +- "
                  f"{point.phi_err:.4f}; written to {post / 'point.csv'}")
            return 0 if steady else 1
        state = run_inclined_plane(case, nprocs=args.np)
        if args.kind == "channel":
            if state == "steady":
                sec = channel_section(case)
                cross_section.write_section(sec, post / "section.csv")
                mw, mw_err = wall_friction(case, 40.0)
                print(f"steady: depth {layer_depth_channel(case, sec) / case.settings['d']:.2f} d, "
                      f"wall friction {mw:.4f} +- {mw_err:.4f}, largest velocity "
                      f"{np.nanmax(sec.velocity[..., 0]):.4g} m/s; section in "
                      f"{post / 'section.csv'}")
            return 0 if state == "steady" else 1
        if state == "steady":
            prof = incline_profiles(case)
            prof.frame().to_csv(post / "profiles.csv", index=False)
            print(f"steady: h = {prof.h / case.settings['d']:.2f} d, surface velocity "
                  f"{np.nanmax(prof.u):.4g} m/s; profiles in {post / 'profiles.csv'}")
        return 0 if state in ("steady", "stopped") else 1
    except DemError as exc:
        print(f"error: {exc}")
        return 1
