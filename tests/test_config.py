import pytest

from ebnn_drake.config import ConfigError, load_config


def test_defaults_are_the_design_values():
    config = load_config()
    assert (config.track.straight_length_m, config.track.radius_m,
            config.track.width_m) == (15.0, 6.0, 3.0)
    assert config.target_speed_mps == 5.0


def test_yaml_overrides_only_what_it_names(tmp_path):
    path = tmp_path / "c.yaml"
    path.write_text("track: {radius_m: 8.0}\ntarget_speed_mps: 4.5\nseed: 3\n"
                    "inference: torch\n")
    config = load_config(path)
    assert config.track.radius_m == 8.0 and config.track.width_m == 3.0
    assert (config.target_speed_mps, config.seed, config.inference) == (4.5, 3, "torch")
    assert load_config().inference == "onnx"


@pytest.mark.parametrize("text, match", [
    ("trakc: {radius_m: 8.0}\n", "trakc"),
    ("track: {radius_m: 8.0, colour: red}\n", "colour"),
    ("track: {width_m: -1.0}\n", "track.width_m"),
    ("track: {radius_m: 1.0}\n", "twice"),
    ("cameras: {blur_kernel_px: 0}\n", "cameras.blur_kernel_px"),
    ("inference: tensorrt\n", "inference must be one of"),
    ("target_speed_mps: [1, 2\n", "invalid config"),
])
def test_bad_config_names_the_problem(tmp_path, text, match):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError, match=match):
        load_config(path)


def test_missing_file():
    with pytest.raises(ConfigError, match="not found"):
        load_config("/nonexistent/config.yaml")
