"""Ill-posedness made visible: ``scripts/well-posedness-study OUT``.

The growth rate of short waves on a steady uniform layer (the inclinedPlane tutorial
made 2D: periodic along the slope over a length L, nz cells across the depth h), against
the short-wave dispersion relation of :mod:`..physics.well_posedness` (Barker,
Schaeffer, Bohorquez & Gray, JFM 779, 2015):

- **One mode** (:func:`mode_runs`): the Bagnold state of the chosen law at a uniform I
  plus a divergence-free plane wave ``u' = eps u_s t cos(k_x x + k_z z)`` of one
  wavelength L along the slope, in the direction ``w`` of the fastest growth of the
  Jop-Pouliquen law at that I (``k_z = k_x tan w``, several wavelengths across the
  depth, so that the wave is short against h). The amplitude of the wave at each row of
  cells, ``|2 <u_z exp(-i k_x x)>_x|``, grows or decays at ``sigma(z)``; the local
  theory gives ``sigma = -(eta(z)/rho) k^2 F(w)`` with the run's own viscosity at that
  row. Measured over the rows 0.35 h to 0.65 h, over the stretch of the run where the
  rate is steady (after the projection's transient, before the round-off seeded at the
  grid scale, which grows faster still when the law is ill posed, takes over).
- **Shorter waves on finer meshes**: 5, 10 and 20 wavelengths across h at the same 51
  rows a wavelength (256, 512, 1024 rows; at high I 9, 18 and 36): where the law is ill
  posed the rate grows as k^2 as the mesh that resolves the wave is refined; where it is
  well posed every such wave decays. :func:`fixed_mesh_runs` shortens the wave on one
  mesh of 512 rows instead (102 to 13 rows a wavelength).

The time step is a fraction ``DT_FRACTION`` of the viscous time ``rho/(eta k^2)`` of the
shortest wave measured: the solver lags the viscosity by a step, and the ill-posed
growth is a small difference (a few %) of viscous terms of order one.

``main`` writes ``modes.csv``, ``fixedMesh.csv``, ``growthRate.png``, ``fixedMesh.png`` (and
PDFs) and ``wellPosedness.md`` in OUT; ``--doc`` also writes the two figures in doc/
(``wellPosedness-growthRate.png``, ``wellPosedness-fixedMesh.png``).
"""

from __future__ import annotations

import argparse
import ast
import math
import time
from collections.abc import Sequence
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np
import pandas as pd

from ..core import foamio, paths
from ..core.caseinfo import read_case_settings, set_entry
from ..core.run import prepare, run_solver
from ..physics.bagnold import bagnold_shear_rate, bagnold_velocity
from ..physics.friction import BarkerGrayLaw, FrictionLaw, JopLaw
from ..physics.well_posedness import (ShortWaveResponse, dispersion_factor,
                                      least_stable_direction, local_response,
                                      nonlocal_response)

TUTORIAL = paths.TUTORIALS_DIR / "inclinedPlane"

#: The time step, as a fraction of the viscous time rho/(eta k^2) of the shortest wave
DT_FRACTION = 0.03
#: The rows where the rate is measured [z/h]
BAND = (0.35, 0.65)
#: Acceptance (issue 31): the measured rate within 20 % of the theory where the wave is
#: resolved and short against the depth, from WELL_RESOLVED_WAVES wavelengths across h
#: (k (h - z) >= 30 at mid-depth; at 5 the depth's variation, of relative size
#: 1/(k (h - z)), matters against F); where the law is ill posed the rate at least 4
#: times larger from the coarsest to the finest mesh
RATE_TOLERANCE = 0.2
WELL_RESOLVED_WAVES = 10
RESOLVED_ROWS = 40
GROWTH_FACTOR = 4.0

LAWS = ("JopPouliquen", "BarkerGray", "nonlocalFluidity")
#: The runs' lengths in e-folds of the theory's rate (Barker-Gray's, 0.002 of the viscous
#: rate, floored at 0.01 of it)
E_FOLDS = {"JopPouliquen": 2.0, "BarkerGray": 0.5, "nonlocalFluidity": 3.0}


