"""tiresnow: a reproducible tire-snow terramechanics pipeline.

Sub-packages (lower floors never import higher ones):

- :mod:`tiresnow.dem`            the discrete-element engine (knows nothing of tires or files)
- :mod:`tiresnow.terramechanics` Bekker, rigid-wheel, improved and brush models (knows nothing of DEM)
- :mod:`tiresnow.analysis`       regressions, response surface, model errors, figures
- :mod:`tiresnow.rigs`           the plate-sinkage and tire rigs built on the engine, recording

All quantities are SI (m, s, kg, N, Pa, rad) unless a name says otherwise.
"""

__version__ = "0.1.0"
