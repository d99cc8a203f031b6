"""sweep.config / points / run_shard / verify / write_csv against `resultant-cli sweep`."""

import csv
import io
import pickle

import pytest

from resultant_toolkit import InputError, gyrostat, sweep

A0 = ("2/7", "3/7", "6/7")


@pytest.fixture(scope="module")
def cfg():
    return sweep.config((1, 2, 3), a=A0, grid="latlon", resolution=45)


def _cli_rows(cli, tmp_path, args, name):
    out = tmp_path / name
    code, _, err = cli("sweep", *args, "--no-progress", "-o", out)
    assert code == 0, err
    return out


def _strip_time(text):
    """CSV lines by id without the time_us column (the only one that may differ)."""
    lines = text.splitlines()
    head, rows = lines[0], lines[1:]
    i = head.split(",").index("time_us")
    def cut(l):
        f = l.split(",")
        return ",".join(f[:i] + f[i + 1:])
    return [cut(head)] + sorted((cut(l) for l in rows), key=lambda l: int(l.split(",")[0]))


def test_config_len_and_pickle(cfg):
    assert len(cfg) == 4 * 8
    assert pickle.loads(pickle.dumps(cfg)) == cfg
    c2 = sweep.config((1, 2, 3), a=A0, grid="equal-area", resolution=30, j2_steps=3)
    assert len(c2) == 3 * len(sweep.config((1, 2, 3), a=A0, resolution=30))
    assert "--j2-steps" in c2.cli_args()


def test_run_shard_matches_cli_csv(cli, tmp_path, cfg):
    out = _cli_rows(cli, tmp_path, cfg.cli_args(), "cli.csv")
    rows = sweep.run_shard(cfg, 0, 1)
    ours = tmp_path / "py.csv"
    assert sweep.write_csv(rows, ours) == len(cfg)
    assert _strip_time(ours.read_text()) == _strip_time(out.read_text())
    # the list-of-dicts form writes the same file
    ours2 = tmp_path / "py2.csv"
    sweep.write_csv(sweep.run_shard(cfg, 0, 1, as_frame=False), ours2)
    assert _strip_time(ours2.read_text()) == _strip_time(out.read_text())
    # plot atlas reads it
    code, _, err = cli("plot", "atlas", ours, tmp_path / "atlas.svg")
    assert code == 0, err


def test_shards_partition_the_grid_and_match_cli_shards(cli, tmp_path):
    c = sweep.config((1, 2, 3), a=A0, resolution=30, j2_steps=2, target="b")
    n = len(c)
    parts = [sweep.run_shard(c, i, 4, as_frame=False) for i in range(4)]
    ids = [r["id"] for p in parts for r in p]
    assert sorted(ids) == list(range(n))
    for i, p in enumerate(parts):
        assert all(r["id"] % 4 == i for r in p) and [r["id"] for r in p] == sorted(r["id"] for r in p)
    sweep.verify([r for p in parts for r in p], c)
    out = _cli_rows(cli, tmp_path, c.cli_args() + ["--shard", "2/4"], "s2.csv")
    mine = tmp_path / "mine2.csv"
    sweep.write_csv(parts[2], mine)
    assert _strip_time(mine.read_text()) == _strip_time(out.read_text())


def test_points_are_the_rows_without_counts(cfg):
    pts = sweep.points(cfg, as_frame=False)
    rows = sweep.run_shard(cfg, 0, 1, as_frame=False)
    assert [{k: r[k] for k in sweep.POINT_COLUMNS} for r in rows] == pts
    assert sweep.points(cfg, 1, 3, as_frame=False) == pts[1::3]
    df = sweep.points(cfg)
    assert list(df.columns) == list(sweep.POINT_COLUMNS) and len(df) == len(cfg)


def test_rows_are_certified_counts_of_their_exact_inputs():
    c = sweep.config((1, 2, 3), b=("1/9", "4/9", "8/9"), target="a", grid="latlon", resolution=60, j2_steps=2)
    for r in sweep.run_shard(c, 0, 1, as_frame=False):
        assert r["certified"] and r["error"] is None
        want = gyrostat.counts((1, r["j2"], 3), (r["v1"], r["v2"], r["v3"]), ("1/9", "4/9", "8/9"))
        assert (r["real_roots"], r["orientations_b"], r["orientations_mirror"], r["continuum"]) == tuple(want.values())