@dataclass(frozen=True)
class GrowthCase:
    """One perturbed layer."""

    name: str
    law: str               # one of LAWS
    I: float               # the layer's inertial number (sets the slope)
    nx: int
    nz: int
    h: float = 0.005       # layer depth [m] (10 d)
    waves: float = 5.0     # the mode's wavelengths across h
    amplitude: float = 1e-4  # of u_s
    e_folds: float = 2.0   # the run's length, in theoretical e-folding times
    mu_inf: float = 0.0    # Barker-Gray's high-I slope
    dt_fraction: float = DT_FRACTION
    nz_air: int = 8


def _law(settings: dict[str, float | str], name: str) -> FrictionLaw:
    """The local friction law of ``name`` with the tutorial's grains (the nonlocal
    fluidity's Bagnold state is the Jop-Pouliquen one)."""
    mus, mu2, I0 = (float(settings[k]) for k in ("mus", "mu2", "I0"))
    if name == "BarkerGray":
        return BarkerGrayLaw(mus, mu2, I0, float(settings["muInf"]), float(settings["alphaBG"]))
    return JopLaw(mus, mu2, I0)


def response(settings: dict[str, float | str], name: str, I: float) -> ShortWaveResponse:
    """The law's short-wave response at I."""
    law = _law(settings, name)
    if name == "nonlocalFluidity":
        return nonlocal_response(float(law.mu(I)))
    return local_response(law, I)


def mode_direction(settings: dict[str, float | str], I: float) -> float:
    """The direction of the fastest growth (or slowest decay) of the Jop-Pouliquen law at
    I, on the branch near the bed's normal (``w > pi/4``: a wave short across the depth)."""
    w, _ = least_stable_direction(local_response(_law(settings, "JopPouliquen"), I))
    return 0.5 * math.pi - w


def _wavenumber(case: GrowthCase, w: float) -> float:
    """|k| of the mode: ``waves`` wavelengths across h along z."""
    return 2 * math.pi * case.waves / case.h / math.sin(w)


def case_settings(case: GrowthCase, base: dict[str, float | str]) -> dict[str, str]:
    """The caseSettings entries of the run: the slope of the law's I, the mesh, the time
    step (``dt_fraction`` of the viscous time of the wave at the bed) and the run's
    length (``e_folds`` of the theoretical rate at the bed, at least 1 % of the viscous
    rate, after five viscous times). The period L is one wavelength of the mode along
    the slope: ``L = h tan(w)/waves``."""
    base = {**base, "muInf": case.mu_inf}
    law = _law(base, case.law)
    mu = float(law.mu(case.I))
    theta = math.atan(mu)
    d, rho_s, phi, g = (float(base[k]) for k in ("d", "rhoS", "phi", "g0"))
    w = mode_direction(base, case.I)
    k = _wavenumber(case, w)
    p_bed = phi * rho_s * g * math.cos(theta) * case.h
    viscous_rate = mu * d * math.sqrt(rho_s * p_bed) / case.I * k**2 / (phi * rho_s)
    F = float(dispersion_factor(response(base, case.law, case.I), w))
    # the measurement skips a viscous time of mid-depth (the projection's transient)
    end = case.e_folds / (viscous_rate * max(abs(F), 0.01)) + 5.0 / viscous_rate
    L = case.h * math.tan(w) / case.waves
    return {
        "theta": repr(math.degrees(theta)), "h": repr(case.h), "L": repr(L),
        "nx": str(case.nx), "nz": str(case.nz), "nzAir": str(case.nz_air),
        "frictionLaw": "BarkerGray" if case.law == "BarkerGray" else "JopPouliquen",
        "rheology": "nonlocalFluidity" if case.law == "nonlocalFluidity" else "localMuI",
        "localFluidity": "JopPouliquen", "etaMax": "1e6", "muInf": repr(case.mu_inf),
        "endTime": f"{end:.6g}", "writeInterval": f"{end / 40:.6g}",
        "maxDeltaT": f"{case.dt_fraction / viscous_rate:.6g}", "maxCo": "0.5",
    }


