import math

import pytest

from sumo_acodwa.config import Config, config_from_dict, config_to_dict, load_config, save_config, weight_set
from sumo_acodwa.errors import ConfigError


def test_defaults_hold_the_paper_tables():
    c = Config()
    # Table 1
    assert c.map.puff_radius_m == 0.5
    assert c.dwa.v_res_mps == 0.02
    assert c.dwa.w_res_radps == pytest.approx(math.radians(1.0))
    assert c.dwa.predict_time_s == 3.0
    assert c.dwa.dist_threshold_m == 0.5
    # Table 2
    assert (c.aco.iterations, c.aco.ants, c.aco.alpha, c.aco.beta, c.aco.rho, c.aco.q) == (100, 80, 2.0, 7.0, 0.2, 100.0)
    assert c.aco.deposit == "ant-quantity"


def test_toml_round_trip(tmp_path):
    c = Config().with_overrides({"dwa.predict_time_s": 2.5, "aco.mmas": True, "adapt.levels": (0.2, 0.6, 1.0)})
    p = tmp_path / "c.toml"
    save_config(c, p, header="resolved")
    back = load_config(p)
    assert back == c
    assert config_to_dict(back)["adapt"]["levels"] == (0.2, 0.6, 1.0)


@pytest.mark.parametrize("data, fragment", [
    ({"dwa": {"predict_time": 2.0}}, "unknown parameter 'dwa.predict_time'"),
    ({"nonsense": {}}, "unknown configuration section 'nonsense'"),
    ({"dwa": {"predict_time_s": -1.0}}, "dwa.predict_time_s = -1.0: must be > 0"),
    ({"dwa": {"predict_time_s": float("nan")}}, "dwa.predict_time_s = nan: must be a finite number"),
    ({"aco": {"ants": 2.5}}, "aco.ants = 2.5: must be an integer"),
    ({"aco": {"mmas": "yes"}}, "aco.mmas = 'yes': must be true or false"),
    ({"planner": {"local_planner": "rrt"}}, "planner.local_planner = 'rrt': must be one of aco-dwa, dwa"),
    ({"adapt": {"levels": [0.5, 1.5]}}, "every level must be a number in (0, 1]"),
    ({"vehicle": {"width_m": -1}}, "vehicle.width_m = -1.0: must be >= 0.3"),
])
def test_bad_values_name_the_key(data, fragment):
    with pytest.raises(ConfigError) as e:
        config_from_dict(data)
    assert fragment in str(e.value)


def test_override_of_unknown_key_is_rejected():
    with pytest.raises(ConfigError, match="unknown parameter 'dwa.nope'"):
        Config().with_overrides({"dwa.nope": 1})


def test_load_config_errors(tmp_path):
    with pytest.raises(ConfigError, match="config file not found"):
        load_config(tmp_path / "missing.toml")
    bad = tmp_path / "bad.toml"
    bad.write_text("[dwa\npredict_time_s = 2")
    with pytest.raises(ConfigError, match="is not valid TOML"):
        load_config(bad)


def test_weight_sets_are_normalised():
    for name in ("default", "fig1_high", "fig2_low_heading", "fig3_low_dist_speed"):
        assert sum(weight_set(name)) == pytest.approx(1.0)
    assert weight_set("fig1_high") == pytest.approx((1 / 3, 1 / 3, 1 / 3))
    with pytest.raises(ConfigError, match="unknown weight set"):
        weight_set("nope")
