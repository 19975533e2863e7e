"""Configuration of the EPM: the predictive model, the crash classifier and the offline evaluation.

Defaults are the paper's Table "Common Hyperparameters for Predictive and Classifier Models": Nadam, learning
rates 2e-4 (predictive) and 5e-4 (classifier), batch 64, dropout 0.4, Mish, Gaussian input noise 0.1, geometric
(rotation, zoom) and noise augmentations, evaluation horizon N = 4. What the paper does not give (network sizes,
epochs, augmentation magnitudes, the SSIM window) is ours; ``fast`` and ``tiny`` shrink networks and epochs for
CPUs and tests. Departures are listed in ``docs/paper-fidelity.md``.
"""

from __future__ import annotations

from dataclasses import dataclass, field

from ..config import ConfigError
from ..config import check as _check  # the public name; the local alias keeps this file's lines as they were
from ..device import check_device_name


@dataclass(frozen=True)
class AugmentConfig:
    """Geometric and noise augmentations, applied jointly to the input and target images of a training sample."""

    enabled: bool = True
    """Augment training batches (never evaluation batches)."""
    rotation_deg: float = 5.0
    """Largest random rotation about the image centre (deg)."""
    zoom: float = 0.05
    """Largest random relative zoom in or out (1)."""
    pixel_noise: float = 0.02
    """Standard deviation of the Gaussian pixel noise added to input images in [0, 1] (1)."""

    def __post_init__(self) -> None:
        _check(0 <= self.rotation_deg <= 45, "augment.rotation_deg must lie in [0, 45]")
        _check(0 <= self.zoom < 0.5 and self.pixel_noise >= 0, "augment: need 0 <= zoom < 0.5, pixel_noise >= 0")


@dataclass(frozen=True)
class PredictiveConfig:
    """The predictive model O(s, a) -> (s', r) and its training."""

    lr: float = 2e-4
    """Nadam learning rate (1)."""
    batch_size: int = 64
    """Transitions per step (1)."""
    epochs: int = 30
    """Passes over the training transitions (1)."""
    dropout: float = 0.4
    """Dropout rate at the bottleneck and in the heads (1)."""
    input_noise: float = 0.1
    """Standard deviation of the Gaussian noise layer on the input image in [0, 1], training only (1)."""
    channels: tuple[int, int, int] = (32, 64, 128)
    """Filters of the three stride-2 encoder stages (the decoder mirrors them) (1)."""
    ssim_weight: float = 1.0
    """Weight of the SSIM loss 1 - SSIM(predicted, true next frame) (1)."""
    mae_weight: float = 1.0
    """Weight of the frame MAE (1)."""
    reward_weight: float = 1.0
    """Weight of the reward MAE (1)."""
    sensor_weight: float = 0.5
    """Weight of the MAE of the next sensors, divided by their physical scales (1)."""
    ssim_window: int = 11
    """Side of the Gaussian SSIM window (odd; at most the image height) (px)."""
    augment: AugmentConfig = field(default_factory=AugmentConfig)
    """Augmentations."""
    kind: str = "paper"
    """``paper``: the full-resolution U-Net predicting a change of the newest frame; ``warp``: an ego-motion warp of
    the newest frame (a learned shift and rotation about the ego, from the sensors and the action) plus a residual
    predicted at 1/``scale`` resolution - minutes instead of hours on a CPU."""
    scale: int = 2
    """Down-sampling factor of the ``warp`` model's encoder and residual (1)."""
    reward_debias: bool = True
    """After training, shift the reward head by the mean error on the validation split (bias ~ 0)."""
    select_fraction: float = 0.15
    """Share of the training groups held out to pick the best epoch (lowest validation loss) (1)."""
    batches_per_epoch: int = 0
    """Batches per epoch, drawn at random without replacement (0 = every training transition once) (1)."""
    reward_from: str = "route"
    """Where the predicted per-step reward comes from: ``head`` (the learned reward head, the paper's) or ``route``
    (the env's r_pos, ``reward.positional_reward``, of the distance from the ego's pixel to the nearest route pixel
    of the *predicted* frame, plus one offset for the rest of the reward; ``route_reward.py``). Used by every
    consumer of predicted rewards: Algorithm 2's rollouts, the truth comparison and the report's scores. The
    default ``route`` won by the rule in docs/epm.md (training env's held-out episodes: reward MAE 0.147 vs 0.246,
    bias of the 4-step sum -0.025 vs -0.066)."""
    route_thresholds: tuple[int, ...] = (128, 132, 140, 160, 200, 240)
    """Candidate values of the route channel above which a predicted pixel counts as route (markings are 128, the
    route 255); ``train`` keeps the one with the lowest reward MAE on the selection split, with the offset that
    makes its mean error there 0 (pixel value, 0-254)."""

    def __post_init__(self) -> None:
        _check(self.reward_from in ("head", "route"), f"predictive.reward_from {self.reward_from!r}: choose head or "
               "route")  # fmt: skip
        _check(len(self.route_thresholds) >= 1 and all(0 <= t <= 254 for t in self.route_thresholds),
               "predictive.route_thresholds: give one or more pixel values in [0, 254]")  # fmt: skip
        _check(self.lr > 0 and self.batch_size >= 1 and self.epochs >= 1, "predictive: need lr > 0, batch, epochs >= 1")
        _check(self.kind in ("paper", "warp"), f"predictive.kind {self.kind!r}: choose paper or warp")
        _check(self.batches_per_epoch >= 0, "predictive.batches_per_epoch must be >= 0")
        _check(self.scale in (1, 2, 4), "predictive.scale must be 1, 2 or 4")
        _check(0 <= self.select_fraction < 1, "predictive.select_fraction must lie in [0, 1)")
        _check(0 <= self.dropout < 1 and self.input_noise >= 0, "predictive: need 0 <= dropout < 1, input_noise >= 0")
        _check(all(c > 0 for c in self.channels), "predictive.channels must be > 0")
        _check(self.ssim_window >= 3 and self.ssim_window % 2 == 1, "predictive.ssim_window must be odd and >= 3")
        _check(min(self.ssim_weight, self.mae_weight, self.reward_weight, self.sensor_weight) >= 0, "weights >= 0")


