"""fcregions.dask.library_many on a LocalCluster of two worker processes:
libraries of several objects equal to the CLI's `library` output."""

import json

import distributed
import numpy as np
import pytest

import fcregions
import fcregions.dask
from conftest import ROOT, cli_library, without_seconds

# Seconds: a cluster starts in a few; the whole test takes well under a minute.
TIMEOUT = 120


@pytest.fixture(scope="module")
def client():
    with distributed.LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=":0",
                                  timeout=TIMEOUT) as cluster, distributed.Client(cluster, timeout=TIMEOUT) as c:
        yield c


def test_library_many_equals_the_cli(client, tmp_path):
    hexagon = np.array([[np.cos(a), np.sin(a)] for a in np.linspace(0, 2 * np.pi, 6, endpoint=False)])
    hexagon_file = tmp_path / "hexagon.json"
    hexagon_file.write_text(json.dumps({"name": "hexagon", "polygon": hexagon.tolist(), "friction": 0.2}))
    objects = [
        ROOT / "problems" / "global-triangle-three-friction.json",   # a path
        fcregions.Problem.load(ROOT / "problems" / "regular-12gon.json"),  # a Problem
        json.loads(hexagon_file.read_text()),                      # a dict
        ROOT / "problems" / "fig5a-quadrilateral.json",
    ]
    files = [objects[0], ROOT / "problems" / "regular-12gon.json", hexagon_file, objects[3]]
    # Small chunks, so every object is cut into several tasks (2 to 46 here).
    libraries = fcregions.dask.library_many(objects, 3, client, friction=0.3, chunk_size=8, timeout=TIMEOUT)
    assert len(libraries) == len(objects)
    for path, got in zip(files, libraries):
        expected = cli_library(path, "--fingers", "3", "--friction", "0.3", "--jobs", "1")
        assert len(got) == len(expected) > 8
        assert [without_seconds(line) for line in got] == [without_seconds(line) for line in expected], path.stem


def test_bad_input_fails_before_submitting(client):
    with pytest.raises(fcregions.InputError, match="^method: "):
        fcregions.dask.library_many([ROOT / "problems" / "regular-12gon.json"], 3, client, method="all")
    with pytest.raises(fcregions.InputError, match="^polygon: is required$"):
        fcregions.dask.library_many([{"friction": 1}], 3, client)
