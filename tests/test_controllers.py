"""Classical controllers on hand-built snapshots (no SUMO), and Webster's fixed-time plan."""

from types import SimpleNamespace

import numpy as np
import pytest

from tsc_kit.controllers import (
    CONTROLLERS,
    Actuated,
    FixedTime,
    LongestQueueFirst,
    MaxPressure,
    best_phase,
    make_controller,
    mean_pcu,
    webster_plan,
)
from tsc_kit.options import SimOptions
from tsc_kit.sim.demand import MIXES
from tsc_kit.sim.scenario import Intersection, Movement
from tsc_kit.state import empty_snapshot

KIT = Intersection.from_net()  # lanes 0,1 = N, 2,3 = E, 4,5 = S, 6,7 = W; phase 0 = N-S, 1 = E-W


def snapshot(halting=(), moving=(), out_halting=None, green=0, time_s=0.0, n_lanes=8, n_out=8):
    """Vehicles per incoming lane: `halting[k]` stopped (0 m/s) and `moving[k]` at 10 m/s."""
    lanes, speeds = [], []
    for counts, speed in ((halting, 0.0), (moving, 10.0)):
        for lane, n in enumerate(counts):
            lanes += [lane] * n
            speeds += [speed] * n
    out = np.zeros(n_out, int) if out_halting is None else np.asarray(out_halting)
    return empty_snapshot(n_lanes, n_out, green=green, time_s=time_s, veh_lane=np.array(lanes, int),
                          speed=np.array(speeds), mass=np.full(len(lanes), 1500.0),
                          waiting=np.zeros(len(lanes)), out_halting=out, out_vehicles=out)


def two_lane_intersection():
    """A toy signal: lane 0 -> out 0 has green in phase 0, lane 1 -> out 1 in phase 1."""
    return Intersection(KIT.net_file, "toy", ("a_0", "b_0"), ("c_0", "d_0"), np.full(2, 25.0), np.full(2, 25.0),
                        (Movement(0, 0, 0, "s"), Movement(1, 1, 1, "s")), ("Gr", "rG"), ())


# ----------------------------------------------------------------------------- ties
def test_best_phase_keeps_the_current_green_on_a_tie_else_takes_the_lowest_index():
    assert best_phase([3, 3], current=1) == 1
    assert best_phase([1, 5, 5], current=0) == 1
    assert best_phase([1, 5, 2], current=2) == 1


# ----------------------------------------------------------------------------- Max Pressure
def test_max_pressure_runs_the_phase_with_the_longer_incoming_queues():
    mp = MaxPressure(KIT)
    assert mp.act(snapshot(halting=[0, 0, 4, 0, 0, 0, 0, 1], green=0)) == 1  # E-W queues
    assert mp.act(snapshot(halting=[2, 0, 0, 0, 0, 3, 0, 0], green=1)) == 0  # N-S queues


def test_max_pressure_counts_halting_vehicles_only():
    # four moving vehicles on a N-S lane, one stopped on an E-W lane: only the stopped one queues
    assert MaxPressure(KIT).act(snapshot(halting=[0, 0, 1], moving=[4], green=0)) == 1
    assert MaxPressure(KIT, queue="vehicles").act(snapshot(halting=[0, 0, 1], moving=[4], green=1)) == 0


def test_max_pressure_pressure_is_incoming_minus_outgoing_per_movement():
    toy = two_lane_intersection()
    state = snapshot(halting=[5, 3], out_halting=[4, 0], n_lanes=2, n_out=2, green=0)
    assert MaxPressure(toy).pressures(state).tolist() == [1.0, 3.0]  # 5 - 4 and 3 - 0
    assert MaxPressure(toy).act(state) == 1  # the blocked exit makes phase 0 worth less
    assert LongestQueueFirst(toy).act(state) == 0  # LQF ignores the exits


def test_on_the_kit_intersection_max_pressure_is_twice_the_lqf_queue():
    # every lane feeds two movements of its phase and every exit is fed once by each phase, so the
    # exits cancel out: Max Pressure and LQF pick the same phase here (documented in controllers.py)
    state = snapshot(halting=[3, 1, 0, 2, 4, 0, 1, 1], out_halting=[2, 0, 5, 1, 0, 0, 3, 0])
    assert MaxPressure(KIT).pressures(state).tolist() == (2 * LongestQueueFirst(KIT).queues(state)
                                                          - state.out_halting.sum()).tolist()


def test_max_pressure_rejects_an_unknown_queue_definition():
    with pytest.raises(ValueError, match="halting"):
        MaxPressure(queue="length")


