"""examples/python/dask_sweep.py on a LocalCluster with 2 workers, against resultant-cli."""

import importlib.util
import sys
from pathlib import Path

import pytest

from resultant_toolkit import sweep

EXAMPLE = Path(__file__).resolve().parents[2] / "examples" / "python" / "dask_sweep.py"


@pytest.fixture(scope="module")
def example():
    spec = importlib.util.spec_from_file_location("dask_sweep_example", EXAMPLE)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


@pytest.fixture(scope="module")
def client():
    distributed = pytest.importorskip("dask.distributed")
    cluster = distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0")
    c = distributed.Client(cluster)
    yield c
    c.close()
    cluster.close()


def _cut_time(path):
    lines = Path(path).read_text().splitlines()
    i = lines[0].split(",").index("time_us")
    rows = [l.split(",") for l in lines]
    return [",".join(f[:i] + f[i + 1:]) for f in rows[:1]] + sorted(
        (",".join(f[:i] + f[i + 1:]) for f in rows[1:]), key=lambda l: int(l.split(",")[0])
    )


def test_dask_sweep_matches_the_cli(example, client, cli, tmp_path):
    cfg = sweep.config((1, 2, 3), a=("2/7", "3/7", "6/7"), grid="equal-area", resolution=30, j2_steps=2)
    rows = example.run_on_cluster(cfg, 7, client)
    assert [r["id"] for r in rows] == list(range(len(cfg)))
    assert example.recheck(rows, cfg, 10) == 10
    out = tmp_path / "dask.csv"
    sweep.write_csv(rows, out)
    ref = tmp_path / "cli.csv"
    code, _, err = cli("sweep", *cfg.cli_args(), "--no-progress", "-o", ref)
    assert code == 0, err
    assert _cut_time(out) == _cut_time(ref)
    code, _, err = cli("plot", "atlas", out, tmp_path / "atlas.png", "--slice", 1)
    assert code == 0, err


def test_dask_sweep_detects_a_lost_shard(example, client):
    cfg = sweep.config((1, 2, 3), a=("2/7", "3/7", "6/7"), grid="latlon", resolution=60)
    futures = [client.submit(sweep.run_shard, cfg, i, 3, as_frame=False, pure=False) for i in (0, 2)]
    rows = [r for part in client.gather(futures) for r in part]
    with pytest.raises(sweep.IncompleteSweep) as e:
        sweep.verify(rows, cfg)
    assert e.value.missing == list(range(1, len(cfg), 3))


def test_dask_sweep_main_writes_the_atlas_csv(example, client, cli, tmp_path):
    # the script end to end, on the running cluster (--scheduler)
    out = tmp_path / "main.csv"
    rc = example.main(["--J", "1,2,3", "--a", "2/7,3/7,6/7", "--grid", "latlon", "--resolution", "60",
                       "--shards", "4", "--scheduler", client.scheduler.address, "-o", str(out)])
    assert rc == 0
    code, _, err = cli("plot", "atlas", out, tmp_path / "main.png")
    assert code == 0, err
    assert example.main(["--J", "2,1,3", "--a", "2/7,3/7,6/7", "-o", str(out)]) == 2
