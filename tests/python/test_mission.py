"""mapcomm.Mission: the run of simulate one step at a time. Stepped to the end it is simulate's
run exactly, whatever is read between the steps; step(template=i) sends template i once."""
import numpy as np
import pytest

import mapcomm
from conftest import EARTH, TIMING_COLUMNS, assert_same_run


@pytest.fixture(scope="module")
def earth():
    return mapcomm.load_scenario(EARTH)


@pytest.mark.parametrize("framework", mapcomm.FRAMEWORKS)
def test_a_mission_stepped_to_the_end_is_simulate(earth, framework):
    m = mapcomm.Mission(earth, framework=framework, seed=2)
    rows = []
    while not m.done:
        t = m.step_index
        at, sensor = m.actor_position, m.sensor_position
        plan = m.plan
        assert plan[0].tolist() == list(at)  # pi*_{t-1} starts where the Actor stands
        m.estimate()                         # reads between steps change nothing
        m.template_costs()
        row = m.step()
        assert row["step"] == t and m.step_index == t + 1
        assert (row["actor_row"], row["actor_col"]) == at
        if row["exchange"]:
            assert (row["sensor_row"], row["sensor_col"]) == sensor
        if framework == "u" or t >= earth.sensor_horizon:
            assert sensor is None and not row["exchange"]
        rows.append(row)
    reference = mapcomm.simulate(earth, framework=framework, seed=2)
    assert_same_run(m.result(), reference)
    steps = m.steps()
    for name in mapcomm.step_columns():
        if name not in TIMING_COLUMNS:
            assert [r[name] for r in rows] == steps[name].tolist() == reference.steps[name].tolist(), name
    assert {k: v for k, v in m.summary().items() if not k.endswith("_ms")} == \
           {k: v for k, v in reference.summary.items() if not k.endswith("_ms")}
    assert m.estimate().tolist() == reference.estimate.tolist()
    with pytest.raises(RuntimeError, match=r"the mission is done after \d+ steps .*no step after done"):
        m.step()


def test_template_costs_are_the_exchanges_and_as_picks_their_minimum(earth):
    m = mapcomm.Mission(earth, framework="as", seed=3)
    assert m.template_costs().shape == (0,)  # no exchange yet
    for _ in range(10):
        row = m.step()
        costs = m.template_costs()
        assert costs.shape == (len(earth.codebook),)
        assert row["theta"] == int(np.argmin(costs))  # eq. 11, ties to the lower index
    assert mapcomm.Mission(earth, framework="fi", seed=3).template_costs().shape == (0,)


def test_a_forced_template_is_sent_at_that_step_only(earth):
    own = mapcomm.Mission(earth, framework="as", seed=4)
    forced = mapcomm.Mission(earth, framework="as", seed=4)
    for _ in range(5):
        assert own.step()["theta"] == forced.step()["theta"]
    chosen = own.step()
    other = (chosen["theta"] + 5) % len(earth.codebook)
    sent = forced.step(template=other)
    assert sent["theta"] == other
    assert sent["bits"] == sent["k"] * earth.value_bits + earth.index_bits
    assert forced.template_costs().tolist() == own.template_costs().tolist()  # the selection still ran
    after = forced.step()
    assert after["theta"] == int(np.argmin(forced.template_costs()))  # the encoder's choice again
    # A forced template differs from the framework's run; without one the run is simulate's.
    while not forced.done:
        forced.step()
    assert forced.result().steps["theta"].tolist() != mapcomm.simulate(earth, framework="as", seed=4).steps["theta"].tolist()


def test_asw_and_the_horizon_refuse_a_template_where_no_exchange_is(earth):
    m = mapcomm.Mission(earth, framework="asw", seed=1)
    refused = 0
    while not m.done and m.step_index < earth.sensor_horizon + 2:
        t = m.step_index
        try:
            row = m.step(template=0)
        except RuntimeError as e:
            assert f"step {t} has no exchange" in str(e)
            assert m.step_index == t  # nothing ran
            refused += 1
            row = m.step()
            assert not row["exchange"]
            continue
        assert row["exchange"] and row["theta"] == 0
    assert refused > 0, "asw exchanged at every step: nothing was refused"
    assert "past the Sensor's horizon" in pytest.raises(RuntimeError, m.step, template=0).value.args[0]


def test_a_refused_template_leaves_the_run_unchanged(earth):
    m = mapcomm.Mission(earth, framework="as", seed=5)
    with pytest.raises(IndexError, match=r"template 16 is not in the codebook \(0..15\)"):
        m.step(template=16)
    with pytest.raises(IndexError):
        m.step(template=-1)
    with pytest.raises(TypeError, match="template must be an integer"):
        m.step(template=1.0)
    assert m.step_index == 0
    while not m.done:
        m.step()
    assert_same_run(m.result(), mapcomm.simulate(earth, framework="as", seed=5))


def test_fi_and_u_have_no_template_to_choose(earth):
    with pytest.raises(ValueError, match="the fi framework sends no template index"):
        mapcomm.Mission(earth, framework="fi").step(template=0)
    with pytest.raises(ValueError, match="the u framework runs no Sensor"):
        mapcomm.Mission(earth, framework="u").step(template=0)


def test_the_plan_leads_to_the_goal(earth):
    m = mapcomm.Mission(earth, framework="as", seed=1)
    for _ in range(20):
        plan = m.plan
        assert plan.shape[1] == 2 and plan[-1].tolist() == list(m.goal)
        steps = np.abs(np.diff(plan, axis=0)).max(axis=1)
        assert np.all(steps == 1)  # neighbouring cells
        m.step()
