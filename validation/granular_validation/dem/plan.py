"""The plans of the DEM calibration study: which plane-shear and inclined-plane cases it runs,
with which controls (:data:`FULL`, and :data:`REDUCED`, the test suite's few hundred
grains); :mod:`granular_validation.dem.study` runs a plan, :mod:`granular_validation.dem.analysis`
reduces its runs."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field


@dataclass(frozen=True)
class Task:
    """One DEM case of the study."""

    name: str
    kind: str                     # "shear" or "incline"
    overrides: dict[str, str] = field(default_factory=dict)
    cost: float = 1.0             # relative, to start the longest first


@dataclass(frozen=True)
class StudyPlan:
    """Every case and the run controls of a study."""

    shear_I: Sequence[float]
    angles: Sequence[float]
    hstop_angle: float
    hstop_depths: Sequence[float]
    shear_common: dict[str, str]
    incline_common: dict[str, str]
    shear_window: float = 1.5
    shear_minimum: float = 1.5
    shear_max: float = 6.0
    #: Shortest averaging window in inertial times d sqrt(rho/P): at high I a window of
    #: 1.5 strain lasts a few of them, shorter than the top wall's breathing
    shear_time_window: float = 20.0
    incline_window: float = 40.0
    incline_minimum: float = 60.0
    incline_max: float = 400.0
    incline_resolution: float = 0.05
    #: States of the inclines the analysis uses (the reduced study, whose small layers are
    #: noisy, takes an unsteady one too, to exercise every step)
    incline_states: tuple[str, ...] = ("steady",)
    hstop_start_angle_offset: float = 4.0
    hstop_start_time: float = 40.0

    def shear_window_of(self, I: float) -> float:
        """The averaging window [strain] of the run at nominal I: at least shear_window,
        and at least shear_time_window inertial times (strain = I t / t_P)."""
        return max(self.shear_window, self.shear_time_window * I)

    def tasks(self) -> list[Task]:
        out = [Task(f"shear_I{I:g}", "shear", {**self.shear_common, "I": f"{I:g}"},
                    cost=1.0 / I) for I in self.shear_I]
        out += [Task(f"incline_{a:g}", "incline", {**self.incline_common, "theta": f"{a:g}",
                                                   "thetaStart": f"{a:g}"},
                     cost=2000.0) for a in self.angles]
        out += [Task(f"hstop_{self.hstop_angle:g}_h{h:g}", "incline",
                     {**self.incline_common, "h": f"{h:g}", "theta": f"{self.hstop_angle:g}",
                      "thetaStart": f"{self.hstop_angle + self.hstop_start_angle_offset:g}",
                      "startTime": f"{self.hstop_start_time:g}"}, cost=100.0 * h)
                for h in self.hstop_depths]
        return sorted(out, key=lambda t: -t.cost)


FULL = StudyPlan(shear_I=(0.002, 0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.4, 0.7),
                 angles=(22.0, 24.0, 26.0), hstop_angle=24.0,
                 hstop_depths=(4.0, 6.0, 9.0, 13.0),
                 shear_common={}, incline_common={})

REDUCED = StudyPlan(shear_I=(0.01, 0.03, 0.1, 0.2, 0.4), angles=(24.0,), hstop_angle=24.0,
                    hstop_depths=(2.5,),
                    shear_common={"Lx": "6", "Ly": "4", "H": "10"},
                    incline_common={"Lx": "8", "Ly": "5", "h": "8", "timePerChunk": "10",
                                    "framesPerTime": "1"},
                    shear_window=1.0, shear_minimum=1.0, shear_max=4.0,
                    incline_window=20.0, incline_minimum=30.0, incline_max=80.0,
                    incline_resolution=0.25, incline_states=("steady", "unsteady"),
                    hstop_start_time=10.0)
