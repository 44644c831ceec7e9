#!/usr/bin/python3
"""A mapcomm.Mission loop with a hand-written template policy, beside the framework's own run.

The policy keeps every message within a bit allowance: at each exchange it picks, among the
templates whose message fits (k(theta) n_m + n_a bits over a full window), the one with the
lowest J(theta) at the Sensor's latest exchange (Mission.template_costs(); the first exchange
is left to the framework). AS itself minimises J(theta) over all templates (the paper's eq. 11,
whose lambda term already charges the bits).

  PYTHONPATH=build/python examples/mission_policy.py [--scenario scenarios/earth/scenario.yaml] \
      [--seed 1] [--allowance 150]
"""
import argparse
import os
import sys

import numpy as np

import mapcomm

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def allowance_policy(mission, message_bits, allowance):
    """The template for this step's exchange, or None for the framework's own choice."""
    costs = mission.template_costs()
    if costs.size == 0:
        return None
    fits = np.flatnonzero(message_bits <= allowance)
    if fits.size == 0:
        return int(np.argmin(message_bits))  # nothing fits: the cheapest message
    return int(fits[np.argmin(costs[fits])])


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenario", default=os.path.join(ROOT, "scenarios", "earth", "scenario.yaml"))
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--allowance", type=float, default=150.0, help="most bits per message")
    args = parser.parse_args()
    scenario = mapcomm.load_scenario(args.scenario)
    codebook = scenario.codebook
    message_bits = np.array([codebook.compressed_cells(t) * scenario.value_bits + scenario.index_bits
                             for t in range(len(codebook))])

    mission = mapcomm.Mission(scenario, framework="as", seed=args.seed)
    overruled = 0
    while not mission.done:
        exchange = mission.sensor_position is not None  # AS exchanges at every step before the horizon
        theta = allowance_policy(mission, message_bits, args.allowance) if exchange else None
        row = mission.step(template=theta)
        if row["exchange"] and row["theta"] != int(np.argmin(mission.template_costs())):
            overruled += 1  # the framework would have sent another template at this step
    policy = mission.summary()
    own = mapcomm.simulate(scenario, framework="as", seed=args.seed).summary
    fi = mapcomm.simulate(scenario, framework="fi", seed=args.seed).summary
    print(f"{scenario.name} seed {args.seed}, allowance {args.allowance:g} bits per message:")
    for name, s in (("policy", policy), ("as", own), ("fi", fi)):
        print(f"  {name:>6}: {s['steps']:>4} steps, cost C {s['accumulated_cost']:8.2f}, bits B {s['bits_total']:>7}, "
              f"{s['messages']:>4} messages, {'reached' if s['reached_goal'] else 'did NOT reach'} the goal")
    print(f"  the policy overruled AS's own template at {overruled} of {policy['messages']} exchanges")
    return 0


if __name__ == "__main__":
    sys.exit(main())
