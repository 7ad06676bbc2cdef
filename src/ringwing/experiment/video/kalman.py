"""A constant-acceleration Kalman filter in the image plane, and its Rauch-Tung-Striebel smoother.

The state is ``(x, vx, ax, y, vy, ay)`` in pixels and frames (velocity in px/frame, acceleration
in px/frame^2): a thrown object's image moves with slowly changing acceleration (gravity, drag,
perspective), so the model predicts a parabola and its process noise is white jerk (Bar-Shalom,
Li & Kirubarajan, *Estimation with Applications to Tracking and Navigation*, 2001, sec. 6.3.3:
the discretised continuous Wiener-process acceleration model, spectral density ``q`` in
px^2/frame^5).  The measurements are the centroids, with noise ``r`` px in each coordinate.
Written on numpy (six states: nothing to gain from a library).
"""

from __future__ import annotations

import numpy as np

_AXIS_F = np.array([[1.0, 1.0, 0.5], [0.0, 1.0, 1.0], [0.0, 0.0, 1.0]])
_AXIS_Q = np.array([[1 / 20, 1 / 8, 1 / 6], [1 / 8, 1 / 3, 1 / 2], [1 / 6, 1 / 2, 1.0]])
#: Transition over one frame, and the measured components (x, y).
F = np.kron(np.eye(2), _AXIS_F)
H = np.zeros((2, 6))
H[0, 0] = H[1, 3] = 1.0


def transition(dt: float) -> np.ndarray:
    """The transition over ``dt`` frames (a variable frame rate's intervals are not all 1)."""
    if dt == 1.0:
        return F
    axis = np.array([[1.0, dt, 0.5 * dt * dt], [0.0, 1.0, dt], [0.0, 0.0, 1.0]])
    return np.kron(np.eye(2), axis)


def process_noise(q: float, dt: float) -> np.ndarray:
    """White-jerk process noise over ``dt`` frames (Bar-Shalom et al. 2001, eq. 6.3.3-5)."""
    axis = np.array([[dt**5 / 20, dt**4 / 8, dt**3 / 6], [dt**4 / 8, dt**3 / 3, dt**2 / 2],
                     [dt**3 / 6, dt**2 / 2, dt]])
    return np.kron(np.eye(2), q * axis)


class ConstantAcceleration:
    """The filter's state, its covariance, and one frame's predict and update.

    Parameters
    ----------
    q : float
        Jerk spectral density (px^2/frame^5).
    r : float
        Measurement noise of a centroid coordinate (px).
    """

    def __init__(self, q: float, r: float):
        self.q = q
        self.Q = np.kron(np.eye(2), q * _AXIS_Q)
        self.F = F
        self.R = np.eye(2) * r * r
        self.x = np.zeros(6)
        self.P = np.eye(6)

    def start(self, x: float, y: float, sigma_v: float, sigma_a: float) -> None:
        """Begin at a measured position with unknown velocity and acceleration (their sigmas)."""
        self.x = np.array([x, 0.0, 0.0, y, 0.0, 0.0])
        self.P = np.diag([self.R[0, 0], sigma_v**2, sigma_a**2, self.R[1, 1], sigma_v**2, sigma_a**2])

    def predict(self, dt: float = 1.0) -> None:
        """Advance ``dt`` frames (one by default); the transition used is kept in ``F``."""
        F_dt = transition(dt)
        Q = self.Q if dt == 1.0 else process_noise(self.q, dt)
        self.F = F_dt
        self.x = F_dt @ self.x
        self.P = F_dt @ self.P @ F_dt.T + Q

    @property
    def position(self) -> tuple[float, float]:
        return float(self.x[0]), float(self.x[3])

    def innovation_covariance(self) -> np.ndarray:
        """S = H P H' + R: the spread of the next measurement about the prediction (px^2)."""
        return H @ self.P @ H.T + self.R

    def distances(self, points: np.ndarray) -> np.ndarray:
        """Squared Mahalanobis distances of measured points (n x 2) from the prediction."""
        residual = np.asarray(points, dtype=float).reshape(-1, 2) - (H @ self.x)
        inverse = np.linalg.inv(self.innovation_covariance())
        return np.einsum("ni,ij,nj->n", residual, inverse, residual)

    def update(self, x: float, y: float) -> None:
        """Take a measurement (Joseph form: the covariance stays symmetric and positive)."""
        S = self.innovation_covariance()
        K = self.P @ H.T @ np.linalg.inv(S)
        self.x = self.x + K @ (np.array([x, y]) - H @ self.x)
        A = np.eye(6) - K @ H
        self.P = A @ self.P @ A.T + K @ self.R @ K.T


def smooth(filtered: list, predicted: list, transitions: list | None = None) -> list:
    """Rauch-Tung-Striebel: the states given every measurement of a segment, before and after.

    Parameters
    ----------
    filtered : list of (x, P)
        The filter's state after each frame's update (or its prediction where nothing was measured).
    predicted : list of (x, P)
        The prediction for each frame (the first one's is unused).
    transitions : list of arrays, optional
        The transition into each frame (the first one's is unused); default: one frame each.

    Returns
    -------
    list of (x, P)
        The smoothed states, frame by frame.
    """
    out = [None] * len(filtered)
    out[-1] = filtered[-1]
    for k in range(len(filtered) - 2, -1, -1):
        xf, Pf = filtered[k]
        xp, Pp = predicted[k + 1]
        xs, Ps = out[k + 1]
        F_k = F if transitions is None else transitions[k + 1]
        C = Pf @ F_k.T @ np.linalg.inv(Pp)
        out[k] = (xf + C @ (xs - xp), Pf + C @ (Ps - Pp) @ C.T)
    return out