# ----------------------------------------------------------------------------- LQF
def test_lqf_counts_each_lane_once_and_picks_the_most_halting_vehicles():
    lqf = LongestQueueFirst(KIT)
    state = snapshot(halting=[3, 0, 2, 2, 0, 0, 0, 0], green=0)
    assert lqf.queues(state).tolist() == [3.0, 4.0]
    assert lqf.act(state) == 1
    assert lqf.act(snapshot(halting=[1, 0, 1], green=1)) == 1  # a tie: the current green stays
    assert lqf.act(snapshot(green=0)) == 0  # nobody waits: no switch


# ----------------------------------------------------------------------------- fixed time
def test_webster_cycle_for_the_mean_demand():
    plan = webster_plan(KIT)
    # mean demand: 400 through + 100 left + 100 right = 600 veh/h per approach over 2 lanes
    assert plan.flow_ratios == pytest.approx((600 / 3600, 600 / 3600))
    assert plan.lost_s == 8.0  # two phases x (2 s yellow + 2 s start-up)
    assert plan.cycle_s == pytest.approx((1.5 * 8 + 5) / (1 - 1 / 3))  # 25.5 s
    assert sum(plan.greens_s) == pytest.approx(plan.cycle_s - plan.lost_s)
    assert plan.slots_s == (15, 15) and plan.run_cycle_s == 30
    assert "25.5 s" in plan.describe()


def test_webster_heavier_vehicles_lengthen_the_cycle_and_overload_is_refused():
    pcu = mean_pcu(MIXES["heterogeneous"])
    assert mean_pcu(MIXES["homogeneous"]) == pytest.approx(1.0) and pcu > 1.0
    assert webster_plan(KIT, pcu=pcu).cycle_s > webster_plan(KIT).cycle_s
    with pytest.raises(ValueError, match="Y = "):
        webster_plan(KIT, {"s": (2000, 2000), "l": (500, 500), "r": (500, 500)})


def test_webster_slots_respect_the_minimum_and_maximum_green():
    light = webster_plan(KIT, {"s": (10, 10), "l": (1, 1), "r": (1, 1)}, min_green_s=10)
    assert all(s >= 10 + 2 for s in light.slots_s)
    heavy = webster_plan(KIT, {"s": (800, 800), "l": (200, 200), "r": (200, 200)}, max_green_s=20)
    assert heavy.greens_s[0] > 20 and heavy.slots_s == (20, 20)


def test_fixed_time_follows_the_clock():
    ft = FixedTime()  # Webster's 15 + 15 s for the kit's defaults
    assert [ft.act(empty_snapshot(time_s=t)) for t in (0, 10, 15, 25, 30, 45)] == [0, 0, 1, 1, 0, 1]
    custom = FixedTime(slots_s=(10, 20))
    assert [custom.act(empty_snapshot(time_s=t)) for t in (0, 5, 10, 25, 30)] == [0, 0, 1, 1, 0]


def test_fixed_time_reset_computes_the_plan_of_the_env_and_checks_the_slots():
    env = SimpleNamespace(intersection=KIT, demand_ranges={"s": (300, 500), "l": (50, 150), "r": (50, 150)},
                          mix=MIXES["homogeneous"], streams=None, options=SimOptions())  # the env's scenario
    ft = FixedTime()
    ft.reset(env)
    assert ft.plan.cycle_s == pytest.approx(25.5)
    with pytest.raises(ValueError, match="2 green phases"):
        FixedTime(slots_s=(10, 10, 10)).reset(env)
    with pytest.raises(ValueError, match="positive"):
        FixedTime(slots_s=(10, 0))
    slow = SimpleNamespace(**{**vars(env), "options": SimOptions(delta_t=10, yellow_s=3, min_green_s=10)})
    ft.reset(slow)  # the timing rules come from the env's options
    assert ft.plan == webster_plan(KIT, env.demand_ranges, yellow_s=3, delta_t=10, min_green_s=10)


# ----------------------------------------------------------------------------- actuated, registry
def test_actuated_asks_for_sumos_program_and_checks_the_env():
    act = Actuated()
    assert act.env_options == {"tls_program": "actuated"}
    assert act.act(empty_snapshot(green=1)) == 1
    with pytest.raises(ValueError, match="tls_program='actuated'"):
        act.reset(SimpleNamespace(options=SimOptions()))


def test_make_controller_by_name_and_unknown_names_list_the_valid_ones():
    assert set(CONTROLLERS) == {"max-pressure", "lqf", "fixed-time", "green-wave", "actuated", "static"}
    assert isinstance(make_controller("lqf"), LongestQueueFirst)
    assert make_controller("max-pressure", queue="vehicles").queue == "vehicles"
    with pytest.raises(ValueError, match="actuated.*fixed-time.*lqf.*max-pressure"):
        make_controller("max_pressure")