def test_dataframe_types(cfg):
    df = sweep.run_shard(cfg, 0, 2)
    assert list(df.columns) == list(sweep.COLUMNS)
    assert str(df["orientations_b"].dtype) == "Int64" and df["certified"].all()


def test_verify_names_missing_duplicated_and_foreign_ids(cfg):
    rows = sweep.run_shard(cfg, 0, 1, as_frame=False)
    sweep.verify(rows, cfg)
    with pytest.raises(sweep.IncompleteSweep) as e:
        sweep.verify(rows[:5] + rows[6:] + rows[2:3], cfg)
    assert e.value.missing == [5] and e.value.duplicated == [2]
    assert "missing: 5" in str(e.value) and "duplicated: 2" in str(e.value)
    bad = [dict(r) for r in rows]
    bad[7]["certified"] = False
    bad[8]["v1"] = "1/3"
    with pytest.raises(sweep.IncompleteSweep) as e:
        sweep.verify(bad, cfg)
    assert e.value.uncertified == [7] and e.value.mismatched == [8]
    other = sweep.config((1, 2, 3), a=A0, grid="latlon", resolution=60)
    with pytest.raises(sweep.IncompleteSweep):
        sweep.verify(rows, other)
    e2 = pickle.loads(pickle.dumps(e.value))
    assert e2.mismatched == [8]


def test_csv_line_format():
    line = sweep.to_csv_line({"id": 3, "lat": 1e-5, "lon": -0.0, "lat_lo": 1e16, "lat_hi": 2.5, "lon_lo": 100.0,
                              "lon_hi": 1.5e-10, "ratio_index": 0, "j2": "2", "v1": "0", "v2": "3/5", "v3": "4/5",
                              "deviation": 0.0, "real_roots": None, "orientations_b": 2, "orientations_mirror": 0,
                              "continuum": True, "certified": False, "time_us": 7, "error": 'a "b", c'})
    assert line == '3,1e-5,-0.0,1e16,2.5,100.0,1.5e-10,0,2,0,3/5,4/5,0.0,,2,0,true,false,7,"a ""b"", c"'
    assert next(csv.reader(io.StringIO(line)))[-1] == 'a "b", c'


@pytest.mark.parametrize("kwargs,field", [
    (dict(J=(2, 1, 3), a=A0), "J"),
    (dict(J=(1, 2, 3), a=(1, 1, 0)), "a"),
    (dict(J=(1, 2, 3), a=("0.6", "0.8", "0.0000001")), "a"),  # unit only within the float tolerance
    (dict(J=(1, 2, 3)), "a"),
    (dict(J=(1, 2, 3), a=A0, b=A0), "b"),
    (dict(J=(1, 2, 3), a=A0, target="c"), "target"),
    (dict(J=(1, 2, 3), a=A0, grid="hex"), "grid"),
    (dict(J=(1, 2, 3), a=A0, resolution=0), "resolution"),
    (dict(J=(1, 2, 3), a=A0, resolution=0.01), "resolution"),
    (dict(J=(1, 2, 3), a=A0, resolution="5"), "resolution"),
    (dict(J=(1, 2, 3), a=A0, j2_steps=0), "j2_steps"),
    (dict(J=(1, 2, 3), a=A0, tolerance=-1), "tolerance"),
    (dict(J=(1, 2, 3), b=A0, target="a", a=A0), "a"),
])
def test_config_errors(kwargs, field):
    with pytest.raises(InputError) as e:
        sweep.config(**kwargs)
    assert e.value.field == field, str(e.value)


def test_shard_errors(cfg):
    for index, count in [(3, 3), (-1, 2), (0, 0), ("0", 2)]:
        with pytest.raises(InputError) as e:
            sweep.run_shard(cfg, index, count)
        assert e.value.field == "shard"
    with pytest.raises(InputError):
        sweep.run_shard(cfg, 0, 1, threads=0)


def test_normalize_makes_a_fixed_vector_exact():
    c = sweep.config((1, 2, 3), a=(1, 1, 0), normalize=True, grid="latlon", resolution=90)
    rows = sweep.run_shard(c, 0, 1, as_frame=False)
    sweep.verify(rows, c)
