"""Training the engine surrogate: Latin hypercube -> engine model (parallel) -> RBF networks -> k-fold CV.

Seed 002 section 3.1: two Latin hypercubes over Table 1, 150 samples for the torque-map network and 300
for the maximum-fuelling network; cross-validation gave < 5 % mean relative error for both. The
simulator is pluggable (`EngineModelSimulator` runs `models.engine`; tests use a closed-form engine) and
must be picklable, because samples are simulated in a process pool.
"""

from __future__ import annotations

import datetime as _dt
import os
import sys
import time
import warnings
from collections.abc import Callable
from concurrent.futures import ProcessPoolExecutor
from dataclasses import asdict, dataclass, field
from typing import Protocol

import numpy as np
import sklearn
from sklearn.exceptions import ConvergenceWarning

from surrogates.cv import CVReport, cv_report, out_of_fold_predictions
from surrogates.doe import latin_hypercube
from surrogates.engine_surrogate import EngineSurrogate, bmep_pa, fuel_density_kg_m3, target_scale_factors
from surrogates.map_grid import FractionGrid
from surrogates.progress import ProgressBar
from surrogates.rbf import RBFNetwork
from surrogates.space import MAP_INPUTS, TABLE_1, DesignSpace

# Map points counted in the relative CV error: fuelling >= 25 % of full load. Seed 002 section 4.2 puts
# the map's lower fuel bound at 25 % of the minimum full-load fuelling; below it brake torque passes
# through zero (motoring -> firing), where a relative error is meaningless. All points, including the
# motoring column, are covered by the second figure, the error relative to full-load torque.
MIN_COUNTED_FRACTION = 0.25


class Simulator(Protocol):
    """What training needs from an engine model, for one design `x` (SI, `TABLE_1` order)."""

    def max_fuel(self, x: np.ndarray, speed_rad_s: np.ndarray) -> np.ndarray:
        """Maximum fuelling [mg/stroke] at each speed."""

    def map_on_fractions(self, x: np.ndarray, grid: FractionGrid) -> tuple[np.ndarray, np.ndarray]:
        """(max fuelling [mg/stroke] (n_speed,), timing-optimised torque [N m] (n_speed, n_fraction))."""

    def version(self) -> str | None:
        """Version string of the model, stored in the artifact's provenance."""

    def default_speed_grid_rad_s(self) -> np.ndarray:
        """Speed grid [rad/s] used when the configuration does not give one."""


@dataclass(frozen=True)
class TrainingConfig:
    """Everything that determines a trained surrogate (with the simulator)."""

    samples_map: int = 150  # seed 002 section 3.1
    samples_fuel: int = 300  # seed 002 section 3.1
    folds: int = 5
    seed_map: int = 2004
    seed_fuel: int = 2005
    optimization: str | None = "random-cd"
    speed_rad_s: tuple[float, ...] | None = None  # None: the simulator's default grid
    fraction: tuple[float, ...] = tuple(np.round(np.linspace(0.0, 1.0, 11), 12))
    map_inputs: tuple[str, ...] = MAP_INPUTS  # the optimised map does not depend on injection timing
    # The engine model evaluates the smoke limit at one reference timing (models.engine.operating,
    # MAX_FUEL_REFERENCE_TIMING_DEG), so the max-fuelling curve does not depend on injection timing either.
    fuel_inputs: tuple[str, ...] = MAP_INPUTS
    # RBFNetwork parameters of both networks. Per-input weights (anisotropic) lowered the CV error on the
    # engine model's data from 0.35 % to 0.23 % (map) and 0.22 % to 0.07 % (fuelling); see the report.
    network: dict = field(default_factory=lambda: {"anisotropic": True})
    compare: bool = True  # also cross-validate the stock comparison regressor on the same folds
    workers: int | None = None  # processes for simulation; None: os.cpu_count()
    n_cylinders: int = 6
    # "charge_density": divide both targets by the algebraic full-load p_im / T_im (see engine_surrogate);
    # needs the engine model's boost profile at prediction time. "displacement": displacement only.
    target_scaling: str = "charge_density"

    def __post_init__(self) -> None:
        if self.target_scaling not in ("displacement", "charge_density"):
            raise ValueError("TrainingConfig.target_scaling: must be 'displacement' or 'charge_density', "
                             f"got {self.target_scaling!r}")
        for name in ("samples_map", "samples_fuel"):
            v = getattr(self, name)
            if not isinstance(v, int) or v < max(3, self.folds):
                raise ValueError(f"TrainingConfig.{name}: must be an integer >= max(3, folds), got {v!r}")
        if not isinstance(self.folds, int) or self.folds < 2:
            raise ValueError(f"TrainingConfig.folds: must be an integer >= 2, got {self.folds!r}")


