"""USDEID: planar SSP gait prediction by inverse dynamics without forward integration.

Reproduces Rahmati, Rostami & Beigzadeh (2018), Technol Health Care 26(6):889-907, with the
reconstruction of ``docs/facts.md`` section 6.1.4 (see ``docs/usdeid.md``).
Entry points: ``usdeid.run.run`` and ``usdeid.report.report``, reached through
`gaitopt.methods.METHODS` (imported on first use: they load scipy, CasADi and pyplot).
"""
