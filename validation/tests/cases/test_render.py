"""The headless renderer (granular_validation.render) on a real, short column collapse.

The collapse runs 0.01 s and writes 0, 0.005 and 0.01. The pictures are checked by
their pixels: the collapse preset colours the grain fraction linearly from the air's
colour to the grains', so each pixel's colour gives back the phase fraction it shows.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

pytest.importorskip("pyvista", reason="pyvista is not installed (validation/requirements.txt): "
                    "the renderer cannot run")

from PIL import Image  # noqa: E402  (pillow comes with matplotlib)

from conftest import TUTORIALS, copy_case, run, set_entry  # noqa: E402
from granular_validation import render  # noqa: E402

pytestmark = pytest.mark.needs_build

END_TIME = 0.01
WRITE_INTERVAL = 0.005


@pytest.fixture(scope="module")
def collapse(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """A columnCollapse copy run to END_TIME, a written time every WRITE_INTERVAL."""
    case = copy_case(TUTORIALS / "columnCollapse", tmp_path_factory.mktemp("render") / "columnCollapse")
    for entry, value in (("endTime", END_TIME), ("writeInterval", WRITE_INTERVAL)):
        set_entry(case, "system/controlDict", entry, str(value))
    for app in ("./Allmesh", "setFields", "granularInterFoam"):
        run([app], cwd=case)
    return case


def written_times(case: Path) -> list[float]:
    times = []
    for folder in case.iterdir():
        try:
            times.append(float(folder.name))
        except ValueError:
            continue
    return sorted(times)


def _rgb(colour: str) -> np.ndarray:
    return np.array([int(colour[i:i + 2], 16) for i in (1, 3, 5)], dtype=float)


AIR, GRAINS = (_rgb(colour) for colour in render.GRAINS_COLOURS)


def grain_fraction(image: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The phase fraction each pixel's colour stands for, and which pixels have a colour
    of the map (not the background, the text, the interface line or the arrows)."""
    span = GRAINS - AIR
    offset = image[..., :3].astype(float) - AIR
    fraction = offset @ span / (span @ span)
    distance = np.linalg.norm(offset - fraction[..., None] * span, axis=-1)
    return np.clip(fraction, 0.0, 1.0), (distance < 10) & (fraction > -0.05) & (fraction < 1.05)


def box(image: np.ndarray) -> np.ndarray:
    """The part of the picture the collapse's box covers: the bounding box of the air's
    pixels left of the colour bar (the right quarter of the window)."""
    image = image[:, : int(0.76 * image.shape[1])]
    fraction, coloured = grain_fraction(image)
    rows, columns = np.nonzero(coloured & (fraction < 0.05))
    return image[rows.min(): rows.max() + 1, columns.min(): columns.max() + 1]


def read(path: Path) -> np.ndarray:
    with Image.open(path) as image:
        return np.asarray(image.convert("RGB"))


def test_preset_from_the_folder_name() -> None:
    assert render.guess_preset("/x/columnCollapse") == "collapse"
    assert render.guess_preset("/x/SSH3D_ny40") == "crossSection"      # the longest match
    assert render.guess_preset("/x/ssh_theta24") == "profile"
    assert render.guess_preset("/x/holyoakeChute38") == "freeSurface"
    assert render.guess_preset("/x/myCase") is None


def test_picture_shows_grains_and_air(collapse: Path) -> None:
    """The default picture: the latest time, the preset and the name from the folder,
    the column at the left wall and the air over the rest of the box."""
    assert render.main([str(collapse)]) == 0
    path = collapse / "images" / f"collapse_t{END_TIME:g}.png"
    assert (collapse / "columnCollapse.foam").is_file()
    image = read(path)
    assert image.shape[1::-1] == render.PRESETS["collapse"].window
    assert len(np.unique(image.reshape(-1, 3), axis=0)) > 50, "a blank picture"
    inside = box(image)
    # The suite's box is 4 L0 long and 1.5 L0 high (seen from -y: x to the right, z up)
    assert inside.shape[1] / inside.shape[0] == pytest.approx(4 / 1.5, rel=0.02)
    fraction, coloured = grain_fraction(inside)
    grains = coloured & (fraction > 0.5)
    columns = np.nonzero(grains.any(axis=0))[0] / inside.shape[1]
    rows = np.nonzero(grains.any(axis=1))[0] / inside.shape[0]
    # The column, L0 wide and L0 high, has barely moved at END_TIME
    assert columns.min() < 0.01 and 0.24 < columns.max() < 0.3
    assert rows.max() > 0.99 and 0.30 < rows.min() < 0.37
    # Its share of the box, 1/6, less what the velocity arrows cover
    assert 0.14 < fraction[coloured].mean() < 0.17


def test_picture_at_rest_shows_the_column_share(collapse: Path, tmp_path: Path) -> None:
    """At t = 0 (no arrows) the pixels' mean phase fraction is the column's share of
    the box, 1/6 (L0 x L0 in 4 L0 x 1.5 L0)."""
    out = tmp_path / "rest.png"
    assert render.main([str(collapse), "--time", "0", "--out", str(out)]) == 0
    fraction, coloured = grain_fraction(box(read(out)))
    assert fraction[coloured].mean() == pytest.approx(1 / 6, abs=0.005)


def test_animation_has_one_frame_per_written_time(collapse: Path, tmp_path: Path) -> None:
    times = written_times(collapse)
    assert times == pytest.approx([0.0, WRITE_INTERVAL, END_TIME])
    out = tmp_path / "collapse.gif"
    assert render.main([str(collapse), "--animate", "--out", str(out)]) == 0
    with Image.open(out) as gif:
        n_frames = int(getattr(gif, "n_frames", 1))
        assert n_frames == len(times)
        assert gif.size == render.PRESETS["collapse"].window
        frames = []
        for index in range(n_frames):
            gif.seek(index)
            frames.append(np.asarray(gif.convert("RGB")))
    # No arrows at rest (t = 0), arrows once the column slumps
    arrow_pixels = [int(np.all(box(frame) < 60, axis=-1).sum()) for frame in frames]
    assert arrow_pixels[0] == 0 and arrow_pixels[-1] > 100, arrow_pixels


def test_mp4_has_one_frame_per_written_time(collapse: Path, tmp_path: Path) -> None:
    pytest.importorskip("imageio_ffmpeg", reason="imageio-ffmpeg is not installed: no MP4")
    import imageio.v2 as imageio

    out = tmp_path / "collapse.mp4"
    assert render.main([str(collapse), "--animate", "--out", str(out)]) == 0
    with imageio.get_reader(out) as reader:
        assert reader.count_frames() == len(written_times(collapse))  # type: ignore[attr-defined]


def test_unwritten_time_is_an_error(collapse: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert render.main([str(collapse), "--time", "0.004"]) == 1
    message = capsys.readouterr().err
    assert "no time 0.004 was written" in message and "0 0.005 0.01" in message


def test_every_preset_renders(collapse: Path, tmp_path: Path) -> None:
    """Every preset runs on the collapse (a section one along its empty direction y)."""
    for name in render.PRESETS:
        out = tmp_path / f"{name}.png"
        assert render.main([str(collapse), "--preset", name, "--out", str(out)]) == 0, name
        image = read(out)
        assert image.shape[1::-1] == render.PRESETS[name].window, name
        assert len(np.unique(image.reshape(-1, 3), axis=0)) > 50, name
