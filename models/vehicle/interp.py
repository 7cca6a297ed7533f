"""Small compiled interpolation helpers shared by the component kernels (numba, cached)."""

from __future__ import annotations

import numpy as np
from numba import njit


@njit(cache=True, error_model="numpy")
def interp1(x: float, xp: np.ndarray, fp: np.ndarray) -> float:
    """Linear interpolation on an increasing grid, held at the ends (np.interp for one scalar)."""
    n = xp.size
    if x <= xp[0]:
        return fp[0]
    if x >= xp[n - 1]:
        return fp[n - 1]
    lo, hi = 0, n - 1
    while hi - lo > 1:
        mid = (lo + hi) >> 1
        if xp[mid] <= x:
            lo = mid
        else:
            hi = mid
    t = (x - xp[lo]) / (xp[hi] - xp[lo])
    return fp[lo] + t * (fp[hi] - fp[lo])


@njit(cache=True, error_model="numpy")
def interp_uniform(x: float, x0: float, dx: float, fp: np.ndarray) -> float:
    """Linear interpolation on a uniform grid x0 + i*dx, held at the ends (O(1))."""
    u = (x - x0) / dx
    n = fp.size
    if u <= 0.0:
        return fp[0]
    if u >= n - 1:
        return fp[n - 1]
    i = int(u)
    t = u - i
    return fp[i] + t * (fp[i + 1] - fp[i])


@njit(cache=True, error_model="numpy")
def interp_uniform2(x: float, y: float, x0: float, dx: float, y0: float, dy: float,
                    table: np.ndarray) -> float:
    """Bilinear interpolation on a uniform grid (x0 + i dx, y0 + j dy), inputs clipped to the grid (O(1))."""
    nx, ny = table.shape
    u = (x - x0) / dx
    w = (y - y0) / dy
    if u < 0.0:
        u = 0.0
    elif u > nx - 1:
        u = nx - 1.0
    if w < 0.0:
        w = 0.0
    elif w > ny - 1:
        w = ny - 1.0
    i = min(int(u), nx - 2)
    j = min(int(w), ny - 2)
    tx = u - i
    ty = w - j
    return ((1 - tx) * (1 - ty) * table[i, j] + tx * (1 - ty) * table[i + 1, j]
            + (1 - tx) * ty * table[i, j + 1] + tx * ty * table[i + 1, j + 1])


def resample_uniform(xp: np.ndarray, fp: np.ndarray, n: int) -> tuple[float, float, np.ndarray]:
    """(x0, dx, values) of a piecewise-linear table resampled on n uniform points over its range."""
    x = np.linspace(xp[0], xp[-1], n)
    return float(xp[0]), float(x[1] - x[0]), np.interp(x, xp, fp)