@dataclass(frozen=True)
class ClassifierConfig:
    """The crash classifier C(s, s') -> P(crash) and its training."""

    lr: float = 5e-4
    """Nadam learning rate (1)."""
    batch_size: int = 64
    """Transitions per step (1)."""
    epochs: int = 30
    """Passes over the training transitions (1)."""
    dropout: float = 0.4
    """Dropout rate before the dense layers (1)."""
    input_noise: float = 0.1
    """Standard deviation of the Gaussian noise layer on the input images in [0, 1], training only (1)."""
    channels: tuple[int, int, int, int] = (32, 64, 128, 128)
    """Filters of the four stride-2 conv layers (1)."""
    threshold: float = 0.5
    """P(crash) above which a transition counts as a crash (1)."""
    balance: bool = True
    """Balance the classes: half crashes in every batch (``balanced_batches``), else weight the crash class by
    n_no_crash / n_crash in the binary cross-entropy."""
    balanced_batches: bool = True
    """Draw every batch half from each class (with replacement from the rarer) instead of weighting the loss."""
    batches_per_epoch: int = 0
    """Batches per epoch (0 = training transitions / batch size) (1)."""
    target: str = "crash"
    """``crash``: s' is a crash; ``within``: a crash within the next ``target_k`` steps (s' included)."""
    target_k: int = 4
    """K of the ``within`` target (steps)."""
    crop: tuple[int, int, int] = (0, 0, 0)
    """Input window around the ego: rows ahead, rows behind, columns to each side; (0, 0, 0) = the whole raster
    (px)."""
    scale: int = 1
    """Down-sampling factor of the input images (1)."""
    select_fraction: float = 0.15
    """Share of the training groups held out to pick the best epoch (highest F1 at the threshold) (1)."""
    augment: AugmentConfig = field(default_factory=AugmentConfig)
    """Augmentations."""

    def __post_init__(self) -> None:
        _check(self.target in ("crash", "within"), f"classifier.target {self.target!r}: choose crash or within")
        _check(1 <= self.target_k <= 64 and self.batches_per_epoch >= 0, "classifier: target_k in [1, 64]")
        _check(all(c >= 0 for c in self.crop) and self.scale in (1, 2, 4), "classifier: crop >= 0, scale 1/2/4")
        _check(0 <= self.select_fraction < 1, "classifier.select_fraction must lie in [0, 1)")
        _check(self.lr > 0 and self.batch_size >= 1 and self.epochs >= 1, "classifier: need lr > 0, batch, epochs >= 1")
        _check(0 <= self.dropout < 1 and self.input_noise >= 0, "classifier: need 0 <= dropout < 1, input_noise >= 0")
        _check(all(c > 0 for c in self.channels), "classifier.channels must be > 0")
        _check(0 < self.threshold < 1, "classifier.threshold must lie in (0, 1)")


@dataclass(frozen=True)
class StructuredConfig:
    """The structured-state EPM (``structured.py``): MLPs on the env's low-dimensional state."""

    enabled: bool = True
    """Train and report it where the stores have structured states (``collect`` output)."""
    hidden: int = 256
    """Units of both hidden layers (1)."""
    dropout: float = 0.1
    """Dropout after the first hidden layer (1)."""
    lr: float = 1e-3
    """Nadam learning rate (1)."""
    batch_size: int = 256
    """Transitions per step (1)."""
    epochs: int = 30
    """Passes over the training transitions (1)."""

    def __post_init__(self) -> None:
        _check(self.hidden >= 1 and self.batch_size >= 1 and self.epochs >= 1 and self.lr > 0, "structured: sizes")
        _check(0 <= self.dropout < 1, "structured.dropout must lie in [0, 1)")


