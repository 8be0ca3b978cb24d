"""gaitopt: predictive gait simulation with MuJoCo, reflex control and CMA-ES.

Modules, in data-flow order: scenario -> model -> controller -> simulation ->
objectives -> optimiser -> results -> evaluation -> report (see README.md).
"""

__version__ = "0.1.0"
