"""Grasp libraries for many objects on a dask.distributed cluster.

>>> from dask.distributed import Client, LocalCluster
>>> import fcregions.dask
>>> with LocalCluster(n_workers=2, threads_per_worker=1) as cluster, Client(cluster) as client:
...     libraries = fcregions.dask.library_many(["a.json", "b.json"], 3, client)

The same code runs against a scheduler's address (``Client("tcp://host:8786")``).
Each task solves one chunk of one object's assignments (a shard, as
``fcregions library --shard I/K`` takes it) on one thread; the client ranks
each object's lines as the CLI does. See docs/python.md.
"""

from __future__ import annotations

import json
import math
import os
from typing import Any, Iterable, List, Optional, Tuple, Union

import distributed

from . import Problem, _core, _object, _strict, _warn_uncertified

PathLike = Union[str, "os.PathLike[str]"]


def _chunk(
    object_json: str, fingers: int, friction: Optional[float], method: str, shard: str
) -> Tuple[List[str], List[List[int]]]:
    # Runs on a worker: one thread per task, the cluster provides the parallelism.
    obj = _core.object_from_dict(json.loads(object_json), "object")
    return _core.library_lines(obj, fingers, friction, method, 1, shard)


@_strict
def library_many(
    objects: Iterable[Union[Problem, PathLike, dict]],
    fingers: int,
    client: Any,
    friction: Optional[float] = None,
    method: str = "global",
    *,
    chunk_size: int = 256,
    timeout: Optional[float] = None,
) -> List[List[dict]]:
    """Builds the library of every object on the cluster behind `client`.

    objects: Problems, object or problem files, or their dicts (fingers are
    ignored), read here, on the client, so bad input fails before anything
    is submitted. Each object's C(n + fingers - 1, fingers) assignments are
    cut into shards of about `chunk_size`, one task each. Returns one list
    per object, in the order given: its ranked lines as dicts, equal to
    ``fcregions library OBJECT --fingers N`` with the same friction and
    method (but for `seconds`); regions that failed their certificate (a
    bug) are left out with a RuntimeWarning, as library() does. `timeout`
    (seconds) bounds the wait for the results (then dask's TimeoutError); a
    task's exception is raised here.
    """
    if chunk_size < 1:
        raise ValueError(f"chunk_size: must be at least 1, got {chunk_size}")
    chunks = []
    problems = [_object(o) for o in objects]
    for obj in problems:
        _core.check_library_options(obj, fingers, friction, method)
        text = obj.to_json()
        count = _core.assignment_count(len(obj.vertices), fingers)
        shards = max(1, math.ceil(count / chunk_size))
        chunks.append(
            [
                client.submit(_chunk, text, fingers, friction, method, f"{k}/{shards}")
                for k in range(1, shards + 1)
            ]
        )
    distributed.wait([future for futures in chunks for future in futures], timeout=timeout)
    libraries = []
    for obj, shards in zip(problems, client.gather(chunks)):
        _warn_uncertified([edges for _, uncertified in shards for edges in uncertified], method, obj.name)
        ranked = _core.rank_lines([line for lines, _ in shards for line in lines])
        libraries.append([json.loads(line) for line in ranked])
    return libraries
