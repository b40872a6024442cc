"""ArmFatigue's studies on its FMU and its C API: one command line, ``armfatigue``.

Subcommands (``armfatigue COMMAND --help``), one subpackage each:

* ``drilling``   -- the paper's drilling study (Ma et al. 2010, Sec. 4-5): Tables 5 and 6, Fig. 5-14
* ``population`` -- a workforce sampled from a population survey, run through the C API on Dask
* ``opensim``    -- an OpenSim trial (inverse kinematics and inverse dynamics) on the FMU
* ``met``        -- the fatigue rate k fitted to published endurance-time models (the Rust comparison)

Shared parts:

* ``cli``        -- the command line: subcommands, exit codes, one-line errors
* ``errors``     -- CommandError / UsageError, the exit codes, short numbers in messages
* ``outputs``    -- a command's result directory, written aside and put in place in one step
* ``artefacts``  -- where the build puts the FMU, the library and the comparison binary
* ``paper``      -- the paper's printed numbers and its drilling case
* ``fmu``        -- a small driver of the co-simulation FMU over fmpy
* ``capi``       -- the library's C API over ctypes
* ``formatting`` -- numbers, Markdown tables and CSV files
* ``plotting``   -- matplotlib (Agg) and the figures' common parts
"""

from .errors import CommandError, UsageError

__all__ = ["CommandError", "UsageError", "__version__"]
__version__ = "0.1.0"
