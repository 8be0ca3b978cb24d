"""Tools around the pipeline: `gaitopt bench` (cost), the muscle and contact calibration
checks of `gaitopt model --check`, and `gaitopt robustness`."""
