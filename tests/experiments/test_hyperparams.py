"""Hyperparameter files (``train/<task>/<algo>.yaml``): generation, loading, validation, building.

Every one of the 88 files loads and builds its model on a real task env (with a 100-transition
buffer, so that building is cheap); the values of thesis table 4.1 are checked on the loaded
files and on the built models; bad files and overrides give errors naming the file, key and
reason.
"""

from __future__ import annotations

import functools
import importlib.util
import inspect
import sys
from collections.abc import Iterator
from pathlib import Path
from types import ModuleType
from typing import Any

import gymnasium as gym
import numpy as np
import pytest
import torch as th
from stable_baselines3.common.noise import NormalActionNoise
from stable_baselines3.common.off_policy_algorithm import OffPolicyAlgorithm

from sumo_rl_drive.algos import SHARED_EXTRACTOR_POLICIES, ImageVectorExtractor
from sumo_rl_drive.envs import ENVS
from sumo_rl_drive.experiments.algo_configs import META_KEYS
from sumo_rl_drive.experiments.hyperparams import (
    ALGORITHM_NAMES,
    ALGORITHM_SPECS,
    TASKS,
    TRAIN_DIR_ENV,
    DDPGConfig,
    HyperparameterError,
    HyperparameterFileNotFoundError,
    IQNConfig,
    QRDQNPolicyKwargs,
    SACConfig,
    TD3Config,
    TQCConfig,
    TQCPolicyKwargs,
    hyperparameter_path,
    load_hyperparameters,
    make_model,
    train_dir,
    with_overrides,
)
from tests.helpers import REPO

PAIRS = [(task, algo) for task in TASKS for algo in ALGORITHM_NAMES]
NAVIGATION = ("Navigation-v0", "AdaptiveNavigation-v0")

# Thesis table 4.1, DDPG rows (TD3 takes them too); empty cells continue the previous column.
DDPG_LEARNING_STARTS = {
    "CruiseControl-v0": 10_000,
    "AdaptiveCruiseControl-v0": 10_000,
    "LaneKeeping-v0": 2_000,
    "LaneKeepingPixels-v0": 3_000,
    "CombinedControl-v0": 3_000,
    "CombinedControlPixels-v0": 3_000,
    "AdaptiveCombinedControl-v0": 12_000,
    "AdaptiveCombinedControlPixels-v0": 18_000,
    "ObstacleAvoidance-v0": 18_000,
    "Navigation-v0": 30_000,
    "AdaptiveNavigation-v0": 30_000,
}
SMALL_NOISE_TASKS = (
    "CruiseControl-v0",
    "AdaptiveCruiseControl-v0",
    "LaneKeeping-v0",
    "LaneKeepingPixels-v0",
)


@pytest.fixture(autouse=True)
def _one_torch_thread() -> Iterator[None]:
    previous = th.get_num_threads()
    th.set_num_threads(1)
    yield
    th.set_num_threads(previous)


