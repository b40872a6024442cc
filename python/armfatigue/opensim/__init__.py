"""An OpenSim trial on the FMU (``armfatigue opensim``).

* ``storage``  -- OpenSim's text Storage files (.mot coordinates, .sto inverse dynamics)
* ``motion``   -- OpenSim's arm coordinates as the FMU's joints: the mapping, plausible ranges, derivatives
* ``coupling`` -- a trial read and checked, and the FMU driven by it, repeated, with each frame held
* ``report``   -- the CSV files and the comparison of the FMU's own torques with OpenSim's (Markdown)
* ``figure``   -- its figure
* ``command``  -- the command line

The moments come from the trial's inverse dynamics file; another source of
moments (a model's own inverse dynamics, say) enters as a ``Trial`` with the
same fields (``coupling.Trial``).
"""