def _tight_solvers(run: Path) -> None:
    """Converged pressure and velocity solves: the waves start at 1e-4 of the flow
    (p_rghFinal is its own entry once the file has been rewritten)."""
    for key, value in (("solvers/p_rgh/tolerance", "1e-13"), ("solvers/p_rgh/relTol", "0"),
                       ("solvers/p_rghFinal/tolerance", "1e-13"),
                       ("solvers/p_rghFinal/relTol", "0"),
                       ("solvers/U.*/tolerance", "1e-14")):
        set_entry(run, "system/fvSolution", key, value)


def _cell_centres(run: Path) -> tuple[np.ndarray, np.ndarray]:
    foamio.ensure_cell_geometry(run, "0")
    return (foamio.read_internal_field(run / "0" / "Cx"),
            foamio.read_internal_field(run / "0" / "Cz"))


def _write_internal(path: Path, values: np.ndarray) -> None:
    from foamlib import FoamFieldFile

    FoamFieldFile(path).internal_field = values


def initialise(run: Path, case: GrowthCase) -> dict[str, float]:
    """The Bagnold state of the law plus the mode in 0/U; 0/fluidity the
    local fluidity gammaDot/mu of that state. Returns the mode's parameters."""
    s = read_case_settings(run)
    law = _law(s, case.law)
    theta = math.radians(float(s["theta"]))
    d, rho_s, phi, g, h = (float(s[k]) for k in ("d", "rhoS", "phi", "g0", "h"))
    x, z = _cell_centres(run)
    grain = z < h
    zz = np.minimum(z, h)
    common = dict(h=h, theta=theta, d=d, rho_s=rho_s, phi=phi, g=g, I_theta=case.I,
                  rho_ambient=float(s["rhoAir"]))
    u = np.asarray(bagnold_velocity(zz, **common))
    u_s = float(bagnold_velocity(h, **common))
    w = mode_direction(s, case.I)
    U = np.zeros((x.size, 3))
    U[:, 0] = u
    kx = 2 * math.pi / float(s["L"])
    kz = kx * math.tan(w)
    k = math.hypot(kx, kz)
    phase = kx * x + kz * z
    U[:, 0] += grain * case.amplitude * u_s * (kz / k) * np.cos(phase)
    U[:, 2] += grain * case.amplitude * u_s * (-kx / k) * np.cos(phase)
    _write_internal(run / "0" / "U", U)
    if case.law == "nonlocalFluidity":
        rate = np.asarray(bagnold_shear_rate(zz, **common))
        _write_internal(run / "0" / "fluidity", np.where(grain, rate / float(law.mu(case.I)), 0.0))
    return {"w": w, "k": k, "kx": kx, "u_s": u_s}


def _rows(run: Path) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """The cells ordered by row then along x: ``(order, x rows, z of rows)``."""
    x, z = (foamio.read_internal_field(run / "0" / c) for c in ("Cx", "Cz"))
    s = read_case_settings(run)
    nrows = int(s["nz"]) + int(s["nzAir"])
    # rows by height, then along x within each row
    order = np.argsort(z, kind="stable").reshape(nrows, -1)
    order = np.take_along_axis(order, np.argsort(x[order], axis=1), axis=1).ravel()
    xs = x[order].reshape(nrows, -1)
    zs = z[order].reshape(nrows, -1)[:, 0]
    return order, xs, zs


@dataclass(frozen=True)
class GrowthResult:
    name: str
    law: str
    I: float
    nz: int
    nx: int
    k: float                # |k| of the mode [1/m]
    cells_per_wave: float   # rows a wavelength across the depth
    sigma: float            # measured rate at mid-band [1/s]
    sigma_theory: float     # the short-wave theory at mid-band [1/s]
    ratio: float            # sigma/sigma_theory
    spread: float           # largest |ratio - 1| over the band's rows
    viscous_rate: float     # eta k^2/rho at mid-band [1/s]
    F: float                # theory's F(w)
    window: float           # the fitted stretch, in units of 1/|sigma|
    dt: float               # the time step's limit, maxDeltaT [s]
    wall_time: float


