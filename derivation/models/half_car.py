"""The paper's 6-DOF half car: body bounce and pitch, two seats, two unsprung masses.

Positions along the direction of travel from the body's centre of mass: front axle
+b1, rear axle -b2, driver seat +d1, passenger seat -d2 (notes, erratum 1). All
displacements positive upward, theta positive nose up. Springs are measured from
their unstretched length and gravity is in V; the engine shifts the coordinates to
the static equilibrium, which gives the static axle loads of eq. (3).
"""

from __future__ import annotations

from pathlib import Path

from ..model import Model
from ..notation import coordinate, parameters

y_a = coordinate("y_a", "y_a")
theta = coordinate("theta", r"\theta")
y_s1 = coordinate("y_s1", "y_{y1}")
y_s2 = coordinate("y_s2", "y_{y2}")
y_t1 = coordinate("y_t1", "y_{t1}")
y_t2 = coordinate("y_t2", "y_{t2}")

(m_a, J, m_s1, m_s2, m_t1, m_t2, b1, b2, d1, d2,
 k1, k2, k_t1, k_t2, k_s1, k_s2, c1, c2, c_t1, c_t2, c_s1, c_s2, g) = parameters(
    "m_a:m_a J m_s1:m_{y1} m_s2:m_{y2} m_t1:m_{t1} m_t2:m_{t2} b1:b_1 b2:b_2 d1:d_1 d2:d_2 "
    "k1:k_1 k2:k_2 k_t1:k_{t1} k_t2:k_{t2} k_s1:k_{y1} k_s2:k_{y2} "
    "c1:c_1 c2:c_2 c_t1:c_{t1} c_t2:c_{t2} c_s1:c_{y1} c_s2:c_{y2} g"
)

UNITS = {
    "m_a": "kg", "J": "kg m^2", "m_s1": "kg", "m_s2": "kg", "m_t1": "kg", "m_t2": "kg",
    "b1": "m", "b2": "m", "d1": "m", "d2": "m",
    "k1": "N/m", "k2": "N/m", "k_t1": "N/m", "k_t2": "N/m", "k_s1": "N/m", "k_s2": "N/m",
    "c1": "N s/m", "c2": "N s/m", "c_t1": "N s/m", "c_t2": "N s/m",
    "c_s1": "N s/m", "c_s2": "N s/m", "g": "m/s^2",
}


def body_point(arm):
    """Displacement and velocity of the body point at `arm` ahead of the centre of mass."""
    return y_a[0] + arm * theta[0], y_a[1] + arm * theta[1]


def energies(surface):
    front, rear = surface
    links = [  # (stiffness, damping, upper end, lower end): seat, suspension, tyre
        (k_s1, c_s1, body_point(d1), y_s1),
        (k_s2, c_s2, body_point(-d2), y_s2),
        (k1, c1, body_point(b1), y_t1),
        (k2, c2, body_point(-b2), y_t2),
        (k_t1, c_t1, y_t1[:2], (front.height, front.velocity)),
        (k_t2, c_t2, y_t2[:2], (rear.height, rear.velocity)),
    ]
    masses = [(m_a, y_a), (J, theta), (m_s1, y_s1), (m_s2, y_s2), (m_t1, y_t1), (m_t2, y_t2)]
    T = sum(m * q[1] ** 2 for m, q in masses) / 2
    V = sum(k * (top[0] - bottom[0]) ** 2 for k, _, top, bottom in links) / 2
    V += g * sum(m * q[0] for m, q in masses if q is not theta)
    R = sum(cc * (top[1] - bottom[1]) ** 2 for _, cc, top, bottom in links) / 2
    return T, V, R


def outputs(surface):
    """Tyre contact forces (static plus dynamic), N, positive in compression."""
    front, rear = surface
    return {
        "tyre_force_1": k_t1 * (front.height - y_t1[0]) + c_t1 * (front.velocity - y_t1[1]),
        "tyre_force_2": k_t2 * (rear.height - y_t2[0]) + c_t2 * (rear.velocity - y_t2[1]),
    }


MODEL = Model(
    name="half_car",
    title="6-DOF half car (body bounce and pitch, two seats, two unsprung masses)",
    coordinates=(y_a, theta, y_s1, y_s2, y_t1, y_t2),
    parameters=(m_a, J, m_s1, m_s2, m_t1, m_t2, b1, b2, d1, d2,
                k1, k2, k_t1, k_t2, k_s1, k_s2, c1, c2, c_t1, c_t2, c_s1, c_s2, g),
    contact_offsets=(b1, -b2),
    energies=energies,
    outputs=outputs,
    source=str(Path(__file__).resolve()),
    units=UNITS,
)
