"""Virtual workers: body size from a population data file (or the command
line) and strength positions z, sampled reproducibly from one seed.

All draws come from numpy Generators made from the one seed in the client,
before any work is handed out: worker i's standard normals are row i of an
(n, 5) draw and row i of an (n, 8) draw from a second, independent stream (the
seed's first spawned SeedSequence), so the sample depends on the seed alone
(and the first k workers are the same for any n ≥ k), never on chunking or on
the Dask workers. Row i holds

    g0  sex: a man when Φ(g0) < share of men
    g1  stature:    s = g1
    g2  body mass:  m = ρ_sm g1 + √(1 − ρ_sm²) g2
    g3, g4 and the eight of the second stream, e0…e7: the standard normals of
        the strength positions z of the ten muscle groups, in the order
        shoulder flexion (g3), elbow flexion (g4), then the other eight in
        their AF_GROUP_ order (e0…e7).

The ten z are those normals times the lower Cholesky factor L of the
equicorrelation matrix (1 − ρ_z) I + ρ_z J: any two groups' z correlate by
ρ_z (--z-correlation). Its first two rows are (1) and (ρ_z, √(1 − ρ_z²)), so
the flexion groups' z are g3 and ρ_z g3 + √(1 − ρ_z²) g4, whatever the other
eight draw; at ρ_z = 1 every group has the worker's one z. Ten variables with
one common correlation exist only for ρ_z ≥ −1/9 (the matrix's eigenvalues
are 1 − ρ_z, nine times, and 1 + 9 ρ_z).

Each standard score (s, m, z) is clipped to ±4, the library's domain for z
(the clip touches 6.3 in 100 000 draws; the counts are reported), and body
size is mean + score·SD of the worker's group, or of --stature / --mass. A
group whose mean is less than 4 SD (shoulder adduction by default: 89.6 ±
26.9 N·m, 3.33 SD) would have no strength below z = −mean/SD; its z is also
clipped from below where Γmax = mean + z·SD keeps STRENGTH_FLOOR of the mean
(an assumption: a normal model of strength holds no further; counted with the
rest).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass
from pathlib import Path
from statistics import NormalDist

import numpy as np

from ..capi import AF_GROUP_ELBOW_FLEXION, AF_GROUP_SHOULDER_FLEXION, AF_N_GROUPS, GROUPS
from ..errors import UsageError

CLIP = 4.0  # |score| at most this many SDs
STRENGTH_FLOOR = 0.01  # the least Γmax a clipped z leaves, as a share of the group's mean
SEXES = ("men", "women")
# The groups in the order of the sample's normals: the two flexion groups first (g3, g4), then the others.
Z_ORDER = (AF_GROUP_SHOULDER_FLEXION, AF_GROUP_ELBOW_FLEXION,
           *[g for g in range(AF_N_GROUPS) if g not in (AF_GROUP_SHOULDER_FLEXION, AF_GROUP_ELBOW_FLEXION)])
MIN_Z_CORRELATION = -1.0 / (AF_N_GROUPS - 1)  # the lowest common correlation ten variables can have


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
    z_floor: tuple[float, ...] | None = None  # per group, by AF_GROUP_ index, the lowest z (None: −CLIP each)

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


def z_floors(means, sds) -> tuple[float, ...]:
    """Per group the lowest z: −CLIP, or where mean + z·SD = STRENGTH_FLOOR·mean when that is higher."""
    return tuple(-CLIP if sd <= 0 else max(-CLIP, -(1.0 - STRENGTH_FLOOR) * mean / sd) for mean, sd in zip(means, sds))


def equicorrelation_factor(rho: float, n: int = AF_N_GROUPS) -> list[list[float]]:
    """The lower Cholesky factor L (rows of n floats) of the n × n matrix with 1 on
    the diagonal and `rho` elsewhere, for MIN_Z_CORRELATION ≤ rho ≤ 1 (positive
    semidefinite there; a zero pivot, at rho = 1 or at the lower bound, gives a
    zero column). All rows below the diagonal share column j's entry c_j:
    d_j² = 1 − Σ_{k<j} c_k², c_j = (rho − Σ_{k<j} c_k²) / d_j."""
    if not -1.0 / (n - 1) - 1e-15 <= rho <= 1.0:
        raise ValueError(f"no {n} variables have a common correlation {rho} (it must be in [-1/{n - 1}, 1])")
    L = [[0.0] * n for _ in range(n)]
    s = 0.0  # Σ_{k<j} c_k²
    for j in range(n):
        d = math.sqrt(max(0.0, 1.0 - s))
        c = (rho - s) / d if d > 0.0 else 0.0
        L[j][j] = d
        for i in range(j + 1, n):
            L[i][j] = c
        s += c * c
    return L


def correlated_z(normals: list[np.ndarray], rho: float) -> np.ndarray:
    """(n, AF_N_GROUPS) strength positions, by AF_GROUP_ index, from the AF_N_GROUPS
    independent standard normal columns `normals` in Z_ORDER: row by row of L,
    summed left to right (so the first two are g3 and ρ g3 + √(1 − ρ²) g4 exactly)."""
    L = equicorrelation_factor(rho)
    z = np.empty((len(normals[0]), AF_N_GROUPS))
    for row, g in enumerate(Z_ORDER):
        acc = L[row][0] * normals[0]
        for k in range(1, row + 1):
            if L[row][k] != 0.0:
                acc = acc + L[row][k] * normals[k]
        z[:, g] = acc
    return z


def sample_workers(s: Sampling, n: int, seed: int) -> dict:
    """n virtual workers: arrays sex, body_height [m], body_mass [kg], z
    (n × AF_N_GROUPS, by AF_GROUP_ index), and `clipped`, the number of scores
    clipped to ±4 (stature, mass, and z_<group> for each group)."""
    g = np.random.default_rng(seed).standard_normal((n, 5))
    extra = np.random.default_rng(np.random.SeedSequence(seed).spawn(1)[0]).standard_normal((n, AF_N_GROUPS - 2))
    if s.men >= 1.0:
        men = np.ones(n, dtype=bool)
    elif s.men <= 0.0:
        men = np.zeros(n, dtype=bool)
    else:
        men = g[:, 0] < NormalDist().inv_cdf(s.men)
    z = correlated_z([g[:, 3], g[:, 4], *extra.T], s.z_correlation)
    scores = {
        "stature": g[:, 1],
        "mass": _paired(g[:, 1], g[:, 2], s.rho_size),
        **{f"z_{name}": z[:, k] for k, name in enumerate(GROUPS)},
    }
    floor = {f"z_{name}": (-CLIP if s.z_floor is None else s.z_floor[k]) for k, name in enumerate(GROUPS)}
    low = {k: floor.get(k, -CLIP) for k in scores}
    clipped = {k: int(np.count_nonzero((v > CLIP) | (v < low[k]))) for k, v in scores.items()}
    scores = {k: np.clip(v, low[k], CLIP) for k, v in scores.items()}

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
        "z": np.stack([scores[f"z_{name}"] for name in GROUPS], axis=1),
        "clipped": clipped,
    }
