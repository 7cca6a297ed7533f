"""Training data from the engine model (`models.engine`), implementing `surrogates.training.Simulator`.

The map sample is the paper's timing-optimised map (seed 002 section 3.1): at every speed x fuelling point
the maximum brake torque over injection timings 335..355 deg in 1-degree steps, evaluated on the speed x
fraction-of-max-fuelling grid (`surrogates.map_grid`). The engine model's `operating_point` is vectorised
by broadcasting, so one call evaluates all speeds x fractions x timings of a design.
"""

from __future__ import annotations

import numpy as np

from surrogates.map_grid import FractionGrid
from surrogates.space import TABLE_1


def engine_model_version() -> str:
    """`models.engine.ENGINE_MODEL_VERSION` (a hash of the engine model's sources and constants)."""
    from models.engine import ENGINE_MODEL_VERSION

    return ENGINE_MODEL_VERSION


def _design(x: np.ndarray):
    from models.engine.design import EngineDesign

    values = np.asarray(x, dtype=float)
    return EngineDesign(**{n: float(v) for n, v in zip(TABLE_1.names, values, strict=True)})


def charge_density_ratio(X: np.ndarray, speed_rad_s: np.ndarray) -> np.ndarray:
    """Full-load intake charge density over R, p_im / T_im [Pa/K], per design (rows, TABLE_1 order) x speed.

    Algebraic (the engine model's boost profile and charge-air cooler, no cycle simulation), so the
    surrogate can afford it at every prediction. The smoke-limited fuelling is ~ trapped air / AFR ~
    (p_im / T_im) x volumetric efficiency, so dividing by it leaves the networks the smooth volumetric
    efficiency and removes the kink that the wastegate point puts into the boost over speed.
    """
    from types import SimpleNamespace

    from models.engine.boost import full_load_boost_pa, intake_manifold_temperature_k

    X = np.atleast_2d(np.asarray(X, dtype=float))
    w = np.asarray(speed_rad_s, dtype=float)
    i_boost, i_gate = TABLE_1.index("max_boost_pressure_pa"), TABLE_1.index("wastegate_speed_rad_s")
    out = np.empty((X.shape[0], w.size))
    for k, x in enumerate(X):
        # the two fields the boost profile reads; PIMmid (wastegate_boost_pressure_pa) at its default
        d = SimpleNamespace(max_boost_pressure_pa=x[i_boost], wastegate_speed_rad_s=x[i_gate],
                            wastegate_boost_pressure_pa=None)
        p = full_load_boost_pa(d, w)
        out[k] = p / intake_manifold_temperature_k(p)
    return out


class EngineModelSimulator:
    """The engine model as a training-data source (picklable: it holds no state)."""

    def version(self) -> str:
        return engine_model_version()

    def default_speed_grid_rad_s(self) -> np.ndarray:
        from models.engine import DEFAULT_SPEED_GRID_RAD_S

        return DEFAULT_SPEED_GRID_RAD_S

    def max_fuel(self, x: np.ndarray, speed_rad_s: np.ndarray) -> np.ndarray:
        from models.engine.operating import max_fuelling_curve

        return np.asarray(max_fuelling_curve(_design(x), np.asarray(speed_rad_s, dtype=float)), dtype=float)

    def map_on_fractions(self, x: np.ndarray, grid: FractionGrid) -> tuple[np.ndarray, np.ndarray]:
        """Max fuelling and timing-optimised torque by the engine model's own procedure (`engine_map`'s).

        `models.engine.optimised_torque` is the timing sweep that `engine_map(timing="optimised")` runs,
        callable at arbitrary points, so the fraction grid gets exactly the values the map would hold there.
        """
        from models.engine import optimised_torque

        design = _design(x)
        w = grid.speed_rad_s
        mf = self.max_fuel(x, w)
        fuel = grid.fuel_mg_per_stroke(mf)
        torque, _ = optimised_torque(design, np.broadcast_to(w[:, None], fuel.shape), fuel,
                                     max_fuel_mg_per_stroke=np.broadcast_to(mf[:, None], fuel.shape))
        return mf, np.asarray(torque, dtype=float)
