"""The fatigue rate k fitted to published maximum-endurance-time (MET) models
(``armfatigue met``).

The numbers are computed by the Rust crate (the example binary
``met_comparison``); this package runs it and formats its CSV files.

* ``command`` -- the command line: runs the binary into the result directory, writes the report and figure
* ``results`` -- reads the binary's CSV files and formats them as Markdown
* ``figure``  -- endurance time against load: every model, the paper's k, the fitted k, the three-compartment model
"""
