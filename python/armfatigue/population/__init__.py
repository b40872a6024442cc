"""The population study on Dask (``armfatigue population``).

* ``sample``   -- virtual workers: body size from a population file, strength positions z, one seed
* ``shifts``   -- the worker side: a chunk of workers through the C API (af_arm_run_shift)
* ``engine``   -- dask.distributed: a LocalCluster or an existing scheduler, chunks, progress
* ``summary``  -- results.parquet, summary.csv and summary.md
* ``figures``  -- the share completing against the rest, exhaustion times under continuous work
* ``command``  -- the command line
* ``data/``    -- population files (``ansur2.json``: ANSUR II stature and body mass)

The muscle groups are those of the library's arm (shoulder and elbow flexion):
``shifts.run_chunk`` reads them per worker, ``summary`` counts the limiting one.
"""
