"""Virtual workers: body size from a population data file (or the command
line) and strength positions z, sampled reproducibly from one seed.

All draws come from one numpy Generator in the client, before any work is
handed out: worker i's five standard normals are row i of one (n, 5) draw, so
the sample depends on the seed alone (and the first k workers are the same
for any n ≥ k), never on chunking or on the Dask workers. Row i holds

    g0  sex: a man when Φ(g0) < share of men
    g1  stature:           s = g1
    g2  body mass:         m = ρ_sm g1 + √(1 − ρ_sm²) g2
    g3  shoulder strength: z_shoulder = g3
    g4  elbow strength:    z_elbow = ρ_z g3 + √(1 − ρ_z²) g4

Each standard score (s, m, z) is clipped to ±4, the library's domain for z
(the clip touches 6.3 in 100 000 draws; the counts are reported), and body
size is mean + score·SD of the worker's group, or of --stature / --mass.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from statistics import NormalDist

import numpy as np

from ..errors import UsageError

CLIP = 4.0  # |score| at most this many SDs
SEXES = ("men", "women")


@dataclass(frozen=True)
class Normal:
    mean: float
    sd: float
    source: str = "command line"
    confidence: str = ""


@dataclass(frozen=True)
class Group:
    sample_size: int
    stature: Normal  # [m]
    mass: Normal  # [kg]


@dataclass(frozen=True)
class PopulationData:
    path: Path
    name: str
    groups: dict  # "men" / "women" -> Group
    share_men: float
    share_men_source: str
    stature_mass_correlation: float
    correlation_source: str


def _bad(path: Path, what: str) -> UsageError:
    return UsageError(f"{path}: {what}")


def _normal(path: Path, obj, where: str) -> Normal:
    try:
        n = Normal(float(obj["mean"]), float(obj["sd"]), str(obj["source"]), str(obj.get("confidence", "")))
    except (KeyError, TypeError, ValueError) as e:
        raise _bad(path, f"{where}: expected {{mean, sd, source}} ({e})") from e
    if not (math.isfinite(n.mean) and math.isfinite(n.sd) and n.sd >= 0):
        raise _bad(path, f"{where}: mean and SD must be finite, SD >= 0")
    return n


def read_population(path: Path) -> PopulationData:
    """The population file (armfatigue/population/data/ansur2.json is the default)."""
    try:
        doc = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise _bad(path, f"cannot read the population data ({e})") from e
    try:
        groups = {
            sex: Group(int(doc["groups"][sex]["sample_size"]["value"]),
                       _normal(path, doc["groups"][sex]["stature_m"], f"groups.{sex}.stature_m"),
                       _normal(path, doc["groups"][sex]["body_mass_kg"], f"groups.{sex}.body_mass_kg"))
            for sex in SEXES
        }
        share, rho = doc["share_men"], doc["stature_mass_correlation"]
        data = PopulationData(Path(path), str(doc["name"]), groups, float(share["value"]), str(share["source"]),
                              float(rho["value"]), str(rho["source"]))
    except (KeyError, TypeError, ValueError) as e:
        raise _bad(path, f"expected groups.men and groups.women with sample_size, stature_m, body_mass_kg, "
                         f"and share_men, stature_mass_correlation ({type(e).__name__}: {e})") from e
    if not 0.0 <= data.share_men <= 1.0:
        raise _bad(path, f"share_men = {data.share_men} is not in [0, 1]")
    if not -1.0 <= data.stature_mass_correlation <= 1.0:
        raise _bad(path, f"stature_mass_correlation = {data.stature_mass_correlation} is not in [-1, 1]")
    return data


@dataclass(frozen=True)
class Sampling:
    """How virtual workers are drawn."""

    data: PopulationData
    stature: Normal | None = None  # overrides the data for every worker [m]
    mass: Normal | None = None  # [kg]
    share_men: float | None = None  # None: the data's
    stature_mass_correlation: float | None = None  # None: the data's
    z_correlation: float = 0.0

    @property
    def men(self) -> float:
        return self.data.share_men if self.share_men is None else self.share_men

    @property
    def rho_size(self) -> float:
        return self.data.stature_mass_correlation if self.stature_mass_correlation is None else self.stature_mass_correlation

    @property
    def uses_data(self) -> bool:
        return self.stature is None or self.mass is None


def _paired(first: np.ndarray, second: np.ndarray, rho: float) -> np.ndarray:
    return rho * first + math.sqrt(max(0.0, 1.0 - rho * rho)) * second


def sample_workers(s: Sampling, n: int, seed: int) -> dict:
    """n virtual workers: arrays sex, body_height [m], body_mass [kg],
    z_shoulder, z_elbow, and `clipped`, the number of scores clipped to ±4."""
    g = np.random.default_rng(seed).standard_normal((n, 5))
    if s.men >= 1.0:
        men = np.ones(n, dtype=bool)
    elif s.men <= 0.0:
        men = np.zeros(n, dtype=bool)
    else:
        men = g[:, 0] < NormalDist().inv_cdf(s.men)
    scores = {
        "stature": g[:, 1],
        "mass": _paired(g[:, 1], g[:, 2], s.rho_size),
        "z_shoulder": g[:, 3],
        "z_elbow": _paired(g[:, 3], g[:, 4], s.z_correlation),
    }
    clipped = {k: int(np.count_nonzero(np.abs(v) > CLIP)) for k, v in scores.items()}
    scores = {k: np.clip(v, -CLIP, CLIP) for k, v in scores.items()}

    def size(override: Normal | None, field: str, score: np.ndarray) -> np.ndarray:
        if override is not None:
            return override.mean + override.sd * score
        m, w = (getattr(s.data.groups[sex], field) for sex in SEXES)
        return np.where(men, m.mean + m.sd * score, w.mean + w.sd * score)

    sex = np.where(men, "men", "women") if s.uses_data else np.full(n, "any")
    return {
        "worker": np.arange(n, dtype=np.int64),
        "sex": sex,
        "body_height": size(s.stature, "stature", scores["stature"]),
        "body_mass": size(s.mass, "mass", scores["mass"]),
        "z_shoulder": scores["z_shoulder"],
        "z_elbow": scores["z_elbow"],
        "clipped": clipped,
    }
