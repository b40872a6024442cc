"""Running the chunks on Dask (dask.distributed).

By default a LocalCluster on the loopback interface, one single-threaded
worker process per core (``dask_workers``); with ``scheduler`` an existing
cluster at that address instead. There the study's Python package and the
library are shipped to the workers with distributed's UploadFile worker plugin
(what ``Client.upload_file`` uses; workers that join later get them too): the
cluster's workers need Python with the versions of python/requirements.txt on
the same platform (Linux x86-64), not the repository nor the package.

Chunks are submitted in order and gathered in order; a tqdm bar counts the
workers of the chunks as they finish.
"""

from __future__ import annotations

import contextlib
import hashlib
import logging
import math
import os
import shutil
import tempfile
import zipfile
from dataclasses import replace
from pathlib import Path

import numpy as np

from ..errors import UsageError
from .shifts import ShiftSpec, run_chunk

PACKAGE = Path(__file__).resolve().parents[1]  # the armfatigue package
PACKAGE_NAME = PACKAGE.name


def usable_cores() -> int:
    """The cores this process may run on: the local cluster's default and upper
    bound of worker processes (each runs chunks single-threaded)."""
    try:
        return len(os.sched_getaffinity(0))
    except AttributeError:  # not Linux
        return os.cpu_count() or 1


def chunk_bounds(n: int, chunk: int) -> list[tuple[int, int]]:
    return [(a, min(a + chunk, n)) for a in range(0, n, chunk)]


def auto_chunk(n: int, dask_workers: int) -> int:
    """About 8 chunks per Dask worker (load balance), 1 to 500 workers each."""
    return max(1, min(500, math.ceil(n / (8 * max(1, dask_workers)))))


def _digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()[:12]


def _ship(client, spec: ShiftSpec, tmp: Path) -> ShiftSpec:
    """Ships the armfatigue package (a zip) to the cluster's scheduler and workers and
    the library to its workers (distributed's upload plugins, what
    Client.upload_file uses).

    Both are named by their content, so that repeated runs of the same code reuse
    them; the scheduler and each worker then put this zip first on their path and
    forget the study modules they had imported, so that a long-lived cluster runs
    the code just shipped, not an older one (nor one installed there)."""
    from distributed.diagnostics.plugin import SchedulerUploadFile, UploadFile

    staged = tmp / f"{PACKAGE_NAME}.zip"
    with zipfile.ZipFile(staged, "w", zipfile.ZIP_DEFLATED) as z:
        for f in sorted(PACKAGE.rglob("*")):
            if f.is_file() and "__pycache__" not in f.parts:
                z.writestr(zipfile.ZipInfo(str(Path(PACKAGE_NAME) / f.relative_to(PACKAGE))), f.read_bytes())
    zpath = tmp / f"{PACKAGE_NAME}-{_digest(staged)}.zip"
    staged.rename(zpath)
    library = Path(spec.library)
    name = f"libarmfatigue-{_digest(library)}{library.suffix}"
    shutil.copyfile(library, tmp / name)
    # Plugins (workers that join later get the files too) under fixed names, so that a
    # later run replaces them rather than piling up copies in the scheduler. The
    # scheduler gets the package as well: it unpickles the task graph.
    client.register_plugin(SchedulerUploadFile(str(zpath), load=True), name="armfatigue-package")
    client.register_plugin(UploadFile(str(zpath), load=True), name="armfatigue-package")
    client.register_plugin(UploadFile(str(tmp / name), load=False), name="armfatigue-library")

    def use_shipped_package(zip_name: str, package: str):  # there (cloudpickle sends a nested function by value)
        import sys

        for entry in [p for p in sys.path if p.endswith(zip_name)]:
            sys.path.remove(entry)
            sys.path.insert(0, entry)
        for module in [m for m in sys.modules if m == package or m.startswith(package + ".")]:
            del sys.modules[module]

    client.run_on_scheduler(use_shipped_package, zpath.name, PACKAGE_NAME)
    client.run(use_shipped_package, zpath.name, PACKAGE_NAME)
    return replace(spec, uploaded_library=name)


@contextlib.contextmanager
def connect(dask_workers: int, scheduler: str | None, connect_timeout: float):
    """A Client to a new LocalCluster (loopback only) or to `scheduler`; closed on exit."""
    import dask
    from distributed import Client, LocalCluster

    with dask.config.set({"distributed.comm.timeouts.connect": f"{connect_timeout}s"}):
        if scheduler is None:
            cluster = LocalCluster(n_workers=dask_workers, threads_per_worker=1, processes=True,
                                   host="127.0.0.1", dashboard_address=None, silence_logs=logging.ERROR,
                                   # no dashboard; the scheduler's HTTP routes on a free loopback port
                                   scheduler_kwargs={"dashboard_address": "127.0.0.1:0"})
            try:
                client = Client(cluster, timeout=f"{connect_timeout}s")
            except BaseException:
                cluster.close()
                raise
        else:
            cluster = None
            try:
                client = Client(scheduler, timeout=f"{connect_timeout}s")
            except (OSError, TimeoutError) as e:
                raise UsageError(f"cannot reach the Dask scheduler at {scheduler} within {connect_timeout:g} s "
                                 f"({e})") from e
        try:
            yield client
        finally:
            client.close()
            if cluster is not None:
                cluster.close()


def run_on(client, spec: ShiftSpec, workers: dict, chunk: int | None = None, progress: bool = True,
           timeout: float = 10.0) -> tuple[dict, dict]:
    """All chunks on `client`'s cluster, gathered in order: (results, facts about the run)."""
    from distributed import as_completed
    from tqdm import tqdm

    n = len(workers["body_mass"])
    live = len(client.scheduler_info(n_workers=-1)["workers"])
    if live == 0:
        client.wait_for_workers(1, timeout=timeout)
        live = len(client.scheduler_info(n_workers=-1)["workers"])
    size = chunk or auto_chunk(n, live)
    bounds = chunk_bounds(n, size)
    fields = ("body_mass", "body_height", "z")
    futures = [client.submit(run_chunk, spec, {f: workers[f][a:b] for f in fields}, pure=False) for a, b in bounds]
    index = {f.key: i for i, f in enumerate(futures)}
    with tqdm(total=n, unit="worker", desc="population", disable=None if progress else True,
              dynamic_ncols=True) as bar:
        for fut in as_completed(futures):
            if fut.status == "error":
                fut.result()  # raises the task's exception here
            a, b = bounds[index[fut.key]]
            bar.update(b - a)
    parts = client.gather(futures)
    results = {k: np.concatenate([p[k] for p in parts]) for k in parts[0]}
    return results, {"dask_workers": live, "chunks": len(bounds), "chunk_size": size}


def run(spec: ShiftSpec, workers: dict, *, dask_workers: int, scheduler: str | None = None,
        chunk: int | None = None, connect_timeout: float = 10.0, progress: bool = True) -> tuple[dict, dict]:
    """Connects (or starts a LocalCluster), ships the code to an existing cluster, runs all chunks."""
    with connect(dask_workers, scheduler, connect_timeout) as client, \
            tempfile.TemporaryDirectory(prefix="armfatigue-population-") as tmp:
        if scheduler is not None:
            spec = _ship(client, spec, Path(tmp))
        results, facts = run_on(client, spec, workers, chunk, progress, connect_timeout)
    facts["scheduler"] = scheduler or "LocalCluster (127.0.0.1)"
    return results, facts