def comparison_regressor(n_inputs: int):
    """The stock scikit-learn regressor the report compares with: an anisotropic Gaussian process.

    MinMax-scaled inputs, constant x Matern(5/2) kernel with one length scale per input plus a white-noise
    term, hyperparameters by maximum marginal likelihood, standardised outputs. (With a squared-exponential
    kernel instead, the marginal-likelihood optimiser stalled at length scales ~0.02 on the fuelling data
    and cross-validated at 8.8 % mean error, so that would have been an unfair straw man.)
    """
    from sklearn.gaussian_process import GaussianProcessRegressor
    from sklearn.gaussian_process.kernels import ConstantKernel, Matern, WhiteKernel
    from sklearn.pipeline import make_pipeline
    from sklearn.preprocessing import MinMaxScaler

    kernel = (ConstantKernel(1.0, (1e-3, 1e4)) * Matern(np.ones(n_inputs), (1e-2, 1e3), nu=2.5)
              + WhiteKernel(1e-6, (1e-14, 1e-1)))
    return make_pipeline(MinMaxScaler(), GaussianProcessRegressor(kernel, normalize_y=True, random_state=0))


def _simulate_map(args):
    simulator, x, grid = args
    try:
        return simulator.map_on_fractions(x, grid)
    except (ValueError, ArithmeticError, RuntimeError) as exc:  # a design the model cannot evaluate
        return exc


def _simulate_fuel(args):
    simulator, x, speed = args
    try:
        return simulator.max_fuel(x, speed)
    except (ValueError, ArithmeticError, RuntimeError) as exc:
        return exc


