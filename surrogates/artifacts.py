"""Surrogate artifacts: numpy arrays in `<name>.npz` plus provenance in `<name>.json`, never pickle.

The npz is read with `allow_pickle=False` and its SHA-256 is stored in the JSON, so a swapped or
truncated file is detected. float64 arrays and JSON floats (shortest repr) both round-trip exactly, so a
loaded surrogate predicts bit-identically to the saved one. Provenance records the engine-model version
the training data came from; loading under a different engine model warns (`EngineModelMismatchWarning`).
"""

from __future__ import annotations

import hashlib
import io
import json
import warnings
from pathlib import Path

import numpy as np

from surrogates.engine_surrogate import EngineSurrogate
from surrogates.map_grid import FractionGrid
from surrogates.rbf import RBFNetwork
from surrogates.space import DesignSpace

FORMAT = "truck-atc-engine-surrogate"
FORMAT_VERSION = 1
ARTIFACT_DIR = Path(__file__).resolve().parent / "pretrained"
DEFAULT_ARTIFACT = ARTIFACT_DIR / "engine_default"


class EngineModelMismatchWarning(UserWarning):
    """The surrogate was trained on a different version of the engine model than the one installed."""


def current_engine_model_version() -> str:
    """The installed engine model's version, `models.engine.ENGINE_MODEL_VERSION`."""
    from surrogates.engine_data import engine_model_version

    return engine_model_version()


def _stem(path) -> Path:
    p = Path(path)
    return p.with_suffix("") if p.suffix in (".npz", ".json") else p


def save_surrogate(surrogate: EngineSurrogate, path) -> tuple[Path, Path]:
    """Write the artifact pair; returns (npz path, json path)."""
    stem = _stem(path)
    stem.parent.mkdir(parents=True, exist_ok=True)
    map_arrays, map_meta = surrogate.map_network.to_arrays("map/")
    fuel_arrays, fuel_meta = surrogate.fuel_network.to_arrays("fuel/")
    arrays = {**map_arrays, **fuel_arrays, "grid/speed_rad_s": surrogate.grid.speed_rad_s,
              "grid/fraction": surrogate.grid.fraction}
    buf = io.BytesIO()
    np.savez(buf, **arrays)
    data = buf.getvalue()
    meta = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "npz_sha256": hashlib.sha256(data).hexdigest(),
        "space": {"names": list(surrogate.space.names), "lower": list(surrogate.space.lower),
                  "upper": list(surrogate.space.upper)},
        "map_inputs": list(surrogate.map_inputs),
        "fuel_inputs": list(surrogate.fuel_inputs),
        "n_cylinders": surrogate.n_cylinders,
        "target_scaling": surrogate.target_scaling,
        "map_network": map_meta,
        "fuel_network": fuel_meta,
        "provenance": surrogate.provenance,
    }
    npz_path, json_path = stem.with_suffix(".npz"), stem.with_suffix(".json")
    npz_path.write_bytes(data)
    json_path.write_text(json.dumps(meta, indent=1, sort_keys=True) + "\n")
    return npz_path, json_path


def read_metadata(path) -> dict:
    """The JSON half of an artifact (provenance, CV figures) without loading the networks."""
    json_path = _stem(path).with_suffix(".json")
    meta = json.loads(json_path.read_text())
    if meta.get("format") != FORMAT:
        raise ValueError(f"{json_path}: not a {FORMAT} artifact (format={meta.get('format')!r})")
    if meta.get("format_version") != FORMAT_VERSION:
        raise ValueError(f"{json_path}: format_version {meta.get('format_version')!r} is not supported "
                         f"(this code reads {FORMAT_VERSION})")
    return meta


def load_surrogate(path, *, check_engine_version: bool = True) -> EngineSurrogate:
    """Read an artifact pair written by `save_surrogate`."""
    stem = _stem(path)
    meta = read_metadata(stem)
    data = stem.with_suffix(".npz").read_bytes()
    if hashlib.sha256(data).hexdigest() != meta["npz_sha256"]:
        raise ValueError(f"{stem}.npz: checksum does not match {stem}.json (file replaced or corrupted)")
    with np.load(io.BytesIO(data), allow_pickle=False) as npz:
        arrays = {k: npz[k] for k in npz.files}
    surrogate = EngineSurrogate(
        map_network=RBFNetwork.from_arrays(arrays, meta["map_network"], "map/"),
        fuel_network=RBFNetwork.from_arrays(arrays, meta["fuel_network"], "fuel/"),
        grid=FractionGrid(arrays["grid/speed_rad_s"], arrays["grid/fraction"]),
        space=DesignSpace(tuple(meta["space"]["names"]), tuple(meta["space"]["lower"]),
                          tuple(meta["space"]["upper"])),
        map_inputs=tuple(meta["map_inputs"]),
        fuel_inputs=tuple(meta["fuel_inputs"]),
        n_cylinders=int(meta["n_cylinders"]),
        provenance=meta["provenance"],
        target_scaling=meta.get("target_scaling", "displacement"),
    )
    if check_engine_version:
        check_engine_model_version(surrogate.provenance.get("engine_model_version"), source=str(stem))
    return surrogate


def check_engine_model_version(trained_on: str | None, *, source: str = "surrogate") -> bool:
    """Warn (EngineModelMismatchWarning) unless `trained_on` equals the installed engine-model version."""
    current = current_engine_model_version()
    if trained_on is not None and current is not None and trained_on == current:
        return True
    warnings.warn(
        f"{source}: trained on engine model version {trained_on!r}, but the installed engine model is "
        f"{current!r}; its predictions may not match the engine model. Retrain with "
        "`truck-atc surrogates train`.", EngineModelMismatchWarning, stacklevel=3)
    return False


def load_default(*, check_engine_version: bool = True) -> EngineSurrogate:
    """The pre-trained surrogate shipped in the package (150 map samples, 300 fuelling samples)."""
    if not DEFAULT_ARTIFACT.with_suffix(".npz").exists():
        raise FileNotFoundError(f"{DEFAULT_ARTIFACT}.npz: no default artifact shipped; run "
                                "`truck-atc surrogates train`")
    return load_surrogate(DEFAULT_ARTIFACT, check_engine_version=check_engine_version)