def _amplitudes(run: Path, kx: float, rows: tuple[np.ndarray, np.ndarray, np.ndarray]
                ) -> tuple[np.ndarray, np.ndarray]:
    """Times and, per time and row (``rows`` of :func:`_rows`), the wave's amplitude of
    u_z."""
    order, xs, _ = rows
    times = [t for t in foamio.time_dirs(run)]
    amps = []
    for t in times:
        U = foamio.read_internal_field(run / t / "U")
        uz = U[order, 2].reshape(xs.shape)
        amps.append(2 * np.abs((uz * np.exp(-1j * kx * xs)).mean(axis=1)))
    return np.array([float(t) for t in times]), np.array(amps)


def steady_window(times: np.ndarray, rates: np.ndarray, skip: float,
                  tolerance: float = 0.1) -> slice:
    """The intervals of a steady rate: from the first interval that starts at ``skip`` or
    later (never the first, which holds the projection of the initial wave) for as long
    as each rate stays within ``tolerance`` of the median of the first three."""
    if len(rates) < 4:
        raise ValueError(f"{len(rates)} intervals: too few writes to find a steady rate")
    start = min(max(1, int(np.searchsorted(times, skip))), len(rates) - 3)
    reference = float(np.median(rates[start:start + 3]))
    end = start
    while end < len(rates) and abs(rates[end] / reference - 1) <= tolerance:
        end += 1
    if end - start < 2:
        raise ValueError("no steady rate: the first intervals after the transient differ "
                         f"by more than {tolerance:.0%}")
    return slice(start, end)


def measure(run: Path, case: GrowthCase, mode: dict[str, float], wall: float) -> GrowthResult:
    """The measured and theoretical rates of a finished run."""
    s = read_case_settings(run)
    h, rho = float(s["h"]), float(s["phi"]) * float(s["rhoS"])
    rows = _rows(run)
    order, _, zs = rows
    times, amps = _amplitudes(run, mode["kx"], rows)
    # the viscosity of each row at the first write (0 holds none)
    eta = foamio.read_internal_field(run / foamio.time_dirs(run)[1] / "eta")[order].reshape(
        zs.size, -1).mean(axis=1)
    w, k = mode["w"], mode["k"]
    F = float(dispersion_factor(response(s, case.law, case.I), w))
    band = (zs > BAND[0] * h) & (zs < BAND[1] * h)
    mid = int(np.argmin(np.abs(zs - 0.5 * h)))
    viscous = eta * k**2 / rho
    theory = -viscous * F
    with np.errstate(divide="ignore"):   # the air's rows start without the wave
        logs = np.log(amps)
    rates_mid = np.diff(logs[:, mid]) / np.diff(times)
    skip = 1.0 / viscous[mid]
    if float(np.median(rates_mid)) < 0:
        # a decaying wave: over its first e-fold, before the layer's depth couples the
        # rows (the slowest-decaying depth takes over later)
        first = max(1, int(np.searchsorted(times, skip)))
        if first + 2 >= times.size:
            raise foamio.FoamOutputError(f"{run}: the run ends within a viscous time")
        above = logs[first:, mid] > logs[first, mid] - 1.0
        last = first + (int(np.argmin(above)) if not above.all() else above.size - 1)
        t0, t1 = times[first], times[max(last, first + 2)]
    else:
        window = steady_window(times, rates_mid, skip=skip)
        t0, t1 = times[window.start], times[window.stop]
    fit = (times >= t0) & (times <= t1)
    sigmas = np.array([np.polyfit(times[fit], logs[fit, r], 1)[0] for r in range(zs.size)])
    ratios = sigmas[band] / theory[band]
    sigma = float(sigmas[mid])
    cells = 2 * math.pi / (k * math.sin(w)) / (h / case.nz)
    return GrowthResult(case.name, case.law, case.I, case.nz, case.nx, k, cells, sigma,
                        float(theory[mid]), sigma / float(theory[mid]),
                        float(np.max(np.abs(ratios - 1))), float(viscous[mid]), F,
                        (t1 - t0) * abs(sigma), float(s["maxDeltaT"]), wall)


