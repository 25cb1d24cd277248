"""A long run killed every few minutes: memory, file handles and the mass balance.

Usage: ``benchmarks/long-run [--minutes 30] [--kills-every 120 300] [--seed 5]`` (from
anywhere). Writes ``benchmarks/results/long_run.md`` and ``long_run_samples.csv``,
``long_run_segments.csv``. A measurement, not a test: nothing here passes or fails.

The chute tutorial (holyoakeChute38, its default mesh of 25 600 cells, 2 ranks, binary
writes of 17 digits, purgeWrite 3, endTime far beyond reach) runs through its own
``./Allrun`` for ``--minutes`` of wall time; a seeded kill every ``--kills-every`` seconds
(SIGKILL to the whole job, SIGKILL to one rank, or SIGKILL while a time is being
written) stops it, and the Allrun is started again at once, as a user resumes a run
killed by a batch system. Every two seconds the resident memory (VmRSS) and the number
of open file descriptors (``/proc/<pid>/fd``) of each rank are sampled.

Reported per segment (one Allrun) and rank: the resident memory after the segment's
first minute (largest over smallest: flat within 5 % is the goal), and the file
descriptors' range; for the whole run, the simulated time reached, the restarts'
messages, and the granular volume balance of the open chute over all the segments
joined (granular_validation.cases.chute.volume_balance of the series joined over the
restarts), which a lost or doubled step would break.
"""

from __future__ import annotations

import argparse
import os
import random
import signal
import re
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path

import pandas as pd

from granular_validation.cases import chute
from granular_validation.qa import faults
from granular_validation.core import foamio, report
from granular_validation.core.caseinfo import set_entry

PROJECT = Path(__file__).resolve().parents[1]
RESULTS = PROJECT / "benchmarks" / "results"

#: The chute on its default mesh, 2 ranks, run far beyond the wall time
CONFIG = faults.Config("holyoakeChute38", "holyoakeChute38", 2, {"endTime": "1000"})

#: Older time folders kept (controlDict purgeWrite)
PURGE_WRITE = 3

#: Seconds between samples
SAMPLE_EVERY = 2.0

#: Memory flat after the first minute of a segment [s]
SETTLED_AFTER = 60.0

#: The kinds of kill
KINDS = ("job", "rank", "write")


@dataclass
class Segment:
    """One Allrun: when it ran, how it was stopped, how far the run got."""

    segment: int
    start: float        #: wall time since the study started [s]
    end: float
    kill: str
    simulated_from: float   #: the last step of the segment before [s]
    first_step: float       #: this segment's first step [s]
    simulated_to: float
    restart: str        #: the restart's messages (Restart: ...)


def _simulated_time(case: Path) -> float:
    """The last 'Time =' of the case's latest solver log, NaN if none."""
    logs = foamio.solver_logs(case)
    found = re.findall(r"^Time = (\S+)$", logs[-1].read_text(errors="replace"), re.M) \
        if logs else []
    return float(found[-1]) if found else float("nan")


def _first_step(case: Path) -> float:
    """The first 'Time =' of the case's latest solver log, NaN if none."""
    logs = foamio.solver_logs(case)
    found = re.search(r"^Time = (\S+)$", logs[-1].read_text(errors="replace"), re.M) \
        if logs else None
    return float(found.group(1)) if found else float("nan")


def _sample(sid: int) -> list[tuple[int, int, int]]:
    """(pid, VmRSS [kB], open file descriptors) of each solver process of a session."""
    rows = []
    for pid in faults.solver_processes(sid):
        try:
            status = Path(f"/proc/{pid}/status").read_text()
            rss = int(re.search(r"^VmRSS:\s+(\d+)", status, re.M).group(1))
            fds = len(list(Path(f"/proc/{pid}/fd").iterdir()))
        except (OSError, AttributeError):
            continue
        rows.append((pid, rss, fds))
    return rows


def run(minutes: float, kills_every: tuple[float, float], seed: int, case: Path
        ) -> tuple[pd.DataFrame, list[Segment]]:
    """Run the study in ``case``: the samples and the segments."""
    rng = random.Random(seed)
    faults.prepare(CONFIG, case)
    set_entry(case, "system/controlDict", "purgeWrite", str(PURGE_WRITE))
    samples: list[dict[str, float | int | str]] = []
    segments: list[Segment] = []
    start = time.monotonic()
    stop_at = start + 60.0 * minutes
    n = 0
    while time.monotonic() < stop_at:
        n += 1
        simulated_from = _simulated_time(case)
        seg_start = time.monotonic()
        proc = subprocess.Popen(["./Allrun"], cwd=case, env=faults.environment(),
                                stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                                errors="replace", start_new_session=True)
        kill_at = seg_start + rng.uniform(*kills_every)
        kind = rng.choice(KINDS)
        if kill_at >= stop_at:
            kill_at, kind = stop_at, "end"   # the study's end: the job killed
        pids: dict[int, int] = {}
        while proc.poll() is None and time.monotonic() < kill_at:
            now = time.monotonic()
            for pid, rss, fds in _sample(proc.pid):
                rank = pids.setdefault(pid, len(pids))
                samples.append({"segment": n, "wall": round(now - start, 2),
                                "segment_wall": round(now - seg_start, 2), "rank": rank,
                                "rss_kB": rss, "fds": fds})
            time.sleep(SAMPLE_EVERY)
        if proc.poll() is None:
            if kind == "write":
                folder = case / "processor0"
                known: set[str] = set()
                faults.new_time_folder(folder, known)
                deadline = time.monotonic() + 120
                while not faults.new_time_folder(folder, known) and time.monotonic() < deadline:
                    time.sleep(0.0005)
                time.sleep(rng.uniform(0, 0.003))
                faults.kill_session(proc.pid)
            elif kind == "rank" and faults.solver_processes(proc.pid):
                os.kill(rng.choice(faults.solver_processes(proc.pid)), signal.SIGKILL)
            else:
                faults.kill_session(proc.pid)
        out, _ = proc.communicate()
        segments.append(Segment(n, round(seg_start - start, 1), round(time.monotonic() - start, 1),
                                kind, simulated_from, _first_step(case), _simulated_time(case),
                                "; ".join(line for line in out.splitlines()
                                          if line.startswith("Restart: "))))
        print(f"segment {n}: {segments[-1].simulated_from:.3f} -> "
              f"{segments[-1].simulated_to:.3f} s simulated, stopped by {kind}; "
              f"{segments[-1].restart or 'no restart message'}", flush=True)
    return pd.DataFrame(samples), segments