@functools.cache
def _generator() -> ModuleType:
    spec = importlib.util.spec_from_file_location("train_generate", REPO / "train" / "generate.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # dataclasses look their module up while it is executed
    spec.loader.exec_module(module)
    return module


def _write(root: Path, text: str, task: str = "CruiseControl-v0", algo: str = "dqn") -> Path:
    path = root / task / f"{algo}.yaml"
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(text)
    return path


# --- the files -------------------------------------------------------------------------------


def test_generator_reproduces_the_committed_files() -> None:
    expected = _generator().render_all()
    assert len(expected) == 2 * 88  # the thesis configuration and the CPU profile (cpu/)
    committed = {
        p.relative_to(train_dir()): p.read_text()
        for p in [*train_dir().glob("*/*.yaml"), *train_dir().glob("cpu/*/*.yaml")]
        if p.parent.name in ENVS  # train/studies/ holds study files
    }
    assert set(committed) == set(expected)
    stale = sorted(str(rel) for rel, text in expected.items() if committed[rel] != text)
    assert not stale, f"rerun python train/generate.py: {stale}"


def test_generator_covers_every_task_and_algorithm() -> None:
    generator = _generator()
    assert list(generator.TASKS) == list(ENVS) == list(TASKS)
    assert list(generator.ALGORITHMS) == list(ALGORITHM_NAMES)
    assert set(generator.SHARED_POLICY.values()) == {
        cls.__name__ for cls in SHARED_EXTRACTOR_POLICIES.values()
    }


def test_train_dir_is_the_repository_folder_unless_overridden(
    tmp_path: Path, monkeypatch: pytest.MonkeyPatch
) -> None:
    assert train_dir() == REPO / "train"
    assert hyperparameter_path("LaneKeeping-v0", "sac") == REPO / "train/LaneKeeping-v0/sac.yaml"
    _write(tmp_path, "action_type: discrete\npolicy: MlpPolicy\npolicy_kwargs: {net_arch: [7]}\n")
    monkeypatch.setenv(TRAIN_DIR_ENV, str(tmp_path))
    assert load_hyperparameters("CruiseControl-v0", "dqn").policy_kwargs.net_arch == (7,)


@pytest.mark.parametrize(("task", "algo"), PAIRS)
def test_every_file_loads(task: str, algo: str) -> None:
    config = load_hyperparameters(task, algo)
    spec = ALGORITHM_SPECS[algo]
    assert type(config) is spec.config
    assert config.action_type == spec.action_type
    with pytest.raises(ValueError, match="frozen"):
        config.gamma = 0.5


@pytest.mark.parametrize("algo", ALGORITHM_NAMES)
def test_model_defaults_are_the_constructor_defaults(algo: str) -> None:
    """A key a file leaves out means the library's default: the models must not drift."""
    spec = ALGORITHM_SPECS[algo]
    params = inspect.signature(spec.cls.__init__).parameters
    for name, field in spec.config.model_fields.items():
        if name in META_KEYS:
            continue
        assert name in params, f"{spec.config.__name__}.{name} is no {spec.cls.__name__} argument"
        if field.is_required():
            continue
        assert field.default == params[name].default, name


@pytest.mark.parametrize(
    ("kwargs_model", "algo"), [(QRDQNPolicyKwargs, "qrdqn"), (TQCPolicyKwargs, "tqc")]
)
def test_policy_kwargs_defaults_are_the_policy_defaults(kwargs_model: Any, algo: str) -> None:
    policy = ALGORITHM_SPECS[algo].cls.policy_aliases["MlpPolicy"]
    params = inspect.signature(policy.__init__).parameters
    for name in ("n_quantiles", "n_critics"):
        if name in kwargs_model.model_fields:
            assert kwargs_model.model_fields[name].default == params[name].default


# --- building ----------------------------------------------------------------------------------


@pytest.mark.parametrize(("task", "algo"), PAIRS)
def test_every_model_builds(task: str, algo: str) -> None:
    config = load_hyperparameters(task, algo)
    model = make_model(task, algo, seed=0, device="cpu", buffer_size=100)
    env = model.get_env()
    assert env is not None
    try:
        spec = ALGORITHM_SPECS[algo]
        assert type(model) is spec.cls
        assert model.replay_buffer is not None and model.replay_buffer.buffer_size == 100
        discrete = isinstance(env.action_space, gym.spaces.Discrete)
        assert discrete == (spec.action_type == "discrete")
        assert model.policy.net_arch == list(config.policy_kwargs.net_arch)
        pixels = isinstance(env.observation_space, gym.spaces.Dict)
        extractors = [m for m in model.policy.modules() if isinstance(m, ImageVectorExtractor)]
        assert bool(extractors) == pixels
        if pixels and spec.action_type == "continuous":
            assert isinstance(model.policy, SHARED_EXTRACTOR_POLICIES[algo])
            assert model.policy.share_features_extractor
        image = env.observation_space["image"].shape[0] if pixels else 0  # type: ignore[index]
        assert _generator().TASKS[task].channels == image
        obs = env.reset()
        assert not isinstance(obs, tuple)
        action = model.predict(obs, deterministic=True)[0]
        assert env.action_space.contains(action[0])
    finally:
        env.close()


# --- table 4.1 ---------------------------------------------------------------------------------


def _built(task: str, algo: str) -> OffPolicyAlgorithm:
    model = make_model(task, algo, seed=0, device="cpu", buffer_size=100)
    env = model.get_env()
    assert env is not None
    env.close()
    return model


@pytest.mark.parametrize("algo", ["sac", "tqc"])
def test_sac_rows(algo: str) -> None:
    for task in TASKS:
        config = load_hyperparameters(task, algo)
        assert isinstance(config, SACConfig)
        assert (config.batch_size, config.tau, config.target_update_interval) == (256, 0.005, 1)
        assert config.target_entropy == "auto"
    model = _built("CombinedControl-v0", algo)
    assert model.batch_size == 256 and model.tau == 0.005
    assert model.target_entropy == -2.0  # type: ignore[attr-defined]  # -dim A, A = [-1, 1]^2


@pytest.mark.parametrize("algo", ["ddpg", "td3"])
def test_ddpg_rows_per_task(algo: str) -> None:
    for task in TASKS:
        config = load_hyperparameters(task, algo)
        assert isinstance(config, DDPGConfig)
        assert config.learning_starts == DDPG_LEARNING_STARTS[task], task
        assert config.action_noise is not None
        assert config.action_noise.sigma == (0.1 if task in SMALL_NOISE_TASKS else 0.15), task
    model = _built("AdaptiveCombinedControlPixels-v0", algo)
    assert model.learning_starts == 18_000
    noise = model.action_noise
    assert isinstance(noise, NormalActionNoise)
    np.testing.assert_array_equal(noise._sigma, [0.15, 0.15])
    np.testing.assert_array_equal(noise._mu, [0.0, 0.0])


def test_td3_rows() -> None:
    for task in TASKS:
        config = load_hyperparameters(task, "td3")
        assert isinstance(config, TD3Config)
        assert (config.policy_delay, config.target_policy_noise, config.target_noise_clip) == (
            2,
            0.2,
            0.5,
        )
    model = _built("LaneKeeping-v0", "td3")
    assert (model.policy_delay, model.target_policy_noise, model.target_noise_clip) == (2, 0.2, 0.5)  # type: ignore[attr-defined]


def test_tqc_rows() -> None:
    for task in TASKS:
        config = load_hyperparameters(task, "tqc")
        assert isinstance(config, TQCConfig)
        assert config.policy_kwargs.n_quantiles == 25 and config.policy_kwargs.n_critics == 2
        assert config.top_quantiles_to_drop_per_net == 2
    model = _built("LaneKeeping-v0", "tqc")
    assert model.critic.n_quantiles == 25 and model.critic.n_critics == 2  # type: ignore[attr-defined]
    assert model.top_quantiles_to_drop_per_net == 2  # type: ignore[attr-defined]


def test_iqn_rows() -> None:
    for task in TASKS:
        config = load_hyperparameters(task, "iqn")
        assert isinstance(config, IQNConfig)
        assert (config.n_quantiles, config.n_target_quantiles, config.n_action_quantiles) == (
            64,
            64,
            32,
        )
    model = _built("LaneKeepingPixels-v0", "iqn")
    assert (model.n_quantiles, model.n_target_quantiles, model.n_action_quantiles) == (64, 64, 32)  # type: ignore[attr-defined]


@pytest.mark.parametrize("task", TASKS)
def test_network_width_512_for_navigation_256_otherwise(task: str) -> None:
    """Table 4.1's widths, except the pairs the generator tunes (with their reason)."""
    width = 512 if task in NAVIGATION else 256
    tuned = _generator().TUNED_NET_ARCH
    for algo in ALGORITHM_NAMES:
        kwargs = load_hyperparameters(task, algo).policy_kwargs
        layers = getattr(kwargs, "state_net_arch", ()) + kwargs.net_arch
        expected = tuple(tuned[task, algo][0]) if (task, algo) in tuned else (width, width)
        assert layers == expected, algo


def test_the_main_job_file_is_tuned_for_its_budget() -> None:
    """SAC on LaneKeeping-v0 (make train) scales its observations, learns faster and is smaller;
    every other file keeps table 4.1 and the library defaults for these keys."""
    config = load_hyperparameters("LaneKeeping-v0", "sac")
    assert config.normalize_observations
    assert (config.learning_rate, config.gamma, config.policy_kwargs.net_arch) == (
        1e-3,
        0.98,
        (64, 64),
    )
    assert set(_generator().TUNED) == {("LaneKeeping-v0", "sac")}
    for task in TASKS:
        for algo in ALGORITHM_NAMES:
            if (task, algo) != ("LaneKeeping-v0", "sac"):
                other = load_hyperparameters(task, algo)
                assert not other.normalize_observations and other.gamma == 0.99, (task, algo)


def test_iqn_on_vector_tasks_learns_its_state_embedding() -> None:
    """Vector tasks: psi is the first 256-unit layer (the raw 3-10 features would otherwise be
    what phi(tau) multiplies); pixel tasks: the extractor's output, as in the thesis."""
    for task in TASKS:
        kwargs = load_hyperparameters(task, "iqn").policy_kwargs
        pixels = kwargs.features_extractor_class is not None
        assert kwargs.state_net_arch == (() if pixels else (256,)), task
    model = _built("CruiseControl-v0", "iqn")
    net = model.policy.quantile_net  # type: ignore[attr-defined]
    assert net.embedding_dim == 256
    assert [m.out_features for m in net.state_net if isinstance(m, th.nn.Linear)] == [256]


@pytest.mark.parametrize("algo", ALGORITHM_NAMES)
def test_navigation_models_have_512_unit_layers(algo: str) -> None:
    model = _built("Navigation-v0", algo)
    widths = [m.out_features for m in model.policy.modules() if isinstance(m, th.nn.Linear)]
    assert widths.count(512) >= 2


def test_pixel_replay_buffers_fit_a_24_gb_machine() -> None:
    for task in TASKS:
        env = gym.make(f"sumo_rl_drive/{task}")
        space = env.observation_space
        env.close()
        for algo in ALGORITHM_NAMES:
            config = load_hyperparameters(task, algo)
            if isinstance(space, gym.spaces.Dict):
                image_bytes = gym.spaces.flatdim(space["image"])  # uint8
                assert config.buffer_size == 100_000
                assert 2 * image_bytes * config.buffer_size < 4 * 2**30  # obs + next obs
            else:
                assert config.buffer_size == 1_000_000  # the SB3 default


# --- errors ------------------------------------------------------------------------------------

GOOD_DQN = "action_type: discrete\npolicy: MlpPolicy\npolicy_kwargs:\n  net_arch: [64, 64]\n"
GOOD_TQC = (
    "action_type: continuous\npolicy: MlpPolicy\n"
    "policy_kwargs:\n  net_arch: [64]\n  n_quantiles: {q}\n"
    "top_quantiles_to_drop_per_net: {d}\n"
)


def test_unknown_task_lists_the_known_ones() -> None:
    with pytest.raises(HyperparameterError, match="unknown task 'LaneKeeping'") as info:
        load_hyperparameters("LaneKeeping", "sac")
    assert all(task in str(info.value) for task in TASKS)


def test_unknown_algorithm_lists_the_known_ones() -> None:
    with pytest.raises(HyperparameterError, match="unknown algorithm 'SAC'") as info:
        make_model("LaneKeeping-v0", "SAC")
    assert all(algo in str(info.value) for algo in ALGORITHM_NAMES)


def test_missing_file_names_the_path(tmp_path: Path) -> None:
    with pytest.raises(HyperparameterFileNotFoundError) as info:
        load_hyperparameters("LaneKeeping-v0", "sac", root=tmp_path)
    assert isinstance(info.value, FileNotFoundError)
    assert str(tmp_path / "LaneKeeping-v0" / "sac.yaml") in str(info.value)


@pytest.mark.parametrize(
    ("text", "key", "reason"),
    [
        (GOOD_DQN + "gama: 0.9\n", "gama", "unknown key (known keys: action_type, policy,"),
        (GOOD_DQN.replace("[64, 64]", "[64, 64]\n  width: 3"), "policy_kwargs.width", "net_arch"),
        (GOOD_DQN + "gamma: 1.5\n", "gamma", "less than 1 (got 1.5)"),
        (GOOD_DQN + "tau: 0\n", "tau", "greater than 0"),
        (GOOD_DQN + "batch_size: -32\n", "batch_size", "greater than 0"),
        (GOOD_DQN + "gradient_steps: 0\n", "gradient_steps", "-1 or at least 1"),
        # formerly loaded, then failed at the first gradient step (SB3's DQN always clips)
        (GOOD_DQN + "max_grad_norm: null\n", "max_grad_norm", "always clip gradients"),
        (GOOD_DQN + "learning_rate: .inf\n", "learning_rate", "finite number"),
        (GOOD_DQN + "gamma: .nan\n", "gamma", "finite number"),
        (GOOD_DQN + "buffer_size: lots\n", "buffer_size", "valid integer"),
        (GOOD_DQN.replace("[64, 64]", "[64, 0]"), "policy_kwargs.net_arch.1", "greater than 0"),
        (GOOD_DQN.replace("[64, 64]", "[]"), "policy_kwargs.net_arch", "at least 1 item"),
        (GOOD_DQN.replace("discrete", "continuous"), "action_type", "needs action_type"),
        (GOOD_DQN.replace("MlpPolicy", "CnnPolicy"), "policy", "known: MlpPolicy"),
        ("action_type: discrete\npolicy: MlpPolicy\n", "policy_kwargs", "Field required"),
        (GOOD_DQN + "exploration_final_eps: 0.5\nexploration_initial_eps: 0.2\n", "", "exceed"),
        (
            GOOD_DQN + "  features_extractor_class: ImageVectorExtractor\n",
            "",
            "use MultiInputPolicy",
        ),
        (
            GOOD_DQN + "  features_extractor_class: NatureCNN\n",
            "policy_kwargs.features_extractor_class",
            "'ImageVectorExtractor'",
        ),
    ],
)
def test_bad_values_name_file_key_and_reason(
    tmp_path: Path, text: str, key: str, reason: str
) -> None:
    path = _write(tmp_path, text)
    with pytest.raises(HyperparameterError) as info:
        load_hyperparameters("CruiseControl-v0", "dqn", root=tmp_path)
    message = str(info.value)
    assert message.startswith(f"{path}: invalid DQNConfig:")
    assert f"  {key or '(top level)'}: " in message
    assert reason in message


@pytest.mark.parametrize(
    ("algo", "text", "key", "reason"),
    [
        ("tqc", GOOD_TQC.format(q=25, d=25), "(top level)", "smaller than policy_kwargs"),
        ("tqc", GOOD_TQC.format(q=25, d=2).replace("Mlp", "SharedExtractorSAC"), "policy", ""),
        ("sac", GOOD_TQC.format(q=25, d=2), "top_quantiles_to_drop_per_net", "unknown key"),
        ("sac", GOOD_TQC.format(q=25, d=2), "policy_kwargs.n_quantiles", "unknown key"),
        ("sac", "action_type: continuous\npolicy: MlpPolicy\nent_coef: autox\n", "ent_coef", ""),
        ("ddpg", "action_noise: {sigma: -0.1}\n", "action_noise.sigma", "greater than 0"),
        ("ddpg", "action_noise: {type: ou, sigma: 0.1}\n", "action_noise.type", "'normal'"),
        ("iqn", "n_action_quantiles: 0\n", "n_action_quantiles", "greater than 0"),
        ("double_dqn", "max_grad_norm: null\n", "max_grad_norm", "always clip gradients"),
        ("sac", "learning_rate: .inf\n", "learning_rate", "finite number"),
    ],
)
def test_bad_values_of_other_algorithms(
    tmp_path: Path, algo: str, text: str, key: str, reason: str
) -> None:
    path = _write(tmp_path, text, algo=algo)
    with pytest.raises(HyperparameterError) as info:
        load_hyperparameters("CruiseControl-v0", algo, root=tmp_path)
    message = str(info.value)
    assert message.startswith(f"{path}: invalid ")
    assert f"  {key}: " in message and reason in message


def test_no_clipping_where_the_algorithm_allows_it(tmp_path: Path) -> None:
    for algo in ("qrdqn", "iqn"):  # sb3-contrib's QR-DQN and our IQN skip clipping on None
        text = GOOD_DQN + "max_grad_norm: null\n"
        _write(tmp_path, text, algo=algo)
        assert load_hyperparameters("CruiseControl-v0", algo, root=tmp_path).max_grad_norm is None


def test_binary_file_and_repeated_key(tmp_path: Path) -> None:
    path = _write(tmp_path, "")
    path.write_bytes(b"\x00\xff\xfe binary")
    with pytest.raises(HyperparameterError, match=f"{path}: not a text file"):
        load_hyperparameters("CruiseControl-v0", "dqn", root=tmp_path)
    _write(tmp_path, GOOD_DQN + "gamma: 0.9\ngamma: 0.8\n")
    with pytest.raises(HyperparameterError, match="key 'gamma' appears twice"):
        load_hyperparameters("CruiseControl-v0", "dqn", root=tmp_path)


def test_not_yaml_and_not_a_mapping(tmp_path: Path) -> None:
    path = _write(tmp_path, "policy: [MlpPolicy\n")
    with pytest.raises(HyperparameterError, match="not valid YAML") as info:
        load_hyperparameters("CruiseControl-v0", "dqn", root=tmp_path)
    assert str(path) in str(info.value)
    _write(tmp_path, "- MlpPolicy\n")
    with pytest.raises(
        HyperparameterError, match="expected a mapping of hyperparameters, got list"
    ):
        load_hyperparameters("CruiseControl-v0", "dqn", root=tmp_path)


# --- overrides ---------------------------------------------------------------------------------


def test_overrides_replace_values_and_merge_nested_settings() -> None:
    config = load_hyperparameters("LaneKeepingPixels-v0", "td3")
    changed = with_overrides(
        config, {"gamma": 0.9, "policy_kwargs": {"net_arch": [32]}, "action_noise": {"sigma": 0.3}}
    )
    assert isinstance(changed, TD3Config)
    assert changed.gamma == 0.9 and config.gamma == 0.99
    assert changed.policy_kwargs.net_arch == (32,)
    assert changed.policy_kwargs.features_extractor_class == "ImageVectorExtractor"
    assert changed.action_noise is not None and changed.action_noise.sigma == 0.3
    assert changed.action_noise.type == "normal"
    assert with_overrides(config, {"action_noise": None}).action_noise is None  # type: ignore[attr-defined]


def test_make_model_applies_overrides() -> None:
    model = make_model(
        "CruiseControl-v0",
        "qrdqn",
        seed=3,
        device="cpu",
        buffer_size=50,
        policy_kwargs={"n_quantiles": 7},
    )
    env = model.get_env()
    assert env is not None
    env.close()
    assert model.buffer_size == 50 and model.seed == 3
    assert model.policy.n_quantiles == 7
    assert model.policy.net_arch == [256, 256]


@pytest.mark.parametrize(
    ("overrides", "message"),
    [
        ({"gamma": 2.0}, "override: invalid DQNConfig:\n  gamma: "),
        ({"buffer_sise": 10}, "  buffer_sise: unknown key"),
        ({"policy_kwargs": {"n_quantiles": 7}}, "  policy_kwargs.n_quantiles: unknown key"),
    ],
)
def test_bad_overrides_are_reported(overrides: dict[str, Any], message: str) -> None:
    with pytest.raises(HyperparameterError, match="override") as info:
        make_model("CruiseControl-v0", "dqn", **overrides)
    assert message in str(info.value)


def test_an_env_with_the_wrong_action_space_is_refused() -> None:
    env = gym.make("sumo_rl_drive/CruiseControl-v0", action_type="discrete")
    try:
        with pytest.raises(HyperparameterError, match="sac needs a Box action space"):
            make_model("CruiseControl-v0", "sac", env=env)
    finally:
        env.close()


@pytest.mark.parametrize("algo", ["iqn", "sac"])
def test_extractor_kwargs_reach_the_extractor(algo: str) -> None:
    model = make_model(
        "LaneKeepingPixels-v0",
        algo,
        device="cpu",
        buffer_size=100,
        policy_kwargs={"features_extractor_kwargs": {"cnn_output_dim": 32}},
    )
    env = model.get_env()
    assert env is not None
    env.close()
    extractors = [m for m in model.policy.modules() if isinstance(m, ImageVectorExtractor)]
    assert extractors and all(m.cnn_output_dim == 32 for m in extractors)


def test_extractor_kwargs_need_an_extractor(tmp_path: Path) -> None:
    text = GOOD_DQN.replace("MlpPolicy", "MultiInputPolicy") + (
        "  features_extractor_kwargs: {cnn_output_dim: 32}\n"
    )
    _write(tmp_path, text)
    with pytest.raises(HyperparameterError, match="without features_extractor_class"):
        load_hyperparameters("CruiseControl-v0", "dqn", root=tmp_path)
