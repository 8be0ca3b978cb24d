# Tiny USDEID scenario for CI: one speed, 12 nodes, 4 harmonics.
method: usdeid
name: usdeid_tiny
speeds: [1.55]
timing: {nodes: 12, intervals: 11, reference_interval: 0.0502}
fourier: {harmonics: 4}
constraints: {posture_tol_deg: 10.0}
optimizer: {method: slsqp, max_iter: 150, restore_iter: 40}