def run_parallel(fn: Callable, jobs: list, *, workers: int | None, label: str, progress: bool) -> list:
    """`[fn(j) for j in jobs]` over a process pool (in order), with an optional progress bar."""
    workers = (os.cpu_count() or 1) if workers is None else workers
    bar = ProgressBar(len(jobs), label) if progress else None
    out = []
    if workers <= 1:
        results = map(fn, jobs)
        pool = None
    else:
        pool = ProcessPoolExecutor(workers)
        results = pool.map(fn, jobs, chunksize=max(1, len(jobs) // (8 * workers)))
    try:
        for r in results:
            out.append(r)
            if bar is not None:
                bar.update()
    finally:
        if pool is not None:
            pool.shutdown()
        if bar is not None:
            bar.close()
    return out


@dataclass
class TrainingData:
    """Simulated samples: inputs (SI, TABLE_1 order) and outputs on the grid; failed samples dropped."""

    grid: FractionGrid
    x_map: np.ndarray
    max_fuel_map: np.ndarray  # (n, n_speed), the max fuelling of the map samples (defines the fractions)
    torque: np.ndarray  # (n, n_speed, n_fraction)
    x_fuel: np.ndarray
    max_fuel: np.ndarray  # (n, n_speed)
    n_failed_map: int = 0
    n_failed_fuel: int = 0
    simulate_map_seconds: float = 0.0
    simulate_fuel_seconds: float = 0.0


def generate_data(config: TrainingConfig, simulator: Simulator, *, progress: bool = False) -> TrainingData:
    """Run the simulator on both Latin hypercubes (in parallel)."""
    speed = np.asarray(config.speed_rad_s if config.speed_rad_s is not None
                       else simulator.default_speed_grid_rad_s(), dtype=float)
    grid = FractionGrid(speed, np.asarray(config.fraction, dtype=float))
    x_map = latin_hypercube(config.samples_map, seed=config.seed_map, optimization=config.optimization)
    x_fuel = latin_hypercube(config.samples_fuel, seed=config.seed_fuel, optimization=config.optimization)

    t0 = time.perf_counter()
    res = run_parallel(_simulate_map, [(simulator, x, grid) for x in x_map], workers=config.workers,
                       label="map samples", progress=progress)
    t_map = time.perf_counter() - t0
    ok = [not isinstance(r, Exception) and np.all(np.isfinite(r[0])) and np.all(np.isfinite(r[1]))
          for r in res]
    mf_map = np.array([r[0] for r, k in zip(res, ok, strict=True) if k]).reshape(-1, speed.size)
    torque = np.array([r[1] for r, k in zip(res, ok, strict=True) if k]).reshape(-1, *grid.shape)

    t0 = time.perf_counter()
    res = run_parallel(_simulate_fuel, [(simulator, x, speed) for x in x_fuel], workers=config.workers,
                       label="fuel samples", progress=progress)
    t_fuel = time.perf_counter() - t0
    okf = [not isinstance(r, Exception) and np.all(np.isfinite(r)) and np.all(np.asarray(r) > 0) for r in res]
    mf = np.array([r for r, k in zip(res, okf, strict=True) if k]).reshape(-1, speed.size)
    return TrainingData(grid, x_map[np.array(ok, dtype=bool)], mf_map, torque,
                        x_fuel[np.array(okf, dtype=bool)], mf, int(len(ok) - sum(ok)),
                        int(len(okf) - sum(okf)), t_map, t_fuel)


def _columns(space: DesignSpace, names: tuple[str, ...]) -> np.ndarray:
    return np.array([space.index(n) for n in names])


def map_targets(data: TrainingData, n_cylinders: int = 6, scaling: str = "displacement") -> np.ndarray:
    """Map-network target: bmep [Pa] (/ charge density ratio) on the fraction grid, one row per sample."""
    disp = data.x_map[:, TABLE_1.index("displacement_m3")]
    s = target_scale_factors(data.x_map, data.grid.speed_rad_s, scaling)
    return (bmep_pa(data.torque, disp[:, None, None]) / s[:, :, None]).reshape(len(disp), -1)


def fuel_targets(data: TrainingData, n_cylinders: int = 6, scaling: str = "displacement") -> np.ndarray:
    """Fuelling-network target: max fuel per cycle over one cylinder's swept volume [kg/m^3] (/ ratio)."""
    disp = data.x_fuel[:, TABLE_1.index("displacement_m3")]
    s = target_scale_factors(data.x_fuel, data.grid.speed_rad_s, scaling)
    return fuel_density_kg_m3(data.max_fuel, disp[:, None], n_cylinders) / s


def cross_validate_networks(data: TrainingData, config: TrainingConfig) -> dict:
    """k-fold CV of both networks (and of the comparison regressor on the same folds), in physical units.

    Map: relative torque error at points with fuelling fraction >= MIN_COUNTED_FRACTION, and error
    relative to the same speed's full-load torque at every point. Fuelling: relative max-fuel error.
    Relative errors of bmep equal those of torque (same displacement factor), so the CV runs on the
    networks' own targets.
    """
    n_s, n_f = data.grid.shape
    ym = map_targets(data, config.n_cylinders, config.target_scaling)
    yf = fuel_targets(data, config.n_cylinders, config.target_scaling)
    xm = data.x_map[:, _columns(TABLE_1, config.map_inputs)]
    xf = data.x_fuel[:, _columns(TABLE_1, config.fuel_inputs)]
    counted = np.broadcast_to(data.grid.fraction >= MIN_COUNTED_FRACTION - 1e-12, (n_s, n_f)).ravel()
    mask = np.broadcast_to(counted, ym.shape)
    full_load = np.repeat(ym.reshape(-1, n_s, n_f)[:, :, -1:], n_f, axis=2).reshape(ym.shape)

    estimators = {"rbf": RBFNetwork(**config.network)}
    if config.compare:
        estimators["comparison"] = None
    out: dict = {"map": {}, "fuel": {}}
    with warnings.catch_warnings():
        # the GP's optimiser warns when a length scale reaches its bound (an input that hardly matters)
        warnings.simplefilter("ignore", ConvergenceWarning)
        for key in estimators:
            _cv_one(key, estimators[key], xm, ym, xf, yf, mask, full_load, config, out)
    return out


def _cv_one(key, est, xm, ym, xf, yf, mask, full_load, config, out) -> None:
    em = est or comparison_regressor(xm.shape[1])
    ef = est or comparison_regressor(xf.shape[1])
    jobs = config.workers if config.workers is not None else (os.cpu_count() or 1)
    pred, fold_of, secs = out_of_fold_predictions(em, xm, ym, n_folds=config.folds, seed=config.seed_map,
                                                  n_jobs=jobs, quiet=True)
    out["map"][key] = {
        "relative": cv_report(pred, ym, fold_of, name=_name(em), seed=config.seed_map, fit_seconds=secs,
                              mask=mask),
        "full_load_normalised": cv_report(pred, ym, fold_of, name=_name(em), seed=config.seed_map,
                                          fit_seconds=secs, reference=full_load),
    }
    pred, fold_of, secs = out_of_fold_predictions(ef, xf, yf, n_folds=config.folds, seed=config.seed_fuel,
                                                  n_jobs=jobs, quiet=True)
    out["fuel"][key] = {"relative": cv_report(pred, yf, fold_of, name=_name(ef), seed=config.seed_fuel,
                                              fit_seconds=secs)}


def _name(est) -> str:
    steps = getattr(est, "steps", None)
    return " + ".join(type(s).__name__ for _, s in steps) if steps else type(est).__name__


def fit_surrogate(data: TrainingData, config: TrainingConfig, *, engine_model_version: str | None = None,
                  extra_provenance: dict | None = None) -> EngineSurrogate:
    """Fit both networks on all samples and wrap them with grid, training box and provenance."""
    xm = data.x_map[:, _columns(TABLE_1, config.map_inputs)]
    xf = data.x_fuel[:, _columns(TABLE_1, config.fuel_inputs)]
    t0 = time.perf_counter()
    ym = map_targets(data, config.n_cylinders, config.target_scaling)
    yf = fuel_targets(data, config.n_cylinders, config.target_scaling)
    map_net = RBFNetwork(**config.network).fit(xm, ym)
    t1 = time.perf_counter()
    fuel_net = RBFNetwork(**config.network).fit(xf, yf)
    t2 = time.perf_counter()
    provenance = {
        "engine_model_version": engine_model_version,
        "doe": {"map": {"seed": config.seed_map, "n_samples": config.samples_map,
                        "n_used": len(data.x_map), "optimization": config.optimization},
                "fuel": {"seed": config.seed_fuel, "n_samples": config.samples_fuel,
                         "n_used": len(data.x_fuel), "optimization": config.optimization},
                "generator": "scipy.stats.qmc.LatinHypercube over seed 002 Table 1"},
        "fit_seconds": {"map": t1 - t0, "fuel": t2 - t1},
        "sklearn_version": sklearn.__version__,
        "numpy_version": np.__version__,
        "created_utc": _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
        "config": {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(config).items()
                   if k not in ("workers",)},
        "networks": {
            "map": {"width_factor": map_net.width_factor_, "sigma": map_net.sigma_, "alpha": map_net.alpha_,
                    "n_centres": int(map_net.centers_.shape[0]), "target": "bmep_pa on speed x fraction",
                    "target_scaling": config.target_scaling},
            "fuel": {"width_factor": fuel_net.width_factor_, "sigma": fuel_net.sigma_,
                     "alpha": fuel_net.alpha_, "n_centres": int(fuel_net.centers_.shape[0]),
                     "target": "max fuel per cycle / cylinder swept volume [kg/m^3] on speed",
                     "target_scaling": config.target_scaling},
        },
        **(extra_provenance or {}),
    }
    return EngineSurrogate(map_net, fuel_net, data.grid, TABLE_1, tuple(config.map_inputs),
                           tuple(config.fuel_inputs), config.n_cylinders, provenance, config.target_scaling)


def train_surrogate(config: TrainingConfig = TrainingConfig(), simulator: Simulator | None = None, *,
                    progress: bool = False) -> EngineSurrogate:
    """Simulate, cross-validate and fit; timings and CV figures go into the surrogate's provenance."""
    if simulator is None:
        from surrogates.engine_data import EngineModelSimulator

        simulator = EngineModelSimulator()
    t0 = time.perf_counter()
    data = generate_data(config, simulator, progress=progress)
    t1 = time.perf_counter()
    if progress:
        what = "RBF networks" + (" and the Gaussian-process comparison" if config.compare else "")
        print(f"{config.folds}-fold cross-validation of the {what} ...", file=sys.stderr, flush=True)
    cv = cross_validate_networks(data, config)
    t2 = time.perf_counter()
    if progress:
        print(f"cross-validation {t2 - t1:.1f} s; fitting both networks on all samples ...", file=sys.stderr,
              flush=True)
    surrogate = fit_surrogate(data, config, engine_model_version=simulator.version())
    t3 = time.perf_counter()
    if progress:
        print(f"fit {t3 - t2:.1f} s; total {t3 - t0:.1f} s", file=sys.stderr, flush=True)
    surrogate.provenance.update({
        "cv": _cv_to_dict(cv),
        "failed_samples": {"map": data.n_failed_map, "fuel": data.n_failed_fuel},
        "seconds": {"simulate_map": data.simulate_map_seconds, "simulate_fuel": data.simulate_fuel_seconds,
                    "cross_validation": t2 - t1, "fit": t3 - t2, "total": t3 - t0},
        "min_counted_fraction": MIN_COUNTED_FRACTION,
    })
    return surrogate


def _cv_to_dict(cv: dict) -> dict:
    return {net: {est: {k: (r.to_dict() if isinstance(r, CVReport) else r) for k, r in d.items()}
                  for est, d in per.items()} for net, per in cv.items()}


def summary(provenance: dict) -> dict:
    """The per-network figures of `truck-atc surrogates report`: samples, folds, CV errors, seconds."""
    cv = provenance.get("cv", {})
    secs = provenance.get("seconds", {})
    out = {}
    for net in ("map", "fuel"):
        if net not in cv:
            continue
        rel = cv[net]["rbf"]["relative"]
        item = {
            "samples": provenance["doe"][net]["n_used"],
            "folds": rel["n_folds"],
            "mean_relative_cv_error": rel["mean_relative_error"],
            "max_relative_cv_error": rel["max_relative_error"],
            "per_fold": [{k: f[k] for k in ("fold", "n_test", "mean_relative_error", "max_relative_error")}
                         for f in rel["folds"]],
            "training_seconds": secs.get(f"simulate_{net}", 0.0) + provenance["fit_seconds"][net],
            "simulation_seconds": secs.get(f"simulate_{net}", 0.0),
            "fit_seconds": provenance["fit_seconds"][net],
        }
        if net == "map":
            fl = cv[net]["rbf"]["full_load_normalised"]
            item["mean_error_over_full_load_torque"] = fl["mean_relative_error"]
            item["max_error_over_full_load_torque"] = fl["max_relative_error"]
            item["counted_points"] = f"fuelling >= {provenance.get('min_counted_fraction')} x max fuelling"
        if "comparison" in cv[net]:
            c = cv[net]["comparison"]["relative"]
            item["comparison"] = {"estimator": c["estimator"],
                                  "mean_relative_cv_error": c["mean_relative_error"],
                                  "max_relative_cv_error": c["max_relative_error"],
                                  "cv_fit_seconds": c["fit_seconds"]}
        out[net] = item
    return out