@dataclass(frozen=True)
class EPMConfig:
    """Everything the EPM commands use."""

    predictive: PredictiveConfig = field(default_factory=PredictiveConfig)
    """The predictive model."""
    classifier: ClassifierConfig = field(default_factory=ClassifierConfig)
    """The crash classifier."""
    structured: StructuredConfig = field(default_factory=StructuredConfig)
    """The structured-state baseline."""
    horizon: int = 4
    """Evaluation horizon N of Algorithm 2 (steps; 4 = 0.4 s at 10 Hz, the paper's)."""
    long_horizon: int = 15
    """A second, longer horizon reported beside N (steps; 15 = 1.5 s at 10 Hz; 0 = none)."""
    device: str = "auto"
    """Where the EPM's models run: ``auto`` (CUDA when present, else the CPU), ``cpu`` or ``cuda[:N]``."""
    val_fraction: float = 0.2
    """Fraction of the training stores' episodes held out for the 'training env' column (1)."""
    seed: int = 0
    """Seed of the episode split, the initialisation, the batches, the augmentations and the noise of rollouts."""
    max_transitions: int = 200_000
    """Most transitions loaded per store, the newest kept (1)."""
    bootstrap: int = 200
    """Bootstrap resamples of evaluation episodes for the +- of the EPM table (1)."""
    gallery: int = 8
    """Most disagreement strips per kind in the gallery (1)."""
    ties_agree: bool = True
    """Count sum_r_human == sum_r_agent as agreement (the intervention did no harm)."""
    test_scenario: str = "coastal"
    """The testing env: ``collect --test`` drives it into ``RUN/epm/test_<name>``, which ``evaluate`` reads when no
    ``--test-store`` is given. ``coastal`` is the generalisation suite's coastal village (issue 15); ``coastal_v0``
    the smoke study's first coastal road."""
    verdict_model: str = "image"
    """The EPM that judges the interventions in Algorithm 2: ``image`` (the paper's O and C on the raster) or
    ``structured`` (the structured-state pair; needs structured states of the judged store and rolls open loop)."""
    truth_horizons: tuple[int, ...] = (2, 4, 8)
    """Horizons N at which the verdicts are compared with the true counterfactuals; those longer than the recorded
    rollouts (``counterfactual.horizon`` of the run) are reported as not available (steps)."""

    def __post_init__(self) -> None:
        _check(1 <= self.horizon <= 64, "epm.horizon must lie in [1, 64]")
        _check(0 <= self.long_horizon <= 64, "epm.long_horizon must lie in [0, 64]")
        check_device_name(self.device)
        _check(bool(self.test_scenario.strip()), "epm.test_scenario: name a scenario (coastal, coastal_v0, ...)")
        _check(self.verdict_model in ("image", "structured"), f"epm.verdict_model {self.verdict_model!r}: choose "
               "image or structured")  # fmt: skip
        _check(all(1 <= n <= 64 for n in self.truth_horizons), "epm.truth_horizons must lie in [1, 64]")
        _check(0 < self.val_fraction < 1, "epm.val_fraction must lie in (0, 1)")
        _check(self.max_transitions >= 1 and self.bootstrap >= 1 and self.gallery >= 0, "epm: counts must be >= 1")

    @classmethod
    def paper(cls) -> EPMConfig:
        return cls()

    @classmethod
    def fast(cls) -> EPMConfig:
        """CPU default, sized for a 2-core machine shared by several jobs (each model well under 30 min): the warp
        predictor at half resolution (3 epochs of 150 batches), a classifier on a crop around the ego (8 epochs of
        100 balanced batches), the best epoch of each on a validation split."""
        return cls(
            predictive=PredictiveConfig(channels=(16, 32, 64), epochs=3, kind="warp", scale=2, ssim_window=7,
                                        batches_per_epoch=150),
            classifier=ClassifierConfig(channels=(16, 32, 64, 64), epochs=8, crop=(40, 8, 24), batches_per_epoch=100),
        )  # fmt: skip

    @classmethod
    def tiny(cls) -> EPMConfig:
        """Tests: small networks, few epochs at a 10x learning rate on batches of 16, a 7 px SSIM window for
        32 x 64 rasters."""
        return cls(
            predictive=PredictiveConfig(channels=(8, 16, 32), epochs=8, ssim_window=7, lr=2e-3, batch_size=16),
            classifier=ClassifierConfig(channels=(8, 16, 16, 16), epochs=4, lr=5e-3, batch_size=16),
            structured=StructuredConfig(hidden=64, epochs=10, batch_size=64),
            long_horizon=8,
            bootstrap=20,
            gallery=3,
        )

    @classmethod
    def preset(cls, name: str) -> EPMConfig:
        presets = {"paper": cls.paper, "fast": cls.fast, "tiny": cls.tiny}
        if name not in presets:
            raise ConfigError(f"unknown EPM preset {name!r}; choose one of {', '.join(presets)}")
        return presets[name]()
