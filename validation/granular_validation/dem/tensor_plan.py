"""The plans of the tensorial mu(I) study (:mod:`granular_validation.dem.tensor_study`): the
DEM flows sheared in two directions at once, each a run of ``tutorials/dem/channel``
(:data:`FULL`; :data:`REDUCED`, the test suite's few hundred grains), and where a study
keeps each run (:func:`case_of`, :func:`section_path`)."""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path

from . import runs as dem

#: The DEM deck of every run
TEMPLATE = dem.DEM_TUTORIALS / "channel"


@dataclass(frozen=True)
class ChannelTask:
    """One DEM channel of the study: its name, kind (``channel``: flowing over the whole
    depth; ``heap``: a flowing layer over a static, creeping heap) and settings."""

    name: str
    kind: str
    overrides: dict[str, str] = field(default_factory=dict)

    @property
    def cost(self) -> float:
        """Relative cost (grains), to start the longest first."""
        return float(self.overrides.get("W", 20)) * float(self.overrides.get("h", 20))


@dataclass(frozen=True)
class TensorPlan:
    """Every channel and the run controls of a study (times in ``sqrt(d/g)``)."""

    tasks: tuple[ChannelTask, ...]
    window: float = 40.0           # the averaging window, at the end of the run
    minimum: float = 100.0         # no steady test before this time
    max_time: float = 400.0
    resolution: float = 0.05       # the steady test's allowance, of the mean velocity
    #: Run states the analysis uses (the reduced study's tiny channels are noisy: it
    #: takes an unsteady one too, to exercise every step)
    states: tuple[str, ...] = ("steady",)
    #: Continuum cells per grain diameter across the width and the depth
    cells_per_d: float = 1.0
    #: Seconds of continuum flow by kind (several times the layers' settling time; a heap's
    #: flowing layer settles more slowly over its creeping base)
    continuum_end: tuple[tuple[str, float], ...] = (("channel", 4.0), ("heap", 10.0))

    def end_of(self, kind: str) -> float:
        return dict(self.continuum_end)[kind]

    def ordered(self) -> list[ChannelTask]:
        return sorted(self.tasks, key=lambda t: -t.cost)


FULL = TensorPlan(tasks=(
    ChannelTask("channel_W20", "channel", {"W": "20", "h": "15", "theta": "28"}),
    ChannelTask("channel_W30", "channel", {"W": "30", "h": "15", "theta": "26"}),
    ChannelTask("heap_W10", "heap", {"W": "10", "h": "25", "theta": "32"}),
), cells_per_d=2.0)

REDUCED = TensorPlan(tasks=(
    ChannelTask("channel_W6", "channel", {"W": "6", "h": "6", "Lx": "5", "theta": "30",
                                          "timePerChunk": "10", "framesPerTime": "1"}),
), window=10.0, minimum=20.0, max_time=30.0, resolution=0.5,
    states=("steady", "unsteady"), cells_per_d=1.0,
    continuum_end=(("channel", 1.0), ("heap", 1.0)))


def case_of(out: Path, task: ChannelTask) -> dem.DemCase:
    """The study's copy of the channel deck for ``task`` under ``out/cases`` (made if
    missing)."""
    path = dem.copy_case(TEMPLATE, Path(out) / "cases" / task.name)
    return dem.DemCase(path, task.overrides)


def section_path(out: Path, task: ChannelTask) -> Path:
    """The time-averaged cross-section of ``task`` (:func:`cross_section.write_section`)."""
    return Path(out) / f"{task.name}_section.csv"