def summarise(samples: pd.DataFrame, segments: list[Segment], case: Path) -> dict[str, object]:
    """The per-segment memory and handles, and the run's balance."""
    rows = []
    for (segment, rank), group in samples.groupby(["segment", "rank"]):
        settled = group[group["segment_wall"] >= SETTLED_AFTER]
        rows.append({
            "segment": segment, "rank": rank,
            "samples after 1 min": len(settled),
            "RSS first [MB]": round(group["rss_kB"].iloc[0] / 1024, 1),
            "RSS min after 1 min [MB]": round(settled["rss_kB"].min() / 1024, 1) if len(settled) else float("nan"),
            "RSS max after 1 min [MB]": round(settled["rss_kB"].max() / 1024, 1) if len(settled) else float("nan"),
            "RSS max/min - 1 after 1 min": (round(settled["rss_kB"].max() / settled["rss_kB"].min() - 1, 4)
                                            if len(settled) else float("nan")),
            "fds min": int(group["fds"].min()), "fds max": int(group["fds"].max()),
            "fds min after 1 min": int(settled["fds"].min()) if len(settled) else -1,
            "fds max after 1 min": int(settled["fds"].max()) if len(settled) else -1,
        })
    per_segment = pd.DataFrame(rows)
    fluxes, diag = chute.read_histories(case)
    return {
        "per_segment": per_segment,
        "balance": chute.volume_balance(fluxes, diag),
        "steps": len(fluxes),
        "duplicated steps": int(fluxes["Time"].duplicated().sum()),
        "simulated": float(fluxes["Time"].iloc[-1]),
    }


def write_results(samples: pd.DataFrame, segments: list[Segment], summary: dict[str, object],
                  args: argparse.Namespace) -> None:
    RESULTS.mkdir(parents=True, exist_ok=True)
    samples.to_csv(RESULTS / "long_run_samples.csv", index=False)
    seg = pd.DataFrame([s.__dict__ for s in segments])
    seg.to_csv(RESULTS / "long_run_segments.csv", index=False)
    per = summary["per_segment"]
    flat = per["RSS max/min - 1 after 1 min"].dropna()
    lines = [
        "# A long run killed every few minutes", "",
        f"`benchmarks/long-run --minutes {args.minutes:g} --kills-every "
        f"{args.kills_every[0]:g} {args.kills_every[1]:g} --seed {args.seed}`: the chute "
        f"tutorial (25 600 cells, 2 ranks, purgeWrite {PURGE_WRITE}) through its Allrun, "
        f"killed and resumed, on {os.cpu_count()} cores, {time.strftime('%Y-%m-%d', time.gmtime())}.",
        "",
        f"- Segments (Allruns): {len(segments)}; kills: "
        + ", ".join(f"{k} {sum(s.kill == k for s in segments)}" for k in KINDS)
        + "; the last segment killed at the study's end.",
        f"- Simulated time reached: {summary['simulated']:.3f} s in {summary['steps']} steps "
        f"joined over the restarts, {summary['duplicated steps']} of them twice.",
        f"- Granular volume balance of the open chute over the whole run "
        f"(chute.volume_balance): {summary['balance']:.2e}.",
        f"- Resident memory after each segment's first minute, largest over smallest minus 1: "
        f"at most {flat.max():.4f} ({len(flat)} rank-segments; the goal: 0.05)." if len(flat) else
        "- No segment ran past its first minute.",
        f"- Open file descriptors per rank: {int(per['fds min'].min())} to "
        f"{int(per['fds max'].max())} over every segment; after the first minute "
        f"{int(per['fds min after 1 min'][per['fds min after 1 min'] >= 0].min()) if (per['fds min after 1 min'] >= 0).any() else '-'} to "
        f"{int(per['fds max after 1 min'].max())}.",
        "", "## Segments", "", report.markdown_table(seg),
        "", "## Memory and file descriptors per segment and rank", "",
        report.markdown_table(per), "",
    ]
    (RESULTS / "long_run.md").write_text("\n".join(lines))


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--minutes", type=float, default=30.0)
    parser.add_argument("--kills-every", type=float, nargs=2, default=(120.0, 300.0),
                        metavar=("MIN", "MAX"), help="seconds between kills (uniform)")
    parser.add_argument("--seed", type=int, default=5)
    parser.add_argument("--keep", type=Path, help="run the case in this folder (kept)")
    args = parser.parse_args(argv)
    with tempfile.TemporaryDirectory(prefix="long-run.") as tmp:
        case = args.keep or Path(tmp) / "chute"
        samples, segments = run(args.minutes, tuple(args.kills_every), args.seed, case)
        summary = summarise(samples, segments, case)
        write_results(samples, segments, summary, args)
    print((RESULTS / "long_run.md").read_text())
    return 0


if __name__ == "__main__":
    sys.exit(main())
