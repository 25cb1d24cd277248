"""Unit tests of granular_validation.core.foamio on small synthetic OpenFOAM outputs."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pandas as pd
import pytest

from granular_validation.core.foamio import (FoamOutputError, latest_time, read_all_sets,
                                             read_dat, read_sets, read_time_series,
                                             time_dirs)

Z = np.array([0.0, 0.25, 0.5, 0.75, 1.0])


def write(path: Path, text: str) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


def table(header: str, columns: list[np.ndarray], sep: str = ",") -> str:
    rows = [sep.join(f"{v:.10g}" for v in row) for row in np.column_stack(columns)]
    return "\n".join(([header] if header else []) + rows) + "\n"


def sample_dir(case: Path, time: str = "1", name: str = "sample") -> Path:
    return case / "postProcessing" / name / time


# ---------------------------------------------------------------- time folders


def test_time_dirs_sorted_numerically(tmp_path):
    for name in ("0", "0.5", "10", "2", "1e-3", "0.orig", "constant", "system"):
        (tmp_path / name).mkdir()
    (tmp_path / "3").write_text("a file, not a folder")
    assert time_dirs(tmp_path) == ["0", "1e-3", "0.5", "2", "10"]
    assert latest_time(tmp_path) == "10"
    with pytest.raises(FoamOutputError, match="not found"):
        time_dirs(tmp_path / "missing")
    with pytest.raises(FoamOutputError, match="no time folder"):
        latest_time(tmp_path / "constant")


# ---------------------------------------------------------------- sets


def make_csv_sets(case: Path, time: str = "1", scale: float = 1.0) -> None:
    d = sample_dir(case, time)
    write(d / "centreLine_p_I_alpha.grains.csv",
          table("z,p,I,alpha.grains", [Z, scale * (1 - Z), 0.1 + 0 * Z, 1 - Z / 2]))
    write(d / "centreLine_U.csv", table("z,U_0,U_1,U_2", [Z, scale * Z**1.5, 0 * Z, -1e-6 + 0 * Z]))


def test_read_sets_csv_merges_fields(tmp_path):
    make_csv_sets(tmp_path, "0.5", scale=0.5)
    make_csv_sets(tmp_path, "1")
    df = read_sets(tmp_path, "sample")  # latest time
    assert list(df.columns) == ["z", "U_0", "U_1", "U_2", "p", "I", "alpha.grains"]
    assert len(df) == 5
    np.testing.assert_allclose(df["z"], Z)
    np.testing.assert_allclose(df["U_0"], Z**1.5, rtol=1e-9)
    np.testing.assert_allclose(df["p"], 1 - Z, rtol=1e-9)
    np.testing.assert_allclose(df["U_2"], -1e-6)
    older = read_sets(tmp_path, "sample", time=0.5)
    np.testing.assert_allclose(older["p"], 0.5 * (1 - Z), rtol=1e-9)
    assert read_sets(tmp_path, "sample", time="0.5").equals(older)
    with pytest.raises(FoamOutputError, match="time 2 not found"):
        read_sets(tmp_path, "sample", time=2)


def test_read_sets_component_names_and_xyz_axis(tmp_path):
    d = sample_dir(tmp_path)
    x = np.full(5, 0.1)
    write(d / "probeLine_U.csv", table("x,y,z,U_x,U_y,U_z", [x, x, Z, Z, 2 * Z, 3 * Z]))
    write(d / "probeLine_p.csv", table("x,y,z,p", [x, x, Z, 1 - Z]))
    df = read_sets(tmp_path, "sample")
    assert list(df.columns) == ["x", "y", "z", "U_0", "U_1", "U_2", "p"]
    np.testing.assert_allclose(df["U_1"], 2 * Z)


def test_read_sets_raw_with_header(tmp_path):
    d = sample_dir(tmp_path)
    write(d / "line_p_I.xy", table("# z  p  I", [Z, 1 - Z, Z / 10], sep="  "))
    write(d / "line_U.xy", table("#  z  U_x  U_y  U_z", [Z, Z, 0 * Z, 0 * Z], sep="\t"))
    df = read_sets(tmp_path, "sample")
    assert list(df.columns) == ["z", "U_0", "U_1", "U_2", "p", "I"]
    np.testing.assert_allclose(df["I"], Z / 10)


def test_read_sets_raw_headerless_v1912(tmp_path):
    d = sample_dir(tmp_path)
    write(d / "line_p_I_alpha.grains.xy", table("", [Z, 1 - Z, Z / 10, 0 * Z + 1], sep=" "))
    write(d / "line_U.xy", table("", [Z, Z, 0 * Z, 0 * Z], sep=" "))
    df = read_sets(tmp_path, "sample")
    assert list(df.columns) == ["distance", "U_0", "U_1", "U_2", "p", "I", "alpha.grains"]
    df = read_sets(tmp_path, "sample", axis="z")
    assert df.columns[0] == "z"
    np.testing.assert_allclose(df["alpha.grains"], 1.0)


def test_read_sets_headerless_ambiguous_needs_axis(tmp_path):
    # 4 columns, one field: a vector on axis z, or a scalar on axis xyz
    write(sample_dir(tmp_path) / "line_U.xy", table("", [Z, Z, 0 * Z, 0 * Z], sep=" "))
    with pytest.raises(FoamOutputError, match="pass axis"):
        read_sets(tmp_path, "sample")
    assert list(read_sets(tmp_path, "sample", axis="z").columns) == ["z", "U_0", "U_1", "U_2"]
    assert list(read_sets(tmp_path, "sample", axis="xyz").columns) == ["x", "y", "z", "U"]


def test_several_sets(tmp_path):
    d = sample_dir(tmp_path)
    write(d / "left_p.csv", table("y,p", [Z, 1 - Z]))
    write(d / "right_p.csv", table("y,p", [Z[:3], Z[:3]]))
    with pytest.raises(FoamOutputError, match="several sets"):
        read_sets(tmp_path, "sample")
    assert len(read_sets(tmp_path, "sample", set_name="right")) == 3
    sets = read_all_sets(tmp_path, "sample")
    assert sorted(sets) == ["left", "right"]
    with pytest.raises(FoamOutputError, match="'middle' not found"):
        read_sets(tmp_path, "sample", set_name="middle")


def test_sets_must_share_sample_points(tmp_path):
    d = sample_dir(tmp_path)
    write(d / "line_p.csv", table("z,p", [Z, 1 - Z]))
    write(d / "line_U.csv", table("z,U_0,U_1,U_2", [Z + 0.01, Z, Z, Z]))
    with pytest.raises(FoamOutputError, match="different sample points"):
        read_sets(tmp_path, "sample")
    write(d / "line_U.csv", table("z,U_0,U_1,U_2", [Z[:4], Z[:4], Z[:4], Z[:4]]))
    with pytest.raises(FoamOutputError, match="numbers of samples"):
        read_sets(tmp_path, "sample")


@pytest.mark.parametrize("content, message", [
    ("", "empty file"),
    ("z,p\n", "header but no data"),
    ("z,p\n0,1\n0.5,0.5\n1\n", "1 values, expected 2"),       # truncated last line
    ("z,p\n0,1\n0.5,nan\n1,0\n", "NaN"),
    ("z,p\n0,1\n0.5,abc\n1,0\n", "non-numeric"),
])
def test_set_file_errors(tmp_path, content, message):
    path = write(sample_dir(tmp_path) / "line_p.csv", content)
    with pytest.raises(FoamOutputError, match=message) as err:
        read_sets(tmp_path, "sample")
    assert str(path) in str(err.value)


def test_missing_outputs(tmp_path):
    with pytest.raises(FoamOutputError, match="postProcessing"):
        read_sets(tmp_path, "sample")
    (sample_dir(tmp_path)).mkdir(parents=True)
    with pytest.raises(FoamOutputError, match="no csv/raw set file"):
        read_sets(tmp_path, "sample")


# ---------------------------------------------------------------- .dat files

DAT = """# Volume field value
# Region type : cellZone all
# Time        \tvolAverage(I)\tvolIntegrate(U)
0.1\t0.5\t(1 2 3)
0.2\t0.25\t(4 5 6)
"""


def test_read_dat_vectors(tmp_path):
    df = read_dat(write(tmp_path / "volFieldValue.dat", DAT))
    assert list(df.columns) == ["Time", "volAverage(I)", "volIntegrate(U)_0", "volIntegrate(U)_1",
                                "volIntegrate(U)_2"]
    np.testing.assert_allclose(df.to_numpy(), [[0.1, 0.5, 1, 2, 3], [0.2, 0.25, 4, 5, 6]])


def test_read_dat_expanded_header_and_words(tmp_path):
    forces = "# Time total_x total_y total_z\n1 (0.1 0.2 0.3)\n2 (0.4 0.5 0.6)\n"
    df = read_dat(write(tmp_path / "force.dat", forces))
    assert list(df.columns) == ["Time", "total_x", "total_y", "total_z"]
    assert df["total_z"].iloc[1] == pytest.approx(0.6)
    minmax = ("# Field minima and maxima\n# Time\tfield\tmin\tmax\n"
              "0.1\tp\t-1\t2\n0.1\tI\t0\t0.3\n0.2\tp\t-2\t3\n0.2\tI\t0\t0.4\n")
    df = read_dat(write(tmp_path / "fieldMinMax.dat", minmax))
    assert list(df["field"]) == ["p", "I", "p", "I"]
    assert df["max"].dtype == float and df["max"].iloc[3] == pytest.approx(0.4)


@pytest.mark.parametrize("content, message", [
    ("", "empty file"),
    ("# Time\tvalue\n", "no data rows"),
    ("0.1 2\n", "no '#' header"),
    (DAT + "0.3\t0.1\t(7 8", "unbalanced parentheses"),
    (DAT + "0.3\t0.1\n", "truncated"),
    (DAT + "0.3\tnan\t(7 8 9)\n", "NaN"),
    (DAT + "0.3\t0.1\t(7 nan 9)\n", "NaN"),
    ("# Time a b c\n0.1 1 2\n", "header has 4 names"),
])
def test_read_dat_errors(tmp_path, content, message):
    path = write(tmp_path / "x.dat", content)
    with pytest.raises(FoamOutputError, match=message) as err:
        read_dat(path)
    assert str(path) in str(err.value)
    with pytest.raises(FoamOutputError, match="file not found"):
        read_dat(tmp_path / "missing.dat")


def dat_series(times: np.ndarray, offset: float) -> str:
    rows = "".join(f"{t:.6g}\t{t + offset:.6g}\t({t:.6g} 0 0)\n" for t in times)
    return "# Time\tvolAverage(p)\tvolAverage(U)\n" + rows


def test_read_time_series_concatenates_restarts(tmp_path):
    base = tmp_path / "postProcessing" / "fieldAverages"
    write(base / "0" / "volFieldValue.dat", dat_series(np.arange(1, 11) / 10, 0.0))      # 0.1 .. 1.0
    write(base / "0.5" / "volFieldValue.dat", dat_series(np.arange(6, 16) / 10, 100.0))  # 0.6 .. 1.5
    write(base / "1.5" / "volFieldValue.dat", "# Time\tvolAverage(p)\tvolAverage(U)\n")  # crashed
    (base / "2").mkdir()                                                                 # no file
    df = read_time_series(tmp_path, "fieldAverages", "volFieldValue.dat")
    np.testing.assert_allclose(df["Time"], np.arange(1, 16) / 10)
    offsets = df["volAverage(p)"] - df["Time"]
    np.testing.assert_allclose(offsets[df["Time"] < 0.55], 0.0, atol=1e-12)
    np.testing.assert_allclose(offsets[df["Time"] > 0.55], 100.0, atol=1e-9)  # later run wins
    assert list(df.columns) == ["Time", "volAverage(p)", "volAverage(U)_0", "volAverage(U)_1",
                                "volAverage(U)_2"]
    assert isinstance(df.index, pd.RangeIndex)


def test_read_time_series_takes_a_second_start_from_the_same_time(tmp_path):
    """A second run from t = 0.5 finds 0.5/volFieldValue.dat and writes
    volFieldValue_0.5.dat (OpenFOAM's writeFile): its rows replace the first attempt's."""
    base = tmp_path / "postProcessing" / "fieldAverages"
    write(base / "0" / "volFieldValue.dat", dat_series(np.arange(1, 6) / 10, 0.0))
    write(base / "0.5" / "volFieldValue.dat", dat_series(np.arange(6, 9) / 10, 100.0))
    write(base / "0.5" / "volFieldValue_0.5.dat", dat_series(np.arange(6, 11) / 10, 200.0))
    df = read_time_series(tmp_path, "fieldAverages", "volFieldValue.dat")
    np.testing.assert_allclose(df["Time"], np.arange(1, 11) / 10)
    np.testing.assert_allclose((df["volAverage(p)"] - df["Time"])[df["Time"] > 0.55], 200.0,
                               atol=1e-9)


def test_read_time_series_errors(tmp_path):
    base = tmp_path / "postProcessing" / "fo"
    with pytest.raises(FoamOutputError, match="not found"):
        read_time_series(tmp_path, "fo", "a.dat")
    write(base / "0" / "a.dat", "# Time\tx\n0.1\t1\n")
    with pytest.raises(FoamOutputError, match="no b.dat"):
        read_time_series(tmp_path, "fo", "b.dat")
    write(base / "1" / "a.dat", "# Time\ty\n1.1\t1\n")
    with pytest.raises(FoamOutputError, match="differ"):
        read_time_series(tmp_path, "fo", "a.dat")
    write(base / "1" / "a.dat", "# Time\tx\n1.1\t1\n1.0\t2\n")
    with pytest.raises(FoamOutputError, match="times decrease"):
        read_time_series(tmp_path, "fo", "a.dat")


def test_read_internal_field_scalar_vector_and_errors(tmp_path) -> None:
    import numpy as np
    import pytest

    from granular_validation.core.foamio import FoamOutputError, read_internal_field

    scalar = tmp_path / "p"
    scalar.write_text("FoamFile{}\ninternalField   nonuniform List<scalar> \n3\n(\n1.5\n2\n-3e-2\n)\n;\n")
    assert np.allclose(read_internal_field(scalar), [1.5, 2.0, -0.03])
    vector = tmp_path / "U"
    vector.write_text("internalField nonuniform List<vector> 2((1 0 0) (0.5 0 -1e-3));\n")
    assert read_internal_field(vector).shape == (2, 3)
    partial = tmp_path / "partial"
    partial.write_text("internalField nonuniform List<scalar> 3(1 2")
    with pytest.raises(FoamOutputError, match="partial"):
        read_internal_field(partial)
    bad = tmp_path / "nan"
    bad.write_text("internalField nonuniform List<scalar> 2(1 nan);\n")
    with pytest.raises(FoamOutputError, match="non-finite"):
        read_internal_field(bad)
    uniform = tmp_path / "uniform"
    uniform.write_text("internalField uniform 0;\n")
    with pytest.raises(FoamOutputError):
        read_internal_field(uniform)


PATCH_FILE = """internalField   nonuniform List<vector> 2((1 0 0) (2 0 0));
boundaryField
{
    base
    {
        type            calculated;
        value           nonuniform List<vector>
2
(
(262.7 2.18 0)
(233.9 -0.2 0)
)
;
    }
    inlet
    {
        type            fixedValue;
        value           uniform (1.9 0 0);
    }
    pressure
    {
        type            calculated;
        value           nonuniform List<scalar> 3(1 2.5 -4);
    }
    wall
    {
        type            noSlip;
    }
    broken
    {
        type            calculated;
        value           nonuniform List<scalar> 3(1 nan 2);
    }
}
"""


def test_read_patch_field_values_and_errors(tmp_path) -> None:
    """Nonuniform and uniform patch values; a patch without a value, a missing patch,
    a uniform patch without its size and non-finite values raise, naming the patch."""
    import numpy as np
    import pytest

    from granular_validation.core.foamio import FoamOutputError, read_patch_field

    path = tmp_path / "U"
    path.write_text(PATCH_FILE)
    assert np.allclose(read_patch_field(path, "base"), [[262.7, 2.18, 0], [233.9, -0.2, 0]])
    assert np.allclose(read_patch_field(path, "pressure"), [1, 2.5, -4])
    inlet = read_patch_field(path, "inlet", size=4)
    assert inlet.shape == (4, 3) and np.allclose(inlet[:, 0], 1.9)
    for patch, message, size in (("wall", "no value", None), ("outlet", "no patch", None),
                                 ("inlet", "give its size", None),
                                 ("broken", "non-finite", None)):
        with pytest.raises(FoamOutputError, match=message):
            read_patch_field(path, patch, size)
