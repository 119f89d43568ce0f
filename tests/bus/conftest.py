import pytest

from sumo_eacc import config
from sumo_eacc.bus import model as model_mod


@pytest.fixture(scope="session")
def model():
    """The default bus model with whatever map the environment provides (cached)."""
    return model_mod.load_bus_model()


@pytest.fixture(scope="session")
def builtin_model():
    """The bus model on the built-in parametric engine map (no data dir)."""
    mp = pytest.MonkeyPatch()
    mp.setattr(config, "data_dir", lambda required=False: None)
    try:
        m = model_mod.load_bus_model()
    finally:
        mp.undo()
    assert m.engine.source == "built-in parametric"
    return m


@pytest.fixture(scope="session", params=["default", "builtin"])
def any_model(request, model, builtin_model):
    return model if request.param == "default" else builtin_model


@pytest.fixture(scope="session")
def has_data():
    return config.data_dir() is not None