def run_case(out: Path, case: GrowthCase) -> GrowthResult:
    """Prepare, initialise, run and measure one case in ``out/<name>``: a finished run of
    the same case and caseSettings there is measured again, not run; any other folder of
    that name is set aside."""
    run = out / case.name
    base = read_case_settings(TUTORIAL)
    settings = case_settings(case, base)
    record = {"case": asdict(case), "settings": settings}
    marker = run / "finished"
    saved = ast.literal_eval(marker.read_text()) if marker.is_file() else {}
    if {k: saved.get(k) for k in record} != record:
        if run.exists():
            # a run stopped before it finished, or one of other inputs: kept aside
            run.rename(run.with_name(f"{run.name}.set-aside.{time.time_ns()}"))
        prepare(TUTORIAL, run, settings)
        _tight_solvers(run)
        mode = initialise(run, case)
        start = time.monotonic()
        run_solver(run)
        saved = {**record, "mode": mode, "wall": time.monotonic() - start}
        marker.write_text(repr(saved))
    return measure(run, case, saved["mode"], saved["wall"])


def mode_runs(I_low: float = 0.005, I_mid: float = 0.1, I_high: float = 1.5) -> list[GrowthCase]:
    """The runs, 51 rows a wavelength across h: at low I the three laws at 5 and 10
    wavelengths across h (and the Jop-Pouliquen law at 20 too); the Jop-Pouliquen law
    inside its range at 5; at high I, where the growth is slower than the shear unless
    the wave is far shorter than a grain, the Jop-Pouliquen law at 9, 18 and 36 and the
    Barker-Gray law with Barker & Gray's muInf = 0.05 (well posed up to I = 14.9) at
    18."""
    cases = []
    for law in LAWS:
        for waves in (5, 10, 20):
            if law != "JopPouliquen" and waves == 20:
                continue
            cases.append(GrowthCase(f"mode-{law}-I{I_low:g}-waves{waves}-nz{256 * waves // 5}",
                                    law, I_low, nx=16, nz=256 * waves // 5, waves=waves,
                                    e_folds=E_FOLDS[law]))
    cases.append(GrowthCase(f"mode-JopPouliquen-I{I_mid:g}-waves5-nz256", "JopPouliquen",
                            I_mid, nx=16, nz=256, waves=5))
    for law, waves, mu_inf in (("JopPouliquen", 9, 0.0), ("JopPouliquen", 18, 0.0),
                               ("JopPouliquen", 36, 0.0), ("BarkerGray", 18, 0.05)):
        nz = round(51.2 * waves)
        cases.append(GrowthCase(f"mode-{law}-I{I_high:g}-waves{waves}-nz{nz}", law, I_high,
                                nx=16, nz=nz, waves=waves, mu_inf=mu_inf, e_folds=2.0))
    return cases


FIXED_ROWS = 512


def fixed_mesh_runs(I_low: float = 0.005, I_mid: float = 0.1) -> list[GrowthCase]:
    """One mesh (512 rows across h), the wave shortened to 13 rows: 5, 10, 20 and 40
    wavelengths across h, for the Jop-Pouliquen law at low I (ill posed) and inside its
    range, and the Barker-Gray law at low I."""
    return [GrowthCase(f"mesh{FIXED_ROWS}-{law}-I{I:g}-waves{waves}-nz{FIXED_ROWS}", law, I,
                       nx=16, nz=FIXED_ROWS, waves=waves, e_folds=E_FOLDS[law])
            for law, I in (("JopPouliquen", I_low), ("JopPouliquen", I_mid),
                           ("BarkerGray", I_low))
            for waves in (5, 10, 20, 40)]


LABELS = {"JopPouliquen": "Jop-Pouliquen", "BarkerGray": "Barker-Gray",
          "nonlocalFluidity": "nonlocal fluidity"}


