"""Use a generated kernel directly, without the vbi runtime (numpy + numba only).

A moving constant force P = 100 kN at 20 m/s on the paper's bridge, 8 modes: compare the
midspan deflection when the force is at midspan with the static P L^3 / (48 EI).
"""

import numpy as np

from vbi.generated import moving_force as kernel

print(kernel.__doc__.split("\n\n")[0])
print("parameters:", kernel.PARAMETER_NAMES)

values = {"L": 100.0, "EI": 3.6018e10, "rho": 20000.0, "c": 0.0,
          "u0": 0.0, "v": 20.0, "a": 0.0, "P": 1e5}
params = np.array([values[name] for name in kernel.PARAMETER_NAMES])
n_modes = 8
time = np.linspace(0.0, values["L"] / values["v"], 5001)  # force on the bridge
road = np.array([0.0, 1.0, 0.0, 0.0, 0.0, 0.0])  # smooth road table: [x0, h, r, r', ...]
state0 = np.zeros(2 * (kernel.N_VEHICLE + n_modes))
states = np.zeros((time.size, state0.size))
accelerations = np.zeros((time.size, state0.size // 2))
outputs = np.zeros((time.size, len(kernel.OUTPUT_NAMES)))
assert kernel.rk4(time, state0, params, road, states, accelerations, outputs) == -1

midspan = outputs[:, kernel.OUTPUT_NAMES.index("midspan_deflection")]
static = values["P"] * values["L"] ** 3 / (48 * values["EI"])
print(f"midspan deflection with the force at midspan: {midspan[time.size // 2]:.6e} m")
print(f"static -P L^3 / (48 EI):                      {-static:.6e} m")
print(f"peak dynamic amplification: {np.abs(midspan).max() / static:.4f}")