def plot(modes: pd.DataFrame, path: Path, title: str) -> Path:
    """A figure of the study (:func:`..plots.figures.plot_growth_rates`), one series per
    law and I."""
    from ..plots import figures

    series = {f"{LABELS[law]}, I = {I:g}": (g.k.to_numpy(), g.sigma.to_numpy(),
                                           g.sigma_theory.to_numpy(), g.viscous_rate.to_numpy(),
                                           float(g.F.iloc[0]))
              for (law, I), g in modes.sort_values("k").groupby(["law", "I"], sort=False)}
    return figures.plot_growth_rates(series, path, title=title)


def summary(modes: pd.DataFrame) -> str:
    """The tables of wellPosedness.md."""
    lines = ["| law | I | waves across h | cells a wave | sigma [1/s] | theory [1/s] | "
             "ratio | band spread | F |", "|---|---|---|---|---|---|---|---|---|"]
    for r in modes.itertuples():
        lines.append(f"| {LABELS[r.law]} | {r.I:g} | {r.name.split('waves')[1].split('-')[0]} | "
                     f"{r.cells_per_wave:.0f} | {r.sigma:.4g} | {r.sigma_theory:.4g} | "
                     f"{r.ratio:.3f} | {r.spread:.3f} | {r.F:.4f} |")
    return "\n".join(lines) + "\n"


def main(argv: Sequence[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="well-posedness-study", description=__doc__.split("\n")[0])
    parser.add_argument("out", type=Path)
    parser.add_argument("--doc", action="store_true",
                        help="also write doc/wellPosedness-growthRate.png and "
                             "doc/wellPosedness-fixedMesh.png (and PDFs)")
    args = parser.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    modes = pd.DataFrame([asdict(run_case(args.out, case)) for case in mode_runs()])
    modes.to_csv(args.out / "modes.csv", index=False)
    fixed = pd.DataFrame([asdict(run_case(args.out, case)) for case in fixed_mesh_runs()])
    fixed.to_csv(args.out / "fixedMesh.csv", index=False)
    text = (f"Rows refined with the wave (51 a wavelength):\n\n{summary(modes)}\n"
            f"One mesh of {FIXED_ROWS} rows:\n\n{summary(fixed)}")
    (args.out / "wellPosedness.md").write_text(text)
    print(text)
    figures = {"growthRate": (modes, "short waves on a steady layer, 51 rows a wavelength"),
               "fixedMesh": (fixed, f"one mesh of {FIXED_ROWS} rows across h")}
    for name, (table, title) in figures.items():
        plot(table, args.out / f"{name}.png", title)
        if args.doc:
            plot(table, paths.DOC_DIR / f"wellPosedness-{name}.png", title)
    return 0 if acceptance(modes) and acceptance(fixed) else 1


def waves_of(name: str) -> int:
    """The wavelengths across h of a run's name (``...-waves10-...``)."""
    return int(name.split("-waves")[1].split("-")[0])


def acceptance(modes: pd.DataFrame) -> bool:
    """Every resolved run (WELL_RESOLVED_WAVES wavelengths across h and more, at least
    RESOLVED_ROWS rows a wavelength) within RATE_TOLERANCE of the theory, every wave of a
    well-posed law decaying, and every ill-posed law's rate GROWTH_FACTOR times larger
    on its shortest wave than on its longest."""
    waves = modes.name.map(waves_of)
    resolved = modes[(waves >= WELL_RESOLVED_WAVES) & (modes.cells_per_wave >= RESOLVED_ROWS)]
    ok = bool((abs(resolved.ratio - 1) <= RATE_TOLERANCE).all())
    ok &= bool((modes[modes.F > 0].sigma < 0).all())
    for _, group in modes[modes.F < 0].groupby(["law", "I"]):
        g = group.assign(waves=group.name.map(waves_of)).sort_values("waves")
        ok &= bool(g.sigma.iloc[-1] >= GROWTH_FACTOR * g.sigma.iloc[0] > 0)
    return ok
